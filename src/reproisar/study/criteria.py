"""The thresholds of the claims: the paper's strength words mapped to one value each, the same way everywhere,
and the audits that changed criteria. Each claim's sentence, criterion and changes are in its registration
(:mod:`reproisar.study.claims`).

The source is ``shared/seeds/000_a980665840a0d5f7.txt`` (the paper's LaTeX); Section IV spans lines
973-1227 and the Conclusion follows. ``tests/test_claims.py`` checks that every quote stands verbatim on its
line. These criteria were audited and committed before any claim map was drawn; a map never
changes them. The second audit (the verdicts issue) added the claims of the statements that had none and
tightened the criteria that could not fail; :data:`AUDITS` names each audit.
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
#: the certified-gap target: the AO within this fraction of the upper bound at every certified point
#: (reproisar.studies.certificates)
TARGET_GAP_REL = 0.005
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

#: the audits of the criteria, in order: (number, heading, what prompted it). Each claim's changes are in its
#: registration (``changes``: audit number, before, after, the sentence that motivated it)
AUDITS = (
    (1, "Criteria that changed in the audit", ""),
    (2, "Criteria that changed in the second audit",
     "The verdicts issue: the criteria that could not fail, the grid-decided ones and the statements without a claim "
     "(the new claims are in the table above, each with its quote). Committed before any new search."),
    (3, "Criteria that changed in the third audit",
     "The box issue: explanations judged only where their phenomenon holds, criteria that tested more or less than "
     "their sentence, and drops smaller than the optimizer resolves. Committed before the demonstrations were "
     "looked for."),
)
