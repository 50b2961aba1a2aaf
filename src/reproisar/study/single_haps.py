"""Why the single-HAPs rate of Fig. 9(a) is a cliff, not a degradation: the largest drop the model allows.

The single-HAPs benchmark (P_H) serves the same scene as the bistatic run (l. 1216), so its user gain
per watt is the bistatic one, a_H,n = a_n (eq 10 with the same HAPs-to-scene distance d_H,n); only its
sensing floor differs, L^H_n = SNR_min d_H,n⁴ / ζ_H (the HAPs–ground–HAPs path, eq 9 monostatic). The
power is the capped water-filling of Prop. 1 with floors, P_n = clip(μ − 1/a_n, L^H_n, P_max), Σ P_n δ ≤ E^s.

* If P_max T ≤ E^s (κ = P_max/(E^s/T) ≤ 1, the default 50 W), C9 never binds before C8: every slot sits at
  P_max whatever the floors, as long as they are feasible (L^H_n ≤ P_max). The single-HAPs rate equals the
  bistatic rate at every feasible SNR_min and drops to "infeasible" when the largest floor passes P_max:
  the drop before infeasibility is exactly zero.
* If κ > 1, the floors move power from near slots (large a_n, small d_H,n) to far ones (L ∝ d⁴). The loss is
  the rate lost by forcing P away from the water-filling optimum. It is zero to first order (the water-filling
  point is stationary), so the loss is second order in the displacement. It is largest at the edge of
  feasibility, where P = L^H (Σ L^H δ = E^s) or the largest floor meets P_max. It grows with κ and with the
  spread of d_H,n over the aperture.

:func:`largest_drop` computes that loss, for a profile of d_H,n and a user SNR, on a fine grid of SNR_min up to
the feasibility edge; :func:`drop_table` takes the worst over a family of profiles and user SNRs. For κ > 1 that
is a sampled worst case, not a bound: a profile outside the family can drop further
(:data:`OUTSIDE_THE_FAMILY`). The κ ≤ 1 result (exactly zero) holds for every profile. Both are scale-free
(P̄ = E^s/T = 1 W, δ = 1 s), so they hold for any E^s, T and link constant.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ..core.scenario import Scenario
from ..solve.bounds import beam_reach_m, max_mean_speed
from ..solve.power import PowerCase, capped_water_filling

#: the SNR_min grid below the feasibility edge [dB]: 0 to EDGE_SPAN_DB below it, in EDGE_STEP_DB steps
EDGE_SPAN_DB, EDGE_STEP_DB = 1.0, 0.01
#: the worst case is taken over these user SNRs at the mean power E^s/T [dB] and these profiles of d_H,n
USER_SNR_DB = (-40.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0, 40.0)
PROFILES = ("linear", "two_point_0.1", "two_point_0.5", "two_point_0.9")
KAPPAS = (1.0, 1.1, 1.2, 1.5, 2.0)
SPREADS = (0.0, 0.05, 0.1, 0.15, 0.2, 0.3)


#: a profile outside the table's family that drops further than the table says (found by the hypothesis test
#: of tests/test_kinds.py): 5 slots, one of them at the far end, a user SNR of −15 dB between the table's grid
#: points; κ = 1.2 and spread 0.05 drop 1.54 % where the table's family gives 1.48 %
OUTSIDE_THE_FAMILY = {"kappa": 1.2, "spread": 0.05, "user_snr_db": -15.0, "u": (0.0, 0.0, 0.0, 0.0, 1.0)}


def distance_profile(spread: float, n_slots: int = 60, profile: str = "linear") -> np.ndarray:
    """Relative HAPs-to-scene distances d_H,n / mean with (max − min)/mean = ``spread`` [1].

    ``linear``: evenly spread; ``two_point_<f>``: a fraction f of the slots at the far end, the rest near.
    """
    if profile == "linear":
        u = np.linspace(0.0, 1.0, n_slots)
    elif profile.startswith("two_point_"):
        f = float(profile.rsplit("_", 1)[1])
        u = (np.arange(n_slots) >= round((1 - f) * n_slots)).astype(float)
    else:
        raise ValueError(f"profile {profile!r} is not 'linear' or 'two_point_<fraction>'")
    d = 1.0 + spread * (u - u.mean())
    return d / d.mean()


def rate_drop(d_rel: np.ndarray, kappa: float, user_snr_db: float, floor_scale: np.ndarray) -> np.ndarray:
    """1 − R(c)/R(0) for each floor scale c (L^H_n = c d_n⁴), NaN where infeasible [1].

    ``d_rel`` relative distances, ``kappa`` = P_max/(E^s/T), ``user_snr_db`` = a̅ E^s/T at the mean distance.
    """
    d = np.asarray(d_rel, dtype=float)
    a = 10 ** (user_snr_db / 10) / d ** 2  # a_n with P̄ = 1 W: a_n P̄ is the user SNR in slot n
    n = len(d)

    def rate(floor):
        alloc = capped_water_filling(a, floor, kappa, float(n), 1.0)
        if alloc.case is PowerCase.INFEASIBLE:
            return np.nan
        return float(np.sum(np.log2(1 + a * alloc.power_w)))

    r0 = rate(np.zeros(n))
    return np.array([1 - rate(c * d ** 4) / r0 for c in np.asarray(floor_scale, dtype=float)])


def feasibility_edge(d_rel: np.ndarray, kappa: float) -> float:
    """The largest floor scale c with L^H_n = c d_n⁴ feasible: every floor ≤ P_max and Σ L δ ≤ E^s."""
    w = np.asarray(d_rel, dtype=float) ** 4
    return float(min(kappa / w.max(), len(w) / w.sum()))


def largest_drop(spread: float, kappa: float, user_snr_db: float, profile: str = "linear",
                 n_slots: int = 60) -> float:
    """The largest relative drop of the single-HAPs rate before infeasibility, on the SNR_min grid
    (:data:`EDGE_SPAN_DB` below the edge in :data:`EDGE_STEP_DB` steps) [1]."""
    d = distance_profile(spread, n_slots, profile)
    edge = feasibility_edge(d, kappa)
    x = np.arange(0.0, EDGE_SPAN_DB + EDGE_STEP_DB / 2, EDGE_STEP_DB)
    drops = rate_drop(d, kappa, user_snr_db, edge * 10 ** (-x / 10) * (1 - 1e-12))
    return float(np.nanmax(drops)) if np.isfinite(drops).any() else 0.0


def drop_table(kappas=KAPPAS, spreads=SPREADS, user_snr_db=USER_SNR_DB, profiles=PROFILES,
               n_slots: int = 60) -> pd.DataFrame:
    """The largest drop per (κ, spread), the worst over ``user_snr_db`` and ``profiles``, and where it sits."""
    rows = []
    for k in kappas:
        for s in spreads:
            best = max(((largest_drop(s, k, snr, p, n_slots), snr, p) for snr in user_snr_db for p in profiles))
            rows.append({"kappa": k, "spread": s, "largest_drop": best[0], "at_user_snr_db": best[1],
                         "profile": best[2]})
    return pd.DataFrame(rows)


def table_drop_at(table: pd.DataFrame, kappa: float, spread: float) -> float | None:
    """The table's largest drop at the nearest grid point at or above (κ, spread) (the drop grows with both),
    or None when (κ, spread) lies beyond the table.

    For κ > 1 this is the worst case over the table's family of profiles and user SNRs, not a bound over every
    profile: profiles outside the family drop further (:data:`OUTSIDE_THE_FAMILY`). For κ ≤ 1 it is exactly 0,
    for any profile."""
    k = table[(table.kappa >= kappa - 1e-12) & (table.spread >= spread - 1e-12)]
    if k.empty:
        return None
    k = k[(k.kappa == k.kappa.min())]
    return float(k[k.spread == k.spread.min()].largest_drop.iloc[0])


#: the scenes of the single-HAPs system in one run of the Fig. 9 sweep: the bistatic run's beam centres where that
#: run has a solution, else the communication-only user, the orbit centre
#: (:func:`reproisar.study.run_extras.run_extras`)
SCENES = ("beam centres", "orbit centre")


def single_floor_step_cases(box: Mapping[str, Any]) -> dict[tuple[str, str], float]:
    """The bound on Σ d_k,n⁴ / Σ d_k+1,n⁴ of two runs k, k + 1 of the Fig. 9 sweep on the box [1], for each pair of
    single-HAPs scenes (:data:`SCENES`: run k's, run k + 1's). Above it, the single-HAPs floor ratio (eq 9,
    ∝ SNR_min Σ d_H,n⁴) could fall from one grid point to the next, whose SNR_min is that factor higher.

    Both runs share the HAPs positions p_n, on the circle of radius r around the orbit centre at height H. A beam
    centre of slot n lies within the beam reach ρ_n of the UAV's start q_0
    (:func:`reproisar.solve.bounds.beam_reach_m` with the propulsion budget's mean-speed bound, at the box's highest
    z_0), and L_n = ‖p_n − q_0‖ ≤ r + s (s: the start's distance from the orbit centre), so its horizontal distance
    from the nadir lies in [max(0, L_n − ρ_n), L_n + ρ_n]; the orbit centre's is exactly r in every slot.

    * (beam centres, beam centres): per slot, d_k,n² / d_k+1,n² ≤ (H² + (L + ρ_n)²) / (H² + max(0, L − ρ_n)²),
      maximized over L ∈ [0, r_max + s_max];
    * (beam centres, orbit centre): the denominator is N (H² + r²)² exactly, the numerator at most
      Σ_n (H² + (r + s_max + ρ_n)²)², maximized over the box's radii. A bound per slot is not enough here (its
      last slots' reach is largest), so the slots are summed;
    * (orbit centre, beam centres): at most (H² + r_max²)² / H⁴ (the beam centre's distance is at least H);
    * (orbit centre, orbit centre): 1 (the same distances).

    ``box`` is the config's ``box`` (ranges).
    """
    hi = {k: max(abs(float(x)) for x in e["range"]) for k, e in box.items()}
    scn = Scenario(**{k: hi[k] for k in ("uav_z0_m",) if k in hi})
    start = math.hypot(hi.get("uav_x0_m", scn.uav_x0_m), hi.get("uav_y0_m", scn.uav_y0_m))
    r_lo, r_hi = (float(x) for x in box["haps_radius_m"]["range"]) if "haps_radius_m" in box else (
        scn.haps_radius_m, scn.haps_radius_m)
    n = np.arange(1, scn.n_slots + 1)
    path = n * scn.slot_s * np.array([max_mean_speed(scn, int(k)) for k in n])
    rho = beam_reach_m(path, scn.uav_z0_m, scn.z_max_m, math.tan(scn.observation_angle_rad))
    h2 = scn.haps_altitude_m ** 2
    dist = np.linspace(0.0, r_hi + start, 4001)[:, None]
    beam_beam = float((((h2 + (dist + rho) ** 2) / (h2 + np.maximum(0.0, dist - rho) ** 2)).max()) ** 2)
    radii = np.geomspace(r_lo, r_hi, 801)[:, None]
    beam_centre = float((((h2 + (radii + start + rho) ** 2) ** 2).mean(axis=1) / (h2 + radii[:, 0] ** 2) ** 2).max())
    centre_beam = float(((h2 + r_hi ** 2) / h2) ** 2)
    return {(SCENES[0], SCENES[0]): beam_beam, (SCENES[0], SCENES[1]): beam_centre,
            (SCENES[1], SCENES[0]): centre_beam, (SCENES[1], SCENES[1]): 1.0}


def single_floor_step_bound(box: Mapping[str, Any]) -> float:
    """The largest Σ d_k,n⁴ / Σ d_k+1,n⁴ of two runs of the Fig. 9 sweep on the box [1], whichever scene each run's
    single-HAPs system is judged on (:func:`single_floor_step_cases`)."""
    return max(single_floor_step_cases(box).values())

