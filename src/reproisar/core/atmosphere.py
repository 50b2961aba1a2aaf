"""What physics allows on the HAPs–user link: free-space gain, thermal noise and an attenuation budget.

The paper simulates a free-space LoS link (l. 383–385: "the air-to-ground propagation adheres to the free-space
path loss model") and generalizes it in the Remark of Sec. II by a deterministic extra loss L_atm + L_add; its
Conclusion lists atmospheric and rain attenuation among what is not modelled (l. 1235). So the gain at 1 m is
the free-space (λ/4π)², the user's noise is k T0 B F (F ≥ 1), and any extra loss is bounded by the budget of
:func:`attenuation_budget_db`, the sum of named causes on the scenario's own slant path:

* rain, L_atm: ITU-R P.618-13 §2.2.1.1 at the exceedance 0.01 % of an average year
  (:func:`rain_attenuation_p618_db`), with the rain rate R0.01 = :data:`BUDGET_RAIN_RATE_MMPH` (ITU-R P.837:
  R0.01 runs from a few mm/h in dry climates to about 150 mm/h in the wettest; the value chosen is exceeded only
  in rain zones N–Q), the rain height :data:`BUDGET_RAIN_HEIGHT_M` (P.839) and the latitude term χ at its worst
  (the equator), the path ending at the HAPs where it flies below the rain height; the specific attenuation is
  P.838-3's for the path's elevation and circular polarization (τ = 45°, :data:`BUDGET_POLARIZATION_TILT_RAD`: the
  HAPs antenna the polarization-mismatch term assumes), :func:`rain_coefficients`;
* gases and clouds: an allowance of :data:`BUDGET_GAS_CLOUD_ZENITH_DB` at zenith, scaled by the path's length
  through a layer of height :data:`GAS_CLOUD_LAYER_HEIGHT_M` over a spherical Earth (:func:`slant_path_m`), which
  is 1/sin(elevation) at high elevations and stays finite at the horizon (ITU-R P.676 gives well under 0.1 dB of
  zenith gaseous attenuation below 15 GHz outside the 22 GHz water line, and P.840 under about 1 dB of cloud
  attenuation at 10 GHz even for heavy clouds);
* the deterministic losses L_add the Remark allows, each with its bound (:data:`DETERMINISTIC_LOSSES_DB`).

The P.838-3 rain over the whole slant path below the rain height without P.618's reduction factors
(:func:`worst_case_rain_db`, the former budget) stays beside it: the worst case of heavy rain at the default
frequency, not the budget. P.618's vertical factor can exceed 1 at high frequencies, where the order of the two
reverses.

P.618's rain method is stated for elevations from 5° and frequencies up to :data:`P618_MAX_FREQ_HZ`. Outside that
domain the budget's rain term is P.618's at the domain's edge, the elevation raised to 5° and the frequency lowered
to 55 GHz (:func:`budget_rain_db`): rain attenuation grows as the path lowers and as the frequency rises past 55 GHz
towards 100 GHz, so the edge value is at most what the rain gives there, and a loss the budget accepts is one the
atmosphere can produce. The budget is continuous over every wavelength, altitude and radius a scenario accepts (no
switch between methods), and at most :func:`budget_ceiling_db` (tests/test_atmosphere.py checks both over the
accepted ranges). One vectorized function per equation, SI units in the names.
"""

from __future__ import annotations

import math

import numpy as np

from .constants import BOLTZMANN_JPK, SPEED_OF_LIGHT_MPS
from .docstrings import entry, fill

