"""Every claim criterion on synthetic tables, once for each verdict."""

import numpy as np
import pandas as pd

from reproisar.study import claims as CL


def conv(values, status="converged"):
    return pd.DataFrame({"iteration": range(len(values)), "sum_rate_bps": values, "status": status})


def test_fig3_both_ways():
    assert CL.fig3_monotone(conv([1.0, 2.0, 2.0, 3.0])).verdict == CL.REPRODUCED
    assert CL.fig3_monotone(conv([1.0, 2.0, 1.5])).verdict == CL.NOT_REPRODUCED
    assert CL.fig3_monotone(conv([1.0])).verdict == CL.NOT_TESTABLE
    assert CL.fig3_five_iterations(conv(np.arange(6.0))).verdict == CL.REPRODUCED
    assert CL.fig3_five_iterations(conv(np.arange(21.0))).verdict == CL.NOT_REPRODUCED
    assert CL.fig3_five_iterations(conv(np.arange(6.0), "iteration_cap")).verdict == CL.NOT_REPRODUCED


def traj(spans, zspan=50.0, status="converged"):
    rows = []
    for T, span in spans.items():
        n = 5
        rows.append(pd.DataFrame({"duration_s": T, "status": status, "x_m": np.linspace(0, span, n),
                                  "y_m": np.zeros(n), "z_m": np.linspace(100, 100 + zspan, n)}))
    return pd.concat(rows, ignore_index=True)


def test_fig4_both_ways():
    assert CL.fig4_range(traj({20: 100, 30: 200, 40: 300})).verdict == CL.REPRODUCED
    assert CL.fig4_range(traj({20: 100, 30: 300, 40: 200})).verdict == CL.NOT_REPRODUCED
    assert CL.fig4_range(traj({20: 100})).verdict == CL.NOT_TESTABLE
    # a longer path that starts like the shorter one is "simply extended"; a re-optimized one is not
    short = pd.DataFrame({"duration_s": 20, "status": "converged", "slot": range(5), "x_m": np.linspace(0, 100, 5),
                          "y_m": 0.0, "z_m": 100.0})
    long_ = pd.DataFrame({"duration_s": 40, "status": "converged", "slot": range(9), "x_m": np.linspace(0, 200, 9),
                          "y_m": 0.0, "z_m": 100.0})
    ext = pd.concat([short, long_], ignore_index=True)  # the 40 s path begins with the 20 s path exactly
    distinct = ext.copy()
    distinct.loc[distinct.duration_s == 40, "y_m"] += 50.0
    assert CL.fig4_distinct_shapes(ext).verdict == CL.NOT_REPRODUCED
    assert CL.fig4_distinct_shapes(distinct).verdict == CL.REPRODUCED
    beam = traj({20: 100, 30: 200}).assign(scene_off_boresight_rad=0.1, half_beamwidth_rad=0.15,
                                           beam_x_m=lambda d: d.x_m, beam_y_m=lambda d: d.y_m)
    assert CL.fig4_scene_in_beam(beam).verdict == CL.REPRODUCED
    assert CL.fig4_scene_in_beam(beam.assign(scene_off_boresight_rad=0.2)).verdict == CL.NOT_REPRODUCED
    assert CL.fig4_projection_expands(beam).verdict == CL.REPRODUCED


def variants(free, fixed, unguarded, status="converged"):
    """A Fig. 3 table with the safeguarded run and its variants (sum-rate histories)."""
    rows = []
    for name, h in (("safeguarded", free), ("fixed_altitude", fixed), ("unguarded", unguarded),
                    ("tol_paper", free + [free[-1]] * 6)):
        rows.append(pd.DataFrame({"variant": name, "iteration": range(len(h)), "sum_rate_bps": h, "status": status,
                                  "iterations": len(h) - 1, "final_sum_rate_bps": h[-1], "rejected_worse": 0,
                                  "accepted_worse": 0, "z_span_m": 50.0, "tol": 1e-6}))
    return pd.concat(rows, ignore_index=True)


