"""The fading study of one scenario set as a workflow job (:mod:`reproisar.studies.channel.fading_compute`): the
set's default run and
its Fig. 5–6 sweep runs in (verified), one row per design and the default run's K sweep out."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Mapping, Sequence

import pandas as pd

from ...output import io
from .fading_compute import fading_tables
from .fading_settings import FadingSettings


def read_designs(run_dirs: Sequence, study: str) -> dict:
    """The runs in ``run_dirs``, each read back verified (run id → record); a damaged one ends the job with one line
    naming ``study`` and the file."""
    records = {}
    for d in map(Path, run_dirs):
        try:
            rec = io.read_run(d)
        except io.RunOutputError as exc:
            raise SystemExit(f"{study}: {exc}") from None
        records[rec.run_id] = rec
    return records


def make_fading(run_dirs: Sequence, tables_of: Mapping[str, str], settings: Mapping[str, Any] | None, out_csv,
                sweep_csv, log_path) -> pd.DataFrame:
    """The fading tables of the runs in ``run_dirs`` (each verified; ``tables_of``: run id → its figure table),
    written to ``out_csv`` (one row per design) and ``sweep_csv`` (the default run's K sweep); the cost is a line of
    ``log_path``."""
    t = time.process_time()
    records = read_designs(run_dirs, "fading")
    rows, sweep = fading_tables(records, tables_of, "default", FadingSettings.from_mapping(settings))
    with open(log_path, "w") as log:
        print(f"{len(rows)} designs and {len(sweep)} K values in {time.process_time() - t:.1f} CPU-s", file=log)
    io.write_table(sweep, sweep_csv)
    return io.write_table(rows, out_csv)
