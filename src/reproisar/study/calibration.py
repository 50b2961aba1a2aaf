"""A claim-driven search over the assumptions the paper does not give, with criteria fixed beforehand.

The search space is the assumed scenario parameters that physics leaves free (the derived ones -- ρ0, the
user's noise, the one bandwidth, the communication-only user -- are not searched: reproisar.core.scenario),
each with a documented range in ``config/config.yaml`` (``calibration``); the sweep grids are fixed. The
optimizer is scipy's differential evolution (a maintained library, seeded; deferred updating, so each
generation is evaluated in parallel), started from a Latin hypercube that includes the link-budget set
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

from ..core.scenario import SPECS
from .claims import CHECKS, REPRODUCED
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


def score(row: Mapping[str, Any]) -> float:
    """What the optimizer climbs: claims reproduced plus the margin score scaled into [0, 0.98] (so a claim
    more always counts more than any margin)."""
    return float(row["reproduced"]) + 0.98 * (float(row["margin_score"]) / len(CHECKS) + 1.0) / 2.0


def search(cfg: Mapping[str, Any], pool_map: Callable = map, progress: Callable[[dict], None] | None = None
           ) -> pd.DataFrame:
    """Every candidate differential evolution evaluates (see the module docstring): ``popsize`` × dimensions
    candidates per generation, the initial population and ``generations`` more."""
    from scipy.optimize import differential_evolution

    c = cfg["calibration"]
    dims = dimensions(cfg)
    origin = link_budget_point(cfg, dims)
    rows: list[dict[str, Any]] = []

    def evaluate_generation(_func, population):
        """DE's map: judge a whole generation through ``pool_map``, keep every row, return the energies."""
        jobs = [(cfg, dims, np.asarray(u, dtype=float), len(rows) + i, f"generation {generation[0]}", origin)
                for i, u in enumerate(population)]
        out = []
        for row in pool_map(_evaluate_star, jobs):
            rows.append(row)
            out.append(-score(row))
            if progress is not None:
                progress(row)
        generation[0] += 1
        return out

    generation = [0]
    differential_evolution(_never_called, [(0.0, 1.0)] * len(dims), x0=origin, popsize=int(c["popsize"]),
                           maxiter=int(c["generations"]), init="latinhypercube", seed=int(c["seed"]),
                           polish=False, tol=0.0, atol=0.0, updating="deferred", workers=evaluate_generation)
    # the best candidate's robustness: seeded points of its neighbourhood (a cube of half-width ``radius`` in
    # the unit cube), judged like any candidate but never ranked
    rb = c.get("robustness") or {}
    if int(rb.get("neighbours", 0)):
        best = rank(pd.DataFrame(rows)).iloc[0][[f"u_{d.name}" for d in dims]].to_numpy(float)
        rng = np.random.default_rng([int(c["seed"]), 1])
        points = np.clip(best + rng.uniform(-1, 1, (int(rb["neighbours"]), len(dims))) * float(rb["radius"]), 0, 1)
        jobs = [(cfg, dims, u, len(rows) + i, NEIGHBOURHOOD, origin) for i, u in enumerate(points)]
        for row in pool_map(_evaluate_star, jobs):
            rows.append(row)
            if progress is not None:
                progress(row)
    return pd.DataFrame(rows)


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
    """The communication-only user's SNR at P_max from the first HAPs position [dB]: the one number the link
    parameters collapse into (G_t G_r^c ρ0 10^(−L/10) P_max / (k T0 B F_u (H² + r²)))."""
    from ..core import model
    from .config import base_scenario

    scn = base_scenario(candidate_config(cfg, dims, u))
    d2 = float(((model.haps_orbit(scn)[0] - model.comm_user(scn)) ** 2).sum())
    return float(10 * np.log10(scn.comm_gain_constant * scn.p_max_w / d2))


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
