"""The continuation along the user SNR (reproisar.study.continuation) as workflow jobs: one job per point of
the walk solves the claims' tables there (this module, free of the criteria); one job per set judges every
point (:func:`reproisar.jobs.judging.make_continuation`), so that an edited criterion reruns the judging only."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from ..output import io
from ..study import continuation as Q


def make_point(cfg: Mapping[str, Any], step: int, table_names, point_json, table_csvs, log_path) -> dict[str, Any]:
    """The claims' tables ``table_names`` at point ``step`` of the set's walk (``table_csvs``: one path per
    table, in order) and the point itself (``point_json``). Judging them is
    :func:`reproisar.jobs.judging.make_continuation`."""
    point, tables = Q.solve_point(cfg, step, table_names)
    for name, path in zip(table_names, table_csvs):
        io.write_table(tables[name] if tables is not None else pd.DataFrame({"error": [point["error"]]}), path)
    Path(point_json).write_text(json.dumps(point, indent=1) + "\n")
    with open(log_path, "w") as log:
        print(f"extra loss {point['extra_loss_db']:g} dB ({point['beyond_budget_db']:g} dB beyond the budget), "
              f"user SNR at P_max {point['user_snr_at_pmax_db']:.1f} dB, {point['wall_s']:.1f} s"
              + (f"; {point['error']}" if point["error"] else ""), file=log)
    return point