def test_fig3_variants_both_ways():
    t = variants([100.0, 110.0, 111.0, 111.0], [100.0, 105.0, 106.0], [100.0, 110.0, 109.0, 111.0])
    assert CL.fig3_monotone(t).verdict == CL.REPRODUCED  # judged on the safeguarded run only
    assert CL.fig3_monotone_unguarded(t).verdict == CL.NOT_REPRODUCED  # the unguarded run fell
    assert CL.fig4_altitude_matters(t).verdict == CL.REPRODUCED  # 106 vs 111: 4.5 % lower
    same = variants([100.0, 110.0, 111.0], [100.0, 110.0, 110.99], [100.0, 110.0, 111.0])
    assert CL.fig3_monotone_unguarded(same).verdict == CL.REPRODUCED
    assert CL.fig4_altitude_matters(same).verdict == CL.NOT_REPRODUCED  # 1e-4 lower: not needed
    assert "1e-10" in CL.fig3_five_iterations(t).evidence


def sweep(x, isarac, comm, col, status=None):
    return pd.DataFrame({col: x, "isarac_status": status or ["converged"] * len(x), "isarac_sum_rate_bps": isarac,
                         "comm_only_status": "optimal", "comm_only_sum_rate_bps": comm})


def test_fig5_mechanism_both_ways():
    T = np.array([10.0, 20.0, 30.0, 40.0])
    t = sweep(T, [1, 2, 3, 3], [1, 1, 1, 1], "duration_s").assign(
        p_max_w=50.0, isarac_energy_budget_j=1500.0, isarac_energy_j=np.minimum(50.0 * T, 1500.0),
        isarac_beam_to_nadir_m=200.0, comm_user_to_nadir_m=1000.0)
    assert CL.fig5_saturation_from_c9(t).verdict == CL.REPRODUCED
    assert CL.fig5_saturation_from_c9(t.assign(isarac_energy_j=1400.0)).verdict == CL.NOT_REPRODUCED  # C9 slack
    assert CL.fig5_saturation_from_c9(t[t.duration_s <= 30]).verdict == CL.NOT_REPRODUCED  # never binds
    assert CL.fig5_user_nearer_nadir(t).verdict == CL.REPRODUCED
    assert CL.fig5_user_nearer_nadir(t.assign(isarac_beam_to_nadir_m=995.0)).verdict == CL.NOT_REPRODUCED


def test_fig5_both_ways():
    x = [10, 20, 30, 40]
    sat = sweep(x, [100, 180, 195, 196], [90, 170, 190, 195], "duration_s")
    lin = sweep(x, [100, 200, 300, 400], [99, 199, 299, 401], "duration_s")
    assert CL.fig5_rises_then_saturates(sat).verdict == CL.REPRODUCED
    assert CL.fig5_rises_then_saturates(lin).verdict == CL.NOT_REPRODUCED
    assert CL.fig5_beats_comm_only(sat).verdict == CL.REPRODUCED
    assert CL.fig5_beats_comm_only(lin).verdict == CL.NOT_REPRODUCED  # loses at T = 40
    infeasible = sweep(x, [100, 180, 195, np.nan], [90, 170, 190, 195], "duration_s",
                       ["converged"] * 3 + ["infeasible"])
    assert CL.fig5_beats_comm_only(infeasible).verdict == CL.NOT_REPRODUCED


def test_fig6_both_ways():
    x = [30, 40, 50, 60, 70]
    sat = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")
    rising = sweep(x, [100, 150, 180, 230, 280], [90, 140, 170, 171, 171], "p_max_w")
    assert CL.fig6_rises_then_saturates(sat).verdict == CL.REPRODUCED
    assert CL.fig6_rises_then_saturates(rising).verdict == CL.NOT_REPRODUCED
    assert CL.fig6_rises_then_saturates(sweep([30, 40], [1, 2], [1, 1], "p_max_w")).verdict == CL.NOT_TESTABLE
    assert CL.fig6_beats_comm_only(sat).verdict == CL.REPRODUCED


def traces(power_by_p, speed_by_p=None, dt=0.5, floor=1.0, propulsion=150.0, vstar=20.0):
    rows = []
    for p, power in power_by_p.items():
        n = len(power)
        speed = speed_by_p[p] if speed_by_p else np.full(n, 10.0)
        rows.append(pd.DataFrame({"p_max_w": p, "status": "converged", "t_s": dt * np.arange(1, n + 1),
                                  "power_w": power, "speed_mps": speed, "sensing_floor_w": floor,
                                  "propulsion_w": propulsion, "isarac_energy_budget_j": 1500.0,
                                  "uav_energy_budget_j": 150.0 * n * dt, "slot_s": dt, "min_power_speed_mps": vstar}))
    return pd.concat(rows, ignore_index=True)


