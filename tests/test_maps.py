"""The claim map (reproisar.study.maps): its coordinates, the physical sets they map to, the seeded design and
its batches, and what the map says, on saved synthetic tables."""

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reproisar.study import config as C
from reproisar.study import map_dependence as D
from reproisar.study import map_findings as F
from reproisar.study import map_refine as R
from reproisar.study import maps as M
from reproisar.study.claims import REPRODUCED

CFG = C.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
BOX = CFG["box"]


def scenario_of(u):
    return C.base_scenario({**CFG, "scenario": {**CFG["scenario"], **M.point_overrides(CFG, u)}})


def corners():
    return [np.array([(k >> i) & 1 for i in range(len(M.NAMES))], float) for k in range(2 ** len(M.NAMES))]


@pytest.mark.parametrize("u", corners() + [np.full(len(M.NAMES), 0.5)], ids=lambda u: "".join(str(int(x)) for x in u))
def test_every_corner_is_a_physical_scenario_of_the_box_at_its_coordinates(u):
    o = M.point_overrides(CFG, u)
    scn = scenario_of(u)
    assert not scn.allow_unphysical
    for k, v in o.items():  # every raw value inside its documented range
        lo, hi = BOX[k]["range"]
        assert lo - 1e-9 * abs(lo) <= v <= hi + 1e-9 * abs(hi), (k, v)
    co = M.coordinates(scn)
    assert co["kappa"] == pytest.approx(0.8 + 0.4 * u[1])
    assert co["start_distance_m"] == pytest.approx(3000.0 * u[3], abs=1e-6)
    assert co["haps_radius_m"] == pytest.approx(500.0 * 10 ** u[5])
    assert co["snr_min_db"] == pytest.approx(20.0 * u[6])
    assert co["floor_scale_db"] == pytest.approx(20.0 * u[6] - 10 * math.log10(1.5e4 * 1e4 ** u[2]))
    fixed = {k: o[k] for k in ("p_max_w", "processing_gain", "uav_x0_m", "uav_y0_m", "haps_radius_m")}
    lo, hi = M.snr_range_db(CFG, fixed)
    assert co["user_snr_at_pmax_db"] == pytest.approx(lo + u[0] * (hi - lo), abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0.0, 1.0), min_size=7, max_size=7))
def test_any_point_of_the_cube_is_physical_and_lands_on_its_snr(u):
    u = np.array(u)
    scn = scenario_of(u)
    assert not scn.allow_unphysical
    fixed = {k: v for k, v in M.point_overrides(CFG, u).items()
             if k in ("p_max_w", "processing_gain", "uav_x0_m", "uav_y0_m", "haps_radius_m")}
    lo, hi = M.snr_range_db(CFG, fixed)
    assert M.coordinates(scn)["user_snr_at_pmax_db"] == pytest.approx(lo + u[0] * (hi - lo), abs=1e-9)
    assert 0.0 <= M.coordinates(scn)["start_bearing_rad"] < 2 * math.pi


def test_the_snr_carriers_move_in_their_order():
    """Below the link-budget SNR the noise figure moves first, then the gain, and the extra loss only once the
    receiver is at its worst (free space as far down as the receivers reach); above it the noise figure falls
    first, then the gain rises."""
    fixed = {"p_max_w": 50.0, "processing_gain": 1.5e6, "uav_x0_m": 0.0, "uav_y0_m": 0.0, "haps_radius_m": 1000.0}
    base = M.user_snr_at_pmax_db(C.base_scenario(CFG))
    assert set(M._carry_snr(CFG, fixed, base - 5.0)) == {"user_noise_figure_db"}
    worst_receiver = M._carry_snr(CFG, fixed, base - 9.0 + 1e-6)
    assert "extra_loss_db" not in worst_receiver and "user_rx_gain_dbi" in worst_receiver
    deep = M._carry_snr(CFG, fixed, base - 20.0)
    assert deep["user_noise_figure_db"] == BOX["user_noise_figure_db"]["range"][1]
    assert deep["user_rx_gain_dbi"] == BOX["user_rx_gain_dbi"]["range"][0]
    assert 0.0 < deep["extra_loss_db"] < BOX["extra_loss_db"]["range"][1]
    up = M._carry_snr(CFG, fixed, base + 6.0)
    assert up["user_noise_figure_db"] == BOX["user_noise_figure_db"]["range"][0] and "user_rx_gain_dbi" in up


