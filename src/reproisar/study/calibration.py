"""A claim-driven search over the assumptions the paper does not give, with criteria fixed beforehand.

The search space is the assumed scenario parameters that physics leaves free (the derived ones -- ρ0, the
user's noise, the one bandwidth, the communication-only user -- are not searched: reproisar.core.scenario),
each with a documented range in ``config/config.yaml`` (``calibration``); the sweep grids are fixed. The
optimizer is scipy's differential evolution (a maintained library, seeded; deferred updating, so each
generation is evaluated in parallel; replayed from the saved candidates, so that each generation can be a job
of its own: :func:`population`), started from a Latin hypercube that includes the link-budget set
itself as candidate 0. Each candidate is judged in one process by :func:`reproisar.study.judge.judge` on the
criteria of :mod:`reproisar.study.criteria` (which the search never changes), and scored by

1. the number of claims reproduced,
2. the sum of the claims' margins past their thresholds, each clipped to [−1, 1] (the slope),
3. how little it departs from the link-budget set (the mean distance in the unit cube).

The optimizer climbs 1 + 2 (one number: the count plus the margin score scaled into [0, 1)). Every candidate
is kept, with every verdict and margin. Nothing here writes files.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..core.errors import one_line
from ..core.scenario import SPECS
from .claims import CHECKS, REPRODUCED, verdict_columns
from .config import validate_config, without_sensitivity


@dataclass(frozen=True)
class Dimension:
    """One searched assumption: a scenario parameter, its range, scale and reason."""

    name: str
    lo: float
    hi: float
    scale: str  # 'linear' | 'log'
    reason: str

    def value(self, u: float) -> float:
        if self.scale == "log":
            return float(math.exp(math.log(self.lo) + u * (math.log(self.hi) - math.log(self.lo))))
        return float(self.lo + u * (self.hi - self.lo))

    def unit(self, v: float) -> float:
        if self.scale == "log":
            u = (math.log(v) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        else:
            u = (v - self.lo) / (self.hi - self.lo)
        return float(min(max(u, 0.0), 1.0))


def dimensions(cfg: Mapping[str, Any]) -> list[Dimension]:
    """The search space of the config's ``calibration`` section, in its order."""
    out = []
    for name, e in cfg["calibration"]["parameters"].items():
        if name not in SPECS:
            raise ValueError(f"calibration.parameters: unknown scenario parameter {name!r}")
        lo, hi = (float(x) for x in e["range"])
        if not lo < hi or (e.get("scale") == "log" and lo <= 0):
            raise ValueError(f"calibration.parameters.{name}: range {e['range']} is not an increasing (positive, "
                             "for a log scale) interval")
        out.append(Dimension(name, lo, hi, e.get("scale", "linear"), e["reason"]))
    return out


def candidate_config(cfg: Mapping[str, Any], dims: Sequence[Dimension], u: np.ndarray) -> dict[str, Any]:
    """The workflow config of the candidate at unit-cube point ``u`` (validated; the grids are the config's)."""
    scenario = {**cfg["scenario"], **{d.name: d.value(x) for d, x in zip(dims, u)}}
    return validate_config({**without_sensitivity(cfg), "scenario": scenario})


def link_budget_point(cfg: Mapping[str, Any], dims: Sequence[Dimension]) -> np.ndarray:
    """The link-budget set (the config's own values) in the unit cube."""
    return np.array([d.unit(float(cfg["scenario"].get(d.name, SPECS[d.name].default))) for d in dims])


def evaluate(cfg: Mapping[str, Any], dims: Sequence[Dimension], u: np.ndarray, index: int, stage: str,
             origin: np.ndarray) -> dict[str, Any]:
    """One candidate: its values, every claim's verdict and margin, its score terms (never raises)."""
    from .judge import judge

    row: dict[str, Any] = {"candidate": index, "stage": stage}
    row.update({d.name: d.value(x) for d, x in zip(dims, u)})
    row.update({f"u_{d.name}": float(x) for d, x in zip(dims, u)})
    t = time.perf_counter()
    row["max_gap_to_bound_rel"] = np.nan
    try:
        claims, tables = judge(candidate_config(cfg, dims, u))
        row["error"] = ""
        # how far the AO may be from optimal: the largest relative gap to the reachable upper bound over
        # the solved points of Figs. 5 and 6 (reproisar.solve.bounds), a certificate, not a verdict
        gaps = pd.concat([tables[n].gap_to_bound_rel for n in ("fig5_sum_rate_vs_T", "fig6_sum_rate_vs_pmax")])
        row["max_gap_to_bound_rel"] = float(gaps.max()) if gaps.notna().any() else np.nan
    except Exception as exc:  # noqa: BLE001 - a candidate that cannot be judged scores lowest, with the reason
        claims = None
        row["error"] = one_line(exc)
    row["wall_s"] = time.perf_counter() - t
    cols = verdict_columns(claims)
    row.update(cols)
    margins = np.array([cols[f"margin_{c}"] for c in CHECKS], float)
    row["reproduced"] = sum(cols[f"verdict_{c}"] == REPRODUCED for c in CHECKS)
    row["margin_score"] = float(np.sum(np.clip(np.nan_to_num(margins, nan=-1.0), -1, 1)))
    row["departure"] = float(np.mean(np.abs(np.asarray(u) - origin))) if len(dims) else 0.0
    return row


