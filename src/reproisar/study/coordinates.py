"""The effective coordinates that decide the claims: each collapses several scenario parameters into the one
number a claim's verdict turns on (the thresholds study bisects along them, :mod:`reproisar.studies.thresholds`;
the claim map is drawn in them, :mod:`reproisar.study.maps`; the summary prints the sets' user SNR).
"""

from __future__ import annotations

import math

import numpy as np

from ..core.scenario import Scenario


def user_snr_at_pmax_db(scn: Scenario) -> float:
    """The communication-only user's SNR at P_max from the first HAPs position [dB]: the one number the link
    parameters collapse into, G_t G_r^c ρ0 10^(−L/10) P_max / (k T0 B F_u (H² + r²))."""
    d2 = float(((scn.haps_m[0] - scn.comm_user_m) ** 2).sum())
    return float(10 * np.log10(scn.comm_gain_constant * scn.p_max_w / d2))


def kappa(scn: Scenario) -> float:
    """κ = P_max T / E^s [1]: above 1 the energy budget C9 binds before the cap C8."""
    return float(scn.p_max_w * scn.duration_s / scn.isarac_energy_j)


def floor_scale_db(scn: Scenario) -> float:
    """10 log10(SNR_min / G_p) [dB]: every sensing floor of eq (9) scales with it (monostatic and bistatic)."""
    return float(scn.snr_min_db - 10 * math.log10(scn.processing_gain))


def processing_gain_db(scn: Scenario) -> float:
    """10 log10 G_p [dB]: along the Fig. 9 sweep's fixed SNR_min grid, the one quantity that scales its floors."""
    return float(10 * math.log10(scn.processing_gain))
