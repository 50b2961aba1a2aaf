"""Every claim criterion on synthetic tables, once for each verdict."""

import numpy as np
import pandas as pd

from reproisar.study import claims as C


def conv(values, status="converged"):
    return pd.DataFrame({"iteration": range(len(values)), "sum_rate_bps": values, "status": status})


def test_fig3_both_ways():
    assert C.fig3_monotone(conv([1.0, 2.0, 2.0, 3.0])).verdict == C.REPRODUCED
    assert C.fig3_monotone(conv([1.0, 2.0, 1.5])).verdict == C.NOT_REPRODUCED
    assert C.fig3_monotone(conv([1.0])).verdict == C.NOT_TESTABLE
    assert C.fig3_five_iterations(conv(np.arange(6.0))).verdict == C.REPRODUCED
    assert C.fig3_five_iterations(conv(np.arange(21.0))).verdict == C.NOT_REPRODUCED
    assert C.fig3_five_iterations(conv(np.arange(6.0), "iteration_cap")).verdict == C.NOT_REPRODUCED


def traj(spans, zspan=50.0, status="converged"):
    rows = []
    for T, span in spans.items():
        n = 5
        rows.append(pd.DataFrame({"duration_s": T, "status": status, "x_m": np.linspace(0, span, n),
                                  "y_m": np.zeros(n), "z_m": np.linspace(100, 100 + zspan, n)}))
    return pd.concat(rows, ignore_index=True)


def test_fig4_both_ways():
    assert C.fig4_range(traj({20: 100, 30: 200, 40: 300})).verdict == C.REPRODUCED
    assert C.fig4_range(traj({20: 100, 30: 300, 40: 200})).verdict == C.NOT_REPRODUCED
    assert C.fig4_range(traj({20: 100})).verdict == C.NOT_TESTABLE
    assert C.fig4_altitude_varies(traj({20: 1, 30: 2}, zspan=50)).verdict == C.REPRODUCED
    assert C.fig4_altitude_varies(traj({20: 1, 30: 2}, zspan=1)).verdict == C.NOT_REPRODUCED


def sweep(x, isarac, comm, col, status=None):
    return pd.DataFrame({col: x, "isarac_status": status or ["converged"] * len(x), "isarac_sum_rate_bps": isarac,
                         "comm_only_status": "optimal", "comm_only_sum_rate_bps": comm})


def test_fig5_both_ways():
    x = [10, 20, 30, 40]
    sat = sweep(x, [100, 180, 195, 196], [90, 170, 190, 195], "duration_s")
    lin = sweep(x, [100, 200, 300, 400], [99, 199, 299, 401], "duration_s")
    assert C.fig5_rises_then_saturates(sat).verdict == C.REPRODUCED
    assert C.fig5_rises_then_saturates(lin).verdict == C.NOT_REPRODUCED
    assert C.fig5_beats_comm_only(sat).verdict == C.REPRODUCED
    assert C.fig5_beats_comm_only(lin).verdict == C.NOT_REPRODUCED  # loses at T = 40
    infeasible = sweep(x, [100, 180, 195, np.nan], [90, 170, 190, 195], "duration_s",
                       ["converged"] * 3 + ["infeasible"])
    assert C.fig5_beats_comm_only(infeasible).verdict == C.NOT_REPRODUCED


def test_fig6_both_ways():
    x = [30, 40, 50, 60, 70]
    sat = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")
    rising = sweep(x, [100, 150, 180, 230, 280], [90, 140, 170, 171, 171], "p_max_w")
    assert C.fig6_rises_then_saturates(sat).verdict == C.REPRODUCED
    assert C.fig6_rises_then_saturates(rising).verdict == C.NOT_REPRODUCED
    assert C.fig6_rises_then_saturates(sweep([30, 40], [1, 2], [1, 1], "p_max_w")).verdict == C.NOT_TESTABLE
    assert C.fig6_beats_comm_only(sat).verdict == C.REPRODUCED


def traces(power_by_p, speed_by_p=None, dt=0.5):
    rows = []
    for p, power in power_by_p.items():
        n = len(power)
        speed = speed_by_p[p] if speed_by_p else np.full(n, 10.0)
        rows.append(pd.DataFrame({"p_max_w": p, "status": "converged", "t_s": dt * np.arange(1, n + 1),
                                  "power_w": power, "speed_mps": speed}))
    return pd.concat(rows, ignore_index=True)


