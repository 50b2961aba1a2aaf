"""Bounds behind (P8): each surrogate is a valid restriction / lower bound of the original."""

import math

import cvxpy as cp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.core import model
from reproisar.core import physics as ph
from reproisar.core.feasibility import check_solution
from reproisar.core.scenario import Scenario
from reproisar.solve.ao import initial_trajectory
from reproisar.solve.surrogates import c4_surrogate_lhs, g4_linearization, g5_sq_gradient, rate_surrogate
from reproisar.solve.trajectory import Errata, Linearization, TrajectoryProblem

pos = st.floats(1e-3, 1e3)


@given(st.floats(1e6, 1e10), st.floats(1e6, 1e10), st.floats(0.0, 100.0))
def test_rate_surrogate_is_a_lower_bound_tight_at_the_point(ref_sq, new_sq, power):
    s = Scenario()
    true = ph.achievable_rate(power * ph.comm_gain_per_watt(s.comm_gain_constant, new_sq), s.comm_bandwidth_hz)
    sur = rate_surrogate(s, power, ref_sq, new_sq)
    assert sur <= true * (1 + 1e-12) + 1e-6
    at = rate_surrogate(s, power, ref_sq, ref_sq)
    at_ref = ph.achievable_rate(power * ph.comm_gain_per_watt(s.comm_gain_constant, ref_sq), s.comm_bandwidth_hz)
    assert at == pytest.approx(at_ref, rel=1e-14)


@given(st.floats(1e-3, 1.0), st.floats(0, 100), st.floats(1e-3, 2.0), st.floats(0, 100))
def test_g4_linearization_never_exceeds_g4(hk, vk, h, v):
    v0 = Scenario().v0_mps
    assert g4_linearization(hk, vk, h, v, v0) <= h ** 2 + v ** 2 / v0 ** 2 + 1e-9 * (1 + v ** 2)


@given(st.floats(1e-3, 1.0), st.floats(0, 100), st.floats(1e-3, 2.0), st.floats(0, 100))
def test_c3b_restriction_implies_h_above_true_h_and_energy_bound(hk, vk, h, v):
    s = Scenario()
    if h ** -2 <= g4_linearization(hk, vk, h, v, s.v0_mps):
        assert h >= ph.induced_velocity_ratio(v, s.v0_mps) * (1 - 1e-9)
        pt = ph.propulsion_power_h(v, h, s.p0_w, s.p1_w, s.u_tip_mps, s.fuselage_drag_ratio, s.air_density_kgpm3,
                                   s.rotor_solidity, s.rotor_disc_area_m2)
        assert pt >= model.propulsion_power(s, v) * (1 - 1e-9)


coord = st.floats(-3000, 3000)


@given(coord, coord, st.floats(10, 500), coord, coord, st.floats(10, 500), st.floats(-math.pi, math.pi),
       coord, coord)
def test_c4_surrogate_bounds_two_g5_g6(x, y, z, xk, yk, zk, gamma, px, py):
    alpha = math.pi / 4
    haps = np.array([[px, py, 1e4]])
    q, qk, g = np.array([[x, y, z]]), np.array([[xk, yk, zk]]), np.array([gamma])
    lhs = c4_surrogate_lhs(haps, q, g, alpha, qk)[0]
    c = ph.beam_center(q, g, alpha)
    g5 = math.sqrt(ph.squared_distance(haps, c)[0])
    g6 = z / math.cos(alpha)
    assert lhs >= 2 * g5 * g6 - 1e-7 * (g5 + g6) ** 2
    # so any point meeting the surrogate with 2√(Pζ) meets the true C4: g5·g6 ≤ √(Pζ)
    # and it is tight at the linearization point
    at = c4_surrogate_lhs(haps, qk, g, alpha, qk)[0]
    ck = ph.beam_center(qk, g, alpha)
    assert at == pytest.approx(2 * math.sqrt(ph.squared_distance(haps, ck)[0]) * zk / math.cos(alpha), rel=1e-7)


