"""The claim map's centre stage: each robustness candidate judged over the start ensemble and under the round-off
control, and the held-back points measured as the candidates are, so that the choice is a region, not a point.

The design and the robustness rounds judge every point from the documented start
(:func:`reproisar.study.maps.judge_point`). A verdict there may rest on the AO's start or on rounding. So, after
every robustness round, each candidate (:func:`reproisar.study.map_refine.candidate_rounds`) gets three tasks:

* ``ensemble``: the candidate's scenario judged over the config's start ensemble by the pipeline's own classifier
  (:func:`reproisar.study.judge.judge_ensemble`): each claim's class (holds, fails, rests on the start, within
  resolution, not testable) as the pipeline would give it, were the point a scenario set;
* ``round_off_minus`` and ``round_off_plus``: the candidate with its processing gain moved by one part in 10^12
  either way (:data:`reproisar.study.map_refine.ROUND_OFF_REL`), judged from the documented start: a verdict
  either move changes is decided by rounding there.

The held-back design points (:func:`reproisar.study.map_refine.held_out`) never become candidates. The best of
them, one for each pool (all points, free-space points; most claims holding from the documented start, then the
lower index), get the same three tasks and a neighbourhood of their own
(:func:`reproisar.study.map_refine.neighbourhood`). The chosen point must not be beaten by them
(:func:`reproisar.study.map_findings.hold_out_check`).

Point indices follow from the settings alone: the stage's tasks are numbered after every other stage's points
(:func:`first_index`), task t in job t mod ``jobs``. Nothing here writes files.
"""

from __future__ import annotations

import math
import time
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from ..core.errors import one_line
from . import map_refine as R
from . import maps as M

#: the centre stage's checks of a candidate, in the order of their indices
CHECKS = ("ensemble", "round_off_minus", "round_off_plus")
#: the check of a held-back point's neighbour
NEIGHBOUR = "neighbour"
#: the pools of the held-back points, each giving its best one
HOLD_OUT_POOLS = ("held_out", "held_out_free_space")


def first_index(map_cfg: Mapping[str, Any]) -> int:
    """The index of the centre stage's first task: after the design, the refinement, the dependence moves and every
    robustness round (:func:`reproisar.study.map_refine.map_size`)."""
    return R.map_size(map_cfg)[0]


def stage_size(map_cfg: Mapping[str, Any]) -> int:
    """The most tasks the stage holds: three checks per candidate of every robustness round, and three checks and
    a neighbourhood per held-back point."""
    lay = R.layout(map_cfg)
    return (lay["candidates"] * lay["robust_rounds"] * len(CHECKS)
            + len(HOLD_OUT_POOLS) * (len(CHECKS) + lay["neighbours"]))


def held_out_best(map_cfg: Mapping[str, Any], design: pd.DataFrame) -> pd.DataFrame:
    """The best held-back design point of each pool (:data:`HOLD_OUT_POOLS`): the most discriminating claims holding
    from the documented start, then the lower index; the free-space one among points without extra loss, not the
    first's."""
    df = design[R.held_out(map_cfg, design) & M.no_error(design)].copy()
    df["holding"] = sum(M.holds(df, c).astype(int) for c in R.discriminating())
    df = df.sort_values(["holding", "point"], ascending=[False, True])
    top = df.head(1)
    free = df[R.free_space(df) & ~df.point.isin(top.point)].head(1)
    return pd.concat([top.assign(pool=HOLD_OUT_POOLS[0]), free.assign(pool=HOLD_OUT_POOLS[1])], ignore_index=True)


