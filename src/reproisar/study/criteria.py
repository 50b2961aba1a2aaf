"""What each claim encodes: the paper's sentence (with its line in the LaTeX source), the strength words
mapped to thresholds the same way everywhere, and every criterion that changed with its reason.

The source is ``shared/seeds/000_a980665840a0d5f7.txt`` (the paper's LaTeX); Section IV spans lines
973-1227 and the Conclusion follows. ``tests/test_claims.py`` checks that every quote stands verbatim on its
line. These criteria were audited and committed before any claim map was drawn; a map never
changes them. The second audit (the verdicts issue) added the claims of the statements that had none and
tightened the criteria that could not fail; :data:`CHANGES` lists each change with its sentence.
"""

from __future__ import annotations

#: the paper's strength words -> (threshold, how it is applied). Every claim that quotes one of these
#: words uses this threshold, so the same word is never judged two ways.
STRENGTH = {
    # an effect the paper calls small: at most 10 % of the reference quantity
    "small": (0.10, "'negligible', 'only marginal', 'minor', 'almost': an effect of at most 10 % of its reference"),
    # an effect the paper calls visible: at least 1 % of the plotted quantity (a line-width on the figure)
    "clear": (0.01, "'clear', 'significant', 'dynamically regulate': an effect of at least 1 % of the plotted value"),
    # far below: an order of magnitude
    "far": (0.10, "'far below': at most a tenth of the reference"),
}
SMALL, CLEAR, FAR = (STRENGTH[k][0] for k in ("small", "clear", "far"))

# Thresholds: every strength word of the paper maps to one value (reproisar.study.criteria.STRENGTH).
#: "nondecreasing" up to solver noise: a step may drop by at most this fraction of the largest value
MONOTONE_RTOL = 1e-6
#: "approximately five iterations": converged within this many AO iterations (inclusive range)
ABOUT_FIVE = (3, 8)
#: "variations in the altitude dimension": max z − min z along a trajectory at least this [m]
ALTITUDE_VARIATION_M = 10.0
#: "negligible improvement": the last step of a sweep adds at most SMALL of the first step's gain
SATURATION_FRACTION = SMALL
#: "only marginal improvements" beyond 50 W: the gain above the knee at most SMALL of the gain up to it
KNEE_FRACTION = SMALL
KNEE_P_MAX_W = 50.0
#: "almost always adheres closely to the ceiling": ≥ 1 − SMALL of the slots within CLEAR of P_max
HUG_SHARE, CAP_TOL = 1 - SMALL, CLEAR
#: "dynamically regulate": (max − min) / mean of the power at least CLEAR
VARIES_FRACTION = CLEAR
#: C9 "binds": |Σ P δ − E^s| / E^s at most this (the solver's tolerance, not a strength word)
BINDS_TOL = 1e-6
#: "decline–stabilization": first-20 % mean speed ≥ (1 + CLEAR) × the last-50 % mean, and the last
#: 50 % with a coefficient of variation at most SMALL
DECLINE_FRACTION, STABLE_CV = CLEAR, SMALL
#: "only a marginal influence": RMS difference between traces / mean speed at most SMALL
MARGINAL_FRACTION = SMALL
#: "almost stable": (max − min) / max of the sum rate over the sweep at most SMALL
FLAT_FRACTION = SMALL
#: "clear rate degradation": the single-HAPs rate falls by at least CLEAR over its feasible points
DEGRADE_FRACTION = CLEAR
#: "clear advantage": ISARAC at least (1 + CLEAR) × communication-only
ADVANTAGE_FRACTION = CLEAR
#: "far below the available energy budget": the normalized bistatic floor at most FAR at every point of the sweep
FAR_BELOW = FAR
#: "the third dimension matters" (Fig. 4): holding the altitude fixed costs at least CLEAR of the sum rate
ALTITUDE_MATTERS = CLEAR
#: "approximately semicircular" (Fig. 4): within SMALL of a circle (RMS radial residual / radius) and of half a turn
SEMICIRCLE_TOL = SMALL
#: "grows rapidly ... in the low-power region" (Fig. 6): R(50 W) ≥ (1 + CLEAR) × R(lowest P_max), every point
#: of the low-power region feasible
RAPID_GAIN = CLEAR
#: "slightly reduce the UAV's adjustment margin" (Fig. 8): the speed range at the lowest traced P_max below the
#: highest's by at least NONZERO_SHIFT (a difference the AO computed) and at most SMALL
SLIGHT_REDUCTION = SMALL
#: "distinct shapes ... rather than ... extending" (Fig. 4): the shorter path departs from the longer one's
#: beginning by an RMS of at least CLEAR of its own extent
DISTINCT_FRACTION = CLEAR
#: "drives the ground user closer to the ground projection of the HAPs": at least CLEAR closer
NEARER_FRACTION = CLEAR
#: "small shifts in steady-state velocity": each shift at least this fraction of the plateau speed. Two
#: solves of the same problem agree to ~2e-5 (the 55 and 60 W traces of the link-budget set, both at 50 W),
#: so 1e-3 is 50x that reproducibility: a shift the AO computed, not noise
NONZERO_SHIFT = 1e-3
#: "small shifts": each shift at most SMALL of the plateau speed
SMALL_SHIFT = SMALL
#: "convergence toward a steady value ... balance propulsion energy": the plateau within SMALL of the
#: minimum-power speed of eq (4)
PLATEAU_NEAR = SMALL
#: "balance propulsion energy with mission endurance": the propulsion budget C3 used to within CLEAR
C3_USED = CLEAR

