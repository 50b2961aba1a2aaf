"""The verdicts counted by kind, the kinds with their derivations, and the single-HAPs derivation (markdown)."""

from __future__ import annotations

import pandas as pd

from ..study.kinds import DISCRIMINATING, KINDS, STRUCTURAL, UNCLASSIFIED, UNREACHABLE


def headline(claims: pd.DataFrame) -> str:
    """"k of m discriminating claims reproduced; s structural claims hold, as the model guarantees; ..."."""
    ok = claims.verdict == "reproduced"
    kind = claims.kind if "kind" in claims else pd.Series(UNCLASSIFIED, index=claims.index)
    n = {k: int((kind == k).sum()) for k in (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)}
    r = {k: int((ok & (kind == k)).sum()) for k in n}
    parts = [f"**{r[DISCRIMINATING]} of {n[DISCRIMINATING]} discriminating claims reproduced**",
             f"{r[STRUCTURAL]} of {n[STRUCTURAL]} structural claims hold, as the model guarantees"]
    if n[UNREACHABLE]:
        parts.append(f"{n[UNREACHABLE] - r[UNREACHABLE]} of {n[UNREACHABLE]} unreachable claims fail, as the model "
                     "as printed guarantees")
    if n[UNCLASSIFIED]:
        parts.append(f"{r[UNCLASSIFIED]} of {n[UNCLASSIFIED]} unclassified claims reproduced")
    nt = int((claims.verdict == "not testable").sum())
    return "; ".join(parts) + (f"; {nt} not testable" if nt else "") + f" ({len(claims)} claims in all)."


def kinds_markdown(claims: pd.DataFrame, demonstrations: dict) -> list[str]:
    """Every claim's kind with its derivation, or its demonstration scenarios."""
    rows = []
    for c in claims.itertuples():
        k = KINDS.get(c.claim_id)
        demo = demonstrations.get(c.claim_id)
        shown = "" if not demo else "holds: " + _over(demo["holds"]) + "; fails: " + _over(demo["fails"])
        rows.append({"claim": c.claim_id, "kind": k.kind if k else UNCLASSIFIED, "verdict here": c.verdict,
                     "why (derivation, or what decides it)": k.reason if k else "no derivation and no saved "
                     "demonstration: a finding", "demonstration scenarios (overrides)": shown})
    return ["## What kind of evidence each claim is", "",
            "A claim the model guarantees is not a reproduction. **structural**: the model (or the AO's safeguard) "
            "guarantees it wherever the runs are feasible, with the derivation; **unreachable**: the model as "
            "printed guarantees it fails; **discriminating**: the model can get it either way, shown by two saved "
            "scenarios inside the documented ranges, one where it holds and one where it fails "
            "(`reproisar.study.demonstrations`). `tests/test_kinds.py` checks the structural and unreachable claims "
            "on a seeded random sample of feasible scenarios and judges every demonstration.", "",
            _table(pd.DataFrame(rows)), ""]


def _over(o: dict) -> str:
    return ", ".join(f"{k}={v:g}" for k, v in o.items()) or "the link-budget defaults"


def _table(df: pd.DataFrame) -> str:
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(str(r[c]).replace("|", "\\|").replace("\n", " ") for c in cols) + " |")
    return "\n".join(lines)
