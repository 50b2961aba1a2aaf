"""Judge every claim for one configuration in one process: its runs, its tables and its claims, no files.

The sensitivity study and the pipeline benchmark's in-process floor use this; the workflow reaches the
same verdicts through files (:mod:`reproisar.jobs`).
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import pandas as pd

from .claims import CLAIM_TABLES, evaluate
from .solving import solve_tables


def claim_tables(cfg: Mapping[str, Any], progress: Callable[[str], None] | None = None
                 ) -> dict[str, pd.DataFrame]:
    """The claims' tables of configuration ``cfg`` (already validated), all computed in this process."""
    return solve_tables(cfg, CLAIM_TABLES, progress)


def judge(cfg: Mapping[str, Any], progress: Callable[[str], None] | None = None
          ) -> tuple[pd.DataFrame, dict[str, pd.DataFrame]]:
    """(claims, tables) of configuration ``cfg`` (already validated), all computed in this process."""
    tables = claim_tables(cfg, progress)
    return evaluate(tables), tables