def test_g5_gradient_matches_finite_differences_and_paper_form_is_half():
    rng = np.random.default_rng(1)
    haps = np.array([[300.0, -200.0, 1e4]])
    q = np.array([[50.0, 80.0, 120.0]])
    g = np.array([0.7])
    f = lambda qq: ph.squared_distance(haps, ph.beam_center(qq, g, math.pi / 4))[0]  # noqa: E731
    fd = np.array([(f(q + e) - f(q - e)) / 2e-3 for e in np.eye(3)[:, None, :] * 1e-3])
    grad = g5_sq_gradient(haps, q, g, math.pi / 4)[0]
    assert np.allclose(grad, fd, rtol=1e-6)
    assert np.allclose(g5_sq_gradient(haps, q, g, math.pi / 4, paper_form=True)[0], grad / 2)
    del rng


def test_paper_eq28_gradient_breaks_the_lower_bound():
    # With eq (28) as printed (no factor 2) the 'linearization' of g5² is not a lower bound: the C4
    # surrogate can then fall below 2 g5 g6 and accept points that violate C4.
    alpha = math.pi / 4
    haps = np.array([[0.0, 0.0, 1e4]])
    qk = np.array([[2000.0, 0.0, 100.0]])
    q = np.array([[1000.0, 0.0, 100.0]])
    g = np.array([0.0])
    ok = c4_surrogate_lhs(haps, q, g, alpha, qk)[0]
    bad = c4_surrogate_lhs(haps, q, g, alpha, qk, paper_gradient=True)[0]
    two_g5g6 = 2 * math.sqrt(ph.squared_distance(haps, ph.beam_center(q, g, alpha))[0]) * 100 * math.sqrt(2)
    assert ok >= two_g5g6
    assert bad < two_g5g6


def test_problem_is_dpp_for_every_errata_form():
    s = Scenario(duration_s=5.0)
    for e in (Errata(), Errata(c4_form="paper"), Errata(c5_form="paper"), Errata(g5_gradient="paper")):
        assert TrajectoryProblem(s, e).problem.is_dpp()
    kappa_pos = Scenario(duration_s=5.0, signal_bandwidth_hz=10e6)
    assert kappa_pos.range_cos_beta_min > 0
    assert TrajectoryProblem(kappa_pos).problem.is_dpp()


def test_errata_values_are_checked():
    with pytest.raises(ValueError, match="c4_form"):
        Errata(c4_form="literal")


def test_one_step_from_a_feasible_point_is_optimal_and_feasible():
    s = Scenario()
    q, v = initial_trajectory(s)
    prob = TrajectoryProblem(s)
    g = ph.flight_heading(q, s.uav_start_m)
    res = prob.solve(Linearization(q, v, ph.induced_velocity_ratio(v, s.v0_mps), g, np.full(s.n_slots, 50.0)), 100.0)
    assert res.status == "optimal"
    # with the frozen headings every original constraint holds (C4 at P = 50 W)
    rep = check_solution(s, res.uav_m, res.speed_mps, np.full(s.n_slots, 50.0), g)
    assert rep.feasible, rep.summary()
    assert np.max(np.abs(res.uav_m[:, :2] - q[:, :2])) <= 100.0 * (1 + 1e-6)