def test_fig7_both_ways():
    n = 60
    capped = traces({45.0: np.full(n, 45.0), 50.0: np.full(n, 50.0)})
    below = traces({45.0: np.full(n, 40.0), 50.0: np.full(n, 50.0)})
    assert CL.fig7_hugs_cap(capped).verdict == CL.REPRODUCED
    assert CL.fig7_hugs_cap(below).verdict == CL.NOT_REPRODUCED
    vary = traces({55.0: np.linspace(45.0, 54.0, n), 60.0: np.linspace(40.0, 58.0, n)})
    flat = traces({55.0: np.full(n, 50.0), 60.0: np.full(n, 50.0)})
    assert CL.fig7_varies_below_cap(vary).verdict == CL.REPRODUCED
    assert CL.fig7_varies_below_cap(flat).verdict == CL.NOT_REPRODUCED
    assert CL.fig7_c9_binds(flat).verdict == CL.REPRODUCED
    assert CL.fig7_c9_binds(traces({55.0: np.full(n, 40.0), 60.0: np.full(n, 40.0)})).verdict == CL.NOT_REPRODUCED
    assert CL.fig7_c4_governs(capped).verdict == CL.NOT_REPRODUCED  # floors at 1 W never bind at 45-50 W
    near = pd.concat([traces({45.0: np.full(n, 45.0)}, floor=44.8), traces({50.0: np.full(n, 50.0)}, floor=49.8)])
    assert CL.fig7_c4_governs(near).verdict == CL.REPRODUCED