#: the seed file's line numbers of Section IV, for the report
SECTION_IV_LINES = (973, 1227)
#: the lines a claim may quote: Section IV and the Conclusion (Sec. V)
QUOTED_LINES = (973, 1240)

#: claim id -> ((line, verbatim quote), ...): the sentence(s) of Section IV the claim encodes
QUOTES: dict[str, tuple[tuple[int, str], ...]] = {
    "fig3_monotone": ((1071, "the sum rate monotonically increases and converges after approximately five "
                             "iterations"),),
    "fig3_five_iterations": ((1071, "converges after approximately five iterations"),),
    "fig3_stable_and_fast": ((1071, "the proposed algorithm exhibits stable and fast convergence"),),
    "fig4_semicircular": ((1085, "Although the projection appears approximately semicircular in shape"),),
    "fig4_longer_paths": ((1085, "longer sensing durations result in extended flight paths"),),
    "fig6_rapid_low_power": ((1106, "the sum rate grows rapidly with increasing $P_{\\max}$ in the low-power region"),),
    "fig7_c4_c8_c9_together": ((1122, "transmit power is simultaneously constrained by $C4$, $C8$, and $C9$"),),
    "fig8_lower_pmax_less_margin": ((1137, "values slightly reduce the UAV’s adjustment margin"),),
    "fig9_wider_feasible_region": ((1226, "the proposed dual-platform design provides a wider feasible operating "
                                          "region"),
                                   (1231, "a wider feasible operating region under stringent SAR SNR requirements")),
    "fig4_range": ((1085, "as the sensing time increases from 20s to 40s, the UAV spans a larger horizontal "
                          "range"),),
    "fig4_projection_expands": ((1085, "Correspondingly, the ground projections (red curves) expand"),),
    "fig4_distinct_shapes": ((1085, "the UAV trajectories corresponding to different sensing durations exhibit "
                                    "distinct shapes"),
                             (1085, "rather than by simply extending a previously optimized path")),
    "fig4_altitude_matters": ((1085, "the actual trajectory exhibits variations in the altitude dimension. This "
                                     "clearly demonstrates the correctness of the three-dimensional trajectory "
                                     "planning"),),
    "fig4_scene_in_beam": ((1061, "The shaded area on the ground represents the beam coverage region, within which "
                                  "users can establish communication links with the HAPs, while the signals "
                                  "reflected from targets can be received by the UAV"),),
    "fig3_monotone_unguarded": ((1071, "the sum rate monotonically increases"),),
    "fig5_user_nearer_nadir": ((1052, "not only adjusts the transmit power but also drives the ground user closer "
                                      "to the ground projection of the HAPs"),),
    "fig5_saturation_from_c9": ((1095, "This saturation effect is attributed to constraint $C9$"),),
    "fig7_c4_governs": ((1121, "at lower maximum power levels, the transmit power is mainly governed by $C4$ (the "
                               "SNR constraint) and $C8$"),),
    "fig8_plateau_min_power": ((1136, "convergence toward a steady value as the flight enters a stable regime"),
                               (1136, "regulates velocity to balance propulsion energy with mission endurance")),
    "fig8_c3_binds": ((1136, "balance propulsion energy with mission endurance"),),
    "fig8_ordered_shifts": ((1137, "higher values yield small shifts in steady-state velocity"),),
    "fig9_less_sensitive": ((1225, "the communication sum rate of the proposed architecture is much less sensitive "
                                   "to the sensing threshold"),),
    "conclusion_monotone_decrease": ((1232, "tightening the imaging SNR threshold reduces the degrees of freedom for "
                                            "communication-oriented power allocation, thereby causing the sum rate "
                                            "to monotonically decrease and approach a lower performance floor"),),
    "fig5_beats_comm_only": ((1095, "the communication performance of the HAPs–UAV ISARAC system surpasses that "
                                    "of the communication-only case"),),
    "fig5_rises_then_saturates": ((1095, "the sum rate initially increases with the sensing duration. However, once "
                                         "the synthetic aperture time exceeds a certain threshold, further "
                                         "extensions yield negligible improvement"),),
    "fig6_beats_comm_only": ((1105, "with the ISARAC system consistently maintaining a clear advantage across the "
                                    "entire range"),),
    "fig6_both_improve": ((1105, "as transmit power gradually increases, the sum rate of both systems improves"),),
    "fig6_rises_then_saturates": ((1106, "once the maximum transmit power exceeds 50 W, the performance gain "
                                         "begins to saturate, and further power increases yield only marginal "
                                         "improvements"),),
    "fig7_hugs_cap": ((1121, "when $P_{\\max}$ is set to 45 W and 50 W, the transmit-power curve almost always "
                             "adheres closely to the maximum power ceiling"),),
    "fig7_c9_binds": ((1122, "the total-energy budget constraint $C9$ prevents the HAPs from maintaining "
                             "transmission at the peak power level throughout the mission duration"),),
    "fig7_varies_below_cap": ((1122, "prevents the HAPs from maintaining transmission at the peak power level "
                                     "throughout the mission duration"),
                              (1122, "the system must dynamically regulate its transmit power over time")),
    "fig8_declines_then_stabilizes": ((1136, "the UAV velocity exhibits a consistent decline–stabilization "
                                             "trend"),),
    "fig8_pmax_marginal": ((1135, "variations in $P_{\\max}$ exert only a marginal influence on the overall "
                                  "velocity profile"),),
    "fig9_bistatic_flat": ((1220, "maintains an almost stable sensing-constrained sum rate over a wide range of "
                                  "$\\mathrm{SNR}_{\\min}$ thresholds"),),
    "fig9_single_degrades_then_infeasible": ((1221, "experiences a clear rate degradation as the SAR SNR "
                                                    "requirement becomes more stringent and eventually becomes "
                                                    "infeasible"),),
    "fig9_single_floor_crosses": ((1208, "values above one indicate infeasibility under the available ISARAC "
                                         "energy budget"),
                                  (1221, "eventually becomes infeasible when the required sensing energy exceeds "
                                         "the available ISARAC energy budget")),
    "fig9_single_floor_rises": ((1223, "leading to a rapidly increasing sensing-induced transmit-energy floor as "
                                       "the $\\mathrm{SNR}_{\\min}$ increases"),),
    "fig9_bistatic_floor_far_below": ((1225, "remains far below the available energy budget"),),
}

