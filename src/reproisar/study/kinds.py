"""What kind of evidence each claim is, as a statement about the whole box: every scenario ``Scenario`` accepts
without ``allow_unphysical`` inside the documented ranges (the config's ``box``; the grids, T
and E^s fixed).

* ``structural``: the model (or the project's safeguard) guarantees the claim on the whole box wherever the runs
  are feasible; the derivation is stated here, valid on the whole box, and a test judges it on scenarios that
  span the box, its corners included (tests/test_kinds.py). Holding is not a reproduction of the paper's
  mechanism.
* ``unreachable``: the model as printed guarantees that the claim fails on the whole box; derivation and test.
* ``discriminating``: the model gets it either way inside the box; a saved scenario where it holds and one where
  it fails (:data:`reproisar.study.demonstrations.DEMONSTRATIONS`), both accepted without ``allow_unphysical``
  and both tested. Where a derivation covers part of the box it is stated with its consequence.
* ``unclassified``: none of the three could be shown (no derivation, and no failing scenario found): a finding,
  reported as such with the evidence it rests on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from ..core.scenario import Scenario
from ..solve.bounds import beam_reach_m, max_mean_speed

STRUCTURAL, UNREACHABLE, DISCRIMINATING, UNCLASSIFIED = "structural", "unreachable", "discriminating", "unclassified"
KIND_NAMES = (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)


@dataclass(frozen=True)
class Kind:
    kind: str
    reason: str  # the derivation (structural, unreachable) or what decides it (discriminating)


_S = Scenario()  # the paper's given values (Table II, Sec. IV text) and the documented defaults
_KNEE_W = _S.isarac_energy_j / _S.duration_s  # E^s / T [W]
_CAP = ("with P_max T ≤ E^s, N P_max δ ≤ E^s, so P ≡ P_max satisfies C9; the rate B log2(1 + a_n P_n) "
        "rises strictly in every P_n, so the water level lies above every cap and P_n = P_max in every slot "
        "(C4 needs L̃_n ≤ P_max, which feasibility already implies)")
_C9 = ("with P_max T > E^s, P ≡ P_max would break C9; an allocation leaving energy unused could raise "
       "some P_n < P_max and gain rate, so the water-filling spends all of E^s (case ENERGY_ACTIVE, exact to "
       "round-off)")
_PROP1_CAP, _PROP1_C9 = "Prop. 1: " + _CAP, "Prop. 1: " + _C9
_CLIFF = ("κ = P_max T / E^s decides it. The single-HAPs system serves the same scene as the bistatic run (l. 1216), "
          "so a_H,n = a_n; for κ ≤ 1 (P_max ≤ E^s/T) every slot sits at P_max whatever the floors while they are "
          "feasible (Prop. 1), so its rate equals the bistatic rate until the largest floor passes P_max, then it is "
          "infeasible: unreachable for κ ≤ 1 (the drop before infeasibility is exactly zero). The box reaches κ > 1 "
          "(P_max above E^s/T, as in the paper's own Figs. 7-8); there the floors move power off the water-filling "
          "optimum, a second-order loss that grows with κ, the spread of d_H,n and a weak link, largest at the "
          "feasibility edge: it holds only where the grid's last feasible SNR_min lies within a narrow window of the "
          "floor scale below the edge (demonstration kappa_1.2_far_weak, its processing gain placed inside that "
          "window by a bisection on the edge; the window is narrower than one step of the SNR_min grid)")


KINDS: dict[str, Kind] = {
    # ---------------------------------------------------------------- structural
    "fig3_monotone": Kind(STRUCTURAL, "the AO accepts a (P8) step only if the true sum rate of (P1) does not fall "
                          "(AOOptions.monotone_safeguard), and keeps the old powers if water-filling would lower it: "
                          "the objective history is nondecreasing by construction on every scenario; "
                          "fig3_monotone_unguarded judges Algorithm 1 as printed"),
    "fig7_hugs_cap": Kind(STRUCTURAL, _PROP1_CAP + f"; T = {_S.duration_s:g} s and E^s = {_S.isarac_energy_j:g} J are "
                          "not dimensions of the box and the traced P_max are the fixed grid, so κ = P_max T / E^s "
                          "≤ 1 at 45 and 50 W on the whole box"),
    "fig7_c9_binds": Kind(STRUCTURAL, _PROP1_C9 + f"; T = {_S.duration_s:g} s and E^s are fixed on the box, so κ > 1 "
                          f"at 55 and 60 W (P_max > {_KNEE_W:g} W) on every scenario"),
    "fig5_saturation_from_c9": Kind(STRUCTURAL, "both halves of Prop. 1 across T: Σ P δ = P_max T below T = E^s/P_max "
                                    f"({_CAP}) and Σ P δ = E^s above it ({_C9}), for every P_max of the box; judged "
                                    "only where the saturation it explains (fig5_rises_then_saturates) holds"),
    "fig9_single_floor_rises": Kind(STRUCTURAL, "L^H_n = SNR_min d_H,n⁴ / ζ_H (eq 9, monostatic), so the floor ratio "
                                    "of grid point k + 1 over that of k is 10^(5/10) Σ d_k+1,n⁴ / Σ d_k,n⁴; the HAPs "
                                    "positions are the same in every run, and both beam centres of slot n lie within "
                                    "the beam reach of slot n from the UAV's start (solve.bounds.beam_reach_m with "
                                    "the propulsion budget's mean-speed bound), so d_k,n / d_k+1,n is bounded by the "
                                    "box's extremes (the orbit radius, the start's distance, z_0): "
                                    "single_floor_step_bound() computes that bound to the fourth power, below the "
                                    "grid's factor 10^(5/10) on the whole box, so the ratio rises at every step"),
    # ---------------------------------------------------------------- unclassified
    "fig9_wider_feasible_region": Kind(UNCLASSIFIED, "no derivation: the single-HAPs system is judged on the "
                                       "bistatic run's scene, so it is feasible only where the bistatic run is, and "
                                       "its floor lies at least (H / d_U,max)² above the bistatic one; a failure "
                                       "needs the bistatic run infeasible at every grid point where the single-HAPs "
                                       "system is not, for a reason other than its floor. No such scenario was found: "
                                       "it held in every scenario of the box sample and of the demonstrations"),
}
#: what decides each discriminating claim (its demonstration scenarios are in reproisar.study.demonstrations)
_DECIDES = {
    "fig3_monotone_unguarded": "whether (P8)'s surrogate ever proposes a step the true objective rejects",
    "fig3_five_iterations": "the stopping tolerance ξ and the start; at the paper's ξ the count differs (evidence)",
    "fig4_range": "the start and the orbit: a longer T need not leave a larger bounding box",
    "fig4_projection_expands": "as fig4_range, for the beam centres",
    "fig4_distinct_shapes": "whether the optimum for T1 is the beginning of the optimum for T2",
    "fig4_altitude_matters": "whether C4 or C6 binds: the objective depends on z only through the beam centre",
    "fig4_scene_in_beam": "where the scene lies against the HAPs beam (aimed at the communication-only user)",
    "fig5_beats_comm_only": "the communication-only user's distance to the HAPs nadir against the beam centre's",
    "fig5_user_nearer_nadir": "the communication-only user's placement and the UAV's reach",
    "fig5_rises_then_saturates": "the user SNR at P_max: the closed form (T/δ) B log2(1 + a E^s/T) saturates only on a "
                                 "weak link",
    "fig6_beats_comm_only": "as fig5_beats_comm_only, with the 'clear' threshold",
    "fig7_c4_governs": "whether a sensing floor reaches P_max at 45 or 50 W (near the C4 feasibility edge)",
    "fig7_varies_below_cap": "the spread of 1/a_n: the water-filled power varies only on a weak link",
    "fig8_declines_then_stabilizes": "the start: a far start gives a dash, a near one a flat profile",
    "fig8_plateau_min_power": "whether the plateau is set by the propulsion optimum or by the geometry",
    "fig8_c3_binds": "whether the trajectory has a use for more speed than the budget allows",
    "fig8_pmax_marginal": "whether P_max changes which slots the water-filling favours",
    "fig9_bistatic_flat": "whether the bistatic floor reaches P_max inside the grid (then infeasible points)",
    "fig9_single_floor_crosses": "where the grid ends against the crossing SNR_min (linear in SNR_min, eq 9)",
    "conclusion_monotone_decrease": "whether C4 binds in (P8) near the bistatic feasibility edge inside the grid",
}
_DECIDES.update({
    "fig3_stable_and_fast": "as fig3_monotone_unguarded and fig3_five_iterations together: whether Algorithm 1 as "
                            "printed ever accepts a step the true objective rejects, and how many iterations the start "
                            "needs",
    "fig4_semicircular": "the start against the orbit: a start near the orbit centre with a fast HAPs bends the beam "
                         "centre's path into about half a circle; a far start gives a nearly straight dash",
    "fig4_longer_paths": "whether the longer optimum keeps flying: where the UAV can loiter near its best beam point "
                         "the 40 s path can be shorter than the 30 s one",
    "fig6_rapid_low_power": "whether the low-power points are feasible (C4 with a far start and a high floor); where "
                            "they are, P ≡ P_max below the knee (Prop. 1) and the gain is that of log(1 + a P): a "
                            "few % on the strongest links of the box, tens of % on weak ones",
    "fig7_c4_c8_c9_together": "whether a sensing floor reaches the water-filled power in some slot at 55 and 60 W "
                              "while another slot sits at the cap: a weak link with a far start and a high floor",
    "fig8_lower_pmax_less_margin": "whether P_max moves the speed profile at all (as fig8_ordered_shifts), and by "
                                   "how much",
    "fig6_both_improve": "whether the sweep has feasible points below the knee E^s/T. For the global optimum of (P1) "
                         "neither rate can drop with P_max (a larger P_max only enlarges the feasible set, C8), and "
                         "both rise strictly below the knee, where P_max T < E^s leaves room to raise every slot; "
                         "the AO is judged to what it resolves (a drop within ξ or within the later point's certified "
                         "gap is no evidence, since U(p2) ≥ R*(p2) ≥ R*(p1) ≥ R(p1)), so that part tests the "
                         "optimizer's consistency with its certificate. Above the knee C9 fixes the energy and the "
                         "communication-only rate (a fixed user, nearly equal a_n) is flat: where C4 makes every "
                         "point below the knee infeasible (a far start with a high floor), the rates do not improve",
    "fig6_rises_then_saturates": "above the knee E^s/T the energy is fixed and a larger cap only lets the "
                                 "water-filling move E^s between slots whose a_n differ by the spread of d_H,n: a "
                                 "second-order gain that stays under the 'small' threshold on strong links and near "
                                 "starts, and passes it where the spread is large",
    "fig8_ordered_shifts": "whether P_max moves the plateau at all: at 45 and 50 W P ≡ P_max (Prop. 1) and the "
                           "trajectory step's maximizer of Σ log(1 + a_n P_max) hardly depends on P_max; where C9 "
                           "binds (55, 60 W) on a weak link the water-filling moves power between slots and the "
                           "plateau shifts",
    "fig9_bistatic_floor_far_below": "the floor scale: SNR_min at the grid's top over the bistatic ζ (processing gain, "
                                     "wavelength) and d_H,n² d_U,n², against E^s/T",
    "fig9_single_degrades_then_infeasible": _CLIFF,
    "fig9_less_sensitive": _CLIFF + "; where both are feasible and κ ≤ 1 the two rates are equal, so the single-HAPs "
                           "rate cannot fall by the 'clear' threshold there",
})
KINDS.update({cid: Kind(DISCRIMINATING, why) for cid, why in _DECIDES.items()})


def single_floor_step_bound(box: Mapping[str, Any]) -> float:
    """The largest Σ d_k,n⁴ / Σ d_k+1,n⁴ of two runs of the Fig. 9 sweep on the box [1]: above it, the single-HAPs
    floor ratio (eq 9, ∝ SNR_min Σ d_H,n⁴) could fall from one grid point to the next, whose SNR_min is that
    factor higher.

    Both runs share the HAPs positions p_n; each beam centre of slot n lies within the beam reach ρ_n of the UAV's
    start q_0 (:func:`reproisar.solve.bounds.beam_reach_m` with the propulsion budget's mean-speed bound, at the
    box's highest z_0), so with L_n = ‖p_n − q_0‖ ≤ the orbit radius plus the start's distance from the orbit
    centre, d_k,n² / d_k+1,n² ≤ (H² + (L_n + ρ_n)²) / (H² + max(0, L_n − ρ_n)²), maximized over L_n. ``box`` is the
    config's ``box`` (ranges).
    """
    hi = {k: max(abs(float(x)) for x in e["range"]) for k, e in box.items()}
    scn = Scenario(**{k: hi[k] for k in ("uav_z0_m",) if k in hi})
    start = math.hypot(hi.get("uav_x0_m", scn.uav_x0_m), hi.get("uav_y0_m", scn.uav_y0_m))
    l_max = hi.get("haps_radius_m", scn.haps_radius_m) + start
    n = np.arange(1, scn.n_slots + 1)
    path = n * scn.slot_s * np.array([max_mean_speed(scn, int(k)) for k in n])
    rho = beam_reach_m(path, scn.uav_z0_m, scn.z_max_m, math.tan(scn.observation_angle_rad))
    dist = np.linspace(0.0, l_max, 4001)[:, None]
    h2 = scn.haps_altitude_m ** 2
    ratio_sq = (h2 + (dist + rho) ** 2) / (h2 + np.maximum(0.0, dist - rho) ** 2)
    return float(ratio_sq.max() ** 2)


def kind_of(claim_id: str) -> str:
    return KINDS[claim_id].kind if claim_id in KINDS else UNCLASSIFIED
