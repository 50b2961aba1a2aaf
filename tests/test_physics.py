import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.optimize import minimize_scalar

from reproisar.core import physics as ph
from reproisar.core.scenario import Scenario

# Zeng, Xu & Zhang (2019), "Energy minimization for wireless communication with rotary-wing UAV", Table I
ZENG = dict(p0_w=79.86, p1_w=88.63, u_tip_mps=120.0, v0_mps=4.03, d0=0.6, air_density_kgpm3=1.225, solidity=0.05,
            disc_area_m2=0.503)


def table2_power(v):
    s = Scenario()
    return ph.propulsion_power(v, s.p0_w, s.p1_w, s.u_tip_mps, s.v0_mps, s.fuselage_drag_ratio,
                               s.air_density_kgpm3, s.rotor_solidity, s.rotor_disc_area_m2)


def test_hover_power_is_p0_plus_p1():
    assert table2_power(0.0) == pytest.approx(3.4 + 118.0, rel=1e-15)
    assert ph.propulsion_power(0.0, **ZENG) == pytest.approx(168.49, rel=1e-12)


def test_propulsion_minimum_matches_zeng_2019():
    # Zeng et al. (2019) report, for their rotor, the maximum-endurance (minimum-power) speed
    # V_me ~ 10.2 m/s and the maximum-range (minimum energy per metre) speed V_mr ~ 18.3 m/s
    v = np.linspace(0.01, 60, 600_001)
    p = ph.propulsion_power(v, **ZENG)
    assert v[np.argmin(p)] == pytest.approx(10.2, abs=0.1)
    assert v[np.argmin(p / v)] == pytest.approx(18.3, abs=0.1)
    res = minimize_scalar(lambda x: ph.propulsion_power(x, **ZENG), bounds=(5, 15), method="bounded")
    assert res.x == pytest.approx(v[np.argmin(p)], abs=1e-3)


def test_propulsion_by_hand_at_30mps():
    # Table II rotor at V = 30 m/s, computed by hand:
    blade = 3.4 * (1 + 3 * 900 / 3600)  # 5.95
    parasite = 0.5 * 0.3 * 1.225 * 0.02 * 0.5 * 27000  # 49.6125
    x = 900 / (2 * 5.4 ** 2)
    induced = 118 * math.sqrt(math.sqrt(1 + x ** 2) - x)
    assert table2_power(30.0) == pytest.approx(blade + parasite + induced, rel=1e-12)


@given(st.floats(0, 200))
def test_h_identity_eq21_and_h_form_equals_eq4(v):
    s = Scenario()
    h = ph.induced_velocity_ratio(v, s.v0_mps)
    assert 0 < h <= 1
    assert 1 / h ** 2 == pytest.approx(h ** 2 + v ** 2 / s.v0_mps ** 2, rel=1e-10)
    pt = ph.propulsion_power_h(v, h, s.p0_w, s.p1_w, s.u_tip_mps, s.fuselage_drag_ratio, s.air_density_kgpm3,
                               s.rotor_solidity, s.rotor_disc_area_m2)
    assert pt == pytest.approx(table2_power(v), rel=1e-12)


def test_haps_orbit():
    p = ph.haps_position([0, 1, 2], 1000.0, 30.0, 0.5, 1e4, 0.5)
    assert np.allclose(np.hypot(p[:, 0], p[:, 1]), 1000.0)
    assert np.allclose(p[:, 2], 1e4)
    ang = np.unwrap(np.arctan2(p[:, 1], p[:, 0]))
    assert np.allclose(np.diff(ang), 0.5 * 30 / 1000)
    assert ang[0] == pytest.approx(0.5)


def test_beam_center_looks_right_of_flight_direction():
    q = np.array([[10.0, 20.0, 100.0]])
    # flying along +x (γ = 0): beam at y − z tan α
    c = ph.beam_center(q, np.array([0.0]), math.pi / 4)
    assert np.allclose(c, [[10.0, 20.0 - 100.0, 0.0]])
    # flying along +y (γ = π/2): beam at x + z tan α
    c = ph.beam_center(q, np.array([math.pi / 2]), math.pi / 4)
    assert np.allclose(c, [[110.0, 20.0, 0.0]])
    # ‖q − q_c‖ = z √(1 + tan² α) (g6 of the paper)
    assert ph.squared_distance(q, c)[0] == pytest.approx(100.0 ** 2 * 2)


def test_flight_heading_holds_through_hover():
    q = np.array([[1.0, 0, 50], [1.0, 0, 50], [1.0, 1.0, 50]])
    g = ph.flight_heading(q, np.array([0.0, 0, 50]))
    assert np.allclose(g, [0.0, 0.0, math.pi / 2])


def test_sar_snr_at_a_simple_geometry_by_hand():
    s = Scenario()
    # beam centre directly below the HAPs, UAV at 100 m: d_p² = H², d_q² = 2 z²
    P, H, z = 50.0, 1e4, 100.0
    num = P * 100 * 100 * 0.03 ** 3 * 0.1 * 1.5e6
    den = (4 * math.pi) ** 3 * H ** 2 * (2 * z ** 2) * 1.380649e-23 * 290 * 10 ** 0.4 * 150e6 * 10 ** 0.3
    k = ph.sar_link_constant(s.g_t, s.g_r, s.wavelength_m, s.rcs_m2, s.processing_gain, s.receiver_temperature_k,
                             s.noise_figure, s.receiver_bandwidth_hz, s.system_loss)
    assert k == s.sar_link_constant  # eq (9) has one code path
    snr = ph.sar_snr(P, H ** 2, 2 * z ** 2, k)
    assert snr == pytest.approx(num / den, rel=1e-12)
    # the floor is the power at which SNR = SNR_min
    L = ph.bistatic_power_floor(H ** 2, 2 * z ** 2, s.snr_min, s.sar_link_constant)
    assert L == pytest.approx(P * s.snr_min / snr, rel=1e-12)


def test_monostatic_floor_and_snr_agree():
    s = Scenario()
    d = 1.02e4
    L = ph.monostatic_power_floor(d, s.snr_min, s.sar_link_constant)
    assert ph.monostatic_snr(L, d, s.sar_link_constant) == pytest.approx(s.snr_min, rel=1e-12)
    assert L == pytest.approx(s.snr_min * d ** 4 / s.sar_link_constant)


def test_resolutions():
    assert ph.range_resolution(0.0, math.pi / 6, 150e6) == pytest.approx(299792458 / 150e6 / 0.5)
    assert ph.azimuth_resolution(100.0, 10.0, 0.03, 1.0, math.pi / 3) == pytest.approx(0.03 * 100 / (10 * 0.5))
    assert np.isinf(ph.azimuth_resolution(100.0, 0.0, 0.03, 1.0, 0.5))


def test_rate_and_link():
    assert ph.achievable_rate(1.0, 1e6) == pytest.approx(1e6)
    rho = ph.channel_gain(1e8, 1e-6)
    assert rho == pytest.approx(1e-14)
    assert ph.user_snr(50.0, rho, 100.0, 1.0, 1e-14) == pytest.approx(5000.0)


def test_cos_grazing():
    p = np.array([[0.0, 0.0, 3.0]])
    c = np.array([[4.0, 0.0, 0.0]])
    assert ph.cos_grazing_angle(p, c)[0] == pytest.approx(0.8)