#: the reference temperature of the noise figure [K] (IEEE definition)
T0_K = 290.0
#: R0.01, the rain rate exceeded 0.01 % of an average year [mm/h]: an assumption; ITU-R P.837 puts it between a
#: few mm/h (dry climates) and about 150 mm/h, and 100 mm/h is reached only in the wettest rain zones (N–Q)
BUDGET_RAIN_RATE_MMPH = 100.0
#: the rain height of the budget [m]: ITU-R P.839-4's h_R = h_0 + 0.36 km, with h_0 the annual mean 0 °C isotherm
#: height of its digital map; 5.5 km is an assumption near the map's top (P.839-4 reaches 5.585 km at 27° N
#: 85.5° E), not a bound at every latitude
BUDGET_RAIN_HEIGHT_M = 5_500.0
#: the allowance for gases and clouds at zenith [dB]
BUDGET_GAS_CLOUD_ZENITH_DB = 1.0
#: the height of the layer the gas and cloud allowance is spread over [m]: the equivalent height of oxygen's
#: absorption below 50 GHz (ITU-R P.676-13 Annex 2, about 6 km), above water vapour's (about 2 km) and the clouds'
GAS_CLOUD_LAYER_HEIGHT_M = 6_000.0
#: the Earth's mean radius [m], for the slant paths through the atmosphere's layers
EARTH_RADIUS_M = 6_371_000.0
#: the exceedance of the rain attenuation [% of an average year]
BUDGET_EXCEEDANCE_PERCENT = 0.01
#: L_add of the Remark: name -> (bound [dB], why that bound)
DETERMINISTIC_LOSSES_DB: dict[str, tuple[float, str]] = {
    "polarization_mismatch": (3.0, "a circularly polarized HAPs antenna received by a linearly polarized handset "
                                   "loses exactly half the power; a matched pair loses nothing"),
    "pointing": (1.0, "the HAPs beam aimed at its user with an error of at most 0.29 of the half-power beamwidth: "
                      "12 (θ/θ_3dB)² dB in the parabolic main-lobe model"),
    "implementation": (2.0, "the user receiver's filtering, synchronization and quantization losses: an assumed "
                            "allowance of link-budget practice"),
}

# ITU-R P.838-3, Tables 1–4: log10 k and α of each linear polarization (H, V) as sums of Gaussians in log10 f
# [GHz] plus a line: (a_j, b_j, c_j, m, c)
_K_H = ((-5.33980, -0.35351, -0.23789, -0.94158), (-0.10008, 1.26970, 0.86036, 0.64552),
        (1.13098, 0.45400, 0.15354, 0.16817), -0.18961, 0.71147)
_K_V = ((-3.80595, -3.44965, -0.39902, 0.50167), (0.56934, -0.22911, 0.73042, 1.07319),
        (0.81061, 0.51059, 0.11899, 0.27195), -0.16398, 0.63297)
_ALPHA_H = ((-0.14318, 0.29591, 0.32177, -5.37610, 16.1721), (1.82442, 0.77564, 0.63773, -0.96230, -3.29980),
            (-0.55187, 0.19822, 0.13164, 1.47828, 3.43990), 0.67849, -1.95537)
_ALPHA_V = ((-0.07771, 0.56727, -0.20238, -48.2991, 48.5833), (2.33840, 0.95545, 1.14520, 0.791669, 0.791459),
            (-0.76284, 0.54039, 0.26809, 0.116226, 0.116479), -0.053739, 0.83433)
#: the polarization tilt angle τ of the budget's link relative to the horizontal [rad]: circular polarization
#: (τ = 45°, P.838-3 §1), the HAPs antenna the budget's polarization-mismatch term assumes
#: (:data:`DETERMINISTIC_LOSSES_DB`)
BUDGET_POLARIZATION_TILT_RAD = math.pi / 4


_FREQ = entry("freq_hz", "float or array", "Carrier frequency f [Hz].")
_GROUND_ELEVATION = entry("elevation_rad", "float or array",
                          "Elevation of the transmitter seen from the ground θ [rad].")
_RAIN_TOP = entry("platform_height_m", "float, optional",
                  "Height of the transmitter; the rain top is the lower of it and the rain height [m].")
#: the numpydoc entries several functions of this module share (:mod:`reproisar.core.docstrings`)
_DOC = {
    "rain_path": "\n".join((_FREQ, _GROUND_ELEVATION,
                            entry("rain_rate_mmph", "float, optional",
                                  "Rain rate R exceeded 0.01 % of an average year [mm/h]."),
                            entry("rain_height_m", "float, optional", "Rain height h_R above the ground station [m]."),
                            _RAIN_TOP)),
    "tilt_rad": entry("tilt_rad", "float or array, optional",
                      "Polarization tilt angle τ relative to the horizontal [rad]; circular polarization is τ = π/4."),
    "path_elevation_rad": entry("elevation_rad", "float or array, optional", "Path elevation θ [rad]."),
    "freq_hz": _FREQ,
    "ground_elevation_rad": _GROUND_ELEVATION,
    "rain_top": _RAIN_TOP,
}
#: the frequency range of P.838-3 [Hz]
P838_RANGE_HZ = (1e9, 1000e9)