def rank(df: pd.DataFrame) -> pd.DataFrame:
    """Candidates best first: most claims reproduced, then largest margin score, then least departure."""
    return df.sort_values(["reproduced", "margin_score", "departure"], ascending=[False, False, True],
                          ignore_index=True)


def score(row: Mapping[str, Any]) -> float:
    """What the optimizer climbs: claims reproduced plus the margin score scaled into [0, 0.98] (so a claim
    more always counts more than any margin)."""
    return float(row["reproduced"]) + 0.98 * (float(row["margin_score"]) / len(CHECKS) + 1.0) / 2.0


def stages(cfg: Mapping[str, Any]) -> list[tuple[str, int]]:
    """The search's stages in order, each (name, number of candidates): differential evolution's initial
    population (``generation 0``) and ``generations`` more, each ``popsize`` × dimensions candidates, then the
    best candidate's neighbourhood (``robustness.neighbours``, if any)."""
    c = cfg["calibration"]
    size = int(c["popsize"]) * len(dimensions(cfg))
    out = [(f"generation {g}", size) for g in range(int(c["generations"]) + 1)]
    n = int((c.get("robustness") or {}).get("neighbours", 0))
    return out + ([(NEIGHBOURHOOD, n)] if n else [])


class _Asked(Exception):
    """Raised inside DE's map to hand the population of the stage asked for back to :func:`population`."""

    def __init__(self, points):
        super().__init__("population asked for")
        self.points = points


class _Mismatch(Exception):
    """Raised inside DE's map when the saved candidates are not the points asked for (scipy would wrap a
    ValueError raised there in a RuntimeError about the map's signature)."""


def population(cfg: Mapping[str, Any], stage: int, before: pd.DataFrame) -> np.ndarray:
    """The unit-cube points of stage ``stage`` (:func:`stages`), given every candidate of the stages before it
    (``before``, in order, as :func:`evaluate` returned or a file kept them).

    A generation comes from differential evolution replayed from the seed: its map is answered with the saved
    energies of the generations before (after checking that DE asks for exactly the saved points) and stops
    DE when it asks for this one. The state of the search is therefore its saved candidates, and a stage can be
    computed by a job of its own (the workflow's chain of stages). The neighbourhood is a seeded cube around
    the best candidate of the generations.
    """
    names = stages(cfg)
    if not 0 <= stage < len(names):
        raise ValueError(f"calibration: stage {stage} is not one of the {len(names)} stages of the config")
    expected = sum(n for _, n in names[:stage])
    if len(before) != expected:
        raise ValueError(f"calibration: stage {stage} needs the {expected} candidates of the stages before it; "
                         f"got {len(before)}")
    c = cfg["calibration"]
    dims = dimensions(cfg)
    cols = [f"u_{d.name}" for d in dims]
    if names[stage][0] == NEIGHBOURHOOD:
        best = rank(before).iloc[0][cols].to_numpy(float)
        rb = c["robustness"]
        rng = np.random.default_rng([int(c["seed"]), 1])
        return np.clip(best + rng.uniform(-1, 1, (int(rb["neighbours"]), len(dims))) * float(rb["radius"]), 0, 1)
    asked = [0]

    def answer(_func, points):
        """DE's map: the saved energies of a generation before ``stage``, or stop DE at ``stage``."""
        k = asked[0]
        asked[0] += 1
        points = np.asarray(points, dtype=float)
        if k == stage:
            raise _Asked(points)
        saved = before[before.stage == f"generation {k}"]
        if len(saved) != len(points) or not np.allclose(saved[cols].to_numpy(float), points, rtol=0, atol=1e-12):
            raise _Mismatch(f"calibration: the saved candidates of generation {k} are not the points the seeded "
                             "search asks for (a different config or an edited file); delete results/calibration/"
                             "search to start the search again")
        return [-score(r) for r in saved.to_dict("records")]

    try:
        run_de(cfg, answer)
    except _Asked as got:
        return got.points
    except _Mismatch as bad:
        raise ValueError(str(bad)) from None
    raise ValueError(f"calibration: differential evolution stopped after generation {asked[0] - 1} (every "
                     f"candidate scored alike), before generation {stage}")


