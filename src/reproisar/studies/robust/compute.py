"""A trajectory robust to the UAV's positioning error, and what it costs (the paper's future work: "robust trajectory
design under UAV positioning errors", l. 1239).

For each ball radius ε of the settings, (P1) is solved again by the same AO (the documented start) on the tightened
scenario of :func:`reproisar.studies.robust.model.robust_scenario`, whose C4–C6 imply C4–C6 for every UAV position
within ε of the planned one (the scene and the HAPs where the plan puts them; the bounds and their proofs are that
module's).
Each design is checked three ways before it counts:

* on C1–C9 of the tightened scenario (the AO's own check: ``verified``);
* on the exact worst case of C4–C6 over the ball at every slot's own geometry (the closed forms,
  :func:`reproisar.studies.robust.model.exact_worst_residuals`: ``exact_worst``);
* on the original C4–C6 with the UAV moved to ``samples`` uniform draws in the ball per slot and to each slot's three
  worst directions (:func:`reproisar.studies.robust.model.ball_offsets_m`, seeded by ``(seed, ball index)``:
  ``sampled_worst``).

The nominal design (the set's default run) is checked the same way at every ε (``nominal_*``): where it passes, it is
robust already, and the best robust design known is the better of the two. The **price** of robustness at ε is
1 − (best robust sum rate) / (nominal sum rate), judged against the resolution, the larger of ξ and the certified gaps
of the designs compared (a smaller difference is no evidence). The **certificate**: both upper bounds on (P1)
(:mod:`reproisar.solve.bounds`, :mod:`reproisar.solve.relaxation`) drop C4–C6, so they bound the robust problem at
every ε too; each robust design's certified gap is measured to the smaller, U. Since that bound cannot see the
ball, the measured price is never beyond the robust design's own gap (so it is no evidence by itself); what the bound
does certify is a ceiling on the true price: with OPT(P1) ≤ U and OPT(robust) ≥ the best robust design's rate R,
1 − OPT(robust) / OPT(P1) ≤ 1 − R / U (``price_at_most``).

The image (:func:`robust_image`): the design of the largest ε the AO solves (the most robust one) imaged under the
UAV errors of the positioning-error study, with its settings and its seeds (the same draws), so that its σ* reads
against the nominal design's. Nothing here writes files.
"""

from __future__ import annotations

import math
from typing import Any, Callable

import numpy as np
import pandas as pd

from ...core.feasibility import DEFAULT_TOL
from ...core.status import SOLVED
from ...study.record import RunRecord
from . import model as rb
from .settings import RobustSettings

#: the columns of a set's table (results/<set>/robust.csv)
COLUMNS = ("ball_m", "ball_source", "ball_limit_m", "limit_set_by", "snr_margin_db", "range_resolution_min_m",
           "azimuth_resolution_min_m", "status", "iterations",
           "verified", "worst_violation", "exact_worst", "exact_binding", "sampled_worst", "samples_per_slot",
           "lowest_altitude_m", "objective_bps", "nominal_bps", "nominal_exact_worst", "nominal_sampled_worst",
           "nominal_robust", "best_bps", "best_from", "price_share", "upper_bound_bps", "certified_gap_rel",
           "price_at_most", "resolution_rel")
SENSING = ("C4", "C5", "C6")


def plan_arrays(slots: pd.DataFrame) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(q [m], V [m/s], P [W], γ [rad]) of a run's slot table."""
    return (slots[["x_m", "y_m", "z_m"]].to_numpy(float), slots["speed_mps"].to_numpy(float),
            slots["power_w"].to_numpy(float), slots["heading_rad"].to_numpy(float))


def ball_checks(scn, plan, ball_m: float, rng: np.random.Generator, samples: int) -> dict[str, Any]:
    """The exact worst case of C4–C6 over the ball (its largest normalized violation and which constraint) and the
    largest violation at the sampled positions, for one plan (:func:`plan_arrays`) of the nominal scenario ``scn``."""
    q, V, P, g = plan
    exact = rb.exact_worst_residuals(scn, q, V, P, g, ball_m)
    worst = {k: float(np.max(v)) for k, v in exact.items()}
    off = rb.ball_offsets_m(scn, q, g, ball_m, rng, samples)
    sampled = rb.sensing_at(scn, q, V, P, g, q[:, None, :] + off)
    return {"exact_worst": max(worst.values()), "exact_binding": max(worst, key=worst.get),
            "sampled_worst": max(float(np.max(v)) for v in sampled.values())}


def certified_bound_bps(nominal: RunRecord) -> float:
    """U: the smaller of the convex relaxation's bound and the closed-form reachable bound (the run's summary) on
    (P1) of the nominal run's scenario, which bounds every robust problem too (both drop C4–C6) [bit/s]."""
    from ...solve.relaxation import relaxed_upper_bound

    reach = float((nominal.summary.get("bounds") or {}).get("reachable_bps") or math.inf)
    return min(relaxed_upper_bound(nominal.scenario).sum_rate_bps, reach)


