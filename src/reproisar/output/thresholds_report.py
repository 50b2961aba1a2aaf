"""The REPRODUCTION.md section of what each claim needs in the quantity that decides it
(:mod:`reproisar.study.thresholds`), every number from each set's ``thresholds.csv``."""

from __future__ import annotations

import pandas as pd

from .markdown import md_table


def _v(x: float, unit: str) -> str:
    return f"{x:.2f}" + ("" if unit == "1" else f" {unit}")


def thresholds_markdown(by_set: dict[str, pd.DataFrame]) -> list[str]:
    """For each set and each claim it does not reproduce that one coordinate decides: the threshold found by
    bisection, the range of that coordinate the box reaches from the set (its extremes named) and, for the user
    SNR, the set's value under the paper's free-space model."""
    from ..study.thresholds import COORDINATES, RESOLUTION_DB

    out = ["## What each claim not reproduced needs, in the quantity that decides it", "",
           "For each claim a set does not reproduce whose kind names one deciding quantity, the claim is judged "
           "along a path through the box that moves only that quantity, from the set to the box's end in the "
           "direction the claim needs (`reproisar.study.thresholds`): "
           + "; ".join(f"**{c.label}** [{c.unit}] moved by {', '.join(f'`{d}`' for d in c.dims)}"
                       for c in COORDINATES.values())
           + f". Where it holds at the box's end, a bisection finds the boundary to {RESOLUTION_DB:g} dB of the "
           "quantity (a boundary between a failing and a holding point of the path; the verdict need not be "
           "monotone along it); where it does not, the box does not reach it along that quantity. Every point is a "
           "scenario of the box (no `allow_unphysical`). The box's range is over every corner of the box's "
           "dimensions that move the quantity, the set's other values held.", ""]
    for s, t in by_set.items():
        if t is None:
            continue
        out += [f"### {s}", ""]
        if t.empty:
            out += ["No claim this set does not reproduce has a single deciding quantity.", ""]
            continue
        rows = []
        for r in t[t.coordinate.fillna("") != ""].itertuples():
            if pd.isna(r.threshold):
                need = r.finding
            else:
                side = "≤" if r.direction == "lower" else "≥"
                need = f"needs {r.label} {side} {_v(r.threshold, r.unit)} (bisection to {r.resolution_db:.2f} dB)"
            free = "" if pd.isna(r.free_space_value) else f"; {_v(r.free_space_value, r.unit)} in free space"
            rows.append({"claim": r.claim_id, "at the set": r.verdict_at_set, "what it needs": need,
                         "the set": _v(r.set_value, r.unit) + free,
                         "the box reaches": f"{_v(r.box_min, r.unit)} ({r.box_min_corner}) to "
                                            f"{_v(r.box_max, r.unit)} ({r.box_max_corner})",
                         "evaluations": int(r.evaluations)})
        out += [md_table(pd.DataFrame(rows)), ""] if rows else []
        other = t[t.coordinate.fillna("") == ""]
        if len(other):
            out += ["The claims it does not reproduce that no single quantity decides:", ""]
            out += [f"- `{r.claim_id}` ({r.verdict_at_set}): {r.finding}." for r in other.itertuples()]
            out.append("")
    return out
