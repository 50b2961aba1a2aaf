import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.core import model
from reproisar.core.feasibility import FeasibilityError, check_solution
from reproisar.core.scenario import Scenario
from reproisar.solve.ao import AOOptions, initial_trajectory, run_ao
from reproisar.solve.trajectory import Errata


@pytest.fixture(scope="module")
def default_run():
    return run_ao(Scenario())


def test_default_scenario_converges_monotonically_and_feasibly(default_run):
    r = default_run
    assert r.status == "converged", r.stop_reason
    h = np.array(r.objective_history_bps)
    assert np.all(np.diff(h) >= 0)
    assert r.feasibility.feasible
    check_solution(r.scenario, r.uav_m, r.speed_mps, r.power_w, r.heading_rad).raise_if_infeasible()
    assert r.sum_rate_bps == pytest.approx(float(np.sum(r.rate_bps)))
    assert r.sum_rate_bps == h[-1]
    for rec in r.history:
        if rec.accepted:
            assert rec.solver_status == "optimal"


def test_result_carries_every_per_slot_quantity(default_run):
    r = default_run
    N = r.scenario.n_slots
    for name in ("speed_mps", "heading_rad", "power_w", "sar_snr", "range_resolution_m", "azimuth_resolution_m",
                 "propulsion_w", "rate_bps"):
        arr = getattr(r, name)
        assert arr.shape == (N,) and np.all(np.isfinite(arr)), name
    for name in ("uav_m", "beam_m", "haps_m"):
        assert getattr(r, name).shape == (N, 3)
    assert np.all(r.sar_snr >= r.scenario.snr_min * (1 - 1e-6))
    assert len(r.iterates_m) == len(r.objective_history_bps)
    assert r.compile_s >= 0 and r.solve_s > 0


def test_aoresult_beats_its_start_and_comm_only(default_run):
    from reproisar.solve.baselines import communication_only
    r = default_run
    assert r.objective_history_bps[-1] > r.objective_history_bps[0]
    assert r.sum_rate_bps > communication_only(r.scenario).sum_rate_bps


scenarios = st.fixed_dictionaries({
    "duration_s": st.sampled_from([3.0, 5.0]),
    "snr_min_db": st.floats(-10, 20),
    "p_max_w": st.floats(20, 80),
    "haps_radius_m": st.floats(300, 3000),
    "haps_speed_mps": st.floats(10, 50),
    "haps_theta0_rad": st.floats(-3, 3),
    "uav_x0_m": st.floats(-1500, 1500),
    "uav_y0_m": st.floats(-1500, 1500),
    "uav_z0_m": st.floats(20, 400),
})


@given(scenarios, st.sampled_from(["frozen", "linearized"]))
def test_ao_history_is_nondecreasing_and_solution_feasible(kw, heading_model):
    s = Scenario(**kw)
    r = run_ao(s, AOOptions(max_iter=8, heading_model=heading_model))
    if r.status == "infeasible":
        assert r.infeasible_constraint and r.stop_reason
        assert r.uav_m is None and r.sum_rate_bps is None
        return
    if r.status == "no_feasible_start":  # a documented outcome (exit 1), never silent: phase I's evidence
        # (e.g. T = 3 s, SNR_min 16.6 dB, P_max 76 W, z_0 286 m: phase I's best start left 4.9e-4 of a
        # constraint; the start heuristic and phase I are a known weak spot, reliability issue)
        assert r.evidence is not None and r.evidence.kind == "phase_one"
        assert r.evidence.worst_violation > r.options.feasibility_tol and r.evidence.constraint.split()[0] in \
            r.stop_reason
        assert r.uav_m is None and r.sum_rate_bps is None
        return
    assert r.status in ("converged", "iteration_cap")
    assert np.all(np.diff(np.array(r.objective_history_bps)) >= 0)
    assert check_solution(s, r.uav_m, r.speed_mps, r.power_w, r.heading_rad).feasible
    assert np.all(np.isfinite(r.power_w)) and np.all(np.isfinite(r.uav_m))