def free_space_gain_at_1m(wavelength_m):
    """Free-space channel power gain at 1 m, ρ0 = (λ / 4π)² (the paper's ρ0 under its free-space model,
    l. 383–385 with eq 10).

    Parameters
    ----------
    wavelength_m : float or array
        Carrier wavelength λ [m].

    Returns
    -------
    numpy.ndarray
        ρ0 [1].
    """
    return (np.asarray(wavelength_m, dtype=float) / (4.0 * math.pi)) ** 2


def thermal_noise_power_w(bandwidth_hz, noise_figure_lin):
    """Receiver noise power k T0 B F, T0 = 290 K.

    Parameters
    ----------
    bandwidth_hz : float or array
        Noise bandwidth B [Hz].
    noise_figure_lin : float or array
        Noise figure F, linear (≥ 1 for a physical receiver) [1].

    Returns
    -------
    numpy.ndarray
        The noise power [W].
    """
    return BOLTZMANN_JPK * T0_K * np.asarray(bandwidth_hz, dtype=float) * np.asarray(noise_figure_lin, dtype=float)


def _p838(coeffs, freq_hz):
    a, b, c, m, c0 = coeffs
    x = np.log10(np.clip(np.asarray(freq_hz, dtype=float), *P838_RANGE_HZ) / 1e9)
    return sum(aj * np.exp(-(((x - bj) / cj) ** 2)) for aj, bj, cj in zip(a, b, c)) + m * x + c0


@fill(_DOC)
def rain_coefficients(freq_hz, elevation_rad=0.0, tilt_rad=BUDGET_POLARIZATION_TILT_RAD):
    """The power-law coefficients k and α of rain's specific attenuation, ITU-R P.838-3 eqs (2)–(5): k_H, k_V, α_H,
    α_V of Tables 1–4 (eqs 2–3), combined for the path elevation θ and the polarization tilt τ,
    k = [k_H + k_V + (k_H − k_V) cos² θ cos 2τ] / 2 and α = [k_H α_H + k_V α_V + (k_H α_H − k_V α_V) cos² θ cos 2τ]
    / (2k). A horizontal path with τ = 0 gives (k_H, α_H), τ = 90° gives (k_V, α_V); circular polarization
    (τ = 45°) gives the means, whatever the elevation.

    ``freq_hz`` outside 1–1000 GHz is clipped to the range (below 1 GHz rain attenuation is smaller still, so
    the clipped value is an upper bound there).

    Parameters
    ----------
    %(freq_hz)s
    %(path_elevation_rad)s
    %(tilt_rad)s

    Returns
    -------
    tuple of numpy.ndarray
        (k [dB/km per (mm/h)^α], α [1]).
    """
    k_h, k_v = 10.0 ** _p838(_K_H, freq_hz), 10.0 ** _p838(_K_V, freq_hz)
    a_h, a_v = _p838(_ALPHA_H, freq_hz), _p838(_ALPHA_V, freq_hz)
    w = np.cos(np.asarray(elevation_rad, dtype=float)) ** 2 * np.cos(2.0 * np.asarray(tilt_rad, dtype=float))
    k = (k_h + k_v + (k_h - k_v) * w) / 2.0
    return k, (k_h * a_h + k_v * a_v + (k_h * a_h - k_v * a_v) * w) / (2.0 * k)


