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


def test_at_high_frequency_p618_can_exceed_the_full_path_and_the_budget_takes_the_larger_above_its_range():
    """P.618's vertical factor exceeds 1 at 30 GHz near zenith: the full path is no worst case there; above the
    method's 55 GHz the budget takes the larger of the two."""
    el = math.radians(89.0)
    assert float(atm.rain_attenuation_p618_db(30e9, el)) > float(atm.worst_case_rain_db(30e9, el))
    f = 2 * atm.P618_MAX_FREQ_HZ
    assert float(atm.budget_rain_db(f, el)) == max(float(atm.rain_attenuation_p618_db(f, el)),
                                                   float(atm.worst_case_rain_db(f, el)))


@given(frequencies, elevations, st.floats(0.0, 20e3), st.floats(0.0, 20e3))
def test_no_rain_above_the_platform_and_more_rain_on_a_longer_wet_path(f_hz, el, h1, h2):
    lo, hi = sorted((h1, h2))
    assert float(atm.rain_attenuation_p618_db(f_hz, el, platform_height_m=0.0)) == 0.0
    assert float(atm.worst_case_rain_db(f_hz, el, platform_height_m=lo)) \
        <= float(atm.worst_case_rain_db(f_hz, el, platform_height_m=hi)) + 1e-12
    # the platform above the rain height changes nothing
    assert float(atm.rain_attenuation_p618_db(f_hz, el, platform_height_m=max(hi, atm.BUDGET_RAIN_HEIGHT_M))) \
        == float(atm.rain_attenuation_p618_db(f_hz, el))


def test_below_five_degrees_the_budget_takes_the_worst_case_and_p618_refuses():
    el = math.radians(3.0)
    assert float(atm.budget_rain_db(10e9, el)) == float(atm.worst_case_rain_db(10e9, el))
    with pytest.raises(ValueError, match="elevation_rad.*P.618"):
        atm.rain_attenuation_p618_db(10e9, el)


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
