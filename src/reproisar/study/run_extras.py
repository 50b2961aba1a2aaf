"""A run's :class:`reproisar.study.record.RunRecord` from its AO result (:func:`record_of`: the slot table, the
history, the summary) and what its job computes beside the AO answer, with the solver: the AO variants of Figs.
3-4, the communication-only and single-HAPs systems and the upper bounds (:func:`run_extras`). Apart from
:mod:`reproisar.study.record` so that reading a table never imports the solver."""

from __future__ import annotations

from dataclasses import replace as _replace
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from .. import __version__
from ..core import model
from ..core import physics as ph
from .consistency import consistency
from .record import SLOT_COLUMNS, RunRecord, clean_tree

if TYPE_CHECKING:
    from ..solve.ao import AOResult


def slots_frame(res: AOResult) -> pd.DataFrame:
    """One row per slot of a feasible AO result (raises if the run was infeasible)."""
    if res.uav_m is None:
        raise ValueError(f"run is {res.status}: {res.stop_reason}; it has no slots")
    scn = res.scenario
    q = res.uav_m
    prev = ph.previous_positions(q, scn.uav_start_m)
    geo = model.geometry(scn, q, res.heading_rad)
    return pd.DataFrame({
        "slot": scn.slot_indices,
        "t_s": scn.slot_times_s,
        "x_m": q[:, 0], "y_m": q[:, 1], "z_m": q[:, 2],
        "speed_mps": res.speed_mps,
        "ground_speed_mps": np.linalg.norm(q - prev, axis=1) / scn.slot_s,
        "heading_rad": res.heading_rad,
        "beam_x_m": res.beam_m[:, 0], "beam_y_m": res.beam_m[:, 1],
        "haps_x_m": res.haps_m[:, 0], "haps_y_m": res.haps_m[:, 1], "haps_z_m": res.haps_m[:, 2],
        "power_w": res.power_w,
        "sensing_floor_w": model.bistatic_power_floor(scn, geo),
        "sar_snr_db": 10 * np.log10(res.sar_snr),
        "range_res_m": res.range_resolution_m,
        "azimuth_res_m": res.azimuth_resolution_m,
        "propulsion_w": res.propulsion_w,
        "rate_bps": res.rate_bps,
    }, columns=list(SLOT_COLUMNS))


def history_frame(res: AOResult) -> pd.DataFrame:
    """One row per solve of (P8) (accepted or rejected)."""
    return pd.DataFrame([{
        "iteration": h.iteration, "attempt": h.attempt, "objective_bps": h.objective_bps,
        "candidate_bps": h.candidate_bps, "surrogate_bps": h.surrogate_bps, "solver_status": h.solver_status,
        "accepted": h.accepted, "trust_region_m": h.trust_region_m, "compile_s": h.compile_s, "solve_s": h.solve_s,
        "step_m": h.step_m, "outcome": h.outcome, "note": h.note} for h in res.history],
        columns=["iteration", "attempt", "objective_bps", "candidate_bps", "surrogate_bps", "solver_status",
                 "accepted", "trust_region_m", "step_m", "compile_s", "solve_s", "outcome", "note"])


def summary_dict(res: AOResult, run_id: str) -> dict[str, Any]:
    o = res.options
    return {
        "run_id": run_id,
        "library_version": __version__,
        "status": res.status,
        "stop_reason": res.stop_reason,
        "infeasible_constraint": res.infeasible_constraint,
        "evidence": None if res.evidence is None else res.evidence.as_dict(),
        "sum_rate_bps": res.sum_rate_bps,
        "iterations": res.iterations,
        "p8_solves": len(res.history),
        "objective_history_bps": list(res.objective_history_bps),
        "power_case": res.power_case,
        "floor_energy_ratio": res.floor_energy_ratio,
        "feasibility": None if res.feasibility is None else {
            "feasible": res.feasibility.feasible, "tol": res.feasibility.tol,
            "worst_normalized_violation": {k: clean_tree(v) for k, v in res.feasibility.violation.items()}},
        "timings_s": {"wall": res.wall_s, "compile": res.compile_s, "solve": res.solve_s},
        "options": {"tol": o.tol, "max_iter": o.max_iter, "trust_region_m": o.trust_region_m,
                    "trust_region_grow": o.trust_region_grow, "trust_region_shrink": o.trust_region_shrink,
                    "memory_limit_gib": o.memory_limit_gib,
                    "heading_rad": o.heading_rad, "heading_model": o.heading_model, "dpp": o.dpp,
                    "errata": vars(o.errata).copy(),
                    "enforce_feasibility": o.enforce_feasibility},
        "history": [{k: clean_tree(v) for k, v in row.items()} for row in history_frame(res).to_dict("records")],
        # is the scenario physical, and where does the solution sit (reproisar.study.consistency)
        "consistency": clean_tree(consistency(res.scenario, slots_frame(res) if res.uav_m is not None else None)),
    }