@fill(_DOC)
def rain_specific_attenuation_db_per_km(freq_hz, rain_rate_mmph, elevation_rad=0.0,
                                        tilt_rad=BUDGET_POLARIZATION_TILT_RAD):
    """Rain specific attenuation γ_R = k R^α, ITU-R P.838-3 eq (1), with k and α for the path elevation and the
    polarization tilt (:func:`rain_coefficients`; circular polarization by default).

    Parameters
    ----------
    %(freq_hz)s
    rain_rate_mmph : float or array
        Rain rate R [mm/h].
    %(path_elevation_rad)s
    %(tilt_rad)s

    Returns
    -------
    numpy.ndarray
        γ_R [dB/km].
    """
    k, alpha = rain_coefficients(freq_hz, elevation_rad, tilt_rad)
    return k * np.asarray(rain_rate_mmph, dtype=float) ** alpha


def _rain_top_km(rain_height_m, platform_height_m):
    """The top of the rainy part of the path [km]: the rain height, or the platform if it flies lower."""
    return np.minimum(np.asarray(rain_height_m, dtype=float), np.asarray(platform_height_m, dtype=float)) / 1e3


@fill(_DOC)
def rain_attenuation_p618_db(freq_hz, elevation_rad, rain_rate_mmph=BUDGET_RAIN_RATE_MMPH,
                             rain_height_m=BUDGET_RAIN_HEIGHT_M, platform_height_m=np.inf, latitude_deg=0.0,
                             tilt_rad=BUDGET_POLARIZATION_TILT_RAD):
    """Rain attenuation exceeded 0.01 % of an average year on a slant path, A0.01 [dB] (ITU-R P.618-13 §2.2.1.1,
    steps 2–9, the ground station at sea level).

    The slant path below the rain top (the rain height, or the platform where it flies below it) L_s = h / sin θ
    [km], its horizontal projection L_G = L_s cos θ, the specific attenuation γ_R of P.838-3 at the path's
    elevation and polarization tilt (:func:`rain_specific_attenuation_db_per_km`), the horizontal
    reduction factor r0.01 = 1 / (1 + 0.78 √(L_G γ_R / f) − 0.38 (1 − e^(−2 L_G))), the vertical adjustment
    v0.01 = 1 / (1 + √(sin θ) (31 (1 − e^(−θ/(1 + χ))) √(L_R γ_R) / f² − 0.45)) with χ = 36° − |φ| for
    |φ| < 36° (else 0), and A0.01 = γ_R L_R v0.01 (f in GHz, θ in degrees). ``elevation_rad`` must lie in
    [5°, 90°], P.618's range for this method.

    Parameters
    ----------
    %(rain_path)s
    latitude_deg : float, optional
        Latitude φ of the ground station [deg].
    %(tilt_rad)s

    Returns
    -------
    numpy.ndarray
        A0.01 [dB].
    """
    el = np.asarray(elevation_rad, dtype=float)
    if np.any(el < math.radians(5.0) - 1e-12) or np.any(el > math.pi / 2 + 1e-12):
        raise ValueError(f"elevation_rad = {el!r} is outside P.618's range [5, 90] deg for the rain method")
    f_ghz = np.asarray(freq_hz, dtype=float) / 1e9
    top = _rain_top_km(rain_height_m, platform_height_m)
    gamma = rain_specific_attenuation_db_per_km(freq_hz, rain_rate_mmph, el, tilt_rad)
    slant = top / np.sin(el)
    ground = slant * np.cos(el)
    r = 1.0 / (1.0 + 0.78 * np.sqrt(ground * gamma / f_ghz) - 0.38 * (1.0 - np.exp(-2.0 * ground)))
    zeta = np.degrees(np.arctan2(top, ground * r))
    theta = np.degrees(el)
    path = np.where(zeta > theta, ground * r / np.maximum(np.cos(el), 1e-12), slant)
    chi = np.where(np.abs(latitude_deg) < 36.0, 36.0 - np.abs(latitude_deg), 0.0)
    v = 1.0 / (1.0 + np.sqrt(np.sin(el)) * (31.0 * (1.0 - np.exp(-theta / (1.0 + chi))) * np.sqrt(path * gamma)
                                          / f_ghz ** 2 - 0.45))
    return gamma * path * v