def test_fig8_both_ways():
    n = 60
    decline = np.r_[np.linspace(80, 20, 20), np.full(n - 20, 20.0)]
    ok = traces({45.0: np.full(n, 50.0), 50.0: np.full(n, 50.0)}, {45.0: decline, 50.0: decline * 1.01})
    assert CL.fig8_declines_then_stabilizes(ok).verdict == CL.REPRODUCED
    assert CL.fig8_pmax_marginal(ok).verdict == CL.REPRODUCED
    flat = traces({45.0: np.full(n, 50.0), 50.0: np.full(n, 50.0)},
                  {45.0: np.full(n, 20.0), 50.0: np.full(n, 40.0)})
    assert CL.fig8_declines_then_stabilizes(flat).verdict == CL.NOT_REPRODUCED
    assert CL.fig8_pmax_marginal(flat).verdict == CL.NOT_REPRODUCED
    # a 2 % "decline" smaller than the plateau's own zig-zag does not stand out
    zigzag = np.r_[np.full(12, 20.4), np.tile([19.0, 21.0], (n - 12) // 2)]
    assert CL.fig8_declines_then_stabilizes(traces({45.0: np.full(n, 45.0)}, {45.0: zigzag})).verdict \
        == CL.NOT_REPRODUCED
    assert CL.fig8_plateau_min_power(ok).verdict == CL.REPRODUCED  # plateau 20 m/s, V* 20 m/s
    assert CL.fig8_plateau_min_power(flat).verdict == CL.NOT_REPRODUCED  # 40 m/s
    assert CL.fig8_c3_binds(ok).verdict == CL.REPRODUCED
    assert CL.fig8_c3_binds(traces({45.0: np.full(n, 45.0)}, propulsion=120.0)).verdict == CL.NOT_REPRODUCED
    ordered = traces({45.0: np.full(n, 45.0), 50.0: np.full(n, 50.0), 55.0: np.full(n, 50.0)},
                     {45.0: np.full(n, 20.0), 50.0: np.full(n, 20.1), 55.0: np.full(n, 20.2)})
    assert CL.fig8_ordered_shifts(ordered).verdict == CL.REPRODUCED
    same = traces({50.0: np.full(n, 50.0), 55.0: np.full(n, 50.0)}, {50.0: np.full(n, 20.0), 55.0: np.full(n, 20.0)})
    assert CL.fig8_ordered_shifts(same).verdict == CL.NOT_REPRODUCED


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
    assert CL.fig9_bistatic_flat(good).verdict == CL.REPRODUCED
    assert CL.fig9_bistatic_flat(bad).verdict == CL.NOT_REPRODUCED
    assert CL.fig9_single_degrades_then_infeasible(good).verdict == CL.REPRODUCED
    assert CL.fig9_single_degrades_then_infeasible(bad).verdict == CL.NOT_REPRODUCED  # a cliff, no degradation
    assert CL.fig9_single_floor_crosses(good).verdict == CL.REPRODUCED
    assert CL.fig9_single_floor_crosses(bad).verdict == CL.NOT_REPRODUCED
    assert CL.fig9_bistatic_floor_far_below(good).verdict == CL.REPRODUCED
    assert CL.fig9_bistatic_floor_far_below(bad).verdict == CL.NOT_REPRODUCED
    assert CL.fig9_less_sensitive(good).verdict == CL.REPRODUCED  # single falls 10 % where bistatic is flat
    assert CL.fig9_less_sensitive(fig9([100.0, 100.0, 99.9, 99.9], [100.0, 100.0, np.nan, np.nan],
                                      ["optimal", "optimal", "infeasible", "infeasible"], [1e-4] * 4,
                                      [0.1, 0.9, 3, 30])).verdict == CL.NOT_REPRODUCED  # equal until the cliff
    assert CL.conclusion_monotone_decrease(bad).verdict == CL.REPRODUCED  # 100 → 70, monotone
    assert CL.conclusion_monotone_decrease(good).verdict == CL.NOT_REPRODUCED  # 0.1 % is not a 1 % decrease


def test_evaluate_covers_every_claim_and_marks_missing_tables():
    df = CL.evaluate({"fig3_convergence": conv([1.0, 2.0])})
    assert list(df.claim_id) == list(CL.REGISTRY)
    assert set(df.verdict) <= {CL.REPRODUCED, CL.NOT_REPRODUCED, CL.NOT_TESTABLE}
    assert (df[df.claim_id.str.startswith("fig9")].verdict == CL.NOT_TESTABLE).all()
    for col in ("claim_id", "figure", "claim", "evidence", "criterion", "verdict", "kind"):
        assert col in df.columns
    from reproisar.study.kinds import KIND_NAMES

    assert set(df.kind) <= set(KIND_NAMES)


def test_new_claims_both_ways():
    x = [30, 40, 50, 60, 70]
    up = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")
    down = sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 160, 150], "p_max_w")
    assert CL.fig6_both_improve(up).verdict == CL.REPRODUCED
    assert CL.fig6_both_improve(down).verdict == CL.NOT_REPRODUCED
    rises = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1, 0.9, 3, 30])
    falls = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1, 0.9, 0.9, 30])
    assert CL.fig9_single_floor_rises(rises).verdict == CL.REPRODUCED
    assert CL.fig9_single_floor_rises(falls).verdict == CL.NOT_REPRODUCED