#: criteria that changed in the audit: claim id -> (before, after, the sentence that motivated it)
CHANGES: dict[str, tuple[str, str, str]] = {
    "fig6_beats_comm_only": ("ISARAC > communication-only at every P_max (any positive gain)",
                             "ISARAC ≥ (1 + 1 %) × communication-only at every P_max ('clear')",
                             "consistently maintaining a clear advantage across the entire range (l. 1105)"),
    "fig7_varies_below_cap": ("max P < P_max (never touching the cap) and (max − min)/mean ≥ 5 %",
                              "fewer than 90 % of slots within 1 % of P_max (not 'throughout', the complement of "
                              "'almost always') and (max − min)/mean ≥ 1 % ('dynamically regulate')",
                              "prevents the HAPs from maintaining transmission at the peak power level throughout "
                              "the mission duration (l. 1122)"),
    "fig9_bistatic_flat": ("(max − min)/max ≤ 1 %", "(max − min)/max ≤ 10 % ('almost', as every small word)",
                           "maintains an almost stable sensing-constrained sum rate (l. 1220)"),
    "fig9_single_degrades_then_infeasible": (
        "some step between feasible points drops by > 0.1 %",
        "the single-HAPs rate falls by ≥ 1 % from its first to its last feasible point ('clear'), then infeasible",
        "experiences a clear rate degradation (l. 1221)"),
    "fig6_both_improve": ("(no claim)", "communication-only rate nondecreasing in P_max and rising overall",
                          "the sum rate of both systems improves (l. 1105)"),
    "fig9_single_floor_rises": ("(no claim)", "single-HAPs floor ratio strictly increasing in SNR_min",
                                "a rapidly increasing sensing-induced transmit-energy floor (l. 1223)"),
}