@fill(_DOC)
def worst_case_rain_db(freq_hz, elevation_rad, rain_rate_mmph=BUDGET_RAIN_RATE_MMPH,
                       rain_height_m=BUDGET_RAIN_HEIGHT_M, platform_height_m=np.inf,
                       tilt_rad=BUDGET_POLARIZATION_TILT_RAD):
    """P.838-3 rain at ``rain_rate_mmph`` over the whole slant path below the rain top, no reduction: the
    worst case of heavy rain at the default frequency, as if it filled the path (the budget uses
    :func:`rain_attenuation_p618_db`; P.618's vertical factor can exceed 1 in light rain and at high frequencies, so
    this is no bound there).

    Parameters
    ----------
    %(rain_path)s
    %(tilt_rad)s

    Returns
    -------
    numpy.ndarray
        The full-path rain attenuation [dB].
    """
    top = _rain_top_km(rain_height_m, platform_height_m)
    el = np.asarray(elevation_rad, dtype=float)
    return rain_specific_attenuation_db_per_km(freq_hz, rain_rate_mmph, el, tilt_rad) * top / np.sin(el)


def slant_path_m(elevation_rad, top_height_m, earth_radius_m=EARTH_RADIUS_M):
    """Length of the straight path from the ground up to the height ``top_height_m`` at the elevation θ over a
    spherical Earth of radius R: L = √((R + h)² − R² cos² θ) − R sin θ, written as (2 R h + h²) / (√(2 R h + h² +
    R² sin² θ) + R sin θ) (no cancellation at any elevation). L = h at zenith, h / sin θ while h ≪ R tan² θ, and
    √(2 R h + h²) at the horizon.

    Parameters
    ----------
    elevation_rad : float or array
        Elevation θ of the path at the ground, in [0, π/2] [rad].
    top_height_m : float or array
        Height h at which the path ends (the top of a layer, or the platform) [m].
    earth_radius_m : float, optional
        The Earth's radius R [m].

    Returns
    -------
    numpy.ndarray
        L [m].
    """
    el = np.asarray(elevation_rad, dtype=float)
    h = np.asarray(top_height_m, dtype=float)
    rad, sin_el = float(earth_radius_m), np.sin(el)
    rise = 2.0 * rad * h + h * h  # (R + h)² − R², without the cancellation
    return rise / (np.sqrt(rise + (rad * sin_el) ** 2) + rad * sin_el)


@fill(_DOC)
def gas_cloud_allowance_db(elevation_rad, zenith_db=BUDGET_GAS_CLOUD_ZENITH_DB, platform_height_m=np.inf,
                           layer_height_m=GAS_CLOUD_LAYER_HEIGHT_M):
    """The gas (P.676) and cloud (P.840) allowance on the slant path: ``zenith_db`` over a layer of height
    ``layer_height_m``, times the path's length through it over the layer's height, the path ending at the platform
    where it flies lower (:func:`slant_path_m`): ``zenith_db`` / sin θ at high elevations, at most
    ``zenith_db`` √(2R/h + 1) (about 46 ``zenith_db`` at the horizon for h = 6 km).

    Parameters
    ----------
    %(ground_elevation_rad)s
    zenith_db : float, optional
        The allowance at zenith through the whole layer [dB].
    platform_height_m : float, optional
        Height of the transmitter [m].
    layer_height_m : float, optional
        Height of the layer the allowance is spread over [m].

    Returns
    -------
    numpy.ndarray
        The allowance [dB].
    """
    top = np.minimum(np.asarray(platform_height_m, dtype=float), float(layer_height_m))
    return zenith_db * slant_path_m(elevation_rad, top) / float(layer_height_m)


def deterministic_loss_db() -> float:
    """Σ L_add: the deterministic losses the Remark allows, each at its bound (:data:`DETERMINISTIC_LOSSES_DB`).

    Returns
    -------
    float
        The sum [dB].
    """
    return float(sum(v for v, _ in DETERMINISTIC_LOSSES_DB.values()))


#: the lowest elevation of P.618's rain method [rad]; below it the budget takes P.618's value at 5°
P618_MIN_ELEVATION_RAD = math.radians(5.0)
#: the highest frequency of P.618's rain method [Hz]; above it the budget takes P.618's value at 55 GHz
P618_MAX_FREQ_HZ = 55e9