@pytest.mark.parametrize("kw,constraint", [
    (dict(uav_energy_j=1000.0), "C3"),
    (dict(v_max_mps=0.5, z_min_m=400.0, uav_z0_m=400.0), "C6"),
    (dict(snr_min_db=60.0), "C4"),
])
def test_infeasible_scenarios_name_the_constraint(kw, constraint):
    r = run_ao(Scenario(**kw))
    assert r.status == "infeasible"
    assert constraint in r.infeasible_constraint
    assert constraint in r.stop_reason
    assert r.sum_rate_bps is None and r.power_w is None


def test_fixed_heading_option():
    r = run_ao(Scenario(duration_s=5.0), AOOptions(heading_rad=0.3))
    assert r.status == "converged"
    assert np.allclose(r.heading_rad, 0.3)


@pytest.mark.parametrize("errata", [Errata(c4_form="paper"), Errata(c5_form="paper"), Errata(g5_gradient="paper")])
def test_paper_literal_forms_run_and_stay_feasible(errata):
    r = run_ao(Scenario(duration_s=5.0), AOOptions(errata=errata))
    assert r.status in ("converged", "iteration_cap")
    assert r.feasibility.feasible
    assert np.all(np.diff(np.array(r.objective_history_bps)) >= 0)


def test_solver_failure_is_reported_not_returned_as_a_step():
    r = run_ao(Scenario(duration_s=5.0), AOOptions(solver_options={"max_iter": 1}))
    assert r.status == "solver_failure"
    assert all(not rec.accepted for rec in r.history)
    assert r.feasibility.feasible  # the (feasible) initial trajectory is what comes back
    assert len(r.objective_history_bps) >= 1


def test_progress_callback_sees_every_solve():
    seen = []
    r = run_ao(Scenario(duration_s=5.0), progress=seen.append)
    assert len(seen) == len(r.history) and seen == list(r.history)


def test_feasibility_check_catches_each_perturbed_constraint(default_run):
    r = default_run
    s = r.scenario
    q, v, p = r.uav_m.copy(), r.speed_mps.copy(), r.power_w.copy()
    cases = {
        "C1": (q + np.r_[[[0, 0, 0]] * 10, [[500.0, 0, 0]], [[0, 0, 0]] * (s.n_slots - 11)], v, p),
        "C2": (q, np.r_[v[:-1], 120.0], p),
        "C3": (q, np.full(s.n_slots, 99.0), p),
        "C7": (np.c_[q[:, :2], np.full(s.n_slots, 5.0)], v, p),
        "C8": (q, v, np.r_[p[:-1], s.p_max_w * 1.1]),
        "C9": (q, v, p * 1.01),
    }
    for name, (qq, vv, pp) in cases.items():
        rep = check_solution(s, qq, vv, pp, r.heading_rad)
        assert name in rep.violated(), (name, rep.summary())
        with pytest.raises(FeasibilityError, match=name):
            rep.raise_if_infeasible()
    rep = check_solution(s, q, np.zeros(s.n_slots), p, r.heading_rad)
    assert "C6" in rep.violated() and "C1" in rep.violated()
    rep = check_solution(s, q, v, p * 1e-4, r.heading_rad)
    assert "C4" in rep.violated()


def test_initial_trajectory_is_feasible():
    s = Scenario()
    q, v = initial_trajectory(s)
    assert q.shape == (s.n_slots, 3)
    geo = model.geometry(s, q)
    floor = model.bistatic_power_floor(s, geo)
    assert np.all(floor <= s.p_max_w)


def test_bad_options_are_rejected():
    with pytest.raises(ValueError, match="tol"):
        AOOptions(tol=0)
    with pytest.raises(ValueError, match="max_iter"):
        AOOptions(max_iter=0)


def test_no_solve_repeats_a_rejected_step_inside_its_radius():
    """After a rejected step, the next radius of the same iteration is below that step's length: a radius that
    still contains the step would return it again ((P8) is convex), so solving it is wasted."""
    hist = run_ao(Scenario(duration_s=5.0)).history
    # this run's last iteration rejects a 17 m step solved at 1 600 m (measured): the old rule solved 400, 100, 25 m
    assert any(not h.accepted and h.step_m is not None and h.step_m < h.trust_region_m / 4 for h in hist)
    for prev, nxt in zip(hist, hist[1:]):
        if not prev.accepted and nxt.iteration == prev.iteration and prev.step_m is not None:
            assert nxt.trust_region_m < prev.step_m, (prev, nxt)


