"""Judge one claim on one scenario, in this process: the runs of its table only, no files.

A discriminating claim (:mod:`reproisar.study.kinds`) has two saved demonstration scenarios, one where it
holds and one where it fails (:data:`DEMONSTRATIONS`), each inside the documented ranges; the property
sample of the structural and unreachable claims draws scenarios with :func:`sample_overrides`.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .claims import CHECKS, Claim
from .config import validate_config, without_sensitivity
from .solving import solve_tables

#: the demonstration scenarios: name -> scenario overrides on the library defaults. They show what the model can
#: do, inside the documented ranges but outside physics, so each sets the override allow_unphysical and every
#: value it depends on explicitly: "link_budget_v1" is the link-budget set as it was before the physical
#: derivation (ρ0 = -60 dB, σ̃0² = -110 dBm over a separate 1 MHz channel); the others are members of that
#: time's property sample (PROPERTY_SEED and that index, the calibration dimensions of then, rounded to 6
#: digits), with ρ0, the user's noise and position and the channel bandwidth set apart from physics.
DEMO_SCENARIOS: dict[str, dict[str, Any]] = {
    "link_budget_v1": {
        "allow_unphysical": True,
        "rho0_db": -60.0,
        "noise_power_dbm": -110.0,
        "comm_bandwidth_hz": 1000000.0,
        "comm_user_x_m": 0.0,
        "comm_user_y_m": 0.0,
    },
    "sample_0": {
        "allow_unphysical": True,
        "rho0_db": -57.4981,
        "noise_power_dbm": -104.486,
        "comm_bandwidth_hz": 796824.0,
        "comm_user_x_m": -1329.45,
        "comm_user_y_m": -1470.78,
        "extra_loss_db": 44.8607,
        "user_rx_gain_dbi": -0.0723065,
        "haps_radius_m": 6846.83,
        "haps_speed_mps": 15.2369,
        "haps_theta0_rad": 5.15993,
        "uav_x0_m": 1782.42,
        "uav_y0_m": -192.39,
        "uav_z0_m": 159.395,
        "wavelength_m": 0.0315394,
        "processing_gain": 1564170.0,
        "snr_min_db": 11.0699,
        "signal_bandwidth_hz": 297591000.0,
        "p_max_w": 47.9266,
    },
    "sample_1": {
        "allow_unphysical": True,
        "rho0_db": -54.5972,
        "noise_power_dbm": -116.218,
        "comm_bandwidth_hz": 1462070.0,
        "comm_user_x_m": -2786.56,
        "comm_user_y_m": 1693.77,
        "extra_loss_db": 5.59636,
        "user_rx_gain_dbi": -0.920582,
        "haps_radius_m": 2247.68,
        "haps_speed_mps": 59.6772,
        "haps_theta0_rad": 1.92505,
        "uav_x0_m": -1044.88,
        "uav_y0_m": 147.563,
        "uav_z0_m": 133.581,
        "wavelength_m": 0.0824208,
        "processing_gain": 36270100.0,
        "snr_min_db": 6.84773,
        "signal_bandwidth_hz": 95767600.0,
        "p_max_w": 45.2138,
    },
    "sample_2": {
        "allow_unphysical": True,
        "rho0_db": -64.4406,
        "noise_power_dbm": -101.325,
        "comm_bandwidth_hz": 631808.0,
        "comm_user_x_m": -1911.56,
        "comm_user_y_m": 171.72,
        "extra_loss_db": 22.2577,
        "user_rx_gain_dbi": 5.87694,
        "haps_radius_m": 1154.63,
        "haps_speed_mps": 21.1607,
        "haps_theta0_rad": 2.51778,
        "uav_x0_m": -2657.85,
        "uav_y0_m": 1670.68,
        "uav_z0_m": 39.901,
        "wavelength_m": 0.0837569,
        "processing_gain": 16994.8,
        "snr_min_db": 14.792,
        "signal_bandwidth_hz": 296317000.0,
        "p_max_w": 47.7516,
    },
    "sample_6": {
        "allow_unphysical": True,
        "rho0_db": -60.2987,
        "noise_power_dbm": -103.177,
        "comm_bandwidth_hz": 1363570.0,
        "comm_user_x_m": 1804.37,
        "comm_user_y_m": -54.528,
        "extra_loss_db": 29.7061,
        "user_rx_gain_dbi": 0.337359,
        "haps_radius_m": 7060.0,
        "haps_speed_mps": 32.0964,
        "haps_theta0_rad": 0.223967,
        "uav_x0_m": -2233.88,
        "uav_y0_m": -2719.24,
        "uav_z0_m": 78.8201,
        "wavelength_m": 0.0148668,
        "processing_gain": 396281.0,
        "snr_min_db": 2.92012,
        "signal_bandwidth_hz": 194015000.0,
        "p_max_w": 46.5615,
    },
    "sample_8": {
        "allow_unphysical": True,
        "rho0_db": -55.6878,
        "noise_power_dbm": -118.934,
        "comm_bandwidth_hz": 464068.0,
        "comm_user_x_m": 2067.72,
        "comm_user_y_m": -2669.67,
        "extra_loss_db": 28.9179,
        "user_rx_gain_dbi": 5.03725,
        "haps_radius_m": 500.306,
        "haps_speed_mps": 42.4012,
        "haps_theta0_rad": 0.492925,
        "uav_x0_m": 2144.47,
        "uav_y0_m": 2363.4,
        "uav_z0_m": 346.358,
        "wavelength_m": 0.0656735,
        "processing_gain": 19732.0,
        "snr_min_db": 2.1535,
        "signal_bandwidth_hz": 115263000.0,
        "p_max_w": 46.1732,
    },
    "sample_12": {
        "allow_unphysical": True,
        "rho0_db": -66.7386,
        "noise_power_dbm": -115.81,
        "comm_bandwidth_hz": 4951460.0,
        "comm_user_x_m": -1451.08,
        "comm_user_y_m": -1333.74,
        "extra_loss_db": 30.6699,
        "user_rx_gain_dbi": 8.21967,
        "haps_radius_m": 1291.94,
        "haps_speed_mps": 17.4479,
        "haps_theta0_rad": 0.730293,
        "uav_x0_m": 1884.41,
        "uav_y0_m": 2526.86,
        "uav_z0_m": 348.805,
        "wavelength_m": 0.0340429,
        "processing_gain": 3524520.0,
        "snr_min_db": 11.5816,
        "signal_bandwidth_hz": 64042500.0,
        "p_max_w": 40.326,
    },
    "sample_58": {
        "allow_unphysical": True,
        "rho0_db": -52.5446,
        "noise_power_dbm": -119.168,
        "comm_bandwidth_hz": 3066520.0,
        "comm_user_x_m": 1906.43,
        "comm_user_y_m": 1704.07,
        "extra_loss_db": 43.2355,
        "user_rx_gain_dbi": -2.01332,
        "haps_radius_m": 657.268,
        "haps_speed_mps": 50.8112,
        "haps_theta0_rad": 5.05838,
        "uav_x0_m": 2399.96,
        "uav_y0_m": 647.013,
        "uav_z0_m": 103.477,
        "wavelength_m": 0.024215,
        "processing_gain": 233394.0,
        "snr_min_db": 11.2192,
        "signal_bandwidth_hz": 284849000.0,
        "p_max_w": 49.5265,
    },
    # member 6 of the property sample (PROPERTY_SEED): physical (no study override); above the knee of Fig. 6 two
    # sweep points end at local optima further apart than the claims' monotone tolerance (found when the exact
    # water-filling of mixed magnitudes moved the AO's last digits; a tighter AO tolerance keeps the drop)
    "property_6": {
        "extra_loss_db": 9.701307313129439, "user_noise_figure_db": 5.941223054613705,
        "user_rx_gain_dbi": 7.935109535319697, "signal_bandwidth_hz": 40082611.938976996,
        "haps_radius_m": 1305.5499263889576, "haps_speed_mps": 54.770470103537725,
        "haps_theta0_rad": 2.387101970840528, "uav_x0_m": -2786.1270166805703, "uav_y0_m": -2233.88359876394,
        "uav_z0_m": 41.52517030499257, "processing_gain": 48704.64882079525, "snr_min_db": 16.014566199617352,
        "p_max_w": 44.90911996648844,
    },
}

#: discriminating claim id -> (the demonstration scenario where it holds, the one where it fails)
DEMONSTRATIONS: dict[str, tuple[str, str]] = {
    "fig3_monotone_unguarded": ("link_budget_v1", "sample_1"),
    "fig3_five_iterations": ("link_budget_v1", "sample_12"),
    "fig4_range": ("link_budget_v1", "sample_1"),
    "fig4_projection_expands": ("link_budget_v1", "sample_8"),
    "fig4_distinct_shapes": ("link_budget_v1", "sample_58"),
    "fig4_altitude_matters": ("sample_0", "link_budget_v1"),
    "fig4_scene_in_beam": ("sample_58", "sample_0"),
    "fig5_beats_comm_only": ("link_budget_v1", "sample_2"),
    "fig5_user_nearer_nadir": ("link_budget_v1", "sample_2"),
    "fig5_rises_then_saturates": ("sample_0", "link_budget_v1"),
    "fig6_beats_comm_only": ("sample_0", "link_budget_v1"),
    "fig6_both_improve": ("link_budget_v1", "property_6"),
    "fig6_rises_then_saturates": ("link_budget_v1", "property_6"),
    "fig7_c4_governs": ("sample_58", "link_budget_v1"),
    "fig7_varies_below_cap": ("sample_0", "link_budget_v1"),
    "fig8_declines_then_stabilizes": ("link_budget_v1", "sample_0"),
    "fig8_plateau_min_power": ("link_budget_v1", "sample_0"),
    "fig8_c3_binds": ("link_budget_v1", "sample_58"),
    "fig8_pmax_marginal": ("link_budget_v1", "sample_0"),
    "fig9_bistatic_flat": ("link_budget_v1", "sample_8"),
    "fig9_single_floor_crosses": ("link_budget_v1", "sample_6"),
    "conclusion_monotone_decrease": ("sample_0", "link_budget_v1"),
}

#: the seed of the property sample (tests/test_kinds.py draws its scenarios with sample_overrides)
PROPERTY_SEED = 7


def with_scenario(cfg: Mapping[str, Any], overrides: Mapping[str, float]) -> dict[str, Any]:
    """The config with its ``scenario`` section replaced by ``overrides`` (validated)."""
    return validate_config({**without_sensitivity(cfg), "scenario": dict(overrides)}, "demonstration")


def judge_claims(cfg: Mapping[str, Any], claim_ids) -> dict[str, Claim]:
    """Each claim of ``claim_ids`` judged on ``cfg`` (already validated)."""
    tables = solve_tables(cfg, sorted({CHECKS[c][0] for c in claim_ids}))
    return {c: CHECKS[c][2](tables[CHECKS[c][0]]) for c in claim_ids}


def sample_overrides(
    cfg: Mapping[str, Any], seed: int, index: int, p_max_hi_w: float | None = None
) -> dict[str, float]:
    """One random scenario of the property sample: every scenario dimension of the config's ``calibration``
    section drawn uniformly (log-uniformly where its scale is log) in its documented range, seeded by
    (``seed``, ``index``); ``p_max_hi_w`` caps P_max (E^s/T: Table II's budget as printed)."""
    rng = np.random.default_rng([seed, index])
    out = {}
    for name, e in cfg["calibration"]["parameters"].items():
        if name.startswith("fig"):
            continue  # a grid end: the property sample keeps the config's grids
        lo, hi = (float(x) for x in e["range"])
        if name == "p_max_w" and p_max_hi_w is not None:
            hi = min(hi, p_max_hi_w)
        u = rng.random()
        out[name] = float(np.exp(np.log(lo) + u * np.log(hi / lo))) if e.get("scale") == "log" else lo + u * (hi - lo)
    return out
