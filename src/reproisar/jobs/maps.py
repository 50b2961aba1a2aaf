"""The claim map's judging stages beyond the design as workflow jobs: the refinement rounds (:func:`run_refine`),
the robustness neighbours (:func:`run_robust`), then every point in one table (:func:`collect`). The design's
batches are :mod:`.map_design`'s; what the map says is :mod:`.map_summary`'s. Every table is read back and
verified before anything is built from it."""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import pandas as pd

from ..output import io
from ..study import map_centre as Z
from ..study import map_dependence as D
from ..study import map_refine as R
from .map_design import U_COLS, _design, _judge, _read_all


def run_refine(cfg: Mapping[str, Any], round_: int, job: int, batch_csvs, round_csvs: Sequence[Sequence],
               out_csv, log_path) -> pd.DataFrame:
    """Job ``job`` of refinement round ``round_``: the midpoints of its active pairs, from the design's batches and
    the jobs of every earlier round (``round_csvs[r]``: round r's jobs)."""
    design = _design(cfg, batch_csvs)
    rounds = [_read_all(r) for r in round_csvs[:round_]]
    pts = R.round_points(cfg["maps"], design, rounds, job)
    return _judge(cfg, f"refine_{round_}", pts, out_csv, log_path)


def run_robust(cfg: Mapping[str, Any], round_: int, job: int, batch_csvs, round_csvs, robust_csvs, out_csv,
               log_path) -> pd.DataFrame:
    """Job ``job`` of robustness round ``round_``: its share of that round's candidates' neighbours
    (``robust_csvs[r]``: the jobs of each earlier robustness round)."""
    placed = pd.concat([_design(cfg, batch_csvs), *[_read_all(r) for r in round_csvs]], ignore_index=True)
    cands = R.candidate_rounds(cfg["maps"], placed, [_read_all(r) for r in robust_csvs[:round_]])
    pts = R.neighbour_points(cfg["maps"], cands[cands["round"] == round_], job, round_)
    return _judge(cfg, f"robust_{round_}", [(i, u) for i, _, u in pts], out_csv, log_path,
                  centres=[c for _, c, _ in pts])


def run_dependence(cfg: Mapping[str, Any], job: int, batch_csvs, out_csv, log_path) -> pd.DataFrame:
    """Job ``job`` of the dependence stage: its share of the moves (move k in job k mod ``jobs``), each a design
    point with one held raw parameter moved and the coordinates held (:mod:`reproisar.study.map_dependence`)."""
    design = _design(cfg, batch_csvs).set_index("point")
    mine = [m for k, m in enumerate(D.moves(cfg["maps"], cfg["box"])) if k % int(cfg["maps"]["jobs"]) == job]
    rows = []
    with open(log_path, "w") as log:
        print(f"dependence: {len(mine)} moves", file=log, flush=True)
        for index, of_point, name, value in mine:
            u = design.loc[of_point, list(U_COLS)].to_numpy(float)
            row = D.judge_move(cfg, index, of_point, u, name, value)
            rows.append({"stage": "dependence", **row})
            print(f"point {index} (design point {of_point}, {name} = {value:g}): {row['reproduced']} claims hold, "
                  f"{row['cpu_s']:.1f} CPU-s" + (f"; error: {row['error']}" if row["error"] else ""), file=log,
                  flush=True)
    cols = ["stage", "point", *U_COLS, "error", "of_point", "moved", "moved_value"]
    return io.write_table(pd.DataFrame(rows) if rows else pd.DataFrame(columns=cols), out_csv)


def run_centre(cfg: Mapping[str, Any], job: int, batch_csvs, round_csvs, robust_csvs, out_csv,
               log_path) -> pd.DataFrame:
    """Job ``job`` of the centre stage: its share of the candidates' ensemble and round-off checks and of the
    held-back points' (:mod:`reproisar.study.map_centre`), one log line each."""
    placed = pd.concat([_design(cfg, batch_csvs), *[_read_all(r) for r in round_csvs]], ignore_index=True)
    cents = Z.centres(cfg["maps"], placed, [_read_all(r) for r in robust_csvs])
    mine = Z.job_tasks(cfg["maps"], cents, job)
    rows = []
    with open(log_path, "w") as log:
        print(f"centre: {len(mine)} tasks", file=log, flush=True)
        for index, centre, check, u in mine:
            row = Z.judge_task(cfg, index, centre, check, u)
            rows.append({"stage": "centre", **row})
            print(f"point {index} (centre {centre}, {check}): {row['cpu_s']:.1f} CPU-s"
                  + (f"; error: {row['error']}" if row["error"] else ""), file=log, flush=True)
    cols = ["stage", "point", *U_COLS, "error", "centre", "check"]
    return io.write_table(pd.DataFrame(rows) if rows else pd.DataFrame(columns=cols), out_csv)


def collect(cfg: Mapping[str, Any], batch_csvs, round_csvs, robust_csvs, dependence_csvs, centre_csvs,
            out_csv) -> pd.DataFrame:
    """Every point of the map (design, refinement rounds, robustness rounds, dependence, centre), each once, in
    index order (``round_csvs``, ``robust_csvs``: each round's jobs)."""
    dependence = _read_all(dependence_csvs)
    stray = sorted(set(dependence.point.astype(int)) - {i for i, *_ in D.moves(cfg["maps"], cfg["box"])}) \
        if len(dependence) else []
    if stray:  # its indices follow the layout, which the robustness settings move
        raise ValueError(f"maps: the dependence stage's point {stray[0]} is not where the layout places it (it was "
                         "drawn with other robustness or refinement settings); rerun that stage "
                         "(snakemake -c2 maps --forcerun map_dependence)")
    parts = [_design(cfg, batch_csvs), *[_read_all(r) for r in round_csvs], *[_read_all(r) for r in robust_csvs],
             dependence, _read_all(centre_csvs)]
    points = pd.concat([p for p in parts if len(p)], ignore_index=True).sort_values("point").reset_index(drop=True)
    if points.point.duplicated().any():
        twice = points[points.point == points.point[points.point.duplicated()].iloc[0]]
        raise ValueError(f"the map holds point {int(twice.point.iloc[0])} twice (stages "
                         f"{', '.join(map(str, twice.get('stage', pd.Series(['?'])).fillna('design')))}): a stage was "
                         "drawn with another layout; rerun it")
    return io.write_table(points, out_csv)
