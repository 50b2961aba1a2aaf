"""Scenarios drawn inside the documented ranges end converged-and-verified or without a solution but
with evidence -- never a crash, a NaN or an unexplained status."""

import math

import numpy as np
import pytest
from hypothesis import event, example, given, settings
from hypothesis import strategies as st

from reproisar.core import model
from reproisar.core.feasibility import check_solution
from reproisar.core.parameters import SPECS
from reproisar.core.scenario import Scenario, ScenarioError
from reproisar.core.status import NO_SOLUTION, SOLVED
from reproisar.solve.ao import run_ao
from reproisar.solve.infeasibility import certificate, first_slot_speed_bound_mps, phase_one, power_floor_lower_bound_w

#: the parameters the fuzz varies (the others stay at their defaults), each over its whole documented range
#: (log-uniform where the range spans decades); N is kept small (T ≤ 4 s) so that each run is quick
FUZZED = ("snr_min_db", "rho0_db", "p_max_w", "isarac_energy_j", "uav_energy_j", "haps_radius_m", "haps_speed_mps",
          "haps_theta0_rad", "uav_x0_m", "uav_y0_m", "comm_user_x_m", "wavelength_m", "processing_gain",
          "g_t_dbi", "v_max_mps", "haps_altitude_m")


def _value(name):
    r = SPECS[name].valid
    lo = max(r.lo, 1e-9) if r.brackets[0] != "[" else r.lo
    if lo > 0 and r.hi / lo > 100:
        # 10 ** log10(hi) can round past hi (300 -> 300.0000000000001): clip to the range it was drawn from
        return st.floats(math.log10(lo), math.log10(r.hi)).map(lambda e: min(max(10.0 ** e, lo), r.hi))
    return st.floats(lo, r.hi, exclude_min=r.brackets[0] != "[", exclude_max=r.brackets[1] == ")")


scenarios = st.fixed_dictionaries(
    {"duration_s": st.sampled_from([1.0, 2.0, 4.0]), "slot_s": st.sampled_from([0.5, 1.0])},
    optional={**{n: _value(n) for n in FUZZED}, "uav_z0_m": st.floats(10.0, 500.0)})  # inside [z_min, z_max]


@pytest.mark.slow
@settings(max_examples=30)
@given(scenarios)
# found by the randomized profile: Clarabel fails on the data updated in place after an almost-solved step
@example({"duration_s": 1.0, "slot_s": 0.5, "snr_min_db": -49.0, "wavelength_m": 1.0, "processing_gain": 1e9})
def test_every_scenario_in_range_is_solved_or_refused_with_evidence(kw):
    try:  # the whole documented ranges, derived parameters included: a solver test, outside physics on purpose
        s = Scenario(allow_unphysical=True, **kw)
    except ScenarioError as exc:  # only a cross-parameter rule may refuse a combination of in-range values
        assert any(w in str(exc) for w in ("uav_z0_m", "haps_altitude_m")), exc
        return
    r = run_ao(s)
    event(r.status)
    assert r.status in SOLVED + NO_SOLUTION, (r.status, r.stop_reason)
    if r.status in NO_SOLUTION:
        assert r.infeasible_constraint and r.evidence is not None and r.sum_rate_bps is None
        if r.status == "infeasible":
            assert r.evidence.kind == "certificate" and r.evidence.worst_violation > 0
        else:
            assert r.evidence.kind == "phase_one" and r.evidence.worst_violation > r.options.feasibility_tol
        assert r.evidence.constraint.split()[0] in r.stop_reason
        return
    assert check_solution(s, r.uav_m, r.speed_mps, r.power_w, r.heading_rad).feasible
    for arr in (r.uav_m, r.power_w, r.speed_mps, r.rate_bps, r.sar_snr):
        assert np.all(np.isfinite(arr))
    assert math.isfinite(r.sum_rate_bps) and r.sum_rate_bps >= 0
    assert np.all(np.diff(np.array(r.objective_history_bps)) >= 0)


