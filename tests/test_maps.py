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
from reproisar.study import maps as M
from reproisar.study.claims import REPRODUCED

CFG = C.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
BOX = CFG["calibration"]["parameters"]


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
    assert co["floor_scale_db"] == pytest.approx(CFG["scenario"].get("snr_min_db", 10.0) - 10 * math.log10(
        1.5e4 * 1e4 ** u[2]))
    fixed = {k: o[k] for k in ("p_max_w", "processing_gain", "uav_x0_m", "uav_y0_m", "haps_radius_m")}
    lo, hi = M.snr_range_db(CFG, fixed)
    assert co["user_snr_at_pmax_db"] == pytest.approx(lo + u[0] * (hi - lo), abs=1e-9)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0.0, 1.0), min_size=6, max_size=6))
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
    """Below the link-budget SNR the extra loss moves first; the noise figure only once the loss is at its
    end; above it the noise figure falls first, then the gain rises."""
    fixed = {"p_max_w": 50.0, "processing_gain": 1.5e6, "uav_x0_m": 0.0, "uav_y0_m": 0.0, "haps_radius_m": 1000.0}
    base = M.user_snr_at_pmax_db(C.base_scenario(CFG))
    assert set(M._carry_snr(CFG, fixed, base - 5.0)) == {"extra_loss_db"}
    assert M._carry_snr(CFG, fixed, base - 20.0)["extra_loss_db"] == BOX["extra_loss_db"]["range"][1]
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
    with pytest.raises(ValueError, match=r"6 values in \[0, 1\]"):
        M.point_overrides(CFG, [0.5] * 5 + [1.5])
    row = M.judge_point(CFG, 3, [0.5] * 5 + [1.5])  # a map job keeps the point, with the reason
    assert row["point"] == 3 and "6 values in [0, 1]" in row["error"] and row["reproduced"] == 0


@pytest.mark.parametrize("value", [0, -3, 2.5, True, None])
def test_bad_map_settings_are_one_line_errors(value):
    with pytest.raises(C.ConfigError, match=r"maps.points = .*expected an integer in \[1, 100000\]"):
        C.validate_config({**CFG, "maps": {"seed": 1, "points": value, "batch_size": 4}})


def synthetic():
    """Four points, claims a and b never together (b closest to holding at point 1), a and c together."""
    v = {"a": ["r", "r", "f", "f"], "b": ["f", "f", "r", "n"], "c": ["r", "f", "f", "r"]}
    m = {"a": [0.2, 0.1, -0.3, -0.1], "b": [-0.5, -0.05, 0.4, np.nan], "c": [0.1, -0.2, -0.2, 0.3]}
    name = {"r": REPRODUCED, "f": "not reproduced", "n": "not testable"}
    df = pd.DataFrame({"point": range(4), "error": ""})
    for k, n in enumerate(M.NAMES):
        df[n] = np.arange(4.0) + k
    for c in v:
        df[f"verdict_{c}"] = [name[x] for x in v[c]]
        df[f"margin_{c}"] = m[c]
    return df


def test_pairs_name_the_closest_miss_of_a_pair_that_never_holds_together():
    p = M.pairs(synthetic(), ["a", "b", "c"]).set_index(["claim_a", "claim_b"])
    ab = p.loc[("a", "b")]
    assert ab.both_hold == 0 and ab.judged_both == 3 and ab.a_holds == 2 and ab.b_holds == 1
    assert ab.closest_miss_point == 1 and ab.closest_miss_margin == pytest.approx(-0.05)
    ac = p.loc[("a", "c")]
    assert ac.both_hold == 1 and ac.closest_miss_point == -1


def test_regions_and_the_largest_sets_read_the_holding_points():
    df = synthetic()
    r = M.claim_regions(df, ["a", "b"]).set_index("claim_id")
    assert r.loc["a", "holds"] == 2 and r.loc["a", "share"] == pytest.approx(0.5)
    assert r.loc["b", "judged"] == 3  # not testable is not judged
    assert r.loc["a", "kappa_min"] == 1.0 and r.loc["a", "kappa_max"] == 2.0
    top = M.largest_sets(df, ["a", "b", "c"], top=2)
    assert top.point.tolist() == [0, 1] and top.holding.tolist() == [2, 1]  # ties: the first point
    assert top.failing[0] == "b"


def test_a_replayed_batch_is_compared_value_by_value_naming_the_first_difference():
    saved = synthetic().assign(cpu_s=1.0)
    assert M.replay_differences(saved, saved.assign(cpu_s=9.0)) == []  # the CPU time is not compared
    moved = saved.copy()
    moved.loc[2, "margin_a"] = -0.3 * (1 + 1e-3)
    moved.loc[1, "verdict_b"] = REPRODUCED
    found = M.replay_differences(saved, moved)
    assert found == ["point 2, margin_a: saved -0.3, again -0.3003",  # in the order of the columns
                     "point 1, verdict_b: saved 'not reproduced', again 'reproduced'"]
    assert M.replay_differences(saved, moved.assign(margin_a=saved.margin_a * (1 + 1e-9)).assign(
        verdict_b=saved.verdict_b)) == []  # within the tolerance
    drawn = saved.assign(u_kappa=0.25)
    assert "the design changed" in M.replay_differences(drawn, drawn.assign(u_kappa=0.75))[0]
    assert M.replay_differences(saved, saved.iloc[:3])[0].startswith("points [0, 1, 2] differ")