def test_a_batch_follows_from_its_index_alone():
    m = {"seed": 7, "points": 20, "batch_size": 8}
    whole = M.design(7, 0, 20)
    for b in range(M.n_batches(m)):
        first, pts = M.batch_points(m, b)
        np.testing.assert_array_equal(pts, whole[first:first + len(pts)])
    assert len(M.batch_points(m, 2)[1]) == 4  # the last batch is short
    with pytest.raises(ValueError, match="batch 3 is outside the map's 3 batches"):
        M.batch_points(m, 3)


def test_a_point_off_the_cube_is_refused_with_its_values():
    with pytest.raises(ValueError, match=r"7 values in \[0, 1\]"):
        M.point_overrides(CFG, [0.5] * 6 + [1.5])
    row = M.judge_point(CFG, 3, [0.5] * 6 + [1.5])  # a map job keeps the point, with the reason
    assert row["point"] == 3 and "7 values in [0, 1]" in row["error"] and row["reproduced"] == 0


@pytest.mark.parametrize("value", [0, -3, 2.5, True, None])
def test_bad_map_settings_are_one_line_errors(value):
    with pytest.raises(C.ConfigError, match=r"maps.points = .*expected an integer in \[1, 100000\]"):
        C.validate_config({**CFG, "maps": {**CFG["maps"], "points": value}})


@pytest.mark.parametrize("key, value, match", [
    ("refine", {"pairs_per_claim": -1, "steps": 3},
     r"maps.refine.pairs_per_claim = -1; expected an integer in \[0, 100\]"),
    ("refine", {"pairs_per_claim": 2, "steps": 2.5}, r"maps.refine.steps = 2.5"),
    ("robustness", {"candidates": 3, "neighbours": 8, "radius": 0.0, "rounds": 1},
     r"maps.robustness.radius = 0.0; expected a number in \(0, 0.5\]"),
    ("jobs", 0, r"maps.jobs = 0; expected an integer in \[1, 1000\]")])
def test_bad_refinement_and_robustness_settings_are_one_line_errors(key, value, match):
    with pytest.raises(C.ConfigError, match=match):
        C.validate_config({**CFG, "maps": {**CFG["maps"], key: value}})


def synthetic():
    """Four points, claims a and b never together (b closest to holding at point 1), a and c together."""
    v = {"a": ["r", "r", "f", "f"], "b": ["f", "f", "r", "n"], "c": ["r", "f", "f", "r"]}
    m = {"a": [0.2, 0.1, -0.3, -0.1], "b": [-0.5, -0.05, 0.4, np.nan], "c": [0.1, -0.2, -0.2, 0.3]}
    name = {"r": REPRODUCED, "f": "not reproduced", "n": "not testable"}
    df = pd.DataFrame({"point": range(4), "error": ""})
    for k, n in enumerate(M.NAMES):
        df[n] = np.arange(4.0) + k
        df[f"u_{n}"] = np.arange(4.0) / 4
    for c in v:
        df[f"verdict_{c}"] = [name[x] for x in v[c]]
        df[f"margin_{c}"] = m[c]
    return df


def test_pairs_name_the_closest_miss_of_a_pair_that_never_holds_together():
    p = F.pairs(synthetic(), ["a", "b", "c"]).set_index(["claim_a", "claim_b"])
    ab = p.loc[("a", "b")]
    assert ab.both_hold == 0 and ab.judged_both == 3 and ab.a_holds == 2 and ab.b_holds == 1
    assert ab.closest_miss_point == 1 and ab.closest_miss_margin == pytest.approx(-0.05)
    ac = p.loc[("a", "c")]
    assert ac.both_hold == 1 and ac.closest_miss_point == -1