def run_de(cfg: Mapping[str, Any], answer: Callable, callback: Callable | None = None):
    """scipy's differential evolution with the search's settings (the config's ``calibration``), its map
    answered by ``answer(func, points) -> energies`` (the search's state is its saved candidates:
    :func:`population`); ``callback(intermediate_result)`` sees each generation's population."""
    from scipy.optimize import differential_evolution

    c = cfg["calibration"]
    dims = dimensions(cfg)
    return differential_evolution(_never_called, [(0.0, 1.0)] * len(dims), x0=link_budget_point(cfg, dims),
                                  popsize=int(c["popsize"]), maxiter=int(c["generations"]), init="latinhypercube",
                                  seed=int(c["seed"]), polish=False, tol=0.0, atol=0.0, updating="deferred",
                                  workers=answer, callback=callback)


def evaluate_points(cfg: Mapping[str, Any], points, first: int, stage: str, pool_map: Callable = map,
                    progress: Callable[[dict], None] | None = None) -> list[dict[str, Any]]:
    """:func:`evaluate` on each point, numbered from ``first``, through ``pool_map``."""
    dims = dimensions(cfg)
    origin = link_budget_point(cfg, dims)
    jobs = [(cfg, dims, np.asarray(u, dtype=float), first + i, stage, origin) for i, u in enumerate(points)]
    rows = []
    for row in pool_map(_evaluate_star, jobs):
        rows.append(row)
        if progress is not None:
            progress(row)
    return rows


def search(cfg: Mapping[str, Any], pool_map: Callable = map, progress: Callable[[dict], None] | None = None
           ) -> pd.DataFrame:
    """Every candidate of every stage (:func:`stages`), in one process (the workflow runs the same stages as
    a chain of jobs: :func:`population`, then batches of :func:`evaluate_points`)."""
    rows = pd.DataFrame()
    for k, (name, _) in enumerate(stages(cfg)):
        new = evaluate_points(cfg, population(cfg, k, rows), len(rows), name, pool_map, progress)
        rows = pd.concat([rows, pd.DataFrame(new)], ignore_index=True)
    return rows


def prune(cfg: Mapping[str, Any], best: Mapping[str, Any], progress: Callable[[dict], None] | None = None
          ) -> tuple[list[str], pd.DataFrame]:
    """The dimensions in which the best candidate ``best`` departs and that change a verdict.

    Each departure is reset in turn to the link-budget value (the config's), the smallest departure in the
    unit cube first, with the resets kept so far, and the candidate judged again; the reset is kept when every
    verdict stays what it was at ``best``. So the set that results departs from the link-budget set only in
    dimensions each of which changed a verdict when it was reset (with the resets kept before it); that is a
    greedy order, not the smallest such set. Returns the names kept and one
    row per step (the dimension, both values, the verdicts that changed, the claims reproduced)."""
    dims = dimensions(cfg)
    origin = link_budget_point(cfg, dims)
    u = np.array([float(best[f"u_{d.name}"]) for d in dims])
    kept = set(range(len(dims)))
    steps = []
    for i in sorted(range(len(dims)), key=lambda j: (abs(u[j] - origin[j]), j)):
        name = dims[i].name
        value, base = float(best[name]), float(cfg["scenario"].get(name, SPECS[name].default))
        if math.isclose(value, base, rel_tol=1e-12, abs_tol=1e-12):  # no departure: nothing to judge
            kept.remove(i)
            row = {"reproduced": int(best["reproduced"]), "error": "", "wall_s": 0.0}
            changed = []
        else:
            trial = sorted(kept - {i})
            row = evaluate(cfg, [dims[j] for j in trial], u[trial], len(steps), f"reset {name}", origin[trial])
            changed = [c for c in CHECKS if row.get(f"verdict_{c}") != best[f"verdict_{c}"]]
            if not changed:
                kept.remove(i)
        step = {"step": len(steps), "dimension": name, "best_value": value, "link_budget_value": base,
                "reset": not changed, "verdicts_changed": "; ".join(changed), "reproduced": row["reproduced"],
                "error": row["error"], "wall_s": row["wall_s"]}
        steps.append(step)
        if progress is not None:
            progress(step)
    return [dims[j].name for j in sorted(kept)], pd.DataFrame(steps)


#: the stage of the best candidate's neighbours (robustness), never ranked
NEIGHBOURHOOD = "neighbourhood"


def searched(df: pd.DataFrame) -> pd.DataFrame:
    """The candidates the optimizer proposed (without the best's neighbourhood)."""
    return df[df.stage != NEIGHBOURHOOD]


