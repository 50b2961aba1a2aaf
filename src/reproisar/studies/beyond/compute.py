"""Beyond the paper: how good the AO's local answer is, and how it scales.

* :func:`multistart` -- the AO from a documented family of feasible initial
  trajectories (headings × altitude profiles × speeds);
* :func:`crosscheck_p3` -- the trajectory subproblem (P3) with the *true*
  objective and the *original* constraints, solved by scipy's SLSQP from the
  AO's answer and from its start, at the AO's powers;
* :func:`aperture_timing` -- AO wall time versus the number of slots.

Upper bounds on the sum rate are in :mod:`reproisar.solve.bounds`. Nothing here
writes files.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from ...core import physics as ph
from ...core.feasibility import FeasibilityReport, check_solution, residuals
from ...core.scenario import Scenario
from ...solve.ao import (
    AOOptions,
    AOResult,
    ScenarioInfeasible,
    initial_trajectory,
    run_ao,
)

#: the family of initial trajectories: heading offsets from the direction to the HAPs [deg],
#: altitude profiles and speed factors (× the minimum-power speed)
HEADING_OFFSETS_DEG = (0, 60, 120, 180, 240, 300)
PROFILES = ("level", "descend", "climb")
SPEED_FACTORS = (1.0, 2.0)


@dataclass(frozen=True)
class Start:
    label: str
    heading_offset_deg: float
    profile: str
    speed_factor: float


def start_family() -> list[Start]:
    return [Start(f"h{h:+04d}_{p}_x{f:g}", h, p, f) for h in HEADING_OFFSETS_DEG for p in PROFILES
            for f in SPEED_FACTORS]


def multistart(scn: Scenario, options: AOOptions = AOOptions(), family: list[Start] | None = None
               ) -> list[tuple[Start, AOResult | None, str]]:
    """Run the AO from every start of the family; (start, result or None, note) per start."""
    out = []
    for st in family or start_family():
        try:
            q, v = initial_trajectory(scn, heading_offset_rad=math.radians(st.heading_offset_deg),
                                      speed_factor=st.speed_factor, profile=st.profile)
        except ScenarioInfeasible as exc:
            out.append((st, None, f"infeasible start: {exc}"))
            continue
        out.append((st, run_ao(scn, options, initial=(q, v)), ""))
    return out


# --------------------------------------------------------------------------- second solver
@dataclass(frozen=True)
class CrossCheck:
    start: str
    success: bool
    message: str
    objective_bps: float
    start_objective_bps: float
    feasibility: FeasibilityReport
    uav_m: np.ndarray
    speed_mps: np.ndarray
    wall_s: float


def _p3_functions(scn: Scenario, power_w: np.ndarray):
    N = scn.n_slots
    KM = 1000.0
    q0 = scn.uav_start_m
    p = scn.haps_m
    c_rate = scn.comm_gain_constant
    ref = float(np.sum(ph.achievable_rate(power_w * (c_rate / scn.haps_altitude_m ** 2), scn.comm_bandwidth_hz)))

    def unpack(x):
        q = x[: 3 * N].reshape(N, 3) * KM
        v = x[3 * N:] * scn.v_max_mps
        return q, v

    def objective(x):
        q, _ = unpack(x)
        c = ph.beam_center(q, ph.flight_heading(q, q0), scn.observation_angle_rad)
        d2 = ph.squared_distance(p, c)
        return -float(np.sum(ph.achievable_rate(power_w * (c_rate / d2), scn.comm_bandwidth_hz))) / ref

    def constraints(x):  # C1, C3-C6 as SLSQP's g(x) ≥ 0, in their smooth forms; C2 and C7 are the bounds
        q, v = unpack(x)
        r = residuals(scn, q, v, power_w, smooth=True)
        return -np.concatenate([r[c] for c in ("C1", "C3", "C4", "C5", "C6")])

    bounds = ([(None, None), (None, None), (scn.z_min_m / KM, scn.z_max_m / KM)] * N + [(0.0, 1.0)] * N)
    return unpack, objective, constraints, bounds, ref


def crosscheck_p3(scn: Scenario, power_w, start_uav_m, start_speed_mps, label: str,
                  maxiter: int = 300) -> CrossCheck:
    """Solve (P3) -- true objective, original constraints C1-C7 at fixed powers -- with SLSQP."""
    P = np.asarray(power_w, float)
    unpack, objective, constraints, bounds, ref = _p3_functions(scn, P)
    x0 = np.concatenate([np.asarray(start_uav_m, float).ravel() / 1000.0,
                         np.asarray(start_speed_mps, float) / scn.v_max_mps])
    t = time.perf_counter()
    res = minimize(objective, x0, method="SLSQP", bounds=bounds,
                   constraints=[{"type": "ineq", "fun": constraints}],
                   options={"maxiter": maxiter, "ftol": 1e-10})
    wall = time.perf_counter() - t
    q, v = unpack(res.x)
    rep = check_solution(scn, q, v, P)
    return CrossCheck(label, bool(res.success), str(res.message), -float(res.fun) * ref,
                      -objective(x0) * ref, rep, q, v, wall)


# --------------------------------------------------------------------------- long apertures
def aperture_timing(scn: Scenario, slot_values_s, options: AOOptions = AOOptions(), repeats: int = 1):
    """AO wall time, iterations and compile/solve split for each slot length (T fixed) [list of dicts]."""
    rows = []
    for slot in slot_values_s:
        s = scn.replace(slot_s=float(slot))
        walls, res = [], None
        for _ in range(repeats):
            t = time.perf_counter()
            res = run_ao(s, options)
            walls.append(time.perf_counter() - t)
        rows.append({"n_slots": s.n_slots, "slot_s": float(slot), "wall_s": float(np.median(walls)),
                     "iterations": res.iterations, "p8_solves": len(res.history), "compile_s": res.compile_s,
                     "solve_s": res.solve_s, "status": res.status, "sum_rate_bps": res.sum_rate_bps})
    return rows


# --------------------------------------------------------------------------- tables of the studies
def multistart_rows(scn: Scenario, rid: str, options: AOOptions = AOOptions()):
    """The AO from every start of :func:`start_family` on ``scn``: (one row per start, trajectories)."""
    import pandas as pd

    rows, trajs = [], []
    for st, res, note in multistart(scn, options):
        rows.append({"run_id": rid, "duration_s": scn.duration_s, "start": st.label,
                     "heading_offset_deg": st.heading_offset_deg, "profile": st.profile,
                     "speed_factor": st.speed_factor, "status": "infeasible start" if res is None else res.status,
                     "sum_rate_bps": None if res is None else res.sum_rate_bps,
                     "iterations": None if res is None else res.iterations, "note": note})
        if res is not None and res.uav_m is not None:
            trajs.append(pd.DataFrame({"start": st.label, "slot": np.arange(1, scn.n_slots + 1),
                                       "x_m": res.uav_m[:, 0], "y_m": res.uav_m[:, 1], "z_m": res.uav_m[:, 2],
                                       "beam_x_m": res.beam_m[:, 0], "beam_y_m": res.beam_m[:, 1]}))
    return pd.DataFrame(rows), (pd.concat(trajs, ignore_index=True) if trajs else pd.DataFrame())


def multistart_summary(points, default_rates_bps):
    """Per scenario: spread and best of the multi-start sum rates against the default-start AO run."""
    import pandas as pd

    rows = []
    for m, default in zip(points, default_rates_bps):
        ok = m[m.sum_rate_bps.notna()]
        best = ok.loc[ok.sum_rate_bps.idxmax()]
        rows.append({"duration_s": float(m.duration_s.iloc[0]), "starts": len(m), "feasible_starts": len(ok),
                     "min_bps": ok.sum_rate_bps.min(), "max_bps": ok.sum_rate_bps.max(),
                     "spread_rel": (ok.sum_rate_bps.max() - ok.sum_rate_bps.min()) / ok.sum_rate_bps.max(),
                     "best_start": best.start, "default_start_bps": default,
                     "best_gain_over_default_rel": (best.sum_rate_bps - default) / default})
    return pd.DataFrame(rows).sort_values("duration_s", ignore_index=True)


def crosscheck_rows(scn: Scenario, options: AOOptions = AOOptions()):
    """(P3) by SLSQP at the AO's powers, from the AO's answer and from its start.

    Two AO variants: the paper's frozen headings (``options``) and the linearized heading model with a
    tight tolerance (an extension), to show which one ends at a stationary point of (P3).
    """
    from dataclasses import replace

    import pandas as pd

    variants = {"frozen headings (paper)": options,
                "linearized headings, tol 1e-9": replace(options, heading_model="linearized", tol=1e-9)}
    q0, v0 = initial_trajectory(scn)
    rows = []
    for name, opts in variants.items():
        res = run_ao(scn, opts)
        starts = {"from the AO answer": (res.uav_m, res.speed_mps)}
        if name.startswith("frozen"):
            starts["from the AO start"] = (q0, v0)
        for label, (q, v) in starts.items():
            cc = crosscheck_p3(scn, res.power_w, q, v, label)
            rows.append({"n_slots": scn.n_slots, "ao_variant": name, "start": label,
                         "ao_sum_rate_bps": res.sum_rate_bps, "ao_iterations": res.iterations,
                         "slsqp_message": cc.message, "slsqp_sum_rate_bps": cc.objective_bps,
                         "slsqp_minus_ao_rel": (cc.objective_bps - res.sum_rate_bps) / res.sum_rate_bps,
                         "slsqp_feasible": cc.feasibility.feasible,
                         "slsqp_worst_violation": max(cc.feasibility.violation.values()),
                         "slsqp_violated": ",".join(cc.feasibility.violated()) or "none", "slsqp_wall_s": cc.wall_s})
    return pd.DataFrame(rows)


def sensitivity_summary(points, default_claims, reasons):
    """Assumption × claim: how many values keep the default verdict, and where it flips.

    ``points``: the claims of every sensitivity point (with ``parameter`` and ``value`` columns);
    ``reasons``: parameter -> why its range is plausible (from the config).
    """
    import pandas as pd

    base = default_claims.set_index("claim_id").verdict
    rows = []
    for name, g in points.groupby("parameter", sort=False):
        row = {"parameter": name, "values": ", ".join(f"{v:g}" for v in sorted(g.value.unique())),
               "range_reason": reasons[name]}
        flips = 0
        for cid in base.index:
            sub = g[g.claim_id == cid]
            changed = sub[sub.verdict != base[cid]]
            flips += len(changed)
            row[cid] = ("same" if changed.empty else
                        "flips at " + ", ".join(f"{v:g} ({vd})" for v, vd in zip(changed.value, changed.verdict)))
        row["verdict_flips"] = flips
        rows.append(row)
    return pd.DataFrame(rows).sort_values("verdict_flips", ascending=False, ignore_index=True)
