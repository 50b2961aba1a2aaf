"""The continuation along the user SNR: the walk of extra losses, its points outside physics saying so, and what
each claim the set does not reproduce would need, read off the walk."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from reproisar.study import config as C
from reproisar.study import continuation as Q
from reproisar.study import continuation_claims as QC
from reproisar.study.claims import CHECKS, CLAIM_TABLES

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cfg():
    full = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    tiny = yaml.safe_load((REPO / "tests" / "data" / "tiny_config.yaml").read_text())
    return C.validate_config({**full, **tiny, "continuation": {"step_db": 20.0, "max_db": 45.0}})


def test_the_walk_starts_at_the_set_and_leaves_physics_only_with_the_override(cfg):
    assert Q.losses_db(cfg) == [0.0, 20.0, 40.0]
    budget = C.base_scenario(cfg).attenuation_budget_db
    for loss in Q.losses_db(cfg):
        scn = C.base_scenario(Q.point_config(cfg, loss))
        assert scn.extra_loss_db == loss and scn.allow_unphysical == (loss > budget)
    # the user SNR falls by exactly the loss
    snr = [Q.user_snr_at_pmax_db(C.base_scenario(Q.point_config(cfg, x))) for x in Q.losses_db(cfg)]
    np.testing.assert_allclose(np.diff(snr), [-20.0, -20.0], atol=1e-9)


def test_a_point_judges_every_claim(cfg):
    point, tables = Q.solve_point(cfg, 2, CLAIM_TABLES)
    row = QC.judge_point(point, tables)
    assert row["error"] == "" and row["beyond_budget_db"] == pytest.approx(40.0 - C.base_scenario(cfg)
                                                                          .attenuation_budget_db)
    assert all(row[f"verdict_{c}"] in ("reproduced", "not reproduced", "not testable") for c in CHECKS)
    failed = QC.judge_point({**point, "error": "SolverError: x"}, None)  # runs that could not be solved
    assert all(failed[f"verdict_{c}"] == "error" for c in CHECKS)


def test_needs_reads_the_first_point_where_each_failing_claim_holds():
    a, b, c = list(CHECKS)[:3]
    walk = pd.DataFrame({"step": [0, 1, 2], "extra_loss_db": [0.0, 5.0, 10.0], "beyond_budget_db": [0.0, 0.0, 1.0],
                         "user_snr_at_pmax_db": [20.0, 15.0, 10.0]})
    for cid in CHECKS:
        walk[f"verdict_{cid}"] = "reproduced"
    walk[f"verdict_{a}"] = ["not reproduced", "not reproduced", "reproduced"]
    walk[f"verdict_{b}"] = "not reproduced"
    walk[f"verdict_{c}"] = ["reproduced", "not reproduced", "not reproduced"]  # holds at the set: not listed
    need = QC.needs(walk.iloc[::-1])  # any order of rows
    assert list(need.claim_id) == [a, b]
    first = need.set_index("claim_id")
    assert first.loc[a, "first_extra_loss_db"] == 10.0 and first.loc[a, "beyond_budget_db"] == 1.0
    assert first.loc[a, "user_snr_at_pmax_db"] == 10.0 and first.loc[a, "holds_at_points"] == 1
    assert pd.isna(first.loc[b, "first_extra_loss_db"]) and first.loc[b, "holds_at_points"] == 0


@pytest.mark.parametrize("bad", [{"step_db": 0.0, "max_db": 10.0}, {"step_db": 5.0, "max_db": -1.0},
                                 {"step_db": "5", "max_db": 10.0}, {"step_db": float("nan"), "max_db": 10.0}])
def test_a_bad_walk_is_refused_naming_the_key(cfg, bad):
    with pytest.raises(C.ConfigError, match="continuation"):
        C.validate_config({**cfg, "continuation": bad})


def test_the_box_user_snr_range_spans_the_link_corners_and_names_them():
    """The lowest and highest user SNR at P_max the box reaches from the link-budget set: every corner of the link
    dimensions, each accepted by Scenario; the weak-link demonstration and the set itself lie inside the range."""
    from reproisar.study.demonstrations import DEMO_SCENARIOS, with_scenario

    full = C.load_config(REPO / "config" / "config.yaml")
    r = Q.box_user_snr_range_db(full)
    weak = Q.user_snr_at_pmax_db(C.base_scenario(with_scenario(full, DEMO_SCENARIOS["weak_link"])))
    lb = Q.user_snr_at_pmax_db(C.base_scenario(full))
    assert r["box_min_user_snr_db"] <= weak < lb <= r["box_max_user_snr_db"]
    assert r["free_space_user_snr_db"] == pytest.approx(lb)  # the link-budget set is the free-space model
    box = full["calibration"]["parameters"]
    assert f"extra_loss_db={max(box['extra_loss_db']['range']):g}" in r["box_weakest_corner"]
    assert f"user_rx_gain_dbi={min(box['user_rx_gain_dbi']['range']):g}" in r["box_weakest_corner"]
