"""Judge every claim for one configuration in one process: its runs, its tables and its claims, no files.

The sensitivity study and the pipeline benchmark's in-process floor use this; the workflow reaches the
same verdicts through files (:mod:`reproisar.jobs`).
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import pandas as pd

from .claims import CLAIM_TABLES, evaluate
from .config import base_scenario
from .solving import solve_runs
from .tables import TABLES, build_tables


def claim_runs(cfg: Mapping[str, Any]) -> list[str]:
    """The run ids the claims need."""
    return sorted({r for n in CLAIM_TABLES for r in TABLES[n].run_ids(cfg)})


def claim_tables(cfg: Mapping[str, Any], progress: Callable[[str], None] | None = None
                 ) -> dict[str, pd.DataFrame]:
    """The claims' tables of configuration ``cfg`` (already validated), all computed in this process."""
    runs = solve_runs(cfg, claim_runs(cfg), progress)
    return build_tables(base_scenario(cfg), cfg, runs, CLAIM_TABLES)


def judge(cfg: Mapping[str, Any], progress: Callable[[str], None] | None = None
          ) -> tuple[pd.DataFrame, dict[str, pd.DataFrame]]:
    """(claims, tables) of configuration ``cfg`` (already validated), all computed in this process."""
    tables = claim_tables(cfg, progress)
    return evaluate(tables), tables
