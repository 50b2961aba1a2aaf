"""The attenuation budget from named causes: ITU-R P.618 rain at 0.01 % of an average year on the scenario's own
slant path, the gas and cloud allowance, and the Remark's deterministic losses at their bounds; the P.838
full-path worst case beside it."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reproisar.core import atmosphere as atm
from reproisar.core.scenario import Scenario, ScenarioError

elevations = st.floats(math.radians(5.0), math.radians(90.0))
frequencies = st.floats(1e9, 30e9)


def test_p618_by_its_steps_at_the_default_geometry():
    """Steps 2-9 of P.618-13 §2.2.1.1 written out by hand (scalar) at 10 GHz, 74.4° elevation, 100 mm/h, 5.5 km,
    the equator; the vectorized function gives the same, and the reduction leaves about half the full path."""
    f_hz, el, R, h = 9.993e9, math.radians(74.4), 100.0, 5.5
    f, th = f_hz / 1e9, math.degrees(el)
    g = float(atm.rain_specific_attenuation_db_per_km(f_hz, R))
    ls = h / math.sin(el)
    lg = ls * math.cos(el)
    r = 1 / (1 + 0.78 * math.sqrt(lg * g / f) - 0.38 * (1 - math.exp(-2 * lg)))
    lr = lg * r / math.cos(el) if math.degrees(math.atan2(h, lg * r)) > th else ls
    v = 1 / (1 + math.sqrt(math.sin(el)) * (31 * (1 - math.exp(-th / (1 + 36.0))) * math.sqrt(lr * g) / f ** 2 - 0.45))
    assert float(atm.rain_attenuation_p618_db(f_hz, el, R, h * 1e3)) == pytest.approx(g * lr * v, rel=1e-12)
    assert 0.4 < g * lr * v / float(atm.worst_case_rain_db(f_hz, el, R, h * 1e3)) < 0.6


@given(st.floats(1e9, 20e9), elevations)
def test_p618_rain_is_finite_positive_and_below_the_full_path_figure_up_to_20_ghz(f_hz, el):
    """At the budget's rain rate, up to 20 GHz (the default is 10 GHz) the full path is the worst case."""
    a = float(atm.rain_attenuation_p618_db(f_hz, el))
    assert np.isfinite(a) and 0.0 < a <= float(atm.worst_case_rain_db(f_hz, el))


def test_at_high_frequency_p618_can_exceed_the_full_path_and_above_its_range_the_budget_holds_its_edge():
    """P.618's vertical factor exceeds 1 at 30 GHz near zenith: the full path is no worst case there; above the
    method's 55 GHz the budget takes P.618's value at 55 GHz (no switch: the same value on both sides)."""
    el = math.radians(89.0)
    assert float(atm.rain_attenuation_p618_db(30e9, el)) > float(atm.worst_case_rain_db(30e9, el))
    edge = float(atm.rain_attenuation_p618_db(atm.P618_MAX_FREQ_HZ, el))
    assert float(atm.budget_rain_db(2 * atm.P618_MAX_FREQ_HZ, el)) == edge
    assert float(atm.budget_rain_db(atm.P618_MAX_FREQ_HZ * (1 - 1e-9), el)) == pytest.approx(edge, rel=1e-6)


@given(frequencies, elevations, st.floats(0.0, 20e3), st.floats(0.0, 20e3))
def test_no_rain_above_the_platform_and_more_rain_on_a_longer_wet_path(f_hz, el, h1, h2):
    lo, hi = sorted((h1, h2))
    assert float(atm.rain_attenuation_p618_db(f_hz, el, platform_height_m=0.0)) == 0.0
    assert float(atm.worst_case_rain_db(f_hz, el, platform_height_m=lo)) \
        <= float(atm.worst_case_rain_db(f_hz, el, platform_height_m=hi)) + 1e-12
    # the platform above the rain height changes nothing
    assert float(atm.rain_attenuation_p618_db(f_hz, el, platform_height_m=max(hi, atm.BUDGET_RAIN_HEIGHT_M))) \
        == float(atm.rain_attenuation_p618_db(f_hz, el))


def test_below_five_degrees_the_budget_holds_p618_s_edge_and_p618_refuses():
    el = math.radians(3.0)
    assert float(atm.budget_rain_db(10e9, el)) == float(atm.rain_attenuation_p618_db(10e9, atm.P618_MIN_ELEVATION_RAD))
    assert float(atm.budget_rain_db(10e9, el)) < float(atm.worst_case_rain_db(10e9, el))  # below the full path
    with pytest.raises(ValueError, match="elevation_rad.*P.618"):
        atm.rain_attenuation_p618_db(10e9, el)