#: the second audit (the verdicts issue), committed before any new search: claim id -> (before, after, sentence)
CHANGES_2 = {
    "fig4_altitude_matters": (
        "fig4_altitude_varies: max z − min z ≥ 10 m for every T (with C4 and C6 slack the altitude is not unique, "
        "so any variation passed)",
        "holding the altitude at z_0 lowers the sum rate by ≥ 1 % ('clearly demonstrates the correctness of the "
        "three-dimensional trajectory planning')",
        "the actual trajectory exhibits variations in the altitude dimension. This clearly demonstrates the "
        "correctness of the three-dimensional trajectory planning (l. 1085)"),
    "fig8_declines_then_stabilizes": (
        "first-20 % mean ≥ 1.01 × last-50 % mean, plateau cv ≤ 0.1 (a 1 % drop passed)",
        "the same, and the drop larger than the plateau's own peak-to-peak variation",
        "a consistent decline–stabilization trend (l. 1136)"),
    "fig9_bistatic_floor_far_below": (
        "bistatic floor ratio ≤ 0.1 at every point of the grid (decided by where the grid ends)",
        "grid-free: single-HAPs floor ≥ 10 × the bistatic floor at every point (both scale with SNR_min, eq 9), so "
        "the bistatic floor is ≤ a tenth of the budget where the single-HAPs floor reaches it",
        "remains far below the available energy budget (l. 1225)"),
    "fig3_five_iterations": (
        "converged in 3..8 iterations at the config's ξ",
        "unchanged, with the iterations at the paper's ξ = 1e-10 reported beside the verdict",
        "converges after approximately five iterations (l. 1071)"),
    "fig3_monotone": (
        "every step ≥ 0 (guaranteed by the AO's safeguard)",
        "unchanged, kept as a structural claim with the number of rejected steps reported; the AO as printed "
        "(no safeguard) is judged by fig3_monotone_unguarded",
        "the sum rate monotonically increases (l. 1071)"),
}


