"""Judge every claim for one configuration in one process: its runs, its tables and its claims, no files.

The sensitivity study and the pipeline benchmark's in-process floor use this; the workflow reaches the
same verdicts through files (:mod:`reproisar.jobs`).
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import pandas as pd

from ..solve.ao import run_ao
from .claims import CLAIM_TABLES, evaluate
from .config import ao_options, base_scenario, scenario_for
from .record import RunRecord, record_of
from .tables import TABLES, build_tables


def claim_runs(cfg: Mapping[str, Any]) -> list[str]:
    """The run ids the claims need."""
    return sorted({r for n in CLAIM_TABLES for r in TABLES[n].run_ids(cfg)})


def solve_runs(cfg: Mapping[str, Any], run_ids, progress: Callable[[str], None] | None = None
               ) -> dict[str, RunRecord]:
    """Every run of ``run_ids`` solved in this process, as records (with the per-run extras)."""
    opts = ao_options(cfg)
    out = {}
    for rid in run_ids:
        out[rid] = record_of(run_ao(scenario_for(cfg, rid), opts), rid)
        if progress is not None:
            progress(rid)
    return out


def judge(cfg: Mapping[str, Any], progress: Callable[[str], None] | None = None
          ) -> tuple[pd.DataFrame, dict[str, pd.DataFrame]]:
    """(claims, tables) of configuration ``cfg`` (already validated), all computed in this process."""
    runs = solve_runs(cfg, claim_runs(cfg), progress)
    base = base_scenario(cfg)
    tables = build_tables(base, cfg, runs, CLAIM_TABLES)
    return evaluate(tables), tables