@given(st.floats(0.0, math.pi / 2), st.floats(1.0, 60e3))
def test_the_slant_path_over_a_round_earth_is_between_the_height_and_the_flat_earth_path(el, h):
    """h <= L <= h / sin θ, L = h at zenith, and the flat earth's h / sin θ where h ≪ R tan² θ; finite at the
    horizon, where L = √(2 R h + h²)."""
    length = float(atm.slant_path_m(el, h))
    assert h * (1 - 1e-12) <= length <= (h / math.sin(el) if el > 0 else math.inf) * (1 + 1e-12)
    assert float(atm.slant_path_m(0.0, h)) == pytest.approx(math.sqrt(2 * atm.EARTH_RADIUS_M * h + h * h), rel=1e-12)
    assert float(atm.slant_path_m(math.pi / 2, h)) == pytest.approx(h, rel=1e-12)
    if el > math.radians(5):  # the flat earth's h / sin θ, to the first order in h / (R tan² θ)
        assert abs(length * math.sin(el) / h - 1) <= h / (atm.EARTH_RADIUS_M * math.tan(el) ** 2) + 1e-12


#: the accepted ranges of the budget's inputs (reproisar.core.parameters.PARAMETERS): λ, H and r
_SPECS = {n: __import__("reproisar.core.parameters", fromlist=["SPECS"]).SPECS[n].valid
          for n in ("wavelength_m", "haps_altitude_m", "haps_radius_m")}


def _budget(lam, h, r):
    return atm.attenuation_budget_db(lam, np.arctan2(h, r), h)


#: the largest relative change of the budget between neighbouring points of the continuity sweeps: each coordinate on
#: 4 001 log-spaced points (steps of 0.23 % in λ and 0.28 % in r, 0.1 % in H), where the steepest smooth slope
#: (the rain term's ∝ f^~2 at 300 GHz) moves a few hundred dB by under 1 %
JUMP_TOL_REL = 0.01


@pytest.mark.parametrize("axis", ["wavelength_m", "haps_altitude_m", "haps_radius_m"])
def test_the_budget_is_continuous_over_every_accepted_geometry_and_frequency(axis):
    """Along each of λ, H and r, over its whole accepted range (the others at their ends and middles), the budget
    changes by at most a stated share between neighbouring points: no switch at 5° of elevation (where r crosses
    H / tan 5°) or at 55 GHz, which once jumped by 170 and 520 dB."""
    lo = {n: _SPECS[n].lo for n in _SPECS}
    hi = {n: _SPECS[n].hi for n in _SPECS}
    mid = {n: math.sqrt(lo[n] * hi[n]) for n in _SPECS}
    grid = np.geomspace(lo[axis], hi[axis], 4001)
    worst = 0.0
    for at in (lo, mid, hi, {"wavelength_m": 0.03, "haps_altitude_m": 5000.0, "haps_radius_m": 57_150.0},
               {"wavelength_m": 2.99792458e8 / 55e9, "haps_altitude_m": 5000.0, "haps_radius_m": 20_000.0}):
        args = {**at, axis: grid}
        b = _budget(args["wavelength_m"], args["haps_altitude_m"], args["haps_radius_m"])
        assert np.all(np.isfinite(b))
        jump = np.abs(np.diff(b)) / np.maximum(b[:-1], 1.0)
        worst = max(worst, float(jump.max()))
    assert worst <= JUMP_TOL_REL, worst


@settings(max_examples=300)
@given(st.floats(math.log(_SPECS["wavelength_m"].lo), math.log(_SPECS["wavelength_m"].hi)),
       st.floats(_SPECS["haps_altitude_m"].lo, _SPECS["haps_altitude_m"].hi),
       st.floats(math.log(_SPECS["haps_radius_m"].lo), math.log(_SPECS["haps_radius_m"].hi)))
def test_the_budget_stays_between_the_deterministic_losses_and_its_ceiling(log_lam, h, log_r):
    """Everywhere a scenario is accepted, the budget is finite, at least the deterministic losses and at most
    :func:`reproisar.core.atmosphere.budget_ceiling_db` (P.618's worst elevation, a horizontal path through the
    gas layer); at 10 GHz that ceiling is some 110 dB, where the flat-earth allowance once reached 100 dB alone."""
    lam, r = math.exp(log_lam), math.exp(log_r)
    b = float(_budget(lam, h, r))
    assert atm.deterministic_loss_db() <= b <= atm.budget_ceiling_db(2.99792458e8 / lam) + 1e-9


