"""Solve runs of a configuration in this process, as records and tables (no files): the loop the in-process
judges share (:mod:`reproisar.study.judge`, :mod:`reproisar.studies.thresholds.compute`,
:mod:`reproisar.study.demonstrations`)."""

from __future__ import annotations

from typing import Any, Callable, Mapping, Sequence

import pandas as pd

from ..solve.ao import run_ao
from .config import ao_options, base_scenario, scenario_for
from .record import RunRecord
from .run_extras import record_of
from .tables import TABLES, build_tables


def solve_runs(cfg: Mapping[str, Any], run_ids, progress: Callable[[str], None] | None = None,
               variants: bool = True) -> dict[str, RunRecord]:
    """Every run of ``run_ids`` solved in this process, as records (with the per-run extras; the AO variants of
    :data:`reproisar.study.run_extras.VARIANT_RUN` only with ``variants``: Fig. 3 alone reads them)."""
    opts = ao_options(cfg)
    out = {}
    for rid in run_ids:
        out[rid] = record_of(run_ao(scenario_for(cfg, rid), opts), rid, variants=variants)
        if progress is not None:
            progress(rid)
    return out


def table_runs(cfg: Mapping[str, Any], table_names: Sequence[str]) -> list[str]:
    """The run ids the tables ``table_names`` of ``cfg`` are built from, each once."""
    return sorted({r for n in table_names for r in TABLES[n].run_ids(cfg)})


def solve_tables(cfg: Mapping[str, Any], table_names: Sequence[str],
                 progress: Callable[[str], None] | None = None) -> dict[str, pd.DataFrame]:
    """The tables ``table_names`` of ``cfg`` (already validated), only the runs they need solved, in this
    process (the AO variants only for a table that reads them, ``TableSpec.reads_variants``)."""
    variants = any(TABLES[n].reads_variants for n in table_names)
    runs = solve_runs(cfg, table_runs(cfg, table_names), progress, variants=variants)
    return build_tables(base_scenario(cfg), cfg, runs, list(table_names))
