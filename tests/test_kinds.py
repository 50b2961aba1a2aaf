"""Each claim is the kind it says, on the whole box (every scenario ``Scenario`` accepts without allow_unphysical
inside the config's documented ranges): structural claims hold on scenarios that span the box, its corners included
(P_max at both ends, far starts, weak and strong links, both ends of the orbit radius and of the floor scale); each
discriminating claim holds in one saved demonstration scenario and fails in the other, both inside the box; the
single-HAPs drop is zero for any profile while κ ≤ 1, and its table is the worst case of its family (not a bound:
a profile outside the family drops further)."""

import functools
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.study import config as C
from reproisar.study import single_haps as H
from reproisar.study.claims import DEPENDS_ON, NOT_REPRODUCED, NOT_TESTABLE, REGISTRY, REPRODUCED
from reproisar.study.coordinates import user_snr_at_pmax_db
from reproisar.study.demonstrations import BOX_SAMPLE, DEMO_SCENARIOS, box_problems, with_scenario
from reproisar.study.judge import judge_claims
from reproisar.study.kinds import DISCRIMINATING, STRUCTURAL, UNCLASSIFIED, UNREACHABLE
from reproisar.study.single_haps import SCENES, single_floor_step_bound, single_floor_step_cases

CFG = C.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
BOX = CFG["box"]
GUARANTEED = [c for c, r in REGISTRY.items() if r.kind in (STRUCTURAL, UNREACHABLE)]
DEMONSTRATIONS = {c: r.demonstrations for c, r in REGISTRY.items() if r.demonstrations}


def test_every_claim_has_a_kind_and_every_discriminating_claim_two_demonstrations():
    for cid, r in REGISTRY.items():
        assert r.reason.strip(), cid
        if r.kind == DISCRIMINATING:
            holds, fails = r.demonstrations
            assert holds in DEMO_SCENARIOS and fails in DEMO_SCENARIOS and holds != fails, cid
    assert set(DEMONSTRATIONS) == {c for c, r in REGISTRY.items() if r.kind == DISCRIMINATING}
    assert all(r.kind != UNCLASSIFIED or "no derivation" in r.reason for r in REGISTRY.values())


def test_every_demonstration_scenario_demonstrates_some_claim():
    """No saved scenario is left over from a claim that no longer names it."""
    assert {s for pair in DEMONSTRATIONS.values() for s in pair} == set(DEMO_SCENARIOS)


@pytest.mark.parametrize("name", sorted({**DEMO_SCENARIOS, **BOX_SAMPLE}))
def test_every_demonstration_and_box_scenario_lies_in_the_box(name):
    """Accepted without allow_unphysical, every override a dimension of the box and inside its range."""
    assert box_problems(CFG, {**DEMO_SCENARIOS, **BOX_SAMPLE}[name]) == []


def test_a_scenario_outside_the_box_is_named_as_such():
    assert any("outside" in p for p in box_problems(CFG, {"p_max_w": 70.0}))
    assert any("not a dimension" in p for p in box_problems(CFG, {"rho0_db": -60.0}))
    assert box_problems(CFG, {"allow_unphysical": True}) != []


def test_the_box_extra_loss_lies_inside_the_attenuation_budget_at_every_orbit_radius():
    """The box's top extra loss is accepted at every orbit radius of the box (the budget's elevation depends on r;
    the other inputs of the budget are not dimensions of the box)."""
    top = max(BOX["extra_loss_db"]["range"])
    for r in np.geomspace(*BOX["haps_radius_m"]["range"], 60):
        scn = C.base_scenario(with_scenario(CFG, {"haps_radius_m": float(r), "extra_loss_db": top}))
        assert scn.extra_loss_db <= scn.attenuation_budget_db


def test_the_box_extra_loss_cap_is_the_least_budget_rounded_down():
    """The cap is derived, not chosen: the attenuation budget's least value over the box's orbit radii, rounded down
    to 0.1 dB. A change of the budget (P.618/P.838) that moves its least value moves the cap with it."""
    from reproisar.core import atmosphere as atm

    top = max(BOX["extra_loss_db"]["range"])
    scn = C.base_scenario(CFG)
    radii = np.geomspace(*BOX["haps_radius_m"]["range"], 4000)  # the budget's elevation is atan(H / r)
    budget = atm.attenuation_budget_db(scn.wavelength_m, np.arctan2(scn.haps_altitude_m, radii), scn.haps_altitude_m)
    least = float(np.min(budget))
    assert top == pytest.approx(np.floor(least * 10.0) / 10.0, abs=1e-12), (top, least)
    # the scenario's own budget agrees with the vectorized one at its least point
    r = float(radii[int(np.argmin(budget))])
    assert C.base_scenario(with_scenario(CFG, {"haps_radius_m": r})).attenuation_budget_db == pytest.approx(least)