def test_paper_c5_slacks_accept_a_point_that_violates_c5():
    # κ > 0 needs a narrow band: with B = 10 MHz, cos β_n ≥ 0.79 (beam far from the HAPs nadir)
    s = Scenario(duration_s=1.0, signal_bandwidth_hz=10e6)
    kappa = s.range_cos_beta_min
    assert kappa > 0
    p = s.haps_m
    beam = p[:, :2].copy()  # beam centre right below the HAPs: cos β = 0 < κ, C5 violated
    H = s.haps_altitude_m / 1000
    t, u = cp.Variable(s.n_slots), cp.Variable(s.n_slots)
    d2 = np.sum((p[:, :2] - beam) ** 2, axis=1) / 1e6 + H ** 2
    prob = cp.Problem(cp.Minimize(0), [t >= d2, H ** 2 * cp.inv_pos(t) <= u, u <= 1 - kappa ** 2])
    prob.solve(solver=cp.CLARABEL)
    assert prob.status == cp.OPTIMAL  # the paper's C̃5a-c hold with a large t
    assert np.all(t.value > d2 * 1.5)
    cos_beta = ph.cos_grazing_angle(p, np.c_[beam, np.zeros(s.n_slots)])
    assert np.all(ph.range_resolution(cos_beta, s.observation_angle_rad, s.signal_bandwidth_hz)
                  > s.range_resolution_min_m)
    # the corrected restriction (affine lower bound of ‖p − q_c‖² ≥ H²/(1−κ²)) rejects it
    assert np.all(d2 < H ** 2 / (1 - kappa ** 2))


def test_constraints_are_keyed_by_the_papers_labels():
    from reproisar.core import physics as ph
    from reproisar.solve.start import initial_trajectory
    from reproisar.solve.trajectory import Linearization, TrajectoryProblem

    s = Scenario(duration_s=3.0)
    prob = TrajectoryProblem(s)
    assert {"C2", "C3a", "C6", "C7"} <= set(prob.constraints) and {"C1", "C3b", "C4"} <= set(prob.cone_columns)
    with pytest.raises(KeyError, match="C9"):
        prob.constraint("C9")  # C8 and C9 belong to the power step
    q, v = initial_trajectory(s)
    P = np.full(s.n_slots, s.p_max_w)
    lin = Linearization(q, v, ph.induced_velocity_ratio(v, s.v0_mps), ph.flight_heading(q, s.uav_start_m), P)
    step = prob.solve(lin, 50.0)
    assert step.status == "optimal"
    assert all(c.value() for c in prob.constraint("C7"))
    # the C1 columns of the shared cone are exactly ‖q_n − q_{n−1}‖ ≤ V_n δ at the solution
    cone = prob.constraint("C1")[0]
    cols = prob.cone_columns["C1"]
    t = cone.args[0].value[cols]
    X = cone.args[1].value[:, cols]
    assert np.all(np.linalg.norm(X, axis=0) <= t + 1e-6)


@pytest.mark.parametrize("heading_model", ["frozen", "linearized"])
def test_a_compiled_problem_reused_for_another_scenario_gives_a_fresh_problems_result_bit_for_bit(heading_model):
    """The process's compiled (P8) (reproisar.solve.compiled) is refilled with each scenario's constants and
    starts a new Clarabel solver, so an AO run's result does not depend on the runs solved before it."""
    from reproisar.solve import compiled
    from reproisar.solve.ao import AOOptions, run_ao

    opts = AOOptions(heading_model=heading_model, max_iter=4)
    a = Scenario(duration_s=3.0, p_max_w=45.0, uav_x0_m=-800.0, haps_radius_m=4000.0, uav_z0_m=80.0)
    b = Scenario(duration_s=3.0, snr_min_db=-5.0)
    compiled.clear()
    alone = run_ao(b, opts)
    compiled.clear()
    run_ao(a, opts)
    after = run_ao(b, opts)  # on the problem compiled for a
    assert compiled.cached() == 1
    assert after.sum_rate_bps == alone.sum_rate_bps and after.iterations == alone.iterations
    np.testing.assert_array_equal(after.uav_m, alone.uav_m)
    np.testing.assert_array_equal(after.power_w, alone.power_w)


def test_a_compiled_problem_refuses_a_scenario_of_another_structure():
    prob = TrajectoryProblem(Scenario(duration_s=3.0))
    with pytest.raises(ValueError, match="N, C5 present"):
        prob.set_scenario(Scenario(duration_s=4.0))