def test_regions_and_the_largest_sets_read_the_holding_points():
    df = synthetic()
    r = F.claim_regions(df, ["a", "b"]).set_index("claim_id")
    assert r.loc["a", "holds"] == 2 and r.loc["a", "share"] == pytest.approx(0.5)
    assert r.loc["b", "judged"] == 3  # not testable is not judged
    assert r.loc["a", "kappa_min"] == 1.0 and r.loc["a", "kappa_max"] == 2.0
    top = F.largest_sets(df, ["a", "b", "c"], top=2)
    assert top.point.tolist() == [0, 1] and top.holding.tolist() == [2, 1]  # ties: the first point
    assert top.failing[0] == "b"


def test_a_replayed_batch_is_compared_value_by_value_naming_the_first_difference():
    saved = synthetic().assign(cpu_s=1.0)
    assert F.replay_differences(saved, saved.assign(cpu_s=9.0)) == []  # the CPU time is not compared
    moved = saved.copy()
    moved.loc[2, "margin_a"] = -0.3 * (1 + 1e-3)
    moved.loc[1, "verdict_b"] = REPRODUCED
    found = F.replay_differences(saved, moved)
    assert found == ["point 2, margin_a: saved -0.3, again -0.3003",  # in the order of the columns
                     "point 1, verdict_b: saved 'not reproduced', again 'reproduced'"]
    assert F.replay_differences(saved, moved.assign(margin_a=saved.margin_a * (1 + 1e-9)).assign(
        verdict_b=saved.verdict_b)) == []  # within the tolerance
    drawn = saved.assign(u_kappa=0.25)
    assert "the design changed" in F.replay_differences(drawn, drawn.assign(u_kappa=0.75))[0]
    assert F.replay_differences(saved, saved.iloc[:3]) == ["points differ: 3 again against 4 saved (gone [3])"]
    assert F.replay_differences(saved, saved.iloc[::-1])[0].endswith("(reordered)")


# ------------------------------------------------------------------------- refinement, robustness, choice
CLAIM = R.discriminating()[0]
MAP = {"seed": 5, "points": 4, "batch_size": 4, "jobs": 2, "refine": {"pairs_per_claim": 1, "steps": 3},
       "robustness": {"candidates": 1, "neighbours": 4, "radius": 0.05, "rounds": 1}}


def cube_rows(us, claim_holds, start=0, stage="design"):
    """Map rows at unit-cube points ``us``, the claim CLAIM judged by ``claim_holds(u)`` (True, False or None
    for not testable), its coordinates equal to its unit-cube values."""
    rows = []
    for k, u in enumerate(us):
        h = claim_holds(np.asarray(u))
        row = {"stage": stage, "point": start + k, "error": "", **dict(zip(R.U_COLS, map(float, u))),
               **dict(zip(M.NAMES, map(float, u))),
               f"verdict_{CLAIM}": {True: REPRODUCED, False: "not reproduced", None: "not testable"}[h],
               f"margin_{CLAIM}": (float(0.3 - u[0]) if h is not None else np.nan)}
        rows.append(row)
    return pd.DataFrame(rows)


def test_the_unit_cube_is_periodic_in_the_bearing_only():
    a, b = np.full(7, 0.5), np.full(7, 0.5)
    a[R.BEARING], b[R.BEARING] = 0.95, 0.05
    assert R.cube_distance(a, b) == pytest.approx(0.1)
    assert R.midpoint(a, b)[R.BEARING] == pytest.approx(0.0)
    a[0], b[0] = 0.95, 0.05  # any other coordinate is not periodic
    assert R.cube_distance(a, b) == pytest.approx(math.hypot(0.9, 0.1))


