"""The paper's future-work sentences judged as a workflow job (:mod:`reproisar.study.claims.future_work`): one
scenario set's study tables in (each verified as it is read), one row per claim out."""

from __future__ import annotations

from typing import Mapping, Sequence

import pandas as pd

from ..output import io
from ..study.claims import evaluate_future_work


def make_future_work(tables: Mapping[str, str], claim_ids: Sequence[str], out_csv, scenario_set: str) -> pd.DataFrame:
    """The future-work claims ``claim_ids`` of set ``scenario_set`` judged on its study tables (``tables``: table
    name → path), written to ``out_csv`` with a ``scenario_set`` column."""
    try:
        read = {name: io.read_table(path) for name, path in tables.items()}
    except io.RunOutputError as exc:  # a missing or damaged table (the guard names it too)
        raise SystemExit(f"future-work claims of {scenario_set}: {exc}") from None
    df = evaluate_future_work(read, claim_ids)
    df.insert(0, "scenario_set", scenario_set)
    return io.write_table(df, out_csv)
