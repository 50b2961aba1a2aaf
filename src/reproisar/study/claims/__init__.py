"""Each claim of Section IV (and the Conclusion), judged on the pipeline's tables by a written-down criterion.

Every check returns a :class:`Claim` with the numbers it was judged on and a verdict: ``reproduced``,
``not reproduced`` or ``not testable`` (with the reason). A claim that does not reproduce is a finding,
not an error; nothing here raises because of a verdict. The thresholds live in
:mod:`reproisar.study.criteria` with the paper's sentences, and each claim's kind (what the model
guarantees, what it cannot reach, what it can get either way) in :mod:`reproisar.study.kinds`. Each
check is tested on synthetic tables for both verdicts (tests/test_claims.py).
"""

from __future__ import annotations

from dataclasses import asdict, replace
from typing import Callable, Mapping

import pandas as pd

from ..criteria import READINGS, quote_text
from ..kinds import kind_of
from .base import NOT_REPRODUCED, NOT_TESTABLE, REPRODUCED, Claim
from .fig3_4 import (
    fig3_five_iterations,
    fig3_monotone,
    fig3_monotone_unguarded,
    fig3_stable_and_fast,
    fig4_altitude_matters,
    fig4_distinct_shapes,
    fig4_longer_paths,
    fig4_projection_expands,
    fig4_range,
    fig4_scene_in_beam,
    fig4_semicircular,
)
from .fig5_6 import (
    fig5_beats_comm_only,
    fig5_rises_then_saturates,
    fig5_saturation_from_c9,
    fig5_user_nearer_nadir,
    fig6_beats_comm_only,
    fig6_both_improve,
    fig6_rapid_low_power,
    fig6_rises_then_saturates,
)
from .fig7_8 import (
    fig7_c4_c8_c9_together,
    fig7_c4_governs,
    fig7_c9_binds,
    fig7_hugs_cap,
    fig7_varies_below_cap,
    fig8_c3_binds,
    fig8_declines_then_stabilizes,
    fig8_lower_pmax_less_margin,
    fig8_ordered_shifts,
    fig8_plateau_min_power,
    fig8_pmax_marginal,
)
from .fig9 import (
    conclusion_monotone_decrease,
    fig9_bistatic_flat,
    fig9_bistatic_floor_far_below,
    fig9_less_sensitive,
    fig9_single_degrades_then_infeasible,
    fig9_single_floor_crosses,
    fig9_single_floor_rises,
    fig9_wider_feasible_region,
)

__all__ = ["CHECKS", "Claim", "DEPENDS_ON", "NOT_REPRODUCED", "NOT_TESTABLE", "REPRODUCED", "evaluate", "judge",
           "judged_together", "verdict_columns"]

#: the registry of claims: claim id -> (table it is judged on, figure label, check)
CHECKS: dict[str, tuple[str, str, Callable[[pd.DataFrame], Claim]]] = {
    "fig3_monotone": ("fig3_convergence", "Fig. 3", fig3_monotone),
    "fig3_monotone_unguarded": ("fig3_convergence", "Fig. 3", fig3_monotone_unguarded),
    "fig3_five_iterations": ("fig3_convergence", "Fig. 3", fig3_five_iterations),
    "fig3_stable_and_fast": ("fig3_convergence", "Fig. 3", fig3_stable_and_fast),
    "fig4_range": ("fig4_trajectories", "Fig. 4", fig4_range),
    "fig4_projection_expands": ("fig4_trajectories", "Fig. 4", fig4_projection_expands),
    "fig4_distinct_shapes": ("fig4_trajectories", "Fig. 4", fig4_distinct_shapes),
    "fig4_semicircular": ("fig4_trajectories", "Fig. 4", fig4_semicircular),
    "fig4_longer_paths": ("fig4_trajectories", "Fig. 4", fig4_longer_paths),
    "fig4_altitude_matters": ("fig3_convergence", "Fig. 4", fig4_altitude_matters),
    "fig4_scene_in_beam": ("fig4_trajectories", "Fig. 4", fig4_scene_in_beam),
    "fig5_beats_comm_only": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_beats_comm_only),
    "fig5_user_nearer_nadir": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_user_nearer_nadir),
    "fig5_rises_then_saturates": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_rises_then_saturates),
    "fig5_saturation_from_c9": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_saturation_from_c9),
    "fig6_beats_comm_only": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_beats_comm_only),
    "fig6_both_improve": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_both_improve),
    "fig6_rises_then_saturates": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_rises_then_saturates),
    "fig6_rapid_low_power": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_rapid_low_power),
    "fig7_hugs_cap": ("fig7_8_traces", "Fig. 7", fig7_hugs_cap),
    "fig7_c4_governs": ("fig7_8_traces", "Fig. 7", fig7_c4_governs),
    "fig7_c9_binds": ("fig7_8_traces", "Fig. 7", fig7_c9_binds),
    "fig7_varies_below_cap": ("fig7_8_traces", "Fig. 7", fig7_varies_below_cap),
    "fig7_c4_c8_c9_together": ("fig7_8_traces", "Fig. 7", fig7_c4_c8_c9_together),
    "fig8_declines_then_stabilizes": ("fig7_8_traces", "Fig. 8", fig8_declines_then_stabilizes),
    "fig8_plateau_min_power": ("fig7_8_traces", "Fig. 8", fig8_plateau_min_power),
    "fig8_c3_binds": ("fig7_8_traces", "Fig. 8", fig8_c3_binds),
    "fig8_pmax_marginal": ("fig7_8_traces", "Fig. 8", fig8_pmax_marginal),
    "fig8_ordered_shifts": ("fig7_8_traces", "Fig. 8", fig8_ordered_shifts),
    "fig8_lower_pmax_less_margin": ("fig7_8_traces", "Fig. 8", fig8_lower_pmax_less_margin),
    "fig9_bistatic_flat": ("fig9_single_haps", "Fig. 9(a)", fig9_bistatic_flat),
    "fig9_single_degrades_then_infeasible": ("fig9_single_haps", "Fig. 9(a)", fig9_single_degrades_then_infeasible),
    "fig9_less_sensitive": ("fig9_single_haps", "Fig. 9(a)", fig9_less_sensitive),
    "fig9_single_floor_crosses": ("fig9_single_haps", "Fig. 9(b)", fig9_single_floor_crosses),
    "fig9_single_floor_rises": ("fig9_single_haps", "Fig. 9(b)", fig9_single_floor_rises),
    "fig9_bistatic_floor_far_below": ("fig9_single_haps", "Fig. 9(b)", fig9_bistatic_floor_far_below),
    "fig9_wider_feasible_region": ("fig9_single_haps", "Fig. 9(a)", fig9_wider_feasible_region),
    "conclusion_monotone_decrease": ("fig9_single_haps", "Fig. 9(a)", conclusion_monotone_decrease),
}