def robust_table(nominal: RunRecord, options, settings: RobustSettings = RobustSettings(),
                 upper_bound_bps: float | None = None, progress: Callable[[str], None] | None = None
                 ) -> tuple[pd.DataFrame, dict[float, Any]]:
    """One row per ball of ``settings`` (:meth:`~reproisar.studies.robust.settings.RobustSettings.balls_for` the
    scenario's limit; :data:`COLUMNS`) and the solved robust designs (ball -> AO result) of the
    nominal run ``nominal`` (its scenario, solved by the AO with ``options``); ``upper_bound_bps`` (by default
    :func:`certified_bound_bps`) bounds (P1) and so
    every robust problem."""
    from ...solve.ao import run_ao

    scn = nominal.scenario
    if upper_bound_bps is None:
        upper_bound_bps = certified_bound_bps(nominal)
    limit_m, limit_by = rb.ball_limit_m(scn)
    balls = settings.balls_for(limit_m, limit_by)
    nominal_bps = float(nominal.summary["sum_rate_bps"])
    plan0 = plan_arrays(nominal.slots)
    xi = float((nominal.summary.get("options") or {}).get("tol") or 0.0)
    gap0 = (upper_bound_bps - nominal_bps) / nominal_bps
    rows, designs = [], {}
    for i, eps in enumerate(balls):
        tight = rb.robust_scenario(scn, eps)
        res = run_ao(tight, options)
        row: dict[str, Any] = {
            "ball_m": eps, "ball_source": "balls_m" if eps in settings.balls_m else "limit_fractions",
            "ball_limit_m": limit_m, "limit_set_by": limit_by,
            "snr_margin_db": tight.snr_min_db - scn.snr_min_db,
            "range_resolution_min_m": tight.range_resolution_min_m,
            "azimuth_resolution_min_m": tight.azimuth_resolution_min_m, "status": res.status,
            "iterations": res.iterations, "samples_per_slot": settings.samples + 3, "nominal_bps": nominal_bps,
            "upper_bound_bps": upper_bound_bps}
        nom = ball_checks(scn, plan0, eps, np.random.default_rng([settings.seed, i, 0]), settings.samples)
        row.update({"nominal_exact_worst": nom["exact_worst"], "nominal_sampled_worst": nom["sampled_worst"],
                    "nominal_robust": bool(max(nom["exact_worst"], nom["sampled_worst"]) <= DEFAULT_TOL)})
        candidates = {"nominal design": nominal_bps} if row["nominal_robust"] else {}
        if res.status in SOLVED and res.uav_m is not None:
            mine = ball_checks(scn, (res.uav_m, res.speed_mps, res.power_w, res.heading_rad), eps,
                               np.random.default_rng([settings.seed, i, 1]), settings.samples)
            ok = bool(res.feasibility is not None and res.feasibility.feasible)
            row.update({"verified": ok, "worst_violation": max(res.feasibility.violation.values())
                        if res.feasibility is not None else math.nan, **mine,
                        "lowest_altitude_m": float(res.uav_m[:, 2].min()), "objective_bps": res.sum_rate_bps})
            if ok and max(mine["exact_worst"], mine["sampled_worst"]) <= DEFAULT_TOL:
                candidates["robust design"] = float(res.sum_rate_bps)
                designs[eps] = res
        else:
            row["verified"] = False
        if candidates:
            best_from = max(candidates, key=candidates.get)
            best = candidates[best_from]
            gaps = [gap0, (upper_bound_bps - best) / best]
            resolution = max([xi, *(g for g in gaps if math.isfinite(g))])
            row.update({"best_bps": best, "best_from": best_from, "price_share": 1.0 - best / nominal_bps,
                        "certified_gap_rel": (upper_bound_bps - best) / best,
                        "price_at_most": 1.0 - best / upper_bound_bps, "resolution_rel": resolution})
        else:
            row["best_from"] = "none"
        rows.append(row)
        if progress is not None:
            progress(f"ε = {eps:g} m: {res.status}, best {row['best_from']}")
    return pd.DataFrame(rows).reindex(columns=list(COLUMNS)), designs


def imaged_ball(table: pd.DataFrame, designs: dict[float, Any]) -> float | None:
    """The ball whose robust design is imaged: the largest with a verified robust design (None if there is none)."""
    solved = [b for b in table.ball_m if b in designs and b > 0]
    return max(solved) if solved else None


def robust_image(scn, res, run_id: str, motion, imaging) -> pd.DataFrame:
    """The positioning-error rows (:func:`reproisar.studies.motion_errors.compute.degradation`, the UAV's errors
    only, the same seeds as the nominal design's) of one robust design ``res`` (an AO result), judged against the
    nominal scenario ``scn``'s d_min (what C5–C6 promise the user; the tightened values only steer the design)."""
    from ...study.run_extras import slots_frame
    from ..motion_errors.compute import degradation

    return degradation(scn, slots_frame(res), run_id, motion, imaging, platforms=("uav",))