def test_fig7_both_ways():
    n = 60
    capped = traces({45.0: np.full(n, 45.0), 50.0: np.full(n, 50.0)})
    below = traces({45.0: np.full(n, 40.0), 50.0: np.full(n, 50.0)})
    assert C.fig7_hugs_cap(capped).verdict == C.REPRODUCED
    assert C.fig7_hugs_cap(below).verdict == C.NOT_REPRODUCED
    vary = traces({55.0: np.linspace(45.0, 54.0, n), 60.0: np.linspace(40.0, 58.0, n)})
    flat = traces({55.0: np.full(n, 50.0), 60.0: np.full(n, 50.0)})
    assert C.fig7_varies_below_cap(vary).verdict == C.REPRODUCED
    assert C.fig7_varies_below_cap(flat).verdict == C.NOT_REPRODUCED
    assert C.fig7_c9_binds(flat, 1500.0).verdict == C.REPRODUCED
    assert C.fig7_c9_binds(traces({55.0: np.full(n, 40.0), 60.0: np.full(n, 40.0)}), 1500.0).verdict \
        == C.NOT_REPRODUCED


def test_fig8_both_ways():
    n = 60
    decline = np.r_[np.linspace(80, 20, 20), np.full(n - 20, 20.0)]
    ok = traces({45.0: np.full(n, 50.0), 50.0: np.full(n, 50.0)}, {45.0: decline, 50.0: decline * 1.01})
    assert C.fig8_declines_then_stabilizes(ok).verdict == C.REPRODUCED
    assert C.fig8_pmax_marginal(ok).verdict == C.REPRODUCED
    flat = traces({45.0: np.full(n, 50.0), 50.0: np.full(n, 50.0)},
                  {45.0: np.full(n, 20.0), 50.0: np.full(n, 40.0)})
    assert C.fig8_declines_then_stabilizes(flat).verdict == C.NOT_REPRODUCED
    assert C.fig8_pmax_marginal(flat).verdict == C.NOT_REPRODUCED


def fig9(bi_rate, single_rate, single_status, bi_floor, single_floor):
    n = len(bi_rate)
    return pd.DataFrame({"snr_min_db": np.linspace(-30, 20, n), "bistatic_status": "converged",
                         "bistatic_sum_rate_bps": bi_rate, "bistatic_floor_ratio": bi_floor,
                         "single_haps_status": single_status, "single_haps_sum_rate_bps": single_rate,
                         "single_haps_floor_ratio": single_floor})


def test_fig9_both_ways():
    good = fig9([100.0, 100.0, 99.9, 99.9], [100.0, 90.0, np.nan, np.nan],
                ["optimal", "optimal", "infeasible", "infeasible"], [1e-4, 1e-3, 1e-2, 5e-2], [0.1, 0.9, 3, 30])
    bad = fig9([100.0, 90.0, 80.0, 70.0], [100.0, 100.0, np.nan, np.nan],
               ["optimal", "optimal", "infeasible", "infeasible"], [1e-2, 0.1, 0.5, 0.9], [0.1, 0.5, 0.7, 0.9])
    assert C.fig9_bistatic_flat(good).verdict == C.REPRODUCED
    assert C.fig9_bistatic_flat(bad).verdict == C.NOT_REPRODUCED
    assert C.fig9_single_degrades_then_infeasible(good).verdict == C.REPRODUCED
    assert C.fig9_single_degrades_then_infeasible(bad).verdict == C.NOT_REPRODUCED  # a cliff, no degradation
    assert C.fig9_single_floor_crosses(good).verdict == C.REPRODUCED
    assert C.fig9_single_floor_crosses(bad).verdict == C.NOT_REPRODUCED
    assert C.fig9_bistatic_floor_far_below(good).verdict == C.REPRODUCED
    assert C.fig9_bistatic_floor_far_below(bad).verdict == C.NOT_REPRODUCED


def test_evaluate_covers_every_claim_and_marks_missing_tables():
    df = C.evaluate({"fig3_convergence": conv([1.0, 2.0])}, 1500.0)
    assert list(df.claim_id) == list(C.CHECKS)
    assert set(df.verdict) <= {C.REPRODUCED, C.NOT_REPRODUCED, C.NOT_TESTABLE}
    assert (df[df.claim_id.str.startswith("fig9")].verdict == C.NOT_TESTABLE).all()
    for col in ("claim_id", "figure", "claim", "evidence", "criterion", "verdict"):
        assert col in df.columns


def test_new_claims_both_ways():
    x = [30, 40, 50, 60, 70]
    up = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")
    down = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 160, 150], "p_max_w")
    assert C.fig6_both_improve(up).verdict == C.REPRODUCED
    assert C.fig6_both_improve(down).verdict == C.NOT_REPRODUCED
    rises = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1, 0.9, 3, 30])
    falls = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1, 0.9, 0.9, 30])
    assert C.fig9_single_floor_rises(rises).verdict == C.REPRODUCED
    assert C.fig9_single_floor_rises(falls).verdict == C.NOT_REPRODUCED