def test_the_ceiling_is_what_p618_gives_at_its_lowest_elevation():
    """The rain of the ceiling is P.618 at 5° (the most over its elevations at each frequency), so the ceiling is
    reached, not a loose bound: at 10 GHz within 0.1 dB of the rain at 5° plus the horizon allowance."""
    rain5 = float(atm.rain_attenuation_p618_db(10e9, atm.P618_MIN_ELEVATION_RAD))
    horizon = float(atm.gas_cloud_allowance_db(0.0))
    assert 40 < horizon < 50
    assert atm.budget_ceiling_db(10e9) == pytest.approx(rain5 + horizon + atm.deterministic_loss_db(), abs=0.1)


def test_the_budget_is_the_sum_of_its_named_parts_and_caps_the_extra_loss():
    s = Scenario()
    parts = atm.attenuation_budget_parts_db(s.wavelength_m, s.budget_elevation_rad, s.haps_altitude_m)
    named = [k for k in parts if k not in ("total", "worst_case_rain_p838_full_path")]
    assert set(atm.DETERMINISTIC_LOSSES_DB) <= set(named) and "rain_p618_0.01pct" in named
    assert parts["total"] == pytest.approx(sum(parts[k] for k in named), rel=1e-12)
    assert parts["total"] == pytest.approx(s.attenuation_budget_db, rel=1e-12)
    assert parts["worst_case_rain_p838_full_path"] > parts["rain_p618_0.01pct"]
    with pytest.raises(ScenarioError, match="extra_loss_db.*exceeds the attenuation budget.*P.618"):
        Scenario(extra_loss_db=s.attenuation_budget_db + 0.01)
    Scenario(extra_loss_db=s.attenuation_budget_db)  # at the budget: allowed
    low = Scenario(haps_altitude_m=3000.0, uav_z0_m=100.0, z_max_m=500.0)  # a platform below the rain height
    assert low.attenuation_budget_db < s.attenuation_budget_db


@settings(max_examples=60, deadline=None)
@given(g_t_dbi=st.floats(-10.0, 60.0), altitude_m=st.floats(1000.0, 50000.0), radius_m=st.floats(1.0, 100000.0))
def test_the_budget_is_finite_on_the_users_own_path_at_every_gain_altitude_and_radius(g_t_dbi, altitude_m, radius_m):
    """The budget is taken at the user's elevation atan(H / r) (it stands at the beam centre), whatever the beam's
    width: finite, and never above the budget at the lowest elevation the P.618 method is stated for (5°), a
    path longer than any the user has above 5°."""
    s = Scenario(g_t_dbi=g_t_dbi, haps_altitude_m=altitude_m, haps_radius_m=radius_m,
                 z_max_m=min(500.0, altitude_m / 2), uav_z0_m=min(100.0, altitude_m / 4))
    el = math.atan2(altitude_m, radius_m)
    assert s.budget_elevation_rad == pytest.approx(el)
    b = s.attenuation_budget_db
    assert math.isfinite(b) and 0.0 < b
    assert b == pytest.approx(float(atm.attenuation_budget_db(s.wavelength_m, el, altitude_m)))
    if el >= math.radians(5.0):
        assert b <= float(atm.attenuation_budget_db(s.wavelength_m, math.radians(5.0), altitude_m)) + 1e-9
    assert s.beam_footprint_radius_m >= 0.0  # inf for a beam wider than a half-space


def test_a_low_gain_no_longer_inflates_the_budget():
    """The red-team's case: G_t = 1.5 dBi gave a footprint past the horizon and a budget of thousands of dB."""
    low, default = Scenario(g_t_dbi=1.5, allow_unphysical=True), Scenario()
    assert low.attenuation_budget_db == pytest.approx(default.attenuation_budget_db)
    with pytest.raises(ScenarioError, match="extra_loss_db = 100.0 dB exceeds the attenuation budget"):
        Scenario(g_t_dbi=1.5, g_r_dbi=40.0, extra_loss_db=100.0)
    assert Scenario(g_t_dbi=-10.0, allow_unphysical=True).beam_footprint_radius_m == math.inf