def test_bisection_halves_each_pair_toward_the_boundary_and_replays_from_the_rows():
    """The claim holds where u0 < 0.3: one pair (0.1 holds, 0.9 fails); after three rounds its ends bracket 0.3,
    an eighth of the first distance apart, every midpoint at the index the layout gives it."""
    rule = lambda u: bool(u[0] < 0.3)  # noqa: E731
    design = cube_rows([[0.1] + [0.5] * 6, [0.9] + [0.5] * 6, [0.95] + [0.5] * 6, [0.99] + [0.5] * 6], rule)
    lay = R.layout(MAP)
    rounds = []
    for r in range(3):
        pts = R.round_points(MAP, design, rounds, 0) + R.round_points(MAP, design, rounds, 1)
        assert [i for i, _ in pts] == [lay["design"] + r * lay["max_pairs"]]
        rounds.append(cube_rows([u for _, u in pts], rule, start=pts[0][0], stage=f"refine_{r}"))
    (pair,) = R.pairs_after(MAP, design, rounds)
    assert pair["steps"] == 3 and pair["u_hold"][0] < 0.3 < pair["u_fail"][0]
    assert R.cube_distance(pair["u_hold"], pair["u_fail"]) == pytest.approx(0.8 / 8)
    with pytest.raises(ValueError, match="past the 3 rounds"):
        R.round_points(MAP, design, rounds, 0)
    b = F.boundaries(MAP, design, rounds, pd.concat([design, *rounds]))
    assert b.distance.iloc[0] == pytest.approx(0.1) and b.first_distance.iloc[0] == pytest.approx(0.8)
    assert b.user_snr_at_pmax_db_hold.iloc[0] < 0.3 < b.user_snr_at_pmax_db_fail.iloc[0]
    with pytest.raises(ValueError, match="round 1 lacks point"):  # a round's rows missing: named, never skipped
        R.pairs_after(MAP, design, [rounds[0], rounds[1].iloc[:0]])


def test_a_midpoint_that_does_not_judge_the_claim_ends_its_pair():
    rule = lambda u: None if 0.4 < u[0] < 0.6 else bool(u[0] < 0.3)  # noqa: E731
    design = cube_rows([[0.1] + [0.5] * 6, [0.9] + [0.5] * 6], rule)
    pts = R.round_points(MAP, design, [], 0) + R.round_points(MAP, design, [], 1)
    first = cube_rows([u for _, u in pts], rule, start=pts[0][0], stage="refine_0")
    (pair,) = R.pairs_after(MAP, design, [first])
    assert not pair["active"] and "did not judge" in pair["ended"]
    assert R.round_points(MAP, design, [first], 0) == []


def test_robustness_neighbours_follow_from_the_seed_and_stay_in_the_cube():
    rule = lambda u: bool(u[0] < 0.3)  # noqa: E731
    design = cube_rows([[0.1, 0.5, 0.5, 0.5, 0.99, 0.0, 0.5], [0.9] + [0.5] * 6], rule).assign(extra_loss_db=[3.0, 0.0])
    cands = R.candidates(MAP, design)
    assert cands.point.tolist() == [0, 1] and cands.pool.tolist() == ["all", "free_space"]
    both = R.neighbour_points(MAP, cands, 0) + R.neighbour_points(MAP, cands, 1)
    assert sorted(i for i, _, _ in both) == list(range(R.layout(MAP)["first_robust"],
                                                       R.layout(MAP)["first_robust"] + 8))
    again = R.neighbour_points(MAP, cands, 0)
    assert [i for i, _, _ in again] == [i for i, _, _ in R.neighbour_points(MAP, cands, 0)]
    for _, c, u in both:
        assert np.all((u >= 0) & (u <= 1))
        assert R.cube_distance(u, R.u_of(design[design.point == c])[0]) <= 0.05 * math.sqrt(7) + 1e-12