#: the run whose job also solves the AO variants (:func:`ao_variants`): the paper's Fig. 3 run
VARIANT_RUN = "default"

#: the AO variants solved beside :data:`VARIANT_RUN`, from the same scenario and start: name -> what changes
VARIANTS = {
    "unguarded": "Algorithm 1 as printed: every feasible optimal step accepted (no monotone safeguard)",
    "tol_paper": "the paper's stopping tolerance ξ = 1e-10 (the project's is the config's ao.tol)",
    "fixed_altitude": "the altitude held at z_0 (C7 narrowed to z_0 ± 0.5 m): a planar trajectory",
}


def ao_variants(res: AOResult) -> dict[str, Any]:
    """The AO on ``res``'s scenario under each of :data:`VARIANTS` (each verified against C1–C9 like every
    run): status, iterations, sum rate, objective history and how many steps were rejected or accepted worse."""
    from ..solve.ao import run_ao

    scn, opts = res.scenario, res.options
    z0 = scn.uav_z0_m
    cases = {
        "unguarded": (scn, _replace(opts, monotone_safeguard=False)),
        "tol_paper": (scn, _replace(opts, tol=1e-10)),
        "fixed_altitude": (scn.replace(z_min_m=max(scn.z_min_m, z0 - 0.5), z_max_m=min(scn.z_max_m, z0 + 0.5)),
                           opts),
    }
    out = {}
    for name, (s, o) in cases.items():
        v = run_ao(s, o)
        outcomes = [h.outcome for h in v.history]
        out[name] = {"status": v.status, "iterations": v.iterations, "sum_rate_bps": v.sum_rate_bps,
                     "objective_history_bps": list(v.objective_history_bps),
                     "rejected_worse": outcomes.count("rejected_worse"),
                     "accepted_worse": outcomes.count("accepted_worse"),
                     "z_span_m": None if v.uav_m is None else float(np.ptp(v.uav_m[:, 2])), "tol": o.tol}
    return out


def run_extras(res: AOResult, variants: bool = False) -> dict[str, Any]:
    """What the figure tables need beside the AO answer, computed in the run's own job: the
    communication-only system (P9) and the single-HAPs system (P_H) on this run's beam centres
    (Figs. 5, 6, 9), the upper bounds on the sum rate (:mod:`reproisar.solve.bounds`) and, when
    ``variants``, the AO variants of :func:`ao_variants` (Figs. 3-4)."""
    from ..solve.baselines import communication_only, single_haps_isarac
    from ..solve.bounds import sum_rate_upper_bound

    scn = res.scenario
    comm = communication_only(scn)
    scene = res.beam_m[:, :2] if res.beam_m is not None else None
    single = single_haps_isarac(scn, scene)
    extra = {"variants": ao_variants(res)} if variants else {}
    return {
        **extra,
        "comm_only": {"status": comm.status, "sum_rate_bps": comm.sum_rate_bps},
        "single_haps": {"status": single.status, "sum_rate_bps": single.sum_rate_bps,
                        "floor_ratio": single.floor_energy_ratio, "reason": single.reason,
                        "scene": "bistatic beam centres" if scene is not None else "communication-only user"},
        "bounds": {"reachable_bps": sum_rate_upper_bound(scn, "reachable").sum_rate_bps,
                   "nadir_bps": sum_rate_upper_bound(scn, "nadir").sum_rate_bps},
    }


def record_of(res: AOResult, run_id: str, extras: bool = True, variants: bool = True) -> RunRecord:
    """The :class:`RunRecord` of an AO result (``extras``: add :func:`run_extras` to the summary, with the
    AO variants for :data:`VARIANT_RUN` unless ``variants`` is false)."""
    slots = slots_frame(res) if res.uav_m is not None else pd.DataFrame(columns=list(SLOT_COLUMNS))
    summary = summary_dict(res, run_id)
    if extras:
        summary.update(clean_tree(run_extras(res, variants=variants and run_id == VARIANT_RUN)))
    return RunRecord(run_id, res.scenario, summary, slots, history_frame(res))
