"""The figure tables as workflow jobs: per scenario set, every run verified, then every table built; once for
all sets, the scale-free single-HAPs drop table."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from ..output import io
from ..study import config as C
from ..study.single_haps import drop_table
from ..study.tables import TABLES, build_tables
from .verify import check_outputs, run_status_report


def make_tables(cfg: Mapping[str, Any], run_root, table_dir, check_txt, recordings: Mapping[str, Any] | None = None
                ) -> dict[str, pd.DataFrame]:
    """Verify every run the tables need (files and recordings), then build and write every figure table.

    Raises ``SystemExit`` naming each problem if any run is missing, partial, edited or unexplained:
    no table is ever built from a partial run. ``check_txt`` gets one status line per run.
    """
    ids = sorted({r for t in TABLES.values() for r in t.run_ids(cfg)})
    dirs = [Path(run_root) / r for r in ids]
    problems = check_outputs(dirs, recordings)
    if problems:
        raise SystemExit("run check failed:\n" + "\n".join(problems))
    runs = {r: io.read_run(d) for r, d in zip(ids, dirs)}
    tables = build_tables(C.base_scenario(cfg), cfg, runs)
    for name, df in tables.items():
        io.write_table(df, Path(table_dir) / f"{name}.csv")
    Path(check_txt).write_text(run_status_report(dirs))
    return tables


def make_single_haps_drop(out_csv) -> pd.DataFrame:
    """The largest single-HAPs rate drop before infeasibility per (κ = P_max T / E^s, spread of d_H,n)
    (:func:`reproisar.study.single_haps.drop_table`): scale-free and free of runs, so one table for every set."""
    return io.write_table(drop_table(), out_csv)