def test_the_choice_takes_the_region_with_the_most_claims_holding_from_every_start():
    """Among the candidates whose neighbourhood keeps their claims at REGION_SHARE, the most claims holding from
    every start, then the larger share, then the lower index; a free-space point beside a lossy one; a held-back
    point never chosen; the knife-edge best (most claims from the documented start) reported beside it."""
    rob = pd.DataFrame({"point": [7, 3, 9, 4, 1, 5, 11], "holding": [9, 5, 4, 4, 6, 3, 8],
                        "holds_every_start": [8, 5, 4, 4, 6, 3, 7], "region_share": [0.5, 0.75, 0.875, 0.875, 1.0, 1.0,
                                                                                   1.0],
                        "extra_loss_db": [2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                        "keep_every_verdict": [0.5, 0.75, 0.25, 0.25, float("nan"), 1.0, 1.0],
                        "neighbours": [8, 8, 8, 8, 0, 8, 8], "ensemble_judged": True,
                        "pool": ["all", "all", "free_space", "free_space", "all", "free_space", "held_out"]})
    rob["region"] = (rob.region_share >= F.REGION_SHARE) & (rob.neighbours > 0)
    # 7 holds most from every start but its neighbourhood keeps them at 50 %: not a region; 1 was never judged
    # around; 11 is held back
    assert F.choose(rob) == {"physical": 3, "free_space": 4}  # 9 and 4 tie on everything: the lower index
    assert F.choose(rob.assign(extra_loss_db=0.0)) == {"physical": 3, "free_space": 3}  # the same point: both sets
    k = F.knife_edge(rob, {"physical": 3}).iloc[0]
    assert k.knife_edge == 7 and k.knife_edge_holding == 9 and k.chosen_holds_every_start == 5
    h = F.hold_out_check(rob, {"physical": 3}).iloc[0]
    assert h.point == 11 and bool(h.beats_chosen)  # a held-back region point holding more: named, not hidden
    assert not F.hold_out_check(rob.assign(holds_every_start=[8, 5, 4, 4, 6, 3, 4]), {"physical": 3}).beats_chosen.any()
    none = rob.assign(region=False)  # no region anywhere: the largest share, then the most claims
    assert F.choose(none) == {"physical": 5, "free_space": 5}


def test_a_held_back_point_beats_the_choice_only_beyond_sampling_error():
    """As many claims from every start and a larger share beats the chosen point only when Fisher's exact test puts
    the difference beyond sampling error (one-sided, HOLD_OUT_LEVEL): one neighbour of 16 does not; 16 of 16
    against 8 of 16 does; a held-back point that is no region never beats."""
    def rob(held_kept: int, chosen_kept: int, n: int = 16, region: bool = True) -> pd.DataFrame:
        return pd.DataFrame({"point": [3, 11], "holding": [5, 5], "holds_every_start": [5, 5],
                             "region_share": [chosen_kept / n, held_kept / n], "neighbours": [n, n],
                             "region": [True, region], "pool": ["all", "held_out"]})

    close = F.hold_out_check(rob(14, 13), {"physical": 3}).iloc[0]
    assert bool(close.larger_share) and not bool(close.beats_chosen) and close.share_p > F.HOLD_OUT_LEVEL
    far = F.hold_out_check(rob(16, 8), {"physical": 3}).iloc[0]
    assert bool(far.beats_chosen) and far.share_p < F.HOLD_OUT_LEVEL
    assert not F.hold_out_check(rob(16, 8, region=False), {"physical": 3}).beats_chosen.any()
    # the test is exact: 16 of 16 against 8 of 16 is p = C(16, 8) / C(32, 16) summed over the tail
    from math import comb
    tail = sum(comb(16, k) * comb(16, 24 - k) for k in range(16, 17)) / comb(32, 24)
    assert far.share_p == pytest.approx(tail, rel=1e-9)
    assert F.share_exceeds_p(3, 0, 1, 4) == 1.0  # no neighbour: no evidence


def test_points_near_both_boundaries_are_counted():
    df = synthetic()
    for n in R.U_COLS:
        df[n] = [0.0, 0.2, 0.25, 0.5]
    near = F.near_boundary(df, "a", k=1)
    assert near.tolist() == [False, True, True, False]  # nearest: 0-1, 1-2, 2-1, 3-2; a flips between 1 and 2
    p = F.pairs(df, ["a", "b", "c"]).set_index(["claim_a", "claim_b"])
    assert p.loc[("a", "b"), "near_both"] >= 1


def test_a_chosen_point_becomes_a_set_that_the_pipeline_accepts(tmp_path):
    from reproisar.core.yamlfile import dump_yaml
    from reproisar.study import scenario_sets as S

    u = np.array([0.1, 0.6, 0.4, 0.3, 0.7, 0.2, 0.8])
    over = M.point_overrides(CFG, u)
    row = pd.Series({"point": 12, **over, **M.coordinates(scenario_of(u))})
    rob = pd.Series({"holding": 20, "holds_every_start": 18, "region_share": 0.875, "radius": 0.03, "neighbours": 8,
                     "keep_every_verdict": 0.5})
    body = F.set_file(CFG["maps"], "physical", row, rob, BOX)
    assert body["map_point"]["point"] == 12 and set(body["scenario"]) == set(over)
    dump_yaml(body, tmp_path / "physical.yaml")
    cfg = {**CFG, "scenario_sets": {"link_budget": None, "physical": str(tmp_path / "physical.yaml")}}
    scn = C.base_scenario(S.set_config(cfg, "physical", tmp_path))
    assert M.coordinates(scn)["kappa"] == pytest.approx(row.kappa, rel=1e-9)
    assert not scn.allow_unphysical


# ------------------------------------------------------------------------------------------------- dependence

def test_the_dependence_moves_follow_from_the_settings_each_held_parameter_both_ways():
    map_cfg = {**CFG["maps"], "dependence": {"points": 2}}
    moves = D.moves(map_cfg, BOX)
    assert [m[0] for m in moves] == list(range(D.first_index(map_cfg), D.first_index(map_cfg) + len(moves)))
    assert len(moves) == 2 * (len(D.HELD) + 2) * 2 and {m[1] for m in moves} == {0, 1}
    assert [v for _, p, n, v in moves if n == D.START and p == 0] == [120.0, 240.0]
    theta = [v for _, _, n, v in moves if n == "haps_theta0_rad"][:2]
    assert theta == [0.0, pytest.approx(math.pi)]  # the periodic phase: its low end and half-way, not 0 and 2π


@pytest.mark.parametrize("name", [*D.HELD, D.ROUND_OFF])
def test_a_move_holds_the_six_coordinates_or_says_which_it_cannot(name):
    cfg = {**CFG, "box": BOX}
    for u in M.design(11, 0, 4):
        target = M.coordinates(scenario_of(u))
        for value in D.values(BOX, name):
            try:
                cfg2, u2 = D.held_point(cfg, u, name, value)
            except ValueError as exc:
                assert name in ("signal_bandwidth_hz", "snr_min_db", D.ROUND_OFF) and f"{name} = " in str(exc)
                continue
            scn = C.base_scenario({**cfg2, "scenario": {**cfg2["scenario"], **M.point_overrides(cfg2, u2)}})
            got = M.coordinates(scn)
            for k, v in target.items():
                assert got[k] == pytest.approx(v, rel=1e-9, abs=1e-9), (name, value, k)
            if name in D.HELD:
                assert getattr(scn, name) == pytest.approx(value)
            assert not scn.allow_unphysical


def test_the_start_control_keeps_the_scenario_and_rotates_the_ao_start():
    cfg = {**CFG, "box": BOX}
    u = M.design(11, 0, 1)[0]
    cfg2, u2 = D.held_point(cfg, u, D.START, 120.0)
    assert np.array_equal(u2, u) and cfg2["scenario"] == cfg["scenario"]
    assert C.ao_options(cfg2).start_heading_offset_deg == 120.0 and C.ao_options(cfg).start_heading_offset_deg == 0


def test_a_record_drawn_with_another_layout_is_refused():
    """A refinement point that is not its pair's midpoint, or a neighbour not where the layout places it, is
    named: the summary never reads a record as if another layout had drawn it."""
    from reproisar.jobs import map_summary
    from reproisar.output import io
    from reproisar.study import map_refine as R

    root = Path(__file__).resolve().parents[1]
    cfg = C.load_config(root / "config" / "config.yaml")
    points = io.read_table(root / "config" / "map_points.csv")
    map_summary.tables(cfg, points)  # the committed record is this layout's
    for stage, col in (("refine_1", R.U_COLS[0]), ("robust_1", R.U_COLS[2])):
        moved = points.copy()
        i = moved.index[moved.stage == stage][0]
        moved.loc[i, col] = (moved.loc[i, col] + 0.01) % 1.0
        with pytest.raises(ValueError, match="another layout"):
            map_summary.tables(cfg, moved)


def test_a_share_is_dependence_only_beyond_both_controls():
    def row(name, moves, not_held, changed):
        return {"parameter": name, "moves": moves, "not_held": not_held, "coordinates_drifted": 0, "changed": changed,
                "share_changed": changed / (moves - not_held) if moves > not_held else float("nan"),
                "claims_changed": ""}

    dep = pd.DataFrame([row("uav_z0_m", 16, 0, 16), row("haps_speed_mps", 16, 0, 11), row("snr_min_db", 16, 16, 0),
                        row(D.ROUND_OFF, 16, 0, 0), row(D.START, 16, 0, 10)])
    got = F.beyond_controls(dep).set_index("parameter")
    assert got.loc["uav_z0_m", "beyond_controls"] == "yes"  # 16/16 against 10/16: p ≈ 0.009
    assert got.loc["haps_speed_mps", "beyond_controls"] == "no"  # 11/16 against the start's 10/16
    assert got.loc["snr_min_db", "beyond_controls"] == ""  # nothing judged: no test
    assert (got.loc[[D.ROUND_OFF, D.START], "beyond_controls"] == "").all()
    # without the start control, the round-off alone (0/16) makes 11/16 evidence
    assert F.beyond_controls(dep[dep.parameter != D.START]).set_index("parameter").loc[
        "haps_speed_mps", "beyond_controls"] == "yes"


def test_a_dependence_stage_drawn_with_another_layout_is_named(tmp_path):
    """The dependence moves' indices follow the layout, which the robustness settings move: a dependence file drawn
    with other settings is refused by name (not as a point held twice), with the command that redraws it."""
    from reproisar.jobs.maps import collect
    from reproisar.output import io

    map_cfg = {**MAP, "dependence": {"points": 1}}
    cfg = {**CFG, "box": BOX, "maps": map_cfg}
    io.write_table(pd.DataFrame({"point": range(map_cfg["points"]), "stage": "design"}), tmp_path / "b.csv")
    moved = {**map_cfg, "robustness": {**map_cfg["robustness"], "neighbours": 8}}  # the old layout
    old = pd.DataFrame({"point": [i for i, *_ in D.moves(moved, BOX)], "stage": "dependence"})
    io.write_table(old, tmp_path / "d.csv")
    with pytest.raises(ValueError, match="the dependence stage's point .*--forcerun map_dependence"):
        collect(cfg, [tmp_path / "b.csv"], [], [], [tmp_path / "d.csv"], [], tmp_path / "out.csv")
    now = pd.DataFrame({"point": [i for i, *_ in D.moves(map_cfg, BOX)], "stage": "dependence"})
    io.write_table(now, tmp_path / "d.csv")
    assert len(collect(cfg, [tmp_path / "b.csv"], [], [], [tmp_path / "d.csv"], [], tmp_path / "out.csv")) == \
        map_cfg["points"] + len(now)