@given(st.integers(0, 2 ** 32 - 1), st.sampled_from([0.0, 1000.0, -3000.0]), st.floats(10.0, 500.0))
def test_power_floor_bound_holds_on_random_reachable_trajectories(seed, x0, z0):
    """The certificate's floor bound is below the true floor of every trajectory C1, C2 and C7 allow."""
    s = Scenario(uav_x0_m=x0, uav_z0_m=z0, duration_s=10.0)
    rng = np.random.default_rng(seed)
    bound = power_floor_lower_bound_w(s)
    q = s.uav_start_m
    traj = []
    for _ in range(s.n_slots):  # a random walk at speeds up to V, heading anywhere, inside [z_min, z_max]
        step = rng.normal(size=3)
        step *= rng.uniform(0, 1) * s.v_max_mps * s.slot_s / np.linalg.norm(step)
        q = q + step
        q[2] = np.clip(q[2], s.z_min_m, s.z_max_m)
        traj.append(q.copy())
    traj = np.array(traj)
    for heading in (None, rng.uniform(-np.pi, np.pi, s.n_slots)):
        floor = model.bistatic_power_floor(s, model.geometry(s, traj, heading))
        assert np.all(bound <= floor * (1 + 1e-12))


def test_certificates_agree_with_their_constraint():
    for kw, name in ((dict(isarac_energy_j=0.01), "C4 with C9"), (dict(snr_min_db=60.0), "C4 with C8"),
                     (dict(uav_energy_j=100.0), "C3 with C6"), (dict(v_max_mps=0.5, z_min_m=400.0, uav_z0_m=400.0),
                                                                "C6 with C2"),
                     (dict(azimuth_resolution_min_m=0.2, z_max_m=1000.0, uav_z0_m=1000.0, snr_min_db=-10.0,
                           slot_s=0.05), "C6 with C1 and C2")):
        c = certificate(Scenario(**kw))
        assert c is not None and c.constraint == name and c.constraint.split()[-1] in c.message
    assert certificate(Scenario()) is None


def test_a_start_the_heuristic_misses_is_found_by_phase_one():
    # the reproducer: the straight level start fails, a descending start at 3x speed is feasible
    s = Scenario(duration_s=5, slot_s=1, p_max_w=70.67, snr_min_db=19.16, haps_radius_m=2337.5, haps_speed_mps=47.8,
                 haps_theta0_rad=1.963, rho0_db=-40.6, uav_x0_m=-1815.6, uav_y0_m=-137, uav_z0_m=199,
                 isarac_energy_j=1919, uav_energy_j=5754, comm_user_x_m=-799, noise_power_dbm=-110.0,
                 comm_bandwidth_hz=1e6, allow_unphysical=True)  # the link-budget values of its time
    r = run_ao(s)
    assert r.status in SOLVED and r.evidence is not None and r.evidence.kind == "phase_one"
    assert check_solution(s, r.uav_m, r.speed_mps, r.power_w, r.heading_rad).feasible


@given(st.sampled_from([0.05, 0.1, 0.25, 0.5, 1.0]), st.floats(10.0, 500.0), st.floats(0.1, 2.0),
       st.floats(-0.999, 0.999))
def test_the_first_slot_speed_bound_is_tight(slot_s, z0, d_az, shortfall):
    """Slot 1 at the bound, flown straight down, meets C6 (so the bound is no larger than needed); any slower
    first slot fails C6 even with the deepest descent C1 allows (so it is a bound)."""
    s = Scenario(slot_s=slot_s, uav_z0_m=z0, azimuth_resolution_min_m=d_az, duration_s=2.0)
    bound = first_slot_speed_bound_mps(s)
    q0 = s.uav_start_m

    def c6_first_slot(v1):
        q = np.tile(q0, (s.n_slots, 1))
        q[0, 2] = max(q0[2] - v1 * s.slot_s, s.z_min_m)
        q[1:, 2] = q[0, 2]
        geo = model.geometry(s, q, np.zeros(s.n_slots))
        return model.azimuth_resolution_m(s, geo, np.full(s.n_slots, v1))[0] / s.azimuth_resolution_min_m - 1

    assert c6_first_slot(bound) <= 1e-9
    slower = bound * (1 - 1e-3 * (1 + shortfall))
    assert c6_first_slot(slower) > 0


