"""The convex-relaxation upper bound (reproisar.solve.relaxation) is valid: its lines lie above g, and no
feasible point -- random ones, ones aimed at the HAPs, the AO's answers -- gets above the bound."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_ao import scenarios

from reproisar.core import model
from reproisar.core import physics as ph
from reproisar.core.scenario import Scenario
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.solve.bounds import sum_rate_upper_bound
from reproisar.solve.power import capped_water_filling
from reproisar.solve.relaxation import dual_rate, majorant_lines, relaxed_upper_bound

#: the weak user link of these solver tests (set apart from physics on purpose: ρ0 below free space, a loss beyond
#: the attenuation budget and a separate 1 MHz channel, the link-budget values of 2026-12-14 plus 44 dB of loss)
WEAK_LINK = {"noise_power_dbm": -110.0, "comm_bandwidth_hz": 1e6, "allow_unphysical": True}


@settings(max_examples=25)
@given(scenarios, st.floats(-3.0, 2.0), st.booleans())
def test_majorant_lines_lie_above_g_everywhere(kw, log_mu_offset, zero_mu):
    s = Scenario(**kw)
    mu = 0.0 if zero_mu else 10.0 ** (log_mu_offset + np.log10(s.comm_bandwidth_hz / (s.slot_s * 60.0)))
    rho_max = 8000.0
    breaks, slopes, icept = majorant_lines(s, mu, rho_max, n_grid=401)
    x = np.linspace(0.0, rho_max, 20011)  # between the grid points too
    g = dual_rate(s, x, mu)
    lines = icept[None, :] + slopes[None, :] * x[:, None]
    assert np.all(lines >= g[:, None] - 1e-9 * np.abs(g).max())
    assert np.all(np.diff(breaks) > 0) and np.all(np.diff(slopes) <= 1e-12)  # concave: slopes non-increasing


def random_feasible_points(s: Scenario, rng: np.random.Generator, count: int):
    """Trajectories that satisfy C1, C2, C3 and C7 (C4-C6, which the relaxation drops, are not imposed), with
    their sum rate under the best power for them (capped water-filling, C8 and C9). Half of them fly
    towards the HAPs' ground point with a random heading offset, the others in random directions."""
    N, dt = s.n_slots, s.slot_s
    p, q0 = s.haps_m, s.uav_start_m
    out = []
    for k in range(count):
        speed = rng.uniform(0.0, s.v_max_mps) * rng.uniform(0.2, 1.0, N) ** rng.uniform(0.0, 2.0)
        q, prev = np.empty((N, 3)), q0.copy()
        offset = rng.normal(0.0, 0.6)
        for n in range(N):
            to_haps = np.arctan2(p[n, 1] - prev[1], p[n, 0] - prev[0])
            heading = to_haps + offset if k % 2 == 0 else rng.uniform(-np.pi, np.pi)
            climb = rng.uniform(-0.5, 0.5)
            d = np.array([np.cos(heading), np.sin(heading), climb]) / np.sqrt(1 + climb ** 2)
            nxt = prev + d * speed[n] * dt
            nxt[2] = np.clip(nxt[2], s.z_min_m, s.z_max_m)
            q[n], prev = nxt, nxt
        V = np.linalg.norm(q - ph.previous_positions(q, s.uav_start_m), axis=1) / dt  # C1 with equality, C2
        if np.sum(model.propulsion_power(s, V)) * dt > s.uav_energy_j or np.any(V > s.v_max_mps):  # C3
            continue
        geo = model.geometry(s, q)  # headings: the flight direction (eq 3)
        a = ph.comm_gain_per_watt(s.comm_gain_constant, geo.haps_to_beam_sq_m2)
        alloc = capped_water_filling(a, np.zeros(N), s.p_max_w, s.isarac_energy_j, s.slot_s)
        out.append(float(np.sum(ph.achievable_rate(alloc.power_w * a, s.comm_bandwidth_hz))))
    return out


@pytest.mark.slow
@settings(max_examples=12)
@given(scenarios, st.integers(0, 2 ** 31 - 1))
def test_no_feasible_point_exceeds_the_relaxed_bound(kw, seed):
    s = Scenario(**kw)
    bound = relaxed_upper_bound(s)
    assert bound.failed < bound.evaluations
    rates = random_feasible_points(s, np.random.default_rng(seed), 60)
    assert len(rates) >= 20  # the test checks a real number of points
    assert max(rates) <= bound.sum_rate_bps
    r = run_ao(s, AOOptions(max_iter=8, heading_model="linearized"))
    if r.sum_rate_bps is not None:
        assert r.sum_rate_bps <= bound.sum_rate_bps


def test_relaxation_is_tighter_than_the_closed_form_bound_on_a_weak_link():
    """Where the trajectory matters (a weak link, a wide orbit) the relaxation beats the closed-form bound
    and still lies above the AO."""
    s = Scenario(duration_s=10.0, rho0_db=-68.0, extra_loss_db=36.0, haps_radius_m=2000.0,
                 uav_x0_m=-800.0, uav_y0_m=-450.0, **WEAK_LINK)
    relaxed, reach = relaxed_upper_bound(s).sum_rate_bps, sum_rate_upper_bound(s, "reachable").sum_rate_bps
    ao = run_ao(s, AOOptions(heading_model="linearized")).sum_rate_bps
    assert ao <= relaxed < reach


def test_certificate_brackets_the_optimum():
    """The certificate's best answer is at least the paper's AO, and its bound lies above both answers."""
    from reproisar.studies.certificates.compute import certificate

    s = Scenario(duration_s=5.0, rho0_db=-68.0, extra_loss_db=36.0, haps_radius_m=2000.0, **WEAK_LINK)
    frozen = run_ao(s, AOOptions())
    row = certificate(s, frozen.status, frozen.sum_rate_bps, AOOptions())
    assert row["best_sum_rate_bps"] >= frozen.sum_rate_bps
    assert row["upper_bound_bps"] == min(row["reachable_bound_bps"], row["relaxed_bound_bps"])
    assert row["upper_bound_bps"] >= max(row["frozen_sum_rate_bps"], row["linearized_sum_rate_bps"])
    assert 0 <= row["certified_gap_rel"] <= row["frozen_gap_rel"]
    none = certificate(s, "infeasible", None, AOOptions(max_iter=1))
    assert none["frozen_sum_rate_bps"] is None and none["best_from"] in (None, "linearized headings")
