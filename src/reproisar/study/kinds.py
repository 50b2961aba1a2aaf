"""What kind of evidence each claim is: guaranteed by the model, out of its reach, or a real test.

* ``structural``: the model (or the project's safeguard) guarantees the claim wherever the runs are
  feasible; the derivation is stated here and a property test checks it on random feasible scenarios
  (tests/test_kinds.py). Holding is not a reproduction of the paper's mechanism.
* ``unreachable``: the model as printed guarantees that the claim fails; derivation and property test.
* ``discriminating``: the model can get it either way; a saved scenario where it holds and one where it
  fails (:data:`reproisar.study.demonstrations.DEMONSTRATIONS`), both tested.
* ``unclassified``: none of the three could be shown (no derivation, and no failing scenario found in
  the property sample): a finding, reported as such.

The property sample draws the assumed parameters the calibration section of the config documents
(ranges and reasons there), with P_max capped at E^s/T so that Table II's E^s and the paper's T hold
as printed (P_max T ≤ E^s); the paper's given values stay fixed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..core.scenario import Scenario

STRUCTURAL, UNREACHABLE, DISCRIMINATING, UNCLASSIFIED = "structural", "unreachable", "discriminating", "unclassified"
KIND_NAMES = (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)


@dataclass(frozen=True)
class Kind:
    kind: str
    reason: str  # the derivation (structural, unreachable) or what decides it (discriminating)


_S = Scenario()  # the paper's given values (Table II, Sec. IV text) and the documented defaults
_KNEE_W = _S.isarac_energy_j / _S.duration_s  # E^s / T [W]
_D_U_MAX_M = _S.z_max_m / math.cos(_S.observation_angle_rad)  # the farthest the UAV sits from its beam centre
_FLOOR_GAP = (_S.haps_altitude_m / _D_U_MAX_M) ** 2  # the least single-HAPs / bistatic floor ratio

_CAP = ("with P_max T ≤ E^s, N P_max δ ≤ E^s, so P ≡ P_max satisfies C9; the rate B log2(1 + a_n P_n) "
        "rises strictly in every P_n, so the water level lies above every cap and P_n = P_max in every slot "
        "(C4 needs L̃_n ≤ P_max, which feasibility already implies)")
_C9 = ("with P_max T > E^s, P ≡ P_max would break C9; an allocation leaving energy unused could raise "
       "some P_n < P_max and gain rate, so the water-filling spends all of E^s (case ENERGY_ACTIVE, exact to "
       "round-off)")
_PROP1_CAP, _PROP1_C9 = "Prop. 1: " + _CAP, "Prop. 1: " + _C9
_CLIFF = ("the single-HAPs system serves the same scene as the bistatic run (l. 1216), so a_H,n = a_n; with P_max T ≤ "
          f"E^s (P_max ≤ {_KNEE_W:g} W in the sample) every slot sits at P_max whatever the floors while they are "
          "feasible "
          "(Prop. 1), so its rate equals the bistatic rate until the largest floor passes P_max, then it is "
          "infeasible: the drop before infeasibility is exactly zero (REPRODUCTION.md, the single-HAPs derivation, "
          "gives the largest drop for P_max T > E^s)")

KINDS: dict[str, Kind] = {
    # ---------------------------------------------------------------- structural
    "fig3_monotone": Kind(STRUCTURAL, "the AO accepts a (P8) step only if the true sum rate of (P1) does not fall "
                          "(AOOptions.monotone_safeguard), and keeps the old powers if water-filling would lower it: "
                          "the objective history is nondecreasing by construction; fig3_monotone_unguarded judges "
                          "Algorithm 1 as printed"),
    "fig7_hugs_cap": Kind(STRUCTURAL, _PROP1_CAP + f"; at T = {_S.duration_s:g} s and E^s = {_S.isarac_energy_j:g} J "
                          f"that is every P_max ≤ {_KNEE_W:g} W, so the lower traced values"),
    "fig7_c9_binds": Kind(STRUCTURAL, _PROP1_C9 + f"; at T = {_S.duration_s:g} s that is every P_max > {_KNEE_W:g} W, "
                          "so the higher traced values"),
    "fig5_saturation_from_c9": Kind(STRUCTURAL, "both halves of Prop. 1 across T: Σ P δ = P_max T below T = E^s/P_max "
                                    f"({_CAP}) and Σ P δ = E^s above it ({_C9})"),
    "fig6_both_improve": Kind(DISCRIMINATING, "communication-only: (P9) at a fixed user is solved exactly by water-"
                              "filling, and a larger P_max only enlarges its feasible set, so its optimum is "
                              "nondecreasing; it rises strictly below E^s/T where P ≡ P_max. ISARAC: the AO is a "
                              "local method, so nondecreasing is not proven for it; above the knee the rate is flat "
                              "and two sweep points can end at local optima that differ by more than the claim's "
                              "tolerance, as in property_6 (member 6 of the property sample): the model gets it "
                              "either way"),
    "fig6_rises_then_saturates": Kind(DISCRIMINATING, f"the knee is placed by E^s/T = {_S.isarac_energy_j:g} J / "
                                      f"{_S.duration_s:g} s = {_KNEE_W:g} W, the paper's own values: below it "
                                      "P ≡ P_max (Prop. 1), above it C9 fixes the energy and a "
                                      "larger cap only lets the water-filling move E^s between slots whose a_n differ "
                                      "by the spread of d_H,n (a second-order gain, the water-filling being "
                                      "stationary); that this gain stays under the 'small' threshold of the gain up to "
                                      "the knee is not proven, and neither is 'nondecreasing' for the AO, a local "
                                      "method: above the knee, where the rate is flat, property_6 (member 6 of the "
                                      "property sample) ends two sweep points at local optima further apart than the "
                                      "claim's tolerance, so the model gets it either way"),
    "fig9_single_floor_rises": Kind(STRUCTURAL, "L^H_n = SNR_min d_H,n⁴ / ζ_H (eq 9, monostatic) is linear in "
                                    "SNR_min on a fixed scene; the scene (the bistatic beam centres) moves little "
                                    "between sweep points, far less than the grid's factor of 10^(5/10) per step"),
    "fig9_bistatic_floor_far_below": Kind(STRUCTURAL, "both floors are linear in SNR_min, so their ratio is the "
                                          "geometry's: L^H_n / L̃_n = d_H,n⁴ / (d_H,n² d_U,n²) = (d_H,n / d_U,n)² "
                                          f"with G^r_H = G_r (Sec. IV-B); d_H,n ≥ H = {_S.haps_altitude_m:g} m and "
                                          f"d_U,n = z_n / cos α ≤ z_max / cos α = {_D_U_MAX_M:.0f} m (C7, Table II), "
                                          f"so the ratio is at least {_FLOOR_GAP:.0f} "
                                          f"({10 * math.log10(_FLOOR_GAP):.1f} dB), above 1/FAR, in every feasible "
                                          "run"),
    # ---------------------------------------------------------------- unreachable
    "fig9_single_degrades_then_infeasible": Kind(UNREACHABLE, _CLIFF),
    "fig9_less_sensitive": Kind(UNREACHABLE, _CLIFF + "; where both are feasible the two rates are equal, so the "
                                "single-HAPs rate cannot fall by the 'clear' threshold there"),
    # ---------------------------------------------------------------- unclassified
    "fig8_ordered_shifts": Kind(UNCLASSIFIED, "no derivation, and it failed in every feasible scenario of the "
                                "property sample and of a targeted weak-link scan: at 45 and 50 W the power is "
                                "P ≡ P_max (Prop. 1), and the trajectory step's objective Σ log(1 + a_n P_max) has "
                                "a P_max-independent maximizer in both limits (log a_n at high SNR, P_max a_n at "
                                "low SNR), so the shift between the lower traced values stays below the threshold "
                                "and is not ordered with the shift between the higher ones"),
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
KINDS.update({cid: Kind(DISCRIMINATING, why) for cid, why in _DECIDES.items()})


def kind_of(claim_id: str) -> str:
    return KINDS[claim_id].kind if claim_id in KINDS else UNCLASSIFIED
