"""How far from optimal the AO can be at the sweep points of Figs. 5 and 6: a certified gap per point.

The certified gap of a point is (upper bound − best feasible sum rate) / best feasible sum rate:

* the best feasible sum rate is the larger of the paper's AO (frozen headings, the figure's run) and the AO
  with linearized headings (an extension, :class:`~reproisar.solve.options.AOOptions` ``heading_model``)
  from the same start; both are verified against the original C1–C9 before they count;
* the upper bound is the smaller of the closed-form reachable bound (:mod:`reproisar.solve.bounds`) and the
  convex relaxation (:mod:`reproisar.solve.relaxation`); both hold for every feasible point.

The optimum of (P1) lies between the two, so the gap bounds how much any method could still gain.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, Mapping

from ...core.scenario import Scenario
from ...core.status import SOLVED
from ...solve.options import AOOptions
from ...study.config import grid_run_ids
from ...study.tables import TABLES

#: the figure tables whose sweep points are certified (the certified-gap target)
CERTIFIED_TABLES = ("fig5_sum_rate_vs_T", "fig6_sum_rate_vs_pmax")


def certified_points(cfg: Mapping[str, Any]) -> list[tuple[str, str]]:
    """(table, run id) of every sweep point to certify, in the tables' order."""
    return [(t, rid) for t in CERTIFIED_TABLES for rid in grid_run_ids(cfg, TABLES[t].grid)]


def certificate(scn: Scenario, frozen_status: str, frozen_sum_rate_bps: float | None,
                options: AOOptions) -> dict[str, Any]:
    """One point's certificate: the two AO answers, the two bounds and the certified gap.

    ``frozen_*`` is the figure run's (verified) answer. A point without a verified solution has no gap
    (``certified_gap_rel`` None) and says why in ``note``.
    """
    from ...solve.ao import run_ao  # cvxpy: imported by the job, not by the workflow's config checks
    from ...solve.bounds import sum_rate_upper_bound
    from ...solve.relaxation import relaxed_upper_bound

    lin = run_ao(scn, replace(options, heading_model="linearized"))
    reach = sum_rate_upper_bound(scn, "reachable").sum_rate_bps
    relaxed = relaxed_upper_bound(scn)
    answers = {"frozen headings (paper)": frozen_sum_rate_bps if frozen_status in SOLVED else None,
               "linearized headings": lin.sum_rate_bps if lin.status in SOLVED else None}
    solved = {k: v for k, v in answers.items() if v is not None}
    bound = min(reach, relaxed.sum_rate_bps)
    row = {"frozen_status": frozen_status, "frozen_sum_rate_bps": answers["frozen headings (paper)"],
           "linearized_status": lin.status, "linearized_sum_rate_bps": answers["linearized headings"],
           "reachable_bound_bps": reach, "relaxed_bound_bps": relaxed.sum_rate_bps,
           "relaxed_mu_per_j": relaxed.mu_per_j, "relaxed_solves": relaxed.evaluations,
           "relaxed_failed_solves": relaxed.failed, "upper_bound_bps": bound,
           "tighter_bound": "relaxed" if relaxed.sum_rate_bps < reach else "reachable"}
    if not solved:
        return {**row, "best_sum_rate_bps": None, "best_from": None, "frozen_gap_rel": None,
                "certified_gap_rel": None, "note": "no verified solution at this point"}
    best_from = max(solved, key=solved.get)
    best = solved[best_from]
    frozen = answers["frozen headings (paper)"]
    return {**row, "best_sum_rate_bps": best, "best_from": best_from,
            "frozen_gap_rel": (bound - frozen) / frozen if frozen is not None else None,
            "certified_gap_rel": (bound - best) / best, "note": ""}