@fill(_DOC)
def budget_rain_db(freq_hz, elevation_rad, platform_height_m=np.inf):
    """The rain part of the budget: P.618 at 0.01 % (:func:`rain_attenuation_p618_db`) at the elevation and
    frequency clamped to its method's domain, [5°, 90°] and at most :data:`P618_MAX_FREQ_HZ`: at a lower path or a
    higher frequency the rain attenuates more, so the clamped value is at most the rain there, and the budget stays
    continuous where the method ends.

    Parameters
    ----------
    %(freq_hz)s
    %(ground_elevation_rad)s
    %(rain_top)s

    Returns
    -------
    numpy.ndarray
        The rain attenuation [dB].
    """
    el = np.clip(np.asarray(elevation_rad, dtype=float), P618_MIN_ELEVATION_RAD, math.pi / 2)
    freq = np.minimum(np.asarray(freq_hz, dtype=float), P618_MAX_FREQ_HZ)
    return rain_attenuation_p618_db(freq, el, platform_height_m=platform_height_m)


def budget_ceiling_db(freq_hz):
    """The most the budget can be at frequency ``freq_hz`` on any path [dB]: P.618's 0.01 % rain at the frequency
    clamped as in :func:`budget_rain_db`, maximized over the method's elevations (a 256-point grid from 5° to 90°,
    the rain top at the rain height), plus the gas and cloud allowance along a horizontal path through its whole
    layer, plus the deterministic losses. A statement of what the budget allows, for its tests: no path through the
    atmosphere is longer than the horizontal one, and no rain heavier than the budget's rain rate is assumed.

    Parameters
    ----------
    freq_hz : float
        Carrier frequency f [Hz].

    Returns
    -------
    float
        The ceiling [dB].
    """
    els = np.linspace(P618_MIN_ELEVATION_RAD, math.pi / 2, 256)
    rain = float(np.max(budget_rain_db(float(freq_hz), els)))
    return rain + float(gas_cloud_allowance_db(0.0)) + deterministic_loss_db()


@fill(_DOC)
def attenuation_budget_parts_db(wavelength_m, elevation_rad, platform_height_m=np.inf) -> dict[str, float]:
    """The parts of :func:`attenuation_budget_db`, and the P.838 worst case beside them (not in the sum).

    Parameters
    ----------
    wavelength_m : float
        Carrier wavelength λ [m].
    elevation_rad : float
        Elevation of the transmitter seen from the ground θ [rad].
    %(rain_top)s

    Returns
    -------
    dict of str to float
        Each part and the ``total`` [dB].
    """
    freq = SPEED_OF_LIGHT_MPS / float(wavelength_m)
    parts = {"rain_p618_0.01pct": float(budget_rain_db(freq, elevation_rad, platform_height_m)),
             "gases_clouds": float(gas_cloud_allowance_db(elevation_rad, platform_height_m=platform_height_m))}
    parts.update({name: v for name, (v, _) in DETERMINISTIC_LOSSES_DB.items()})
    parts["total"] = float(sum(parts.values()))
    parts["worst_case_rain_p838_full_path"] = float(worst_case_rain_db(freq, elevation_rad,
                                                                       platform_height_m=platform_height_m))
    return parts


@fill(_DOC)
def attenuation_budget_db(wavelength_m, elevation_rad, platform_height_m=np.inf):
    """The largest loss beyond free space on a slant path to the ground: P.618 rain at 0.01 % of an average
    year, plus the gas and cloud allowance, plus the Remark's deterministic losses at their bounds.

    Parameters
    ----------
    wavelength_m : float or array
        Carrier wavelength λ [m].
    %(ground_elevation_rad)s
    %(rain_top)s

    Returns
    -------
    numpy.ndarray
        The budget [dB].
    """
    freq = SPEED_OF_LIGHT_MPS / np.asarray(wavelength_m, dtype=float)
    return budget_rain_db(freq, elevation_rad, platform_height_m) \
        + gas_cloud_allowance_db(elevation_rad, platform_height_m=platform_height_m) + deterministic_loss_db()