def test_audited_thresholds_sit_at_their_strength_words():
    from reproisar.study.criteria import CLEAR, SMALL

    x = [30, 40, 50, 60, 70]
    # 'a clear advantage' is a 1 % gain: 0.5 % is not enough, 2 % is
    small_gain = sweep(x, [100.5] * 5, [100.0] * 5, "p_max_w")
    clear_gain = sweep(x, [102.0] * 5, [100.0] * 5, "p_max_w")
    assert CL.fig6_beats_comm_only(small_gain).verdict == CL.NOT_REPRODUCED
    assert CL.fig6_beats_comm_only(clear_gain).verdict == CL.REPRODUCED
    assert CL.fig5_beats_comm_only(sweep(x, [100.5] * 5, [100.0] * 5, "duration_s")).verdict == CL.REPRODUCED
    # 'not throughout at the peak': touching the cap in some slots is allowed, holding it in 90 % is not
    n = 60
    some = traces({55.0: np.r_[np.full(20, 55.0), np.linspace(40, 54, n - 20)],
                   60.0: np.r_[np.full(20, 60.0), np.linspace(40, 58, n - 20)]})
    most = traces({55.0: np.r_[np.full(57, 55.0), [45.0] * 3], 60.0: np.r_[np.full(57, 60.0), [45.0] * 3]})
    assert CL.fig7_varies_below_cap(some).verdict == CL.REPRODUCED
    assert CL.fig7_varies_below_cap(most).verdict == CL.NOT_REPRODUCED
    # 'almost stable' is a spread of at most 10 %
    assert SMALL == 0.10 and CLEAR == 0.01
    flat9 = fig9([100.0, 95.0, 92.0, 91.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)
    assert CL.fig9_bistatic_flat(flat9).verdict == CL.REPRODUCED


def paper_source():
    """The paper's LaTeX source: $REPROISAR_PAPER, else shared/seeds/000_*.txt beside the repository (the layout
    the README documents); None if neither exists."""
    import os
    from pathlib import Path

    if os.environ.get("REPROISAR_PAPER"):
        return Path(os.environ["REPROISAR_PAPER"])
    repo = Path(__file__).resolve().parents[1]
    found = sorted(p for d in (repo.parent, repo.parent.parent) for p in (d / "shared" / "seeds").glob("000_*.txt"))
    return found[0] if found else None


def test_every_claim_quotes_the_paper_verbatim_at_its_line():
    import os

    import pytest

    from reproisar.study.criteria import AUDITS, QUOTED_LINES

    audits = {n for n, _, _ in AUDITS}
    assert all(r.quotes and {n for n, *_ in r.changes} <= audits for r in CL.REGISTRY.values())
    df = CL.evaluate({})
    assert all(q.startswith("l. ") for q in df.quote)
    seed = paper_source()
    if seed is None or not seed.is_file():
        where = seed or "no $REPROISAR_PAPER and no shared/seeds/000_*.txt beside the repository"
        why = f"the paper's LaTeX source was not found ({where}); the quotes were not checked against it"
        if os.environ.get("REPROISAR_REQUIRE_PAPER"):  # .ci/run sets it: there the check must run
            pytest.fail(why)
        pytest.skip(why)
    lines = seed.read_text(encoding="utf-8").splitlines()
    for cid, r in CL.REGISTRY.items():
        for line, quote in r.quotes:
            assert QUOTED_LINES[0] <= line <= QUOTED_LINES[1], (cid, line)
            assert quote in lines[line - 1], (cid, line, quote)
    for cid, r in CL.FUTURE_WORK.items():  # the future-work sentences: the footnote of Sec. III and the closing lines
        for line, quote in r.quotes:
            assert quote in lines[line - 1], (cid, line, quote)


def test_margins_agree_with_verdicts():
    """The margin a search climbs never disagrees with the verdict: > 0 when reproduced, < 0 when not."""
    x = [30, 40, 50, 60, 70]
    n = 60
    cases = [
        CL.fig3_monotone(conv([1.0, 2.0, 3.0])), CL.fig3_monotone(conv([1.0, 3.0, 2.0])),
        CL.fig5_beats_comm_only(sweep(x, [101.0] * 5, [100.0] * 5, "duration_s")),
        CL.fig6_beats_comm_only(sweep(x, [100.5] * 5, [100.0] * 5, "p_max_w")),
        CL.fig6_both_improve(sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 171, 171], "p_max_w")),
        CL.fig6_both_improve(sweep(x, [100, 150, 180, 181, 181], [90, 140, 170, 160, 150], "p_max_w")),
        CL.fig7_hugs_cap(traces({45.0: np.full(n, 45.0), 50.0: np.full(n, 50.0)})),
        CL.fig7_hugs_cap(traces({45.0: np.full(n, 40.0), 50.0: np.full(n, 50.0)})),
        CL.fig7_varies_below_cap(traces({55.0: np.linspace(45.0, 54.0, n), 60.0: np.linspace(40.0, 58.0, n)})),
        CL.fig7_varies_below_cap(traces({55.0: np.full(n, 50.0), 60.0: np.full(n, 50.0)})),
        CL.fig9_bistatic_flat(fig9([100.0, 95.0, 92.0, 91.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        CL.fig9_bistatic_flat(fig9([100.0, 80.0, 70.0, 60.0], [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        CL.fig9_bistatic_floor_far_below(fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [1e-3] * 4, [0.1] * 4)),
        CL.fig9_bistatic_floor_far_below(fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [0.5] * 4, [0.1] * 4)),
    ]
    verdicts = {c.verdict for c in cases}
    assert verdicts == {CL.REPRODUCED, CL.NOT_REPRODUCED}
    for c in cases:
        assert np.isfinite(c.margin) and (c.margin > 0) == (c.verdict == CL.REPRODUCED), c


def test_an_explanation_is_judged_only_where_its_phenomenon_holds():
    """l. 1095's "this saturation effect is attributed to C9" explains fig5_rises_then_saturates: where the sum rate
    does not saturate, the explanation is not testable (its own test kept in the evidence), never reproduced."""
    T = np.array([10.0, 20.0, 30.0, 40.0, 50.0])
    base = dict(p_max_w=50.0, isarac_energy_budget_j=1500.0, isarac_energy_j=np.minimum(50.0 * T, 1500.0),
                isarac_beam_to_nadir_m=200.0, comm_user_to_nadir_m=1000.0)
    saturates = sweep(T, [1.0, 2.0, 3.0, 3.01, 3.02], [1.0] * 5, "duration_s").assign(**base)
    keeps_rising = sweep(T, [1.0, 2.0, 3.0, 4.0, 5.0], [1.0] * 5, "duration_s").assign(**base)
    for table, phenomenon in ((saturates, CL.REPRODUCED), (keeps_rising, CL.NOT_REPRODUCED)):
        got = CL.judge({"fig5_sum_rate_vs_T": table}, ["fig5_saturation_from_c9"])["fig5_saturation_from_c9"]
        assert CL.fig5_rises_then_saturates(table).verdict == phenomenon
        assert CL.fig5_saturation_from_c9(table).verdict == CL.REPRODUCED  # the C9 part alone holds in both
        assert got.depends_on == "fig5_rises_then_saturates"
        assert got.verdict == (CL.REPRODUCED if phenomenon == CL.REPRODUCED else CL.NOT_TESTABLE), got
    row = CL.evaluate({"fig5_sum_rate_vs_T": keeps_rising}).set_index("claim_id").loc["fig5_saturation_from_c9"]
    assert row.verdict == CL.NOT_TESTABLE and "its own test: reproduced" in row.evidence
    assert set(CL.DEPENDS_ON) <= set(CL.REGISTRY) and set(CL.DEPENDS_ON.values()) <= set(CL.REGISTRY)


def test_fig6_drops_count_only_beyond_what_the_optimizer_resolves():
    """A drop along P_max within the later point's certified gap (upper bound − rate) is no evidence: for the
    global optimum U(p2) ≥ R*(p2) ≥ R*(p1) ≥ R(p1). A drop beyond that gap, or beyond ξ without a bound, fails."""
    x = [30, 40, 50, 60, 70]
    rate = [100.0, 150.0, 180.0, 179.0, 181.0]  # a drop of 1 at 60 W (0.55 % of the rate)
    comm = [90.0, 140.0, 170.0, 171.0, 171.0]
    loose = sweep(x, rate, comm, "p_max_w").assign(upper_bound_bps=[101.0, 151.0, 181.0, 181.0, 182.0])
    tight = loose.assign(upper_bound_bps=[100.5, 150.5, 180.5, 179.5, 181.5])
    assert CL.fig6_both_improve(loose).verdict == CL.REPRODUCED  # gap 2 at 60 W > the drop of 1
    assert CL.fig6_both_improve(tight).verdict == CL.NOT_REPRODUCED  # gap 0.5 < 1: a bound the AO contradicts
    assert CL.fig6_both_improve(sweep(x, rate, comm, "p_max_w")).verdict == CL.NOT_REPRODUCED  # ξ only
    assert CL.fig6_rises_then_saturates(loose).verdict == CL.REPRODUCED
    assert CL.fig6_rises_then_saturates(tight).verdict == CL.NOT_REPRODUCED


def test_fig8_shifts_exist_and_are_small_in_any_order():
    """l. 1137 "higher values yield small shifts in steady-state velocity": every higher traced P_max shifts the
    plateau from the lowest's by at least the AO's resolution and at most 'small'; no order is asked."""
    n = 60
    power = {p: np.full(n, min(p, 50.0)) for p in (45.0, 50.0, 55.0, 60.0)}

    def at(*plateaus):
        return traces(power, {p: np.full(n, v) for p, v in zip(power, plateaus)})

    assert CL.fig8_ordered_shifts(at(20.0, 20.2, 20.1, 20.3)).verdict == CL.REPRODUCED  # unordered, 0.5-1.5 %
    assert CL.fig8_ordered_shifts(at(20.0, 19.8, 20.4, 21.0)).verdict == CL.REPRODUCED  # both signs
    assert CL.fig8_ordered_shifts(at(20.0, 20.0, 20.2, 20.4)).verdict == CL.NOT_REPRODUCED  # 50 W: no shift
    assert CL.fig8_ordered_shifts(at(20.0, 20.2, 20.4, 23.0)).verdict == CL.NOT_REPRODUCED  # 15 %: not small


def test_fig9_bistatic_floor_is_judged_against_the_budget_not_against_the_single_floor():
    """l. 1225 "remains far below the available energy budget": the normalized bistatic floor itself ≤ a tenth over
    the sweep. A floor 200 times below the single-HAPs one still fails where it reaches 0.84 of the budget."""
    single = [1.0, 10.0, 100.0, 168.0]
    near_budget = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [0.005, 0.05, 0.5, 0.84], single)
    far = fig9([1.0] * 4, [1.0] * 4, ["optimal"] * 4, [0.0005, 0.005, 0.05, 0.084], single)
    assert CL.fig9_bistatic_floor_far_below(near_budget).verdict == CL.NOT_REPRODUCED
    assert CL.fig9_bistatic_floor_far_below(far).verdict == CL.REPRODUCED


def test_the_statements_encoded_in_the_third_audit_both_ways():
    # l. 1071 "stable and fast": Algorithm 1 as printed, converged, never falling back, within 8 iterations
    def unguarded(values, status="converged"):
        return conv(values, status).assign(variant="unguarded", accepted_worse=0)

    assert CL.fig3_stable_and_fast(unguarded([1.0, 2.0, 2.5, 2.6])).verdict == CL.REPRODUCED
    assert CL.fig3_stable_and_fast(unguarded([1.0, 2.0, 1.9, 2.6])).verdict == CL.NOT_REPRODUCED  # falls back
    assert CL.fig3_stable_and_fast(unguarded(np.linspace(1, 2, 12))).verdict == CL.NOT_REPRODUCED  # 11 iterations
    # l. 1085 "approximately semicircular" (the T = 20 s beam centres) and "extended flight paths"
    ang = np.linspace(0.0, np.pi, 41)

    def fig4(beam_xy, durations=(20.0,), lengths=None):
        rows = []
        for k, T in enumerate(durations):
            n = len(beam_xy)
            x = np.linspace(0.0, (lengths or [100.0 * (k + 1)] * len(durations))[k], n)
            rows.append(pd.DataFrame({"duration_s": T, "status": "converged", "slot": np.arange(n), "x_m": x,
                                      "y_m": 0.0, "z_m": 100.0, "beam_x_m": beam_xy[:, 0], "beam_y_m": beam_xy[:, 1]}))
        return pd.concat(rows, ignore_index=True)

    half = np.c_[500 * np.cos(ang), 500 * np.sin(ang)]
    quarter = half[:21]
    assert CL.fig4_semicircular(fig4(half)).verdict == CL.REPRODUCED
    assert CL.fig4_semicircular(fig4(quarter)).verdict == CL.NOT_REPRODUCED  # a quarter circle
    assert CL.fig4_semicircular(fig4(np.c_[np.linspace(0, 1000, 41), np.zeros(41)] + 1e-3 * ang[:, None])).verdict \
        == CL.NOT_REPRODUCED  # a straight dash
    assert CL.fig4_longer_paths(fig4(half, (20.0, 30.0, 40.0), [100.0, 200.0, 300.0])).verdict == CL.REPRODUCED
    assert CL.fig4_longer_paths(fig4(half, (20.0, 30.0, 40.0), [100.0, 300.0, 200.0])).verdict == CL.NOT_REPRODUCED
    # l. 1106 "grows rapidly ... in the low-power region": a clear gain up to 50 W, every low-power point feasible
    x = [30, 40, 50, 60, 70]
    assert CL.fig6_rapid_low_power(sweep(x, [100, 104, 106, 106, 106], [90] * 5, "p_max_w")).verdict == CL.REPRODUCED
    assert CL.fig6_rapid_low_power(sweep(x, [100, 100.2, 100.5, 101, 101], [90] * 5, "p_max_w")).verdict \
        == CL.NOT_REPRODUCED
    assert CL.fig6_rapid_low_power(sweep(x, [100, 104, 106, 106, 106], [90] * 5, "p_max_w",
                                        ["infeasible"] + ["converged"] * 4)).verdict == CL.NOT_REPRODUCED
    # l. 1122 "simultaneously constrained by C4, C8, and C9" at 55 and 60 W
    n = 60
    def capped_and_floored(p, floor=40.0):  # 10 slots at the cap, 10 at the floor, the rest so that Σ P δ = E^s
        return np.r_[np.full(10, p), np.full(10, floor), np.full(n - 20, (3000.0 - 10 * p - 10 * floor) / (n - 20))]

    both = traces({55.0: capped_and_floored(55.0), 60.0: capped_and_floored(60.0)}, floor=40.0)
    assert CL.fig7_c4_c8_c9_together(both).verdict == CL.REPRODUCED
    no_floor = traces({55.0: capped_and_floored(55.0), 60.0: capped_and_floored(60.0)}, floor=20.0)
    assert CL.fig7_c4_c8_c9_together(no_floor).verdict == CL.NOT_REPRODUCED  # C4 never binds
    flat = traces({55.0: np.full(n, 50.0), 60.0: np.full(n, 50.0)})
    assert CL.fig7_c4_c8_c9_together(flat).verdict == CL.NOT_REPRODUCED  # C9 only
    # l. 1137 "Lower P_max values slightly reduce the UAV's adjustment margin" (the speed range)
    base = np.r_[np.linspace(80, 20, 20), np.full(n - 20, 20.0)]
    power = {45.0: np.full(n, 45.0), 60.0: np.full(n, 50.0)}
    slight = traces(power, {45.0: base - np.r_[np.linspace(1.0, 0, 20), np.zeros(n - 20)], 60.0: base})
    same = traces(power, {45.0: base, 60.0: base})
    assert CL.fig8_lower_pmax_less_margin(slight).verdict == CL.REPRODUCED  # 1.7 % narrower
    assert CL.fig8_lower_pmax_less_margin(same).verdict == CL.NOT_REPRODUCED
    # l. 1226 / l. 1231 "a wider feasible operating region"
    wider = fig9([1.0] * 4, [1.0, 1.0, np.nan, np.nan], ["optimal", "optimal", "infeasible", "infeasible"],
                 [1e-3] * 4, [0.1, 0.9, 3, 30])
    same_region = wider.assign(bistatic_status=["converged", "converged", "infeasible", "infeasible"])
    assert CL.fig9_wider_feasible_region(wider).verdict == CL.REPRODUCED
    assert CL.fig9_wider_feasible_region(same_region).verdict == CL.NOT_REPRODUCED


def test_each_claim_is_written_once_in_the_source():
    """A claim id appears in exactly one module under src/ (its registration, in its figure's module), and every
    registered claim is judged (CL.csv has its row), quoted and classified."""
    import re
    from pathlib import Path

    from reproisar.study.kinds import KIND_NAMES

    src = Path(CL.__file__).resolve().parents[2]
    texts = {p: p.read_text(encoding="utf-8") for p in src.rglob("*") if p.suffix in (".py", ".j2", ".md", ".yaml")}
    df = CL.evaluate({}).set_index("claim_id")
    for cid, r in CL.REGISTRY.items():
        where = [p for p, s in texts.items() if re.search(rf"\b{cid}\b", s)]
        assert [p.name for p in where] == [Path(r.check.__wrapped__.__code__.co_filename).name], (cid, where)
        assert cid in df.index and r.quote and df.loc[cid, "kind"] == r.kind in KIND_NAMES