def robustness(df: pd.DataFrame) -> dict[str, Any]:
    """The share of the best candidate's neighbours that keep every one of its verdicts."""
    nb = df[df.stage == NEIGHBOURHOOD]
    if nb.empty:
        return {"neighbours": 0}
    best = rank(searched(df)).iloc[0]
    same = np.ones(len(nb), dtype=bool)
    for cid in CHECKS:
        same &= (nb[f"verdict_{cid}"] == best[f"verdict_{cid}"]).to_numpy()
    return {"neighbours": int(len(nb)), "keep_every_verdict": int(same.sum()),
            "same_count": int((nb.reproduced == best.reproduced).sum())}


def _never_called(u):  # DE needs an objective; evaluate_generation judges the candidates instead
    raise AssertionError("the calibration search evaluates candidates through its map, not this function")


def _evaluate_star(args):
    return evaluate(*args)


def compatibility(df: pd.DataFrame) -> tuple[int, pd.DataFrame, list[tuple[str, str]]]:
    """From the candidates: the most claims reproduced at once, how often each pair of claims holds together
    (share of candidates), and the pairs that never hold together within the stated ranges."""
    ok = pd.DataFrame({cid: df[f"verdict_{cid}"] == REPRODUCED for cid in CHECKS})
    both = pd.DataFrame({a: [float((ok[a] & ok[b]).mean()) for b in CHECKS] for a in CHECKS}, index=list(CHECKS))
    never = [(a, b) for i, a in enumerate(CHECKS) for b in list(CHECKS)[i + 1:]
             if ok[a].any() and ok[b].any() and not (ok[a] & ok[b]).any()]
    return int(ok.sum(axis=1).max()), both, never


def influence(df: pd.DataFrame, dims: Sequence[Dimension]) -> list[str]:
    """The dimensions ordered by how much the mean number of claims reproduced changes across their quartiles."""
    spread = {}
    for d in dims:
        q = pd.qcut(df[f"u_{d.name}"], 4, labels=False, duplicates="drop")
        means = df.groupby(q).reproduced.mean()
        spread[d.name] = float(means.max() - means.min())
    return sorted(spread, key=spread.get, reverse=True)


def user_snr_at_pmax_db(cfg: Mapping[str, Any], dims: Sequence[Dimension], u: np.ndarray) -> float:
    """The communication-only user's SNR at P_max of the candidate at ``u`` [dB]
    (:func:`reproisar.study.thresholds.user_snr_at_pmax_db`)."""
    from .config import base_scenario
    from .thresholds import user_snr_at_pmax_db as snr_db

    return snr_db(base_scenario(candidate_config(cfg, dims, u)))


def required_departures(df: pd.DataFrame, cfg: Mapping[str, Any], k: int = 3) -> pd.DataFrame:
    """For every claim the best candidate does not reproduce: the nearest candidate (in the unit cube) where it
    holds, how far that is, the ``k`` assumptions that change most on the way (best → there, with their
    values) and the user SNR at P_max at both ends: the smallest departure the search found, with its
    physical reading. A claim no candidate reproduced says so, with the number of evaluations."""
    dims = dimensions(cfg)
    cols = [f"u_{d.name}" for d in dims]
    df = searched(df)
    best = rank(df).iloc[0]
    ub = best[cols].to_numpy(float)
    snr_best = user_snr_at_pmax_db(cfg, dims, ub)
    rows = []
    for cid in CHECKS:
        if best[f"verdict_{cid}"] == REPRODUCED:
            continue
        holds = df[df[f"verdict_{cid}"] == REPRODUCED]
        if holds.empty:
            rows.append({"claim_id": cid, "holds_in": 0, "nearest_candidate": None, "distance": None,
                         "changes": f"never reproduced within the {len(df)} evaluations of the search",
                         "user_snr_best_db": snr_best, "user_snr_there_db": None})
            continue
        dist = np.linalg.norm(holds[cols].to_numpy(float) - ub, axis=1)
        there = holds.iloc[int(np.argmin(dist))]
        ut = there[cols].to_numpy(float)
        order = np.argsort(-np.abs(ut - ub))[:k]
        changes = "; ".join(f"{dims[i].name} {best[dims[i].name]:.4g} → {there[dims[i].name]:.4g}" for i in order)
        rows.append({"claim_id": cid, "holds_in": len(holds), "nearest_candidate": int(there.candidate),
                     "distance": float(dist.min()), "changes": changes, "user_snr_best_db": snr_best,
                     "user_snr_there_db": user_snr_at_pmax_db(cfg, dims, ut)})
    return pd.DataFrame(rows, columns=["claim_id", "holds_in", "nearest_candidate", "distance", "changes",
                                       "user_snr_best_db", "user_snr_there_db"])
