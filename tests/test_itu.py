"""The budget's rain chain (ITU-R P.618-13 with P.838-3's coefficients, reproisar.core.atmosphere) against ITU-Rpy
(``itur``), an independent implementation of the same recommendations.

ITU-Rpy is the optional extra ``itu`` (about 170 MB with its maps): CI installs it from the lock file, the library
and its pipeline never import it, and the quick loop leaves these tests out (``slow``). Without it they fail, naming
the extra, so that the full suite cannot pass without the check.

Same inputs on both sides: ITU-Rpy takes the rain height from P.839's map at a latitude and longitude, so its
``rain_height`` is replaced by the height under test, and the station sits at sea level (``hs = 0``) as the budget's
ground station does.
"""

from __future__ import annotations

import math
from unittest import mock

import numpy as np
import pytest

from reproisar.core import atmosphere as atm
from reproisar.core.constants import SPEED_OF_LIGHT_MPS
from reproisar.study import config as C
from reproisar.study.demonstrations import with_scenario

pytestmark = pytest.mark.slow

CFG = C.load_config("config/config.yaml")
BOX = CFG["box"]
#: the carrier of the documented scenario [Hz]
FREQ_HZ = SPEED_OF_LIGHT_MPS / C.base_scenario(CFG).wavelength_m
TOLERANCE_DB = 0.05


def _itur():
    try:
        import itur  # noqa: F401
        from itur.models import itu618, itu838
    except ImportError as exc:  # the check must not pass without its reference
        pytest.fail(f"ITU-Rpy is missing ({exc}): install the optional extra, pip install -e '.[itu]'")
    return itu618, itu838


def _itur_a001_db(freq_hz, elevation_rad, rain_rate_mmph, rain_height_m, latitude_deg, tilt_rad):
    """ITU-Rpy's P.618-13 A0.01 [dB] with the rain height under test."""
    from astropy import units as u

    itu618, _ = _itur()
    height = rain_height_m / 1e3 * u.km
    with mock.patch.object(itu618, "rain_height", lambda lat, lon: height):
        a = itu618.rain_attenuation(latitude_deg, 0.0, freq_hz / 1e9, math.degrees(elevation_rad), hs=0.0, p=0.01,
                                    R001=rain_rate_mmph, tau=math.degrees(tilt_rad))
    return float(np.asarray(getattr(a, "value", a)))


@pytest.mark.parametrize("tilt_deg", [0.0, 45.0, 90.0])
@pytest.mark.parametrize("elevation_deg", [5.0, 20.0, 45.0, 75.0, 90.0])
def test_p838_coefficients_match_itu_rpy(elevation_deg, tilt_deg):
    _, itu838 = _itur()
    el, tau = math.radians(elevation_deg), math.radians(tilt_deg)
    k, alpha = atm.rain_coefficients(FREQ_HZ, el, tau)
    k_ref, alpha_ref = itu838.rain_specific_attenuation_coefficients(FREQ_HZ / 1e9, elevation_deg, tilt_deg)
    assert float(k) == pytest.approx(float(k_ref), rel=1e-6)
    assert float(alpha) == pytest.approx(float(alpha_ref), rel=1e-6)


def test_circular_polarization_takes_the_means_at_every_elevation():
    """P.838-3 eqs (4)–(5) with τ = 45°: cos 2τ = 0, so k = (k_H + k_V)/2 whatever the elevation."""
    ks = [float(atm.rain_coefficients(FREQ_HZ, math.radians(e))[0]) for e in (5.0, 45.0, 90.0)]
    k_h = float(atm.rain_coefficients(FREQ_HZ, 0.0, 0.0)[0])
    k_v = float(atm.rain_coefficients(FREQ_HZ, 0.0, math.pi / 2)[0])
    assert ks == pytest.approx([(k_h + k_v) / 2] * 3, rel=1e-12)
    assert k_h > k_v  # horizontal polarization attenuates more at 10 GHz: the old coefficients were an upper bound


@pytest.mark.parametrize("latitude_deg", [0.0, 20.0, 45.0])
@pytest.mark.parametrize("rain_height_m", [2_000.0, 4_000.0, atm.BUDGET_RAIN_HEIGHT_M])
@pytest.mark.parametrize("rain_rate_mmph", [10.0, 50.0, atm.BUDGET_RAIN_RATE_MMPH, 150.0])
def test_p618_rain_matches_itu_rpy_over_elevations_rates_and_heights(rain_rate_mmph, rain_height_m, latitude_deg):
    for elevation_deg in (5.0, 10.0, 30.0, 60.0, 90.0):
        for tilt_deg in (0.0, 45.0, 90.0):
            el, tau = math.radians(elevation_deg), math.radians(tilt_deg)
            ours = float(atm.rain_attenuation_p618_db(FREQ_HZ, el, rain_rate_mmph, rain_height_m,
                                                      latitude_deg=latitude_deg, tilt_rad=tau))
            ref = _itur_a001_db(FREQ_HZ, el, rain_rate_mmph, rain_height_m, latitude_deg, tau)
            assert ours == pytest.approx(ref, abs=TOLERANCE_DB), (elevation_deg, tilt_deg, ours, ref)


def test_the_budget_rain_matches_itu_rpy_over_the_box_radii():
    """The budget's rain term at each orbit radius of the box (its elevation atan(H / r)), the budget's rain rate,
    rain height, latitude and circular polarization, against ITU-Rpy with the same inputs."""
    for r in np.geomspace(*BOX["haps_radius_m"]["range"], 12):
        scn = C.base_scenario(with_scenario(CFG, {"haps_radius_m": float(r)}))
        el = scn.budget_elevation_rad
        ours = float(atm.budget_rain_db(SPEED_OF_LIGHT_MPS / scn.wavelength_m, el, scn.haps_altitude_m))
        ref = _itur_a001_db(FREQ_HZ, max(el, atm.P618_MIN_ELEVATION_RAD), atm.BUDGET_RAIN_RATE_MMPH,
                            atm.BUDGET_RAIN_HEIGHT_M, 0.0, atm.BUDGET_POLARIZATION_TILT_RAD)
        assert ours == pytest.approx(ref, abs=TOLERANCE_DB), (r, math.degrees(el), ours, ref)
