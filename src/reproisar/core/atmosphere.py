"""What physics allows on the HAPs–user link: free-space gain, thermal noise and an attenuation budget.

The paper simulates a free-space LoS link (l. 383–385: "the air-to-ground propagation adheres to the free-space
path loss model") and generalizes it in the Remark of Sec. II by a deterministic extra loss L_atm + L_add; its
Conclusion lists atmospheric and rain attenuation among what is not modelled (l. 1235). So the gain at 1 m is
the free-space (λ/4π)², the user's noise is k T0 B F (F ≥ 1), and any extra loss is bounded by what the
atmosphere can take on the slant path: the budget of :func:`attenuation_budget_db`, built from

* rain: the specific attenuation of ITU-R P.838-3 (horizontal polarization, the larger one), γ_R = k R^α
  [dB/km], at the rain rate :data:`BUDGET_RAIN_RATE_MMPH`, over the slant path below the rain height
  :data:`BUDGET_RAIN_HEIGHT_M` without P.618's path-reduction factor (so an upper bound);
* gases and clouds: an allowance of :data:`BUDGET_GAS_CLOUD_ZENITH_DB` at zenith, scaled by 1/sin(elevation)
  (ITU-R P.676 gives well under 0.1 dB of zenith gaseous attenuation below 15 GHz outside the 22 GHz water
  line, and P.840 under about 1 dB of cloud attenuation at 10 GHz even for heavy clouds).

One vectorized function per equation, SI units in the names.
"""

from __future__ import annotations

import math

import numpy as np

from .constants import BOLTZMANN_JPK, SPEED_OF_LIGHT_MPS

#: the reference temperature of the noise figure [K] (IEEE definition)
T0_K = 290.0
#: the rain rate of the budget [mm/h]: exceeded 0.01 % of an average year only in the wettest rain
#: climates of ITU-R P.837 (rain zones N–Q), so a budget no site needs more than 0.01 % of the time
BUDGET_RAIN_RATE_MMPH = 100.0
#: the rain height of the budget [m]: ITU-R P.839's h_R = h_0 + 0.36 km stays below 5.5 km at every latitude
BUDGET_RAIN_HEIGHT_M = 5_500.0
#: the allowance for gases and clouds at zenith [dB]
BUDGET_GAS_CLOUD_ZENITH_DB = 1.0

# ITU-R P.838-3, Tables 1 and 3: log10 k_H and α_H as sums of Gaussians in log10 f [GHz] plus a line
_K_H = ((-5.33980, -0.35351, -0.23789, -0.94158), (-0.10008, 1.26970, 0.86036, 0.64552),
        (1.13098, 0.45400, 0.15354, 0.16817), -0.18961, 0.71147)
_ALPHA_H = ((-0.14318, 0.29591, 0.32177, -5.37610, 16.1721), (1.82442, 0.77564, 0.63773, -0.96230, -3.29980),
            (-0.55187, 0.19822, 0.13164, 1.47828, 3.43990), 0.67849, -1.95537)
#: the frequency range of P.838-3 [Hz]
P838_RANGE_HZ = (1e9, 1000e9)


def free_space_gain_at_1m(wavelength_m):
    """Free-space channel power gain at 1 m, ρ0 = (λ / 4π)² [1] (the paper's ρ0 under its free-space model,
    l. 383–385 with eq 10)."""
    return (np.asarray(wavelength_m, dtype=float) / (4.0 * math.pi)) ** 2


def thermal_noise_power_w(bandwidth_hz, noise_figure_lin):
    """Receiver noise power k T0 B F [W] (T0 = 290 K; ``noise_figure_lin`` F ≥ 1 for a physical receiver)."""
    return BOLTZMANN_JPK * T0_K * np.asarray(bandwidth_hz, dtype=float) * np.asarray(noise_figure_lin, dtype=float)


def _p838(coeffs, freq_hz):
    a, b, c, m, c0 = coeffs
    x = np.log10(np.clip(np.asarray(freq_hz, dtype=float), *P838_RANGE_HZ) / 1e9)
    return sum(aj * np.exp(-(((x - bj) / cj) ** 2)) for aj, bj, cj in zip(a, b, c)) + m * x + c0


def rain_specific_attenuation_db_per_km(freq_hz, rain_rate_mmph):
    """γ_R = k_H R^α_H [dB/km], ITU-R P.838-3 eqs (1)–(3), horizontal polarization.

    ``freq_hz`` outside 1–1000 GHz is clipped to the range (below 1 GHz rain attenuation is smaller still, so
    the clipped value is an upper bound there).
    """
    k = 10.0 ** _p838(_K_H, freq_hz)
    alpha = _p838(_ALPHA_H, freq_hz)
    return k * np.asarray(rain_rate_mmph, dtype=float) ** alpha


def attenuation_budget_db(wavelength_m, elevation_rad, rain_rate_mmph=BUDGET_RAIN_RATE_MMPH,
                          rain_height_m=BUDGET_RAIN_HEIGHT_M, gas_cloud_zenith_db=BUDGET_GAS_CLOUD_ZENITH_DB):
    """The largest loss beyond free space the atmosphere can put on a slant path to the ground [dB].

    Rain over the slant path below the rain height, L_s = h_R / sin(el) (no path reduction), plus the gas and
    cloud allowance / sin(el). ``elevation_rad`` is the elevation of the transmitter seen from the ground.
    """
    el = np.asarray(elevation_rad, dtype=float)
    freq = SPEED_OF_LIGHT_MPS / np.asarray(wavelength_m, dtype=float)
    rain = rain_specific_attenuation_db_per_km(freq, rain_rate_mmph) * (rain_height_m / 1e3) / np.sin(el)
    return rain + gas_cloud_zenith_db / np.sin(el)
