"""Each claim is the kind it says: structural claims hold and unreachable claims fail on a seeded random sample of
feasible scenarios inside the documented ranges; each discriminating claim holds in one saved demonstration
scenario and fails in the other; the single-HAPs drop is zero for any profile while κ ≤ 1, and its table is the
worst case of its family (not a bound: a profile outside the family drops further)."""

import functools
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.study import config as C
from reproisar.study import single_haps as H
from reproisar.study.claims import CHECKS, NOT_REPRODUCED, NOT_TESTABLE, REPRODUCED
from reproisar.study.demonstrations import (
    DEMO_SCENARIOS,
    DEMONSTRATIONS,
    PROPERTY_SEED,
    judge_claims,
    sample_overrides,
    with_scenario,
)
from reproisar.study.kinds import DISCRIMINATING, KINDS, STRUCTURAL, UNCLASSIFIED, UNREACHABLE

CFG = C.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
#: the first members of the property sample (PROPERTY_SEED, indices 0, 1, ...) whose default run is feasible;
#: a member that turns infeasible fails the test below, so the sample never shrinks silently
FEASIBLE_SAMPLE = (0, 1, 4, 5, 6, 7, 8, 9)
GUARANTEED = [c for c, k in KINDS.items() if k.kind in (STRUCTURAL, UNREACHABLE)]


def test_every_claim_has_a_kind_and_every_discriminating_claim_two_demonstrations():
    assert set(KINDS) == set(CHECKS)
    for cid, k in KINDS.items():
        assert k.reason.strip(), cid
        if k.kind == DISCRIMINATING:
            holds, fails = DEMONSTRATIONS[cid]
            assert holds in DEMO_SCENARIOS and fails in DEMO_SCENARIOS and holds != fails, cid
    assert set(DEMONSTRATIONS) == {c for c, k in KINDS.items() if k.kind == DISCRIMINATING}
    assert all(k.kind != UNCLASSIFIED or "no derivation" in k.reason for k in KINDS.values())


def test_the_property_sample_lies_inside_the_documented_ranges():
    e_over_t = CFG["scenario"].get("isarac_energy_j", 1500.0) / 30.0
    for i in FEASIBLE_SAMPLE:
        o = sample_overrides(CFG, PROPERTY_SEED, i, p_max_hi_w=e_over_t)
        for name, v in o.items():
            lo, hi = CFG["calibration"]["parameters"][name]["range"]
            assert lo <= v <= hi, (name, v)
        assert o["p_max_w"] <= e_over_t
        with_scenario(CFG, o)  # a valid scenario: the library's own range checks pass


@pytest.mark.parametrize("index", FEASIBLE_SAMPLE)
def test_structural_claims_hold_and_unreachable_claims_fail(index):
    o = sample_overrides(CFG, PROPERTY_SEED, index, p_max_hi_w=1500.0 / 30.0)
    verdicts = {c: v.verdict for c, v in judge_claims(with_scenario(CFG, o), GUARANTEED).items()}
    assert verdicts["fig3_monotone"] != NOT_TESTABLE, f"sample {index} is no longer feasible: {o}"
    for cid in GUARANTEED:
        if verdicts[cid] == NOT_TESTABLE:
            continue  # e.g. the single-HAPs system infeasible at every SNR_min of the grid
        expected = REPRODUCED if KINDS[cid].kind == STRUCTURAL else NOT_REPRODUCED
        assert verdicts[cid] == expected, (cid, index, verdicts[cid])
    testable = [c for c in GUARANTEED if verdicts[c] != NOT_TESTABLE]
    assert len(testable) >= len(GUARANTEED) - 2, f"too few guaranteed claims testable in sample {index}"


@pytest.mark.parametrize("scenario", sorted(DEMO_SCENARIOS))
def test_discriminating_claims_go_both_ways_in_their_demonstrations(scenario):
    holds = [c for c, (h, _) in DEMONSTRATIONS.items() if h == scenario]
    fails = [c for c, (_, f) in DEMONSTRATIONS.items() if f == scenario]
    assert holds or fails
    verdicts = judge_claims(with_scenario(CFG, DEMO_SCENARIOS[scenario]), holds + fails)
    for c in holds:
        assert verdicts[c].verdict == REPRODUCED, (c, scenario, verdicts[c].evidence)
    for c in fails:
        assert verdicts[c].verdict == NOT_REPRODUCED, (c, scenario, verdicts[c].evidence)


# ----------------------------------------------------------------------------- the single-HAPs derivation
@functools.lru_cache(maxsize=1)
def drop_table():
    """The scale-free drop table, computed once per worker and only where a test asks for it (about 35 s; the
    tests that use it share an xdist group, so one worker computes it)."""
    return H.drop_table()


@pytest.mark.xdist_group("drop_table")
def test_no_drop_when_the_energy_budget_cannot_bind():
    DROP = drop_table()
    assert (DROP[DROP.kappa <= 1.0].largest_drop == 0.0).all()
    assert (DROP[DROP.spread == 0.0].largest_drop < 1e-9).all()
    # and the drop grows with κ and with the spread
    wide = DROP.pivot(index="kappa", columns="spread", values="largest_drop")
    assert (np.diff(wide.to_numpy(), axis=0) >= -1e-12).all() and (np.diff(wide.to_numpy(), axis=1) >= -1e-12).all()


@given(kappa=st.floats(0.2, 1.0), snr_db=st.floats(-40.0, 40.0), u=st.lists(st.floats(0.0, 1.0), min_size=1,
                                                                                  max_size=60),
       spread=st.floats(0.0, 0.5))
def test_no_drop_at_all_for_any_profile_while_kappa_is_at_most_one(kappa, snr_db, u, spread):
    """κ ≤ 1 (P_max T ≤ E^s): every feasible SNR_min gives the single-HAPs rate of no floors, for any profile."""
    u = np.r_[0.0, u, 1.0]
    d = 1.0 + spread * (u - u.mean())
    edge = H.feasibility_edge(d, kappa)
    x = np.arange(0.0, H.EDGE_SPAN_DB + H.EDGE_STEP_DB / 2, 10 * H.EDGE_STEP_DB)
    drops = H.rate_drop(d, kappa, snr_db, edge * 10 ** (-x / 10) * (1 - 1e-12))
    assert np.isfinite(drops).all()  # every point of the grid is feasible: the edge is computed right
    assert np.abs(drops).max() <= 1e-9, drops.max()


@pytest.mark.xdist_group("drop_table")
def test_the_table_is_a_worst_case_of_its_family_not_a_bound():
    """At its grid points the table is the largest drop of its family; a profile outside the family drops further,
    as REPRODUCTION.md says (H.OUTSIDE_THE_FAMILY, found by an earlier form of this test that claimed a bound)."""
    table = drop_table()
    row = table.iloc[int(np.argmax(table.largest_drop.to_numpy()))]
    assert row.largest_drop == pytest.approx(H.largest_drop(row.spread, row.kappa, row.at_user_snr_db, row.profile))
    o = H.OUTSIDE_THE_FAMILY
    u = np.asarray(o["u"])
    d = 1.0 + o["spread"] * (u - u.mean())
    x = np.arange(0.0, H.EDGE_SPAN_DB + H.EDGE_STEP_DB / 2, H.EDGE_STEP_DB)
    drops = H.rate_drop(d, o["kappa"], o["user_snr_db"], H.feasibility_edge(d, o["kappa"]) * 10 ** (-x / 10)
                        * (1 - 1e-12))
    assert np.nanmax(drops) > H.table_drop_at(table, o["kappa"], o["spread"] * (1 - 1e-9)) * 1.02
