"""Is a run physically consistent, and is each constraint in the regime the paper describes? (one report per run)

Two parts, both written into every run's ``summary.json`` (``consistency``) and aggregated into the table
``consistency`` of each scenario set, which REPRODUCTION.md shows:

* **the scenario** (no solution needed): noise at or above thermal (k T0 B), the loss beyond free space
  (ρ0 below (λ/4π)² plus ``extra_loss_db``) inside [0, the attenuation budget], the communication-only user
  at the HAPs beam centre (l. 1052), and whether the override ``allow_unphysical`` was set;
* **the solution**: the slots at which the UAV's scene lies inside the HAPs half-power footprint (l. 1061:
  "The shaded area on the ground represents the beam coverage region, within which users can establish
  communication links with the HAPs, while the signals reflected from targets can be received by the UAV"),
  and how many slots each constraint is active in (C4–C6, C8) or whether it binds (C3, C9), at a relative
  tolerance of :data:`ACTIVE_REL`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from ..core import coverage
from ..core.scenario import Scenario

#: a constraint counts as active (binding) within this relative distance of its bound
ACTIVE_REL = 1e-4


def scenario_consistency(scn: Scenario) -> dict[str, Any]:
    """What physics asks of the scenario itself (see the module docstring)."""
    noise_above = scn.noise_power_dbm - scn.thermal_noise_dbm
    loss = scn.extra_loss_db + (scn.free_space_rho0_db - scn.rho0_db)
    user_at_centre = scn.comm_user_x_m == 0.0 and scn.comm_user_y_m == 0.0
    return {
        "noise_above_thermal_db": noise_above,
        "loss_beyond_free_space_db": loss,
        "attenuation_budget_db": scn.attenuation_budget_db,
        "comm_user_at_beam_centre": bool(user_at_centre),
        "allow_unphysical": bool(scn.allow_unphysical),
        "physical": bool(noise_above >= -1e-9 and -1e-9 <= loss <= scn.attenuation_budget_db + 1e-9
                         and user_at_centre),
    }


def solution_consistency(scn: Scenario, slots: pd.DataFrame) -> dict[str, Any]:
    """Where the solution ``slots`` (a run's slots.csv) sits: the scene against the HAPs footprint, the regimes."""
    n = len(slots)
    half = float(coverage.half_power_beamwidth_rad(scn.g_t)) / 2
    off = coverage.off_boresight_rad(slots[["haps_x_m", "haps_y_m", "haps_z_m"]].to_numpy(),
                                     scn.haps_beam_centre_m, slots[["beam_x_m", "beam_y_m"]].to_numpy())
    power = slots.power_w.to_numpy()
    energy = float(np.sum(power) * scn.slot_s)
    propulsion = float(np.sum(slots.propulsion_w.to_numpy()) * scn.slot_s)
    return {
        "n_slots": n,
        "scene_in_haps_footprint_slots": int(np.sum(off <= half)),
        "scene_max_off_boresight_deg": float(np.degrees(off.max())),
        "haps_half_beamwidth_deg": math.degrees(half),
        "c4_active_slots": int(np.sum(slots.sar_snr_db.to_numpy() <= scn.snr_min_db + 10 * math.log10(1 + ACTIVE_REL))),
        "c5_active_slots": int(np.sum(slots.range_res_m.to_numpy() >= scn.range_resolution_min_m * (1 - ACTIVE_REL))),
        "c6_active_slots": int(np.sum(slots.azimuth_res_m.to_numpy()
                                      >= scn.azimuth_resolution_min_m * (1 - ACTIVE_REL))),
        "c8_active_slots": int(np.sum(power >= scn.p_max_w * (1 - ACTIVE_REL))),
        "c9_binds": bool(energy >= scn.isarac_energy_j * (1 - ACTIVE_REL)),
        "c3_binds": bool(propulsion >= scn.uav_energy_j * (1 - ACTIVE_REL)),
    }


def consistency(scn: Scenario, slots: pd.DataFrame | None) -> dict[str, Any]:
    """The run's report: :func:`scenario_consistency`, and :func:`solution_consistency` when it has slots."""
    out = scenario_consistency(scn)
    if slots is not None and len(slots):
        out.update(solution_consistency(scn, slots))
    return out
