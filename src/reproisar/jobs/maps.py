"""The claim map as workflow jobs: one batch of the design judged per job, then the map's tables and figure
from every batch (each read back and verified first)."""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import pandas as pd

from ..output import io
from ..output.maps_figure import verdict_count
from ..study import maps as M
from ..study.kinds import DISCRIMINATING, KINDS


def map_config(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """The map jobs' config (the rule's one param: scenario, grids, AO options, box, map), validated."""
    from ..study.config import validate_config

    return validate_config(dict(cfg), "the map's config")


def run_batch(cfg: Mapping[str, Any], batch: int, out_csv, log_path) -> pd.DataFrame:
    """Batch ``batch`` of the map judged (one line per point in ``log_path``), written to ``out_csv``."""
    with open(log_path, "w") as log:
        def line(row):
            print(f"point {row['point']}: {row['reproduced']} claims hold, {row['cpu_s']:.1f} CPU-s"
                  + (f"; error: {row['error']}" if row["error"] else ""), file=log, flush=True)

        df = M.judge_batch(cfg, batch, progress=line)
    return io.write_table(df, out_csv)


def make_map(cfg: Mapping[str, Any], batch_csvs: Sequence, outputs: Mapping[str, Any]) -> pd.DataFrame:
    """The map's points (every batch, verified, each point once), each coordinate's range over the map, what
    each claim's region is, the points where most discriminating claims hold at once, every pair of them, and
    the verdict-count figure."""
    map_cfg = cfg["maps"]
    points = pd.concat([io.read_table(p) for p in batch_csvs], ignore_index=True)
    expected = set(range(int(map_cfg["points"])))
    got = points.point.tolist()
    if sorted(got) != sorted(expected):
        missing = sorted(expected - set(got))[:5]
        raise ValueError(f"the map's batches hold {len(got)} points, expected {len(expected)} once each "
                         f"(missing e.g. {missing}): rerun the batches")
    points = points.sort_values("point").reset_index(drop=True)
    disc = [c for c, k in KINDS.items() if k.kind == DISCRIMINATING]
    points["holding"] = sum(M.holds(points, c).astype(int) for c in disc)
    io.write_table(points, outputs["points"])
    io.write_table(M.coordinate_ranges(cfg), outputs["coordinates"])
    io.write_table(M.claim_regions(points, list(KINDS)), outputs["claims"])
    io.write_table(M.largest_sets(points, disc), outputs["largest"])
    io.write_table(M.pairs(points, disc), outputs["pairs"])
    verdict_count(points, len(disc), outputs["figure"])
    return points


def replay(saved_csv, again_csv, out_txt, log_path) -> None:
    """Compare the map's first batch judged again (``again_csv``, verified) with the committed one
    (``saved_csv``): write ``out_txt`` if they agree; otherwise exit 1 naming every difference."""
    saved, again = pd.read_csv(saved_csv), io.read_table(again_csv)
    found = M.replay_differences(saved, again)
    text = (f"the map's first batch ({len(saved)} points) reproduced: every verdict, error and number as "
            f"committed in {saved_csv}" if not found else
            f"the map's first batch differs from {saved_csv}:\n" + "\n".join(found))
    with open(log_path, "w") as log:
        print(text, file=log)
    if found:
        raise SystemExit(text)
    with open(out_txt, "w") as f:
        print(text, file=f)
