"""The numbers of the report's page on whether each set's verdicts rest on the AO's start
(:mod:`reproisar.study.start_control`), every number from each set's ``start_control.csv``."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from .. import io
from ..markdown import md_table
from . import page


def start_offsets(table: pd.DataFrame) -> list[int]:
    """The starts of a start-control table [deg], from its columns ``verdict_start_<offset>deg`` (the table's,
    so that no solver module is imported here)."""
    return [int(c[len("verdict_start_"):-len("deg")]) for c in table.columns if c.startswith("verdict_start_")]


def _m(x) -> str:
    return "" if pd.isna(x) else f"{x:.3g}"


@page("start_control", "Do the verdicts rest on the AO's start? Every claim judged from two other starts", 55,
      reads={"start": "results/{scenario_set}/start_control.csv"})
def start_control_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Per set: how many verdicts differ from another start (of all, and of each kind), and one row per claim
    whose verdict differs, with its margin from each start."""
    sets, offsets = [], []
    for name, path in zip(params["sets"], inputs["start"]):
        t = io.read_table(path)
        offsets = start_offsets(t)
        moved = t[t.rests_on_start.astype(bool)]
        rows = [{"claim": f"`{r.claim_id}`", "kind": r.kind, "documented start": f"{r.verdict} ({_m(r.margin)})",
                 **{f"turned {o}°": f"{getattr(r, f'verdict_start_{o}deg')} ({_m(getattr(r, f'margin_start_{o}deg'))})"
                    for o in offsets}} for r in moved.itertuples()]
        by_kind = [(k, int(g.rests_on_start.astype(bool).sum()), len(g)) for k, g in t.groupby("kind", sort=True)]
        sets.append({"name": name, "moved": len(moved), "total": len(t), "by_kind": by_kind,
                     "table": md_table(pd.DataFrame(rows)) if rows else ""})
    return {"offsets": offsets, "sets": sets}