#: the tables some claim is judged on, in the order of the claims
CLAIM_TABLES = tuple(dict.fromkeys(table for table, _, _ in CHECKS.values()))

#: explanatory claim -> the claim stating the phenomenon it explains. An explanation ("this saturation effect is
#: attributed to C9", "this indicates that ... the transmit power is mainly governed by C4") is judged only where
#: its phenomenon is reproduced; elsewhere it is ``not testable`` and counts in neither direction.
DEPENDS_ON: dict[str, str] = {
    "fig5_saturation_from_c9": "fig5_rises_then_saturates",  # l. 1095: "This saturation effect is attributed to C9"
    "fig7_c4_governs": "fig7_hugs_cap",  # l. 1121: "This indicates that at lower maximum power levels ..."
    "fig8_plateau_min_power": "fig8_declines_then_stabilizes",  # l. 1136: "This convergence indicates that ..."
    "fig8_c3_binds": "fig8_declines_then_stabilizes",  # l. 1136: the same sentence
}


def judged_together(claim_ids) -> list[str]:
    """``claim_ids`` with the phenomena their explanations depend on (:data:`DEPENDS_ON`), in registry order."""
    want = set(claim_ids) | {DEPENDS_ON[c] for c in claim_ids if c in DEPENDS_ON}
    return [c for c in CHECKS if c in want]


def _with_dependency(claim: Claim, phenomenon: Claim) -> Claim:
    """An explanatory ``claim`` as judged: itself where its ``phenomenon`` is reproduced, else not testable (its
    own test's evidence kept beside the reason)."""
    claim = replace(claim, depends_on=phenomenon.claim_id)
    if phenomenon.verdict == REPRODUCED or claim.verdict == NOT_TESTABLE:
        return claim
    return replace(claim, verdict=NOT_TESTABLE, margin=float("nan"),
                   evidence=f"not testable: it explains {phenomenon.claim_id}, which is {phenomenon.verdict} here "
                            f"(its own test: {claim.verdict}; {claim.evidence})")


def judge(tables: Mapping[str, pd.DataFrame], claim_ids=None) -> dict[str, Claim]:
    """The claims ``claim_ids`` (default: all) judged on ``tables`` (name → DataFrame), each explanation only where
    its phenomenon holds; a missing table makes its claims not testable."""
    ids = list(CHECKS) if claim_ids is None else list(claim_ids)
    out: dict[str, Claim] = {}
    for cid in judged_together(ids):
        table, label, fn = CHECKS[cid]
        if table not in tables:
            claim = Claim(cid, label, cid, f"not testable: table {table} missing", "", NOT_TESTABLE)
        else:
            claim = fn(tables[table])
            if claim.figure != label or claim.claim_id != cid:
                raise AssertionError(f"claim {cid}: check returned id {claim.claim_id!r} / figure {claim.figure!r}")
        out[cid] = claim
    for cid, phenomenon in DEPENDS_ON.items():
        if cid in out:
            out[cid] = _with_dependency(out[cid], out[phenomenon])
    return {c: out[c] for c in ids}


def evaluate(tables: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """Every claim on the given tables (name → DataFrame), one row each with its quote, kind and the claim it
    depends on (:func:`judge`)."""
    rows = [replace(c, quote=quote_text(cid), kind=kind_of(cid),
                    reading="; a failure means: ".join(READINGS[cid]) if cid in READINGS else "")
            for cid, c in judge(tables).items()]
    return pd.DataFrame([asdict(r) for r in rows])


def verdict_columns(claims: pd.DataFrame | None) -> dict[str, object]:
    """``verdict_<claim>`` and ``margin_<claim>`` of every claim of :func:`evaluate`'s ``claims``, for one row
    of a table of candidates or points; ``None`` (the runs could not be solved) gives 'error' and no margin."""
    if claims is None:
        claims = pd.DataFrame({"claim_id": list(CHECKS), "verdict": "error", "margin": float("nan")})
    out: dict[str, object] = {}
    for c in claims.itertuples():
        out[f"verdict_{c.claim_id}"] = c.verdict
        out[f"margin_{c.claim_id}"] = float(c.margin)
    return out
