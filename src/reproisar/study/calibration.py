"""A claim-driven search over the assumptions the paper does not give, with criteria fixed beforehand.

The search space is every assumed parameter of the scenario plus ``extra_loss_db`` and the sweep grids
of Figs. 5, 6 and 9, each with a documented plausible range in ``config/config.yaml`` (``calibration``).
A scrambled Sobol design (scipy.stats.qmc, fixed seed) samples it; a local refinement then perturbs the
best candidates (same seed). Each candidate is judged in one process by :func:`reproisar.study.judge.judge`
on the criteria of :mod:`reproisar.study.criteria` (which the search never changes), and scored by

1. the number of claims reproduced,
2. the sum of the claims' margins past their thresholds, each clipped to [−1, 1] (the slope),
3. how little it departs from the link-budget set (the mean distance in the unit cube).

Every candidate is kept, with every verdict and margin. Nothing here writes files.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..core.scenario import SPECS
from .claims import CHECKS, REPRODUCED
from .config import GRID_DIMENSIONS, validate_config  # noqa: F401 - re-exported


@dataclass(frozen=True)
class Dimension:
    """One searched assumption: a scenario parameter or a sweep-grid end, its range, scale and reason."""

    name: str
    lo: float
    hi: float
    scale: str  # 'linear' | 'log'
    reason: str
    kind: str  # 'scenario' | 'grid'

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
        kind = "grid" if name in GRID_DIMENSIONS else "scenario"
        if kind == "scenario" and name not in SPECS:
            raise ValueError(f"calibration.parameters: unknown scenario parameter {name!r}")
        lo, hi = (float(x) for x in e["range"])
        if not lo < hi or (e.get("scale") == "log" and lo <= 0):
            raise ValueError(f"calibration.parameters.{name}: range {e['range']} is not an increasing (positive, "
                             "for a log scale) interval")
        out.append(Dimension(name, lo, hi, e.get("scale", "linear"), e["reason"], kind))
    return out


def _grid(name: str, end: float, slot_s: float) -> list[float]:
    if name == "fig5_t_max_s":
        return sorted({round(t / slot_s) * slot_s for t in np.linspace(10.0, end, 9)})
    if name == "fig6_p_max_max_w":
        return sorted({*np.round(np.linspace(30.0, end, 9), 1).tolist(), 50.0})
    return np.round(np.linspace(-30.0, end, 11), 2).tolist()


def candidate_config(cfg: Mapping[str, Any], dims: Sequence[Dimension], u: np.ndarray) -> dict[str, Any]:
    """The workflow config of the candidate at unit-cube point ``u`` (validated)."""
    scenario = dict(cfg["scenario"])
    figures = {k: list(v) for k, v in cfg["figures"].items()}
    for d, x in zip(dims, u):
        if d.kind == "scenario":
            scenario[d.name] = d.value(x)
    slot = float(scenario.get("slot_s", SPECS["slot_s"].default))
    for d, x in zip(dims, u):
        if d.kind == "grid":
            figures[GRID_DIMENSIONS[d.name]] = _grid(d.name, d.value(x), slot)
    return validate_config({**cfg, "scenario": scenario, "figures": figures})


def link_budget_point(cfg: Mapping[str, Any], dims: Sequence[Dimension]) -> np.ndarray:
    """The link-budget set (the config's own values) in the unit cube."""
    u = []
    for d in dims:
        if d.kind == "scenario":
            u.append(d.unit(float(cfg["scenario"].get(d.name, SPECS[d.name].default))))
        else:
            u.append(d.unit(float(max(cfg["figures"][GRID_DIMENSIONS[d.name]]))))
    return np.array(u)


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
        claims = pd.DataFrame({"claim_id": list(CHECKS), "verdict": "error", "margin": np.nan})
        row["error"] = f"{type(exc).__name__}: {' '.join(str(exc).split())[:300]}"
    row["wall_s"] = time.perf_counter() - t
    for c in claims.itertuples():
        row[f"verdict_{c.claim_id}"] = c.verdict
        row[f"margin_{c.claim_id}"] = float(c.margin)
    row["reproduced"] = int((claims.verdict == REPRODUCED).sum())
    row["margin_score"] = float(np.sum(np.clip(np.nan_to_num(claims.margin.to_numpy(float), nan=-1.0), -1, 1)))
    row["departure"] = float(np.mean(np.abs(np.asarray(u) - origin)))
    return row


def rank(df: pd.DataFrame) -> pd.DataFrame:
    """Candidates best first: most claims reproduced, then largest margin score, then least departure."""
    return df.sort_values(["reproduced", "margin_score", "departure"], ascending=[False, False, True],
                          ignore_index=True)


def search(cfg: Mapping[str, Any], pool_map: Callable = map, progress: Callable[[dict], None] | None = None
           ) -> pd.DataFrame:
    """Every candidate of the Sobol design and of the local refinement (see the module docstring)."""
    from scipy.stats import qmc

    c = cfg["calibration"]
    dims = dimensions(cfg)
    origin = link_budget_point(cfg, dims)
    sobol = qmc.Sobol(len(dims), scramble=True, seed=int(c["seed"])).random_base2(int(c["sobol_log2"]))
    points = [origin] + list(sobol)  # the link-budget set itself is candidate 0
    rows = _run(cfg, dims, points, "sobol", 0, origin, pool_map, progress)
    rng = np.random.default_rng(int(c["seed"]))
    best = rank(pd.DataFrame(rows)).head(int(c["refine_centres"]))
    centres = best[[f"u_{d.name}" for d in dims]].to_numpy()
    refined = [np.clip(centres[k % len(centres)] + rng.normal(0.0, float(c["refine_scale"]), len(dims)), 0, 1)
               for k in range(int(c["refine"]))]
    rows += _run(cfg, dims, refined, "refine", len(rows), origin, pool_map, progress)
    return pd.DataFrame(rows)


def _run(cfg, dims, points, stage, start, origin, pool_map, progress):
    jobs = [(cfg, dims, u, start + i, stage, origin) for i, u in enumerate(points)]
    out = []
    for row in pool_map(_evaluate_star, jobs):
        out.append(row)
        if progress is not None:
            progress(row)
    return out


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
