"""The numbers of the report's page on what each claim needs in the quantity that decides it
(:mod:`reproisar.studies.thresholds.compute`), every number from each set's ``thresholds.csv``."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...output.markdown import md_table
from ...output.pages import page


def _v(x: float, unit: str) -> str:
    return f"{x:.2f}" + ("" if unit == "1" else f" {unit}")


@page("thresholds", "What each claim not reproduced needs, in the quantity that decides it", 50,
      reads={"thresholds": "{thresholds}.csv"})
def thresholds_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """For each set and each claim it does not reproduce that one coordinate decides: the threshold found by
    bisection, the range of that coordinate the box reaches from the set (its extremes named) and, for the user
    SNR, the set's value under the paper's free-space model; the other claims it does not reproduce with what
    decides them."""
    from .compute import COORDINATES, RESOLUTION_DB

    sets = []
    for s, path in zip(params["sets"], inputs["thresholds"]):
        t = io.read_table(path)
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
        other = t[t.coordinate.fillna("") == ""]
        sets.append({"name": s, "empty": t.empty, "table": md_table(pd.DataFrame(rows)) if rows else "",
                     "other": [(r.claim_id, r.verdict_at_set, r.finding) for r in other.itertuples()]})
    return {"coordinates": [(c.label, c.unit, ", ".join(f"`{d}`" for d in c.dims)) for c in COORDINATES.values()],
            "resolution_db": f"{RESOLUTION_DB:g}", "sets": sets}
