"""What each claim needs in the quantity that decides it: the path through the box moves only that quantity, every
point of it is a scenario of the box, the bisection brackets the boundary to its resolution, and a claim the box
does not reach along its quantity says so."""

from pathlib import Path

import pytest

from reproisar.studies.thresholds import compute as T
from reproisar.study import config as C
from reproisar.study.claims import NOT_REPRODUCED, REGISTRY, REPRODUCED
from reproisar.study.demonstrations import box_problems
from reproisar.study.kinds import DISCRIMINATING

REPO = Path(__file__).resolve().parents[1]
CFG = C.load_config(REPO / "config" / "config.yaml")


def test_every_decided_claim_is_discriminating_and_every_coordinate_moves_box_dimensions_only():
    box = CFG["box"]
    for cid, (coord, direction) in T.DECIDED_BY.items():
        assert REGISTRY[cid].kind == DISCRIMINATING and direction in (-1, 1), cid
        assert set(T.COORDINATES[coord].dims) <= set(box), coord


def _judge_by(coordinate, limit, direction, seen):
    """A judge that reproduces the claim where the coordinate is past ``limit`` in ``direction``."""
    def judge(cfg_at, claim_id):
        scn = C.base_scenario(cfg_at)
        seen.append(cfg_at["scenario"])
        v = T.COORDINATES[coordinate].value(scn)
        return REPRODUCED if direction * (v - limit) >= 0 else NOT_REPRODUCED
    return judge


@pytest.mark.parametrize("claim_id,limit", [("fig5_rises_then_saturates", 5.0),
                                            ("fig9_bistatic_floor_far_below", 70.0),
                                            ("fig9_less_sensitive", 1.1)])
def test_the_bisection_brackets_the_boundary_inside_the_box(claim_id, limit):
    coord, direction = T.DECIDED_BY[claim_id]
    seen = []
    row = T.find_threshold(CFG, claim_id, _judge_by(coord, limit, -1 if direction < 0 else 1, seen))
    c = T.COORDINATES[coord]
    assert row["threshold"] == pytest.approx(limit, abs=abs(c.as_db(limit) - c.as_db(row["threshold"])) + 1e-12)
    assert row["resolution_db"] <= T.RESOLUTION_DB
    assert abs(c.as_db(row["threshold"]) - c.as_db(limit)) <= T.RESOLUTION_DB
    assert direction * (row["threshold"] - limit) >= 0  # on the holding side
    assert row["box_min"] <= row["set_value"] <= row["box_max"]
    assert row["evaluations"] == len(seen) <= 12
    for o in seen:  # every point of the path is a scenario of the box
        assert box_problems(CFG, {k: v for k, v in o.items() if k in CFG["box"]}) == []
        assert not o.get("allow_unphysical")


def test_a_claim_the_box_does_not_reach_along_its_quantity_says_so_naming_the_points_judged():
    seen = []
    row = T.find_threshold(CFG, "fig7_varies_below_cap", lambda cfg_at, cid: seen.append(1) or NOT_REPRODUCED)
    assert row["evaluations"] == T.SCAN_POINTS and "not reached" in row["finding"]
    assert row["threshold"] != row["threshold"]  # NaN: no threshold
    assert f"any of {T.SCAN_POINTS} evenly spaced points" in row["finding"]


def test_only_the_claims_a_set_does_not_reproduce_get_a_row():
    verdicts = {c: REPRODUCED for c in REGISTRY}
    verdicts["fig9_less_sensitive"] = NOT_REPRODUCED
    verdicts["fig4_semicircular"] = NOT_REPRODUCED  # no single deciding quantity
    verdicts["fig5_saturation_from_c9"] = "not testable"  # an explanation
    df = T.thresholds(CFG, verdicts, lambda cfg_at, cid: NOT_REPRODUCED).set_index("claim_id")
    assert set(df.index) == {"fig9_less_sensitive", "fig4_semicircular", "fig5_saturation_from_c9"}
    assert list(df.reset_index().columns) == list(T.THRESHOLD_COLUMNS)
    assert df.loc["fig4_semicircular", "evaluations"] == 0 and "holds in the demonstration" in \
        df.loc["fig4_semicircular", "finding"]
    assert "fig5_rises_then_saturates" in df.loc["fig5_saturation_from_c9", "finding"]


def test_the_user_snr_range_of_the_box_is_named_by_its_corners():
    lo, lo_c, hi, hi_c = T.box_range(CFG, T.COORDINATES["user_snr_at_pmax_db"])
    box = CFG["box"]
    assert lo < T.user_snr_at_pmax_db(C.base_scenario(CFG)) < hi
    assert f"extra_loss_db={max(box['extra_loss_db']['range']):g}" in lo_c
    assert f"user_rx_gain_dbi={max(box['user_rx_gain_dbi']['range']):g}" in hi_c


def test_a_claim_that_holds_only_on_a_band_before_the_end_is_found_by_the_scan():
    """fig7_c4_governs needs a floor near P_max: past the band its runs are infeasible (not testable at the end)."""
    coord = T.COORDINATES["floor_scale_db"]

    def band(cfg_at, cid):
        v = coord.value(C.base_scenario(cfg_at))
        return "not testable" if v > -35.0 else REPRODUCED if v > -45.0 else NOT_REPRODUCED

    row = T.find_threshold(CFG, "fig7_c4_governs", band)
    assert abs(row["threshold"] - -45.0) <= T.RESOLUTION_DB and row["threshold"] >= -45.0
