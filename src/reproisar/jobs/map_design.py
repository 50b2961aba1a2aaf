"""The claim map's design as workflow jobs: one batch of the seeded design judged per job (its own module, so
that editing the refinement, the summary or the figures never makes the design's batches out of date)."""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import pandas as pd

from ..output import io
from ..study import maps as M

U_COLS = tuple(f"u_{n}" for n in M.NAMES)


def map_config(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """The map jobs' config (the rules' one param: scenario, grids, AO options, box, map), validated."""
    from ..study.config import validate_config

    return validate_config(dict(cfg), "the map's config")


def in_rounds(cfg: Mapping[str, Any], files: Sequence, rounds: int | None = None) -> list[list]:
    """A stage's flat list of job files split into its rounds, ``maps.jobs`` files each (the rules list them
    round by round, job by job); ``rounds``: the first that many rounds, else all the list holds."""
    jobs = int(cfg["maps"]["jobs"])
    n = len(files) // jobs if rounds is None else rounds
    return [list(files[k * jobs:(k + 1) * jobs]) for k in range(n)]


def _judge(cfg, stage: str, points, out_csv, log_path, centres=None) -> pd.DataFrame:
    """Judge ``points`` ((index, unit-cube point) pairs), one log line each; write them with their stage."""
    rows = []
    with open(log_path, "w") as log:
        print(f"{stage}: {len(points)} points", file=log, flush=True)
        for k, (index, u) in enumerate(points):
            row = M.judge_point(cfg, index, u)
            rows.append({"stage": stage, **({"centre": centres[k]} if centres is not None else {}), **row})
            print(f"point {row['point']}: {row['reproduced']} claims hold, {row['cpu_s']:.1f} CPU-s"
                  + (f"; error: {row['error']}" if row["error"] else ""), file=log, flush=True)
    cols = ["stage", *(["centre"] if centres is not None else []), "point", *U_COLS, "error"]
    return io.write_table(pd.DataFrame(rows) if rows else pd.DataFrame(columns=cols), out_csv)


def run_batch(cfg: Mapping[str, Any], batch: int, out_csv, log_path) -> pd.DataFrame:
    """Batch ``batch`` of the map's design judged, written to ``out_csv``."""
    first, pts = M.batch_points(cfg["maps"], batch)
    return _judge(cfg, "design", [(first + k, u) for k, u in enumerate(pts)], out_csv, log_path)


def _read_all(csvs: Sequence) -> pd.DataFrame:
    frames = [io.read_table(p) for p in csvs]
    frames = [f for f in frames if len(f)]
    return pd.concat(frames, ignore_index=True).sort_values("point").reset_index(drop=True) if frames else \
        pd.DataFrame(columns=["point"])


def _design(cfg, batch_csvs) -> pd.DataFrame:
    design = _read_all(batch_csvs)
    expected = list(range(int(cfg["maps"]["points"])))
    if design.point.tolist() != expected:
        missing = sorted(set(expected) - set(design.point))[:5]
        raise ValueError(f"the map's batches hold {len(design)} points, expected {len(expected)} once each "
                         f"(missing e.g. {missing}): rerun the batches")
    return design
