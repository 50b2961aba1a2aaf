"""The derivation that the bistatic design has the wider feasible operating region of Fig. 9(a): its premises,
each computed on the box (:func:`wider_region_premises`). Its own module, apart from
:mod:`reproisar.study.single_haps`, because it reads the solver's certificates: the report's pages, which read the
single-HAPs derivation, stay out of the AO's import closure."""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from ..core.scenario import Scenario


def wider_region_premises(box: Mapping[str, Any], grid_db) -> dict[str, float]:
    """The premises of the derivation that the bistatic design's feasible region is wider (Fig. 9(a)) on the box,
    each a margin that must exceed 1 [1].

    The single-HAPs system is judged on the bistatic run's beam centres where that run has a solution, else on the
    orbit centre (:data:`SCENES`); a bistatic run without a solution is certified infeasible
    (:func:`reproisar.solve.infeasibility.certificate`) or reported ``no_feasible_start`` when phase I finds no
    start. Premise S, of the solver, not of the box: phase I finds a start wherever no certificate applies.

    * ``no_snr_free_certificate``: the certificates that do not depend on SNR_min (C6 with C2, C6 with C1 and C2,
      C3 with C6, C5) apply nowhere on the box: the certificate is None at the box's corners of z_0 and B (each bound
      is monotone in them), at the grid's lowest SNR_min and the largest G_p (so that C4's cannot apply); reported
      as 2 (none applies) or 0;
    * ``centre_over_bistatic_bound``: the single-HAPs floor at the orbit centre over the bistatic floor's
      certified lower bound, per slot, at least (H² + r²)² cos²α / ((H² + (r + s)²) z_0²) over the box: above 1, a
      C4 certificate of the bistatic run (its floor bound above P_max or its energy above E^s) makes the
      single-HAPs system infeasible too, so the bistatic run is never without a solution where it is feasible;
    * ``same_scene_over_grid_step``: on the same scene the single-HAPs floor is d_H² / d_U² ≥ H² cos²α / z_max²
      times the bistatic one; over the grid's factor 10^(step/10), the bistatic run is not certified at the first
      grid point where the single-HAPs system turns infeasible (its bound there is at most the grid's factor times
      the bistatic floor one step lower, itself at most the feasible single-HAPs floor over that ratio);
    * ``lowest_point_bistatic_uncertified``: the budget over the bistatic floor's certified lower bound at the
      grid's lowest SNR_min at the box's worst corner (at most SNR_min (H² + (r + s)²) z_0² / (cos²α K) per slot,
      the largest z_0 and radius, the farthest start, the smallest G_p), the smaller of C8's and C9's: above 1, no
      C4 certificate applies there, so the bistatic run has a solution at the grid's lowest point;
    * ``top_point_single_infeasible``: the single-HAPs floor energy at the grid's top SNR_min at the box's best
      corner (d_H = H, the largest G_p) over E^s: above 1, it is infeasible there.

    With S, the five give: wherever the single-HAPs system is feasible the bistatic run is too (the first two), and
    the bistatic run is feasible at a point where the single-HAPs system is not: at the grid's lowest point if the
    single-HAPs system is infeasible there (the fourth), else at the first grid point where it turns infeasible,
    which the fifth puts inside the grid (the third): strictly more points. ``box`` is the config's ``box``
    (ranges), ``grid_db`` the Fig. 9 sweep's SNR_min grid [dB].
    """
    from ..solve.infeasibility import certificate

    grid = np.sort(np.asarray(grid_db, dtype=float))
    rng = {k: tuple(float(x) for x in e["range"]) for k, e in box.items()}
    scn = Scenario()
    g_lo, g_hi = rng.get("processing_gain", (scn.processing_gain,) * 2)
    z_lo, z_hi = rng.get("uav_z0_m", (scn.uav_z0_m,) * 2)
    b_lo, b_hi = rng.get("signal_bandwidth_hz", (scn.signal_bandwidth_hz,) * 2)
    r_lo, r_hi = rng.get("haps_radius_m", (scn.haps_radius_m,) * 2)
    p_lo, p_hi = rng.get("p_max_w", (scn.p_max_w,) * 2)
    start = math.hypot(max(abs(x) for x in rng.get("uav_x0_m", (scn.uav_x0_m,))),
                       max(abs(y) for y in rng.get("uav_y0_m", (scn.uav_y0_m,))))
    free = all(certificate(Scenario(uav_z0_m=z, signal_bandwidth_hz=b, snr_min_db=float(grid[0]),
                                    processing_gain=g_hi)) is None for z in (z_lo, z_hi) for b in (b_lo, b_hi))
    h2, cos2 = scn.haps_altitude_m ** 2, math.cos(scn.observation_angle_rad) ** 2
    radii = np.geomspace(r_lo, r_hi, 801)
    centre = float(((h2 + radii ** 2) ** 2 * cos2 / ((h2 + (radii + start) ** 2) * z_hi ** 2)).min())
    same = h2 * cos2 / scn.z_max_m ** 2 / 10 ** (np.diff(grid).min() / 10)
    far = Scenario(uav_z0_m=z_hi, processing_gain=g_lo, snr_min_db=float(grid[0]))
    bound = far.snr_min * (h2 + (r_hi + start) ** 2) * z_hi ** 2 / cos2 / far.sar_link_constant  # every slot
    lowest = min(p_lo / bound, far.isarac_energy_j / (far.n_slots * far.slot_s * bound))
    near = Scenario(processing_gain=g_hi, snr_min_db=float(grid[-1]))
    top = near.n_slots * near.slot_s * near.snr_min * h2 ** 2 / near.sar_link_constant / near.isarac_energy_j
    top = max(top, near.snr_min * h2 ** 2 / near.sar_link_constant / p_hi)
    return {"no_snr_free_certificate": 2.0 if free else 0.0, "centre_over_bistatic_bound": centre,
            "same_scene_over_grid_step": float(same), "lowest_point_bistatic_uncertified": float(lowest),
            "top_point_single_infeasible": float(top)}
