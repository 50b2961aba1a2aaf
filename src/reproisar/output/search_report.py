"""CALIBRATION.md: the calibration search's candidates, the best beside the link-budget set, which claims hold
together and what each claim the best does not reproduce would need (from the saved candidates only)."""

from __future__ import annotations

import pandas as pd

from ..study.calibration import compatibility as claim_compatibility
from ..study.certify import TARGET_GAP_REL
from .markdown import md_table


def calibration_markdown(candidates: pd.DataFrame, compatibility: pd.DataFrame, dims, top: list[str],
                         claim_ids: list[str], required: pd.DataFrame | None = None,
                         robust: dict | None = None, pruning: pd.DataFrame | None = None) -> str:
    """CALIBRATION.md: the search, the best candidate beside the link-budget set, which claims hold together."""
    ranked = candidates.sort_values(["reproduced", "margin_score", "departure"], ascending=[False, False, True])
    best, base = ranked.iloc[0], candidates.iloc[0]
    ok = pd.DataFrame({c: candidates[f"verdict_{c}"] == "reproduced" for c in claim_ids})
    most, _, never = claim_compatibility(candidates)
    gens = candidates.stage.nunique()
    out = ["# Calibration: the physical assumptions under which the paper's figures reappear", "",
           "Written by `snakemake -c2 calibrate` from `results/calibration/candidates.csv`; do not edit.", "",
           f"{len(candidates)} candidates in {gens} generations of differential evolution (scipy, seeded; candidate "
           "0 is the link-budget set itself), each judged on the audited criteria of REPRODUCTION.md, which the "
           "search never changes, and each physically consistent (free-space ρ0, thermal noise k T0 B F_u, one "
           "bandwidth B, the user at the HAPs beam centre, any extra loss inside the ITU-R attenuation budget; "
           "see docs/calibration.md). Ranked by claims reproduced, then the sum of the claims' margins past "
           "their thresholds (each clipped to ±1), then the departure from the link-budget set (mean distance "
           "in the unit cube). Every statement below holds within these evaluations, not as a proof.", "",
           f"**Best: candidate {int(best.candidate)}, {int(best.reproduced)} of {len(claim_ids)} claims reproduced** "
           f"(the link-budget set: {int(base.reproduced)}). The most claims any candidate reproduced at once: "
           f"{most}.", "",
           f"Optimality: at every solved point of Figs. 5 and 6 the best candidate's AO is within "
           f"{best.max_gap_to_bound_rel:.2%} of the reachable upper bound (`reproisar.solve.bounds`; the link-budget "
           f"set: {base.max_gap_to_bound_rel:.3%}). That is the search's measure; the certified gaps with the "
           "convex-relaxation bound and the linearized-heading AO, against the target of "
           f"{TARGET_GAP_REL:.1%}, are in REPRODUCTION.md (built by `snakemake -c2`).", "",
           *([f"Robustness: {robust['keep_every_verdict']} of {robust['neighbours']} seeded neighbours of the best "
              f"(a cube of half-width {robust['radius']:g} in the unit cube of the search space) keep every one of "
              f"its verdicts; {robust['same_count']} reproduce as many claims.", ""]
             if robust and robust.get("neighbours") else []),
           "![calibration](figures/calibration/map.png)", "",
           "## The search space and the best candidate", ""]
    out.append(md_table(pd.DataFrame([{"assumption": d.name, "range": f"{d.lo:g}..{d.hi:g} ({d.scale})",
                                        "link-budget value": f"{base[d.name]:.4g}", "best": f"{best[d.name]:.4g}",
                                        "reason for the range": d.reason} for d in dims])))
    out += ["", f"The two most influential (largest change of the mean claims reproduced across their quartiles): "
            f"{top[0]}, {top[1]}.", ""]
    if pruning is not None and len(pruning):
        kept = pruning[~pruning.reset.astype(bool)]
        out += ["## Departures that change no verdict are dropped", "",
                "Each departure of the best was reset in turn to its link-budget value (the smallest departure in "
                "the unit cube first, with the resets kept so far) and the candidate judged again; the reset was "
                "kept when no verdict changed (`results/calibration/pruning.csv`). The `physical` set departs "
                f"only in the {len(kept)} dimensions left: {', '.join(kept.dimension) or 'none'}.", ""]
        out.append(md_table(pd.DataFrame([{
            "step": int(r.step), "reset": r.dimension, "best → link-budget value":
                f"{r.best_value:.4g} → {r.link_budget_value:.4g}",
            "verdicts that changed": r.verdicts_changed if isinstance(r.verdicts_changed, str) and r.verdicts_changed
            else "none: reset kept", "claims reproduced": int(r.reproduced)} for r in pruning.itertuples()])))
        out.append("")
    out += ["## Verdicts side by side", ""]
    out.append(md_table(pd.DataFrame([{"claim": c, "link-budget set": base[f"verdict_{c}"],
                                        "margin": f"{base[f'margin_{c}']:+.3g}", "best candidate": best[f"verdict_{c}"],
                                        "margin ": f"{best[f'margin_{c}']:+.3g}",
                                        "share of candidates": f"{ok[c].mean():.0%}"} for c in claim_ids])))
    out += ["", "## Which claims hold together", "",
            "Share of candidates in which both claims of a pair are reproduced "
            "(`results/calibration/compatibility.csv` has the full matrix). Pairs that held together in none of "
            f"the {len(candidates)} candidates (a finding of this sample, not a proof):", ""]
    out += [f"- {a} and {b}" for a, b in never] or ["- none: every pair holds together in some candidate"]
    if required is not None and len(required):
        out += ["", "## What each claim the best does not reproduce would need", "",
                "The nearest candidate (unit-cube distance) in which the claim holds, the assumptions that change "
                "most on the way there, and the user SNR at P_max (the one number the link parameters collapse "
                "into) at both ends: the smallest departure the search found, within its evaluations.", "",
                required_markdown(required)]
    return "\n".join(out) + "\n"


def required_markdown(required: pd.DataFrame) -> str:
    """The required departures (:func:`reproisar.study.calibration.required_departures`) as a table."""
    def snr(x):
        return "-" if x is None or pd.isna(x) else f"{x:.1f}"

    return md_table(pd.DataFrame([{
        "claim": r.claim_id, "holds in": f"{int(r.holds_in)} candidates",
        "nearest holding candidate": "-" if pd.isna(r.nearest_candidate) else int(r.nearest_candidate),
        "distance": "-" if pd.isna(r.distance) else f"{r.distance:.2f}", "largest changes (best → there)": r.changes,
        "user SNR at P_max [dB] (best → there)": f"{snr(r.user_snr_best_db)} → {snr(r.user_snr_there_db)}"}
        for r in required.itertuples()]))