def test_the_box_sample_reaches_the_corners():
    """κ on both sides of 1 (P_max at both ends of its range), far and near starts, weak and strong links, both ends
    of the orbit radius and of the floor scale (processing gain)."""
    scns = {n: C.base_scenario(with_scenario(CFG, o)) for n, o in BOX_SAMPLE.items()}
    assert len(scns) >= 8
    for name, lo_hi in (("p_max_w", BOX["p_max_w"]["range"]), ("haps_radius_m", BOX["haps_radius_m"]["range"]),
                        ("processing_gain", BOX["processing_gain"]["range"]), ("uav_x0_m", BOX["uav_x0_m"]["range"])):
        values = {getattr(s, name) for s in scns.values()}
        assert min(lo_hi) in values and max(lo_hi) in values, name
    kappa = [s.p_max_w * s.duration_s / s.isarac_energy_j for s in scns.values()]
    assert min(kappa) < 1 < max(kappa)
    snr = [user_snr_at_pmax_db(s) for s in scns.values()]
    assert min(snr) < -5.0 and max(snr) > 30.0  # weak and strong links


def test_the_single_floor_derivation_closes_on_the_box():
    """fig9_single_floor_rises: the bound on Σ d_k,n⁴ / Σ d_k+1,n⁴ over the box stays below the grid's factor, so
    the single-HAPs floor ratio rises at every step of the fixed grid on every scenario of the box."""
    grid = np.asarray(CFG["figures"]["fig9_snr_min_db"], float)
    assert single_floor_step_bound(BOX) < 10 ** (np.diff(grid).min() / 10)
    # and the bound is not vacuous: it would not cover a grid of 3 dB steps
    assert single_floor_step_bound(BOX) > 10 ** (3.0 / 10)
    # every pair of scenes is covered, the fallback to the orbit centre included (a run without a solution)
    cases = single_floor_step_cases(BOX)
    assert set(cases) == {(a, b) for a in SCENES for b in SCENES}
    assert cases[(SCENES[0], SCENES[1])] == max(cases.values())  # the fallback decides the bound


def test_the_wider_region_derivation_closes_on_the_box():
    """fig9_wider_feasible_region: every premise of its derivation has a margin above 1 on the box (with the
    solver's premise that phase I finds a start wherever no certificate applies)."""
    from reproisar.study.wider_region import wider_region_premises

    premises = wider_region_premises(BOX, CFG["figures"]["fig9_snr_min_db"])
    assert set(premises) == {"no_snr_free_certificate", "centre_over_bistatic_bound", "same_scene_over_grid_step",
                             "lowest_point_bistatic_uncertified", "top_point_single_infeasible"}
    assert all(v > 1 for v in premises.values()), premises
    # and the premises can fail: a grid ending at -10 dB leaves the single-HAPs system feasible at its top corner
    assert wider_region_premises(BOX, [-30.0, -25.0, -20.0, -15.0, -10.0])["top_point_single_infeasible"] < 1


def test_the_fallback_case_needs_the_slots_summed():
    """Per slot, beam centres at the far end of the reach against the orbit centre exceed the grid's factor at the
    box's widest orbit and farthest start (the bound summed over the slots is what closes)."""
    from reproisar.core.scenario import Scenario
    from reproisar.solve.bounds import beam_reach_m
    from reproisar.study.single_haps import max_mean_speed

    scn = Scenario(uav_z0_m=max(BOX["uav_z0_m"]["range"]))
    h2, r = scn.haps_altitude_m ** 2, max(BOX["haps_radius_m"]["range"])
    s = math.hypot(max(BOX["uav_x0_m"]["range"]), max(BOX["uav_y0_m"]["range"]))
    last = scn.n_slots * scn.slot_s * max_mean_speed(scn, scn.n_slots)  # the last slot's path bound
    reach = float(beam_reach_m(last, scn.uav_z0_m, scn.z_max_m, math.tan(scn.observation_angle_rad))[0])
    per_slot = ((h2 + (r + s + reach) ** 2) / (h2 + r ** 2)) ** 2
    assert per_slot > 10 ** 0.5 > single_floor_step_cases(BOX)[(SCENES[0], SCENES[1])]


@pytest.mark.slow
@pytest.mark.parametrize("scenario", sorted(BOX_SAMPLE))
def test_structural_claims_hold_on_the_box(scenario):
    """Every structural claim holds (every unreachable one fails) on each scenario of the box sample; not testable
    only where the claim explains a phenomenon that does not hold there (claims.DEPENDS_ON)."""
    verdicts = judge_claims(with_scenario(CFG, BOX_SAMPLE[scenario]), GUARANTEED + ["fig3_monotone"])
    assert verdicts["fig3_monotone"].verdict != NOT_TESTABLE, f"{scenario}: the default run is no longer feasible"
    for cid in GUARANTEED:
        v = verdicts[cid]
        if v.verdict == NOT_TESTABLE:
            assert cid in DEPENDS_ON and v.depends_on == DEPENDS_ON[cid], (cid, scenario, v.evidence)
            assert "the phenomenon it explains" in v.evidence, (cid, scenario, v.evidence)
            continue
        expected = REPRODUCED if REGISTRY[cid].kind == STRUCTURAL else NOT_REPRODUCED
        assert v.verdict == expected, (cid, scenario, v.evidence)


@pytest.mark.slow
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


@pytest.mark.slow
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


@pytest.mark.slow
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