def test_the_skipped_radius_returns_the_rejected_step():
    """What the rule above rests on: (P8) solved again at a radius that contains the step it returned gives
    that step again (to the solver's precision)."""
    from reproisar.solve.ao import Linearization, _h_of
    from reproisar.solve.compiled import problem_for

    r = run_ao(Scenario(duration_s=5.0))
    s = r.scenario
    prob = problem_for(s, r.options.errata, r.options.solver_options, r.options.dpp, r.options.heading_model)
    lin = Linearization(r.uav_m, r.speed_mps, _h_of(s, r.speed_mps), r.heading_rad, r.power_w)
    wide = prob.solve(lin, 3200.0)
    step_m = float(np.max(np.abs(wide.uav_m - r.uav_m)))
    assert 0 < step_m < 800.0
    again = prob.solve(lin, max(step_m * 1.01, 1.0))
    assert np.max(np.abs(again.uav_m - wide.uav_m)) < 1e-3 * max(step_m, 1.0)


@pytest.mark.parametrize("tr, step, expect", [(3200.0, 68.4, 50.0), (200.0, 200.0, 50.0), (400.0, None, 100.0),
                                              (800.0, 1.0, 0.78125)])
def test_shrunk_radius(tr, step, expect):
    from reproisar.solve.ao import shrunk_radius_m

    assert shrunk_radius_m(tr, 4.0, step) == pytest.approx(expect)


def test_an_almost_solved_step_is_judged_like_any_other(monkeypatch):
    """Clarabel's optimal_inaccurate point is a candidate: accepted when it passes C1–C9 and raises the true
    objective (the AO used to reject it and stop with solver_failure on large N)."""
    import dataclasses

    from reproisar.solve import trajectory

    real = trajectory.TrajectoryProblem.solve

    def almost(self, lin, tr):
        return dataclasses.replace(real(self, lin, tr), status="optimal_inaccurate")

    monkeypatch.setattr(trajectory.TrajectoryProblem, "solve", almost)
    r = run_ao(Scenario(duration_s=5.0))
    assert r.status == "converged", r.stop_reason
    acc = [h for h in r.history if h.accepted]
    assert acc and all(h.solver_status == "optimal_inaccurate" and "verified on C1–C9" in h.note for h in acc)
    assert r.feasibility.feasible


def test_the_start_rotation_gives_another_feasible_start_and_zero_is_the_documented_one():
    s = Scenario(duration_s=5.0)
    base, same, turned = (run_ao(s, AOOptions(start_heading_offset_deg=d, max_iter=1)) for d in (0.0, 0.0, 120.0))
    q0 = initial_trajectory(s)[0]
    assert np.array_equal(base.iterates_m[0], q0) and np.array_equal(same.iterates_m[0], q0)
    assert not np.allclose(turned.iterates_m[0], q0)
    assert turned.feasibility.feasible
    for bad in (400.0, float("nan"), "90"):
        with pytest.raises(ValueError, match="start_heading_offset_deg"):
            AOOptions(start_heading_offset_deg=bad)


def test_a_solver_error_on_the_updated_solver_is_retried_from_a_new_one():
    """Two slots far outside physics (λ = 1 m, G_p = 10⁹, SNR_min = −49 dB): Clarabel fails on the data cvxpy
    updated in place after an almost-solved step, at every radius of the next iteration. Solved once more from a
    new solver, the run ends converged and feasible instead of in solver_failure (the old behaviour)."""
    scn = Scenario(allow_unphysical=True, duration_s=1.0, slot_s=0.5, snr_min_db=-49.0, wavelength_m=1.0,
                   processing_gain=1e9)
    r = run_ao(scn)
    assert r.status == "converged", (r.status, r.stop_reason)
    assert any("also from a new solver" in h.solver_status for h in r.history)  # the retry ran (and may fail)
    check_solution(scn, r.uav_m, r.speed_mps, r.power_w, r.heading_rad).raise_if_infeasible()