def centres(map_cfg: Mapping[str, Any], placed: pd.DataFrame, robust: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Every point the stage measures: each robustness round's candidates (a ``round`` column, replayed from
    ``placed``, the design and refinement points, and ``robust``, every robustness round's rows), then the
    held-back best (round −1)."""
    cands = R.candidate_rounds(map_cfg, placed, robust[:-1])
    design = placed[placed.point < int(map_cfg["points"])]
    return pd.concat([cands, held_out_best(map_cfg, design).assign(round=-1)], ignore_index=True)


def tasks(map_cfg: Mapping[str, Any], cents: pd.DataFrame) -> list[tuple[int, int, str, np.ndarray]]:
    """(index, centre, check, unit-cube point) of every task of the stage, in index order: the candidates' three
    checks each (at the candidate's point), then each held-back point's three checks and its neighbourhood."""
    first, out = first_index(map_cfg), []
    u = R.u_of(cents)
    for k, centre in enumerate(cents.point.astype(int)):
        for check in CHECKS:
            out.append((first + len(out), int(centre), check, u[k]))
        if int(cents["round"].iloc[k]) < 0:
            for v in R.neighbourhood(map_cfg, int(centre), u[k]):
                out.append((first + len(out), int(centre), NEIGHBOUR, v))
    if len(out) > stage_size(map_cfg):
        raise ValueError(f"maps: the centre stage has {len(out)} tasks, more than the {stage_size(map_cfg)} laid out")
    return out


def job_tasks(map_cfg: Mapping[str, Any], cents: pd.DataFrame, job: int) -> list[tuple[int, int, str, np.ndarray]]:
    """The tasks job ``job`` judges: task t in job t mod ``jobs``."""
    jobs = int(map_cfg["jobs"])
    return [t for k, t in enumerate(tasks(map_cfg, cents)) if k % jobs == job]


def judge_task(cfg: Mapping[str, Any], index: int, centre: int, check: str, u) -> dict[str, Any]:
    """One task as a map row (never raises: a task that cannot be judged keeps its reason). ``ensemble``: the
    point's classes over the start ensemble (``class_<claim>`` columns) and their CPU time; a round-off move: the
    point with its processing gain moved, judged as a map point; a neighbour: a map point."""
    tag = {"centre": centre, "check": check}
    u = np.asarray(u, float).copy()
    if check in ("round_off_minus", "round_off_plus"):
        g_lo, g_hi = (float(x) for x in cfg["box"]["processing_gain"]["range"])
        rel = -R.ROUND_OFF_REL if check == "round_off_minus" else R.ROUND_OFF_REL
        u[2] += math.log1p(rel) / (math.log(g_hi) - math.log(g_lo))
        if not 0.0 <= u[2] <= 1.0:
            return {"point": index, **_u(u), "error": f"{check}: the processing gain is at its range's end",
                    "reproduced": 0, "cpu_s": 0.0, **tag}
        return {**M.judge_point(cfg, index, u), **tag}
    if check == NEIGHBOUR:
        return {**M.judge_point(cfg, index, u), **tag}
    if check != "ensemble":
        raise ValueError(f"maps: unknown centre check {check!r}; expected one of {[*CHECKS, NEIGHBOUR]}")
    from .config import base_scenario, validate_config, without_sensitivity
    from .judge import judge_ensemble

    row: dict[str, Any] = {"point": index, **_u(u), **tag}
    t = time.process_time()
    try:
        over = M.point_overrides(cfg, u)
        c = validate_config({**without_sensitivity(cfg), "scenario": {**cfg["scenario"], **over}},
                            f"map point {index}")
        row.update({k: float(v) for k, v in M.coordinates(base_scenario(c)).items()})
        row.update(over)
        classes, _ = judge_ensemble(c)
        row["error"] = ""
        row.update({f"class_{cid}": cls for cid, cls in zip(classes.claim_id, classes["class"])})
    except Exception as exc:  # noqa: BLE001 - a task that cannot be judged is kept, with the reason
        row["error"] = one_line(exc)
    row["reproduced"] = 0  # an ensemble row is no map point of its own: its classes are read by its centre
    row["cpu_s"] = time.process_time() - t
    return row


def _u(u) -> dict[str, float]:
    return {f"u_{n}": float(x) for n, x in zip(M.NAMES, u)}