#: the third audit (the box issue): claim id -> (before, after, sentence). Each change encodes the sentence as
#: written; none was chosen from a search's results (the demonstrations were looked for after it was committed)
CHANGES_3 = {
    "fig5_saturation_from_c9": (
        "judged on its own: C9 binds exactly where P_max T > E^s (reproduced where Fig. 5 does not saturate)",
        "the same test, judged only where fig5_rises_then_saturates holds, else not testable (an explanation of a "
        "saturation that is not there is not reproduced)",
        "This saturation effect is attributed to constraint C9 (l. 1095)"),
    "fig7_c4_governs": (
        "judged on its own", "judged only where fig7_hugs_cap holds (the observation it explains)",
        "This indicates that at lower maximum power levels, the transmit power is mainly governed by C4 (l. 1121)"),
    "fig8_plateau_min_power": (
        "judged on its own", "judged only where fig8_declines_then_stabilizes holds (the convergence it explains)",
        "This convergence indicates that the optimization framework effectively regulates velocity to balance "
        "propulsion energy with mission endurance (l. 1136)"),
    "fig8_c3_binds": (
        "judged on its own", "judged only where fig8_declines_then_stabilizes holds", "the same sentence (l. 1136)"),
    "fig9_bistatic_floor_far_below": (
        "grid-free: single-HAPs floor ≥ 10 × the bistatic floor (a geometric ratio, ≥ 200 on the whole box by "
        "construction)",
        "the normalized bistatic floor ≤ 0.1 of the budget at every point of the fixed SNR_min grid",
        "remains far below the available energy budget (l. 1225)"),
    "fig8_ordered_shifts": (
        "plateau strictly monotone in P_max, each step ≥ 0.1 % (an order the sentence does not state, no bound "
        "for 'small')",
        "every higher traced P_max shifts the plateau from the lowest's by ≥ 0.1 % and ≤ 10 % ('small'), in any "
        "order",
        "higher values yield small shifts in steady-state velocity (l. 1137)"),
    "fig6_both_improve": (
        "nondecreasing to 1e-6 of the rate (a drop of 1.4e-6 failed)",
        "no drop beyond ξ or the later point's certified gap to its upper bound (a smaller drop is no evidence "
        "against the paper: the global optimum cannot drop), and rising overall",
        "as transmit power gradually increases, the sum rate of both systems improves (l. 1105)"),
    "fig6_rises_then_saturates": (
        "nondecreasing to 1e-6 of the rate, and the gain above 50 W < 10 % of the gain up to it",
        "the same saturation test, drops judged as in fig6_both_improve",
        "the performance gain begins to saturate (l. 1106)"),
}

#: the audits in order: (heading, what prompted it, claim id -> (before, after, sentence))
AUDITS = (
    ("Criteria that changed in the audit", "", CHANGES),
    ("Criteria that changed in the second audit",
     "The verdicts issue: the criteria that could not fail, the grid-decided ones and the statements without a claim "
     "(the new claims are in the table above, each with its quote). Committed before any new search.", CHANGES_2),
    ("Criteria that changed in the third audit",
     "The box issue: explanations judged only where their phenomenon holds, criteria that tested more or less than "
     "their sentence, and drops smaller than the optimizer resolves. Committed before the demonstrations were "
     "looked for.", CHANGES_3),
)


#: the interpretive readings: claim id -> (the reading the criterion takes of its sentence, what a failure means)
READINGS: dict[str, tuple[str, str]] = {
    "fig4_altitude_matters": ("'clearly demonstrates the correctness of the three-dimensional trajectory planning' "
                              "read as: planning the altitude pays, holding it at z_0 costs a clear share of the rate",
                              "the third dimension is not needed here: a fixed-altitude trajectory does as well"),
    "fig8_plateau_min_power": ("'balance propulsion energy with mission endurance' read as: the plateau sits at the "
                               "speed of least propulsion power (eq 4)",
                               "the plateau is set by something else (the geometry, the sensing), not by propulsion"),
    "fig8_c3_binds": ("'balance propulsion energy with mission endurance' read as: the propulsion budget C3 is spent",
                      "the flight leaves propulsion energy unused: endurance does not limit it here"),
    "fig7_c4_governs": ("'mainly governed by C4 (the SNR constraint) and C8' read as: C4 binds in some slot at 45 and "
                        "50 W, besides C8 (the cap, which fig7_hugs_cap shows)",
                        "only the cap shapes the power at 45 and 50 W: the SNR constraint never binds"),
    "fig8_lower_pmax_less_margin": ("'adjustment margin' read as: the range of speeds the trace uses (max − min)",
                                    "the lowest P_max does not narrow the speed range, or narrows it by more than "
                                    "'slightly'"),
    "fig4_semicircular": ("'approximately' read as the strength word 'small'",
                          "the beam-centre projection is not close to half a circle"),
}


def quote_text(claim_id: str) -> str:
    """The quote(s) of a claim as one line: ``l. 1105: "..."; l. 1106: "..."``."""
    return "; ".join(f'l. {line}: "{q}"' for line, q in QUOTES[claim_id])