def test_audited_thresholds_sit_at_their_strength_words():
    from reproisar.study.criteria import CLEAR, SMALL

    x = [30, 40, 50, 60, 70]
    # 'a clear advantage' is a 1 % gain: 0.5 % is not enough, 2 % is
    small_gain = sweep(x, [100.5] * 5, [100.0] * 5, "p_max_w")
    clear_gain = sweep(x, [102.0] * 5, [100.0] * 5, "p_max_w")
    assert C.fig6_beats_comm_only(small_gain).verdict == C.NOT_REPRODUCED
    assert C.fig6_beats_comm_only(clear_gain).verdict == C.REPRODUCED
    assert C.fig5_beats_comm_only(sweep(x, [100.5] * 5, [100.0] * 5, "duration_s")).verdict == C.REPRODUCED
    # 'not throughout at the peak': touching the cap in some slots is allowed, holding it in 90 % is not
    n = 60
    some = traces({55.0: np.r_[np.full(20, 55.0), np.linspace(40, 54, n - 20)],
                   60.0: np.r_[np.full(20, 60.0), np.linspace(40, 58, n - 20)]})
    most = traces({55.0: np.r_[np.full(57, 55.0), [45.0] * 3], 60.0: np.r_[np.full(57, 60.0), [45.0] * 3]})
    assert C.fig7_varies_below_cap(some).verdict == C.REPRODUCED
    assert C.fig7_varies_below_cap(most).verdict == C.NOT_REPRODUCED
    # 'almost stable' is a spread of at most 10 %
    assert SMALL == 0.10 and CLEAR == 0.01
    flat9 = fig9([100.0, 95.0, 92.0, 91.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)
    assert C.fig9_bistatic_flat(flat9).verdict == C.REPRODUCED


def test_every_claim_quotes_the_paper_verbatim_at_its_line():
    from pathlib import Path

    from reproisar.study.criteria import CHANGES, QUOTES, SECTION_IV_LINES

    # the paper's LaTeX source lives in shared/seeds beside the repository (the session's and CI's layout)
    repo = Path(__file__).resolve().parents[1]
    found = [p for d in (repo.parent, repo.parent.parent) for p in (d / "shared" / "seeds").glob("000_*.txt")]
    assert found, f"the paper's source shared/seeds/000_*.txt was not found beside {repo}"
    seed = found[0]
    lines = seed.read_text(encoding="utf-8").splitlines()
    assert set(QUOTES) == set(C.CHECKS) and set(CHANGES) <= set(C.CHECKS)
    for cid, quotes in QUOTES.items():
        for line, quote in quotes:
            assert SECTION_IV_LINES[0] <= line <= SECTION_IV_LINES[1], (cid, line)
            assert quote in lines[line - 1], (cid, line, quote)
    df = C.evaluate({}, 1500.0)
    assert all(q.startswith("l. ") for q in df.quote)


def test_margins_agree_with_verdicts():
    """The margin a search climbs never disagrees with the verdict: > 0 when reproduced, < 0 when not."""
    x = [30, 40, 50, 60, 70]
    n = 60
    cases = [
        C.fig3_monotone(conv([1.0, 2.0, 3.0])), C.fig3_monotone(conv([1.0, 3.0, 2.0])),
        C.fig5_beats_comm_only(sweep(x, [101.0] * 5, [100.0] * 5, "duration_s")),
        C.fig6_beats_comm_only(sweep(x, [100.5] * 5, [100.0] * 5, "p_max_w")),
        C.fig6_both_improve(sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")),
        C.fig6_both_improve(sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 160, 150], "p_max_w")),
        C.fig7_hugs_cap(traces({45.0: np.full(n, 45.0), 50.0: np.full(n, 50.0)})),
        C.fig7_hugs_cap(traces({45.0: np.full(n, 40.0), 50.0: np.full(n, 50.0)})),
        C.fig7_varies_below_cap(traces({55.0: np.linspace(45.0, 54.0, n), 60.0: np.linspace(40.0, 58.0, n)})),
        C.fig7_varies_below_cap(traces({55.0: np.full(n, 50.0), 60.0: np.full(n, 50.0)})),
        C.fig9_bistatic_flat(fig9([100.0, 95.0, 92.0, 91.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        C.fig9_bistatic_flat(fig9([100.0, 80.0, 70.0, 60.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        C.fig9_bistatic_floor_far_below(fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        C.fig9_bistatic_floor_far_below(fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [0.5] * 4, [0.1] * 4)),
    ]
    verdicts = {c.verdict for c in cases}
    assert verdicts == {C.REPRODUCED, C.NOT_REPRODUCED}
    for c in cases:
        assert np.isfinite(c.margin) and (c.margin > 0) == (c.verdict == C.REPRODUCED), c
