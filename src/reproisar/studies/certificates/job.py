"""Certified optimality gaps at the sweep points of Figs. 5–6 of one scenario set, as a workflow job."""

from __future__ import annotations

from typing import Any, Mapping, TextIO

import pandas as pd

from ...output import io
from ...study import config as C
from .compute import certificate, certified_points


def certify_set(cfg: Mapping[str, Any], runs_root: str, out_csv, log: TextIO | None = None) -> pd.DataFrame:
    """One row per sweep point of :data:`~reproisar.studies.certificates.compute.CERTIFIED_TABLES`: the figure run's AO
    (read from its verified run folder), the linearized-heading AO, both upper bounds and the certified gap."""
    rows = []
    points = certified_points(cfg)
    for i, (table, rid) in enumerate(points, 1):
        summary = io.verify_run(f"{runs_root}/{rid}")
        row = certificate(C.scenario_for(cfg, rid), summary["status"], summary.get("sum_rate_bps"),
                          C.ao_options(cfg))
        rows.append({"table": table, "run_id": rid, **row})
        if log is not None:
            gap = row["certified_gap_rel"]
            print(f"[{i}/{len(points)}] {rid}: certified gap "
                  + (f"{gap:.3%} ({row['tighter_bound']} bound)" if gap is not None else row["note"]),
                  file=log, flush=True)
    return io.write_table(pd.DataFrame(rows), out_csv)