@settings(max_examples=10, deadline=None)
@given(st.integers(0, 2 ** 32 - 1), st.floats(0.0, 50.0))
def test_phase_ones_problem_is_solved_at_any_linearization_point(seed, jitter_m):
    """Phase I's form of (P8) puts its slack on every constraint that can fail, so Clarabel returns a point
    ('optimal', or 'optimal_inaccurate', which phase I also judges on C1–C9) around any point, feasible or not."""
    from reproisar.core import physics as ph
    from reproisar.solve.compiled import problem_for
    from reproisar.solve.trajectory import Linearization

    s = Scenario(duration_s=6.0, snr_min_db=18.0)
    rng = np.random.default_rng(seed)
    q = s.uav_start_m + np.cumsum(rng.normal(0.0, 20.0, (s.n_slots, 3)), axis=0)
    q[:, 2] = np.clip(q[:, 2] + rng.normal(0.0, jitter_m, s.n_slots), s.z_min_m, s.z_max_m)
    v = rng.uniform(0.0, s.v_max_mps, s.n_slots)
    prob = problem_for(s, phase_one=True)
    lin = Linearization(q, v, ph.induced_velocity_ratio(v, s.v0_mps), ph.flight_heading(q, s.uav_start_m),
                        np.full(s.n_slots, s.p_max_w))
    step = prob.solve(lin, 200.0)
    assert step.status in ("optimal", "optimal_inaccurate") and np.isfinite(step.worst_bound)
    assert np.all(np.abs(step.uav_m - q) <= 200.0 + 1e-6)


@pytest.mark.slow
def test_phase_one_finds_a_start_at_600_slots():
    """At N = 600 phase I solves problems of (P8)'s size (a dense SLSQP took about 22 s per iteration there)."""
    s = Scenario(duration_s=60.0, slot_s=0.1, snr_min_db=15.0, p_max_w=76.0, uav_z0_m=286.0)
    assert certificate(s) is None
    ev = phase_one(s)
    assert ev.start_point is not None
    q, v = ev.start_point
    floor = model.bistatic_power_floor(s, model.geometry(s, q))
    assert check_solution(s, q, v, floor).feasible


@pytest.mark.parametrize("excess", [1e-7, 1e-5])
def test_a_speed_certificate_never_refuses_what_the_check_accepts(excess):
    """C6 is accepted within the check's tolerance (1e-6, normalized): a first-slot bound above V by less than
    that is not certified, since a straight descent at V then passes check_solution; above it, it is."""
    base = dict(azimuth_resolution_min_m=0.2, z_max_m=1000.0, uav_z0_m=1000.0, snr_min_db=-10.0, slot_s=0.05,
                duration_s=1.0)
    v = first_slot_speed_bound_mps(Scenario(**base)) / (1 + excess)
    s = Scenario(**base, v_max_mps=v)
    c = certificate(s)
    q = np.tile(s.uav_start_m, (s.n_slots, 1))
    q[:, 2] -= np.arange(1, s.n_slots + 1) * v * s.slot_s  # straight down at V in every slot
    floor = model.bistatic_power_floor(s, model.geometry(s, q, np.zeros(s.n_slots)))
    rep = check_solution(s, q, np.full(s.n_slots, v), floor, np.zeros(s.n_slots))
    if excess < 1e-6:
        assert (c is None or c.constraint != "C6 with C1 and C2") and rep.violation["C6"] <= rep.tol
    else:
        assert c is not None and c.constraint == "C6 with C1 and C2" and rep.violation["C6"] > rep.tol
