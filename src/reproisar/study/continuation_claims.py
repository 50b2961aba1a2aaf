"""Every claim judged at each point of the continuation along the user SNR (:mod:`reproisar.study.continuation`),
and what each claim a set does not reproduce would need, read off the walk. No files."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from .claims import CHECKS, REPRODUCED, evaluate, verdict_columns


def judge_point(point: Mapping[str, Any], tables: Mapping[str, pd.DataFrame] | None) -> dict[str, Any]:
    """Every claim judged on one point's tables (:func:`solve_point`): the point with a verdict and a margin
    per claim ('error' where its runs could not be solved)."""
    return {**point, **verdict_columns(None if tables is None else evaluate(tables))}


def needs(walk: pd.DataFrame) -> pd.DataFrame:
    """For each claim not reproduced at the walk's first point (the set itself): the first extra loss at which
    it holds, the user SNR at P_max there and how far beyond the attenuation budget that is, and at how many
    points of the walk it holds; or that it holds nowhere on the walk."""
    walk = walk.sort_values("step", ignore_index=True)
    first = walk.iloc[0]
    rows = []
    for cid in CHECKS:
        if first[f"verdict_{cid}"] == REPRODUCED:
            continue
        ok = walk[walk[f"verdict_{cid}"] == REPRODUCED]
        there = ok.iloc[0] if len(ok) else None
        rows.append({"claim_id": cid, "verdict_at_set": first[f"verdict_{cid}"], "holds_at_points": len(ok),
                     "points": len(walk), "first_extra_loss_db": None if there is None else float(there.extra_loss_db),
                     "user_snr_at_pmax_db": None if there is None else float(there.user_snr_at_pmax_db),
                     "beyond_budget_db": None if there is None else float(there.beyond_budget_db),
                     "set_user_snr_db": float(first.user_snr_at_pmax_db),
                     "walk_db": f"{walk.extra_loss_db.min():g}..{walk.extra_loss_db.max():g}",
                     **{k: first.get(k) for k in BOX_COLUMNS}})
    return pd.DataFrame(rows, columns=["claim_id", "verdict_at_set", "holds_at_points", "points",
                                       "first_extra_loss_db", "user_snr_at_pmax_db", "beyond_budget_db",
                                       "set_user_snr_db", "walk_db", *BOX_COLUMNS])


#: what every point carries of the box (:func:`reproisar.study.continuation.box_user_snr_range_db`)
BOX_COLUMNS = ("box_min_user_snr_db", "box_weakest_corner", "box_max_user_snr_db", "box_strongest_corner",
               "free_space_user_snr_db")
