"""Algorithm 1: alternating optimization of power (Prop. 1) and trajectory (P8).

Each iteration k:

1. capped water-filling at the current trajectory q^(k−1) → P^(k);
2. (P8) around q^(k−1) at the powers P^(k) → candidate q^(k), V^(k);
3. the candidate's headings are recomputed from its flight direction, and the
   **true** objective of (P1) and the **original** constraints C1–C9 are
   evaluated; the candidate is accepted only if the solver returned a point
   (``optimal``, or ``optimal_inaccurate``: Clarabel's almost-solved point, judged by
   the same checks), it is feasible and its true sum rate is not lower than that of
   (q^(k−1), P^(k)). Otherwise the trust region shrinks (÷ ``trust_region_shrink``, 4) and P8 is
   solved again; it grows (× ``trust_region_grow``, 2) after an accepted step. A rejected step shorter
   than the shrunk radius would be solved again to the same answer (it is feasible in the smaller box and
   optimal in the larger one), so the radius keeps shrinking until it is below the rejected step's
   length (:func:`shrunk_radius_m`): the radii solved are the same as dividing by 4 once per solve, without
   the solves that cannot change the step.

So the objective history is nondecreasing by construction (``AOOptions.monotone_safeguard``; with it
off, every feasible optimal step is accepted, as Algorithm 1 is printed, outcome ``accepted_worse``). The loop stops
when ξ = |R^(k) − R^(k−1)| / R^(k) ≤ ``tol`` (status ``converged``), when no
improving step exists down to the smallest trust region (``converged``, with
that stop reason), or at ``max_iter`` (``iteration_cap``).

Tolerance: the paper's 10⁻¹⁰ (Algorithm 1 reuses the symbol δ for it) is
below what an interior-point solve delivers -- Clarabel's default relative gap
is 1e-8 -- so successive objectives differ by solver noise long before that.
The default here is 1e-6.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.docstrings import fill
from ..core.feasibility import FeasibilityReport, check_solution
from ..core.scenario import Scenario
from .compiled import problem_for
from .infeasibility import Evidence, certificate, phase_one
from .options import AOOptions, Errata, ProblemTooLarge, check_problem_size  # noqa: F401 - re-exported
from .power import PowerAllocation, PowerCase, capped_water_filling
from .start import ScenarioInfeasible, initial_trajectory  # noqa: F401 - re-exported
from .trajectory import Linearization, TrajectoryProblem


@dataclass(frozen=True)
class IterationRecord:
    """One solve of (P8) inside the AO (several per iteration when steps are rejected)."""

    iteration: int
    attempt: int
    objective_bps: float  # true Σ R(n) of the accepted iterate after this attempt
    candidate_bps: float | None  # true Σ R(n) of the candidate (None if the solver failed)
    surrogate_bps: float | None  # Σ R̃(n) at the candidate (frozen headings)
    solver_status: str
    compile_s: float
    solve_s: float
    accepted: bool
    trust_region_m: float
    note: str = ""
    #: why: 'accepted', 'accepted_worse' (without the monotone safeguard), 'accepted_infeasible' (diagnostic
    #: runs only), 'rejected_solver',
    #: 'rejected_infeasible' or 'rejected_worse'
    outcome: str = "accepted"
    #: the candidate's largest position change from the linearization point, max over slots and x, y, z [m]
    #: (the trust region's norm; None if the solver failed)
    step_m: float | None = None


@dataclass(frozen=True)
class AOResult:
    """Everything one AO run produced. Arrays are per slot (n = 1..N); None when infeasible."""

    scenario: Scenario
    options: AOOptions
    #: 'converged' | 'iteration_cap' (a verified solution) | 'infeasible' (with a certificate) |
    #: 'no_feasible_start' (no start found, with phase I's best violation) | 'solver_failure' |
    #: 'violates_constraints' (diagnostic runs only)
    status: str
    stop_reason: str
    iterations: int
    history: tuple[IterationRecord, ...]
    objective_history_bps: tuple[float, ...]  # R^(0), R^(1), ... (accepted iterates)
    iterates_m: tuple[np.ndarray, ...]  # accepted trajectories q^(0), q^(1), ...
    wall_s: float
    uav_m: np.ndarray | None = None
    speed_mps: np.ndarray | None = None
    heading_rad: np.ndarray | None = None
    beam_m: np.ndarray | None = None
    haps_m: np.ndarray | None = None
    power_w: np.ndarray | None = None
    sar_snr: np.ndarray | None = None
    range_resolution_m: np.ndarray | None = None
    azimuth_resolution_m: np.ndarray | None = None
    propulsion_w: np.ndarray | None = None
    rate_bps: np.ndarray | None = None
    sum_rate_bps: float | None = None
    power_case: str | None = None
    floor_energy_ratio: float | None = None  # Σ L̃_n δ / E^s at the final trajectory
    feasibility: FeasibilityReport | None = None
    infeasible_constraint: str | None = None
    #: why there is no solution ('infeasible': a certificate; 'no_feasible_start': the phase-I search),
    #: or how the start was found when the heuristic failed and phase I succeeded
    evidence: Evidence | None = None

    @property
    def compile_s(self) -> float:
        return float(sum(r.compile_s for r in self.history))

    @property
    def solve_s(self) -> float:
        return float(sum(r.solve_s for r in self.history))


def _true_state(scn: Scenario, q, heading_rad):
    geo = model.geometry(scn, q, heading_rad)
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, geo.haps_to_beam_sq_m2)
    return geo, a, model.bistatic_power_floor(scn, geo)


def _water_fill(scn: Scenario, a, floor) -> PowerAllocation:
    return capped_water_filling(a, floor, scn.p_max_w, scn.isarac_energy_j, scn.slot_s)


def _h_of(scn: Scenario, speed):
    return ph.induced_velocity_ratio(speed, scn.v0_mps)


@dataclass(frozen=True)
class Iterate:
    """One point of Algorithm 1: trajectory, speeds, headings, powers and the true state there."""

    uav_m: np.ndarray
    speed_mps: np.ndarray
    heading_rad: np.ndarray
    geo: model.Geometry
    a: np.ndarray  # a_n, the user's gain per watt (Prop. 1) [1/W]
    floor_w: np.ndarray  # L̃_n [W]
    alloc: PowerAllocation
    sum_rate_bps: float

    @property
    def power_w(self) -> np.ndarray:
        return self.alloc.power_w


def _heading_rule(scn: Scenario, options: AOOptions) -> Callable[[np.ndarray], np.ndarray]:
    fixed = options.heading_rad
    if fixed is not None:
        return lambda q: np.full(scn.n_slots, float(fixed))
    return lambda q: ph.flight_heading(q, scn.uav_start_m)


def _start(scn: Scenario, options: AOOptions, initial, heading_of, phase_progress=None
           ) -> tuple[Iterate | None, Evidence | None, str]:
    """The first iterate, or (None, evidence, reason) when there is none (see the module docstring)."""
    evidence = None
    if initial is None:
        cert = certificate(scn)
        if cert is not None:
            return None, cert, cert.message
        try:
            q, V = initial_trajectory(scn, options.heading_rad,
                                      heading_offset_rad=math.radians(options.start_heading_offset_deg),
                                      speed_factor=options.start_speed_factor, profile=options.start_profile)
        except ScenarioInfeasible as exc:
            if options.heading_rad is not None:  # phase I steers the heading freely; a fixed one is reported
                return None, Evidence("phase_one", exc.constraint, str(exc), math.inf), str(exc)
            evidence = phase_one(scn, options.feasibility_tol, maxiter=options.phase_one_max_iter,
                                 progress=phase_progress)
            if evidence.start_point is None:
                return None, evidence, f"start heuristic: {exc}; {evidence.message}"
            q, V = evidence.start_point
    else:
        q, V = (np.asarray(initial[0], float), np.asarray(initial[1], float))
    gamma = heading_of(q)
    geo, a, floor = _true_state(scn, q, gamma)
    alloc = _water_fill(scn, a, floor)
    if alloc.case is PowerCase.INFEASIBLE:
        c = "C4 with C8" if alloc.infeasibility.slots_above_pmax else "C4 with C9"
        msg = f"initial trajectory: {alloc.infeasibility.message()}"
        return None, Evidence("phase_one", c, msg, math.inf), msg
    rep = check_solution(scn, q, V, alloc.power_w, geo.heading_rad, options.feasibility_tol)
    if not rep.feasible:
        msg = f"initial trajectory: {rep.summary()}"
        return None, Evidence("phase_one", ",".join(rep.violated()), msg, max(rep.violation.values())), msg
    return Iterate(q, V, gamma, geo, a, floor, alloc, model.sum_rate_bps(scn, geo, alloc.power_w)), evidence, ""


@fill()
def power_step(scn: Scenario, it: Iterate) -> Iterate:
    """Step 1 of an iteration: capped water-filling (Prop. 1) at the current trajectory, kept if not worse.

    %(scenario)s
    it : Iterate
        The current iterate (trajectory [m], speeds [m/s], powers [W]) [-].

    Returns
    -------
    Iterate
        The iterate with the water-filled powers if they do not lower the sum rate, else ``it`` [-].
    """
    alloc = _water_fill(scn, it.a, it.floor_w)
    if alloc.case is PowerCase.INFEASIBLE:
        return it
    rate = model.sum_rate_bps(scn, it.geo, alloc.power_w)
    if rate < it.sum_rate_bps:  # never lose to round-off in the water level
        return it
    return replace(it, alloc=alloc, sum_rate_bps=rate)


@fill()
def trajectory_step(scn: Scenario, options: AOOptions, prob: TrajectoryProblem, it: Iterate, iteration: int,
                    attempt: int, trust_region_m: float, heading_of) -> tuple[IterationRecord, Iterate | None]:
    """Steps 2-3: one solve of (P8) around ``it`` at its powers, judged on the true objective and C1–C9.

    %(scenario)s
    options : AOOptions
        The AO's options [-].
    prob : TrajectoryProblem
        The compiled (P8) [-].
    it : Iterate
        The current iterate [-].
    iteration : int
        The AO iteration [1].
    attempt : int
        The attempt within it (after a rejected one, with a smaller trust region) [1].
    trust_region_m : float
        Trust-region radius [m].
    heading_of : callable
        Trajectory (N, 3) [m] -> beam headings (N,) [rad].

    Returns
    -------
    tuple of IterationRecord and Iterate or None
        The record of the attempt and the accepted iterate (None if rejected) [-].
    """
    P = it.power_w
    step = prob.solve(Linearization(it.uav_m, it.speed_mps, _h_of(scn, it.speed_mps), it.heading_rad, P),
                      trust_region_m)
    note, cand_R, new, outcome, step_m = "", None, None, "rejected_solver", None
    if step.uav_m is None:  # neither 'optimal' nor 'optimal_inaccurate': no point to judge
        note = f"solver status {step.status}"
    else:
        step_m = float(np.max(np.abs(step.uav_m - it.uav_m)))
        g_new = heading_of(step.uav_m)
        geo_n, a_n, floor_n = _true_state(scn, step.uav_m, g_new)
        cand_R = model.sum_rate_bps(scn, geo_n, P)
        rep = check_solution(scn, step.uav_m, step.speed_mps, P, g_new, options.feasibility_tol)
        if not rep.feasible and options.enforce_feasibility:
            note, outcome = "candidate " + rep.summary(), "rejected_infeasible"
        elif cand_R < it.sum_rate_bps and options.monotone_safeguard:
            note, outcome = f"true objective decreased by {it.sum_rate_bps - cand_R:.6g} bit/s", "rejected_worse"
        else:
            outcome = "accepted" if rep.feasible else "accepted_infeasible"
            note = "" if rep.feasible else "accepted although " + rep.summary()
            if step.status != "optimal":
                note = (note + "; " if note else "") + f"solver status {step.status}, the step verified on C1–C9"
            if cand_R < it.sum_rate_bps:  # only without the safeguard
                outcome, note = "accepted_worse", f"true objective decreased by {it.sum_rate_bps - cand_R:.6g} bit/s"
            new = Iterate(step.uav_m, step.speed_mps, g_new, geo_n, a_n, floor_n, it.alloc, cand_R)
    rate = new.sum_rate_bps if new is not None else it.sum_rate_bps
    rec = IterationRecord(iteration, attempt, rate, cand_R, step.surrogate_bps, step.status, step.compile_s,
                          step.solve_s, new is not None, trust_region_m, note, outcome, step_m)
    return rec, new


def shrunk_radius_m(trust_region_m: float, shrink: float, step_m: float | None) -> float:
    """The trust region after a rejected step: ÷ ``shrink`` until it is below the rejected step's length.

    (P8) is convex, so its solution in a radius that still contains the rejected step (every slot's x, y, z
    within ``step_m`` of the linearization point) is that step again: solving it would be rejected again.
    Dividing until the radius binds skips those solves and keeps the radii that are solved.

    Parameters
    ----------
    trust_region_m : float
        The radius the step was solved in [m].
    shrink : float
        The divisor, > 1 (``AOOptions.trust_region_shrink``) [-].
    step_m : float or None
        The rejected step's length in the trust region's norm (None: the solver failed, divide once) [m].

    Returns
    -------
    float
        The next radius [m] (not clipped to the smallest; the caller stops there).
    """
    tr = trust_region_m / shrink
    if step_m is not None:
        while tr >= step_m and tr > 0:
            tr /= shrink
    return tr


def _finalize(scn: Scenario, options: AOOptions, it: Iterate, status: str, reason: str, k: int, history,
              objective, iterates, t_start: float, evidence) -> AOResult:
    """The final evaluation with the original functions, and the independent check against C1–C9."""
    q, V, P, geo = it.uav_m, it.speed_mps, it.power_w, it.geo
    rep = check_solution(scn, q, V, P, it.heading_rad, options.feasibility_tol)
    if options.enforce_feasibility:
        rep.raise_if_infeasible()
    elif not rep.feasible:
        status, reason = "violates_constraints", f"diagnostic run (enforce_feasibility=False): {rep.summary()}"
    return AOResult(
        scn, options, status, reason, k, tuple(history), tuple(objective), tuple(iterates),
        time.perf_counter() - t_start, uav_m=q, speed_mps=V, heading_rad=it.heading_rad, beam_m=geo.beam_m,
        haps_m=geo.haps_m, power_w=P, sar_snr=model.sar_snr(scn, geo, P),
        range_resolution_m=model.range_resolution_m(scn, geo),
        azimuth_resolution_m=model.azimuth_resolution_m(scn, geo, V),
        propulsion_w=model.propulsion_power(scn, V), rate_bps=ph.achievable_rate(P * it.a, scn.comm_bandwidth_hz),
        sum_rate_bps=it.sum_rate_bps, power_case=it.alloc.case.value,
        floor_energy_ratio=float(np.sum(it.floor_w) * scn.slot_s / scn.isarac_energy_j), feasibility=rep,
        evidence=evidence)


@fill()
def run_ao(scn: Scenario, options: AOOptions = AOOptions(),
           progress: Callable[[IterationRecord], None] | None = None,
           initial: tuple[np.ndarray, np.ndarray] | None = None,
           problem: TrajectoryProblem | None = None,
           phase_progress: Callable[[str], None] | None = None) -> AOResult:
    """Run Algorithm 1 on ``scn``; see the module docstring.

    ``progress`` is called with each :class:`IterationRecord` as it happens, ``phase_progress`` with a line
    of text as phase I goes (it runs only when the start heuristic fails, for at most 3 ×
    ``options.phase_one_max_iter`` solves of a problem of (P8)'s size). At most ``options.max_solves`` (P8)
    solves are made in all.
    ``initial`` overrides the initial (q, V) (it is checked like any iterate).
    ``problem`` reuses an already built :class:`TrajectoryProblem` for ``scn``.
    The returned solution has passed :func:`~reproisar.core.feasibility.check_solution`;
    a violation raises :class:`~reproisar.core.feasibility.FeasibilityError`.

    %(scenario)s
    options : AOOptions, optional
        The AO's options [-].
    progress : callable, optional
        Called with each :class:`IterationRecord` [-].
    initial : tuple of (N, 3) and (N,) arrays, optional
        The initial trajectory [m] and speeds [m/s].
    problem : TrajectoryProblem, optional
        An already built (P8) for ``scn`` [-].
    phase_progress : callable, optional
        Called with a line of text as phase I goes [-].

    Returns
    -------
    AOResult
        The solution (positions [m], speeds [m/s], powers [W], sum rate [bit/s]) or the status and evidence of
        why none [-].
    """
    check_problem_size(scn, options)
    t_start = time.perf_counter()
    heading_of = _heading_rule(scn, options)
    it, evidence, why = _start(scn, options, initial, heading_of, phase_progress)
    if it is None:
        status = "infeasible" if evidence.kind == "certificate" else "no_feasible_start"
        return AOResult(scn, options, status, why, 0, (), (), (), time.perf_counter() - t_start,
                        infeasible_constraint=evidence.constraint, evidence=evidence)
    prob = problem if problem is not None else problem_for(scn, options.errata, options.solver_options,
                                                           options.dpp, options.heading_model)
    objective, iterates, history = [it.sum_rate_bps], [it.uav_m.copy()], []
    tr = options.trust_region_m
    status, reason = "iteration_cap", f"reached max_iter = {options.max_iter}"
    k = 0
    for k in range(1, options.max_iter + 1):
        it = power_step(scn, it)
        new, attempt = None, 0
        while new is None:
            if len(history) >= options.max_solves:
                break
            attempt += 1
            rec, new = trajectory_step(scn, options, prob, it, k, attempt, tr, heading_of)
            history.append(rec)
            if progress is not None:
                progress(rec)
            if new is not None:
                tr = min(tr * options.trust_region_grow, options.trust_region_max_m)
                break
            tr = shrunk_radius_m(tr, options.trust_region_shrink, rec.step_m)
            if tr < options.trust_region_min_m:
                tr = options.trust_region_min_m
                break
        if new is None and len(history) >= options.max_solves:
            if it.sum_rate_bps > objective[-1]:
                objective.append(it.sum_rate_bps)
                iterates.append(it.uav_m.copy())
            status, reason = "iteration_cap", (f"reached max_solves = {options.max_solves} (P8) solves in iteration "
                                               f"{k} (the AO's work bound, AOOptions.max_solves)")
            break
        if new is None:
            if it.sum_rate_bps > objective[-1]:  # the power step alone still improved the objective
                objective.append(it.sum_rate_bps)
                iterates.append(it.uav_m.copy())
            tried = [r for r in history if r.iteration == k]
            if all(r.candidate_bps is None for r in tried):
                status, reason = "solver_failure", ("(P8) returned no point (neither optimal nor optimal_inaccurate) "
                                                    "at any trust region in "
                                                    f"iteration {k} (last: {tried[-1].solver_status}); the "
                                                    "returned iterate is the last accepted one")
            else:
                status, reason = "converged", ("no improving feasible step down to the smallest trust region "
                                               f"({options.trust_region_min_m} m): stationary to solver precision")
            break
        r_old, it = it.sum_rate_bps, new
        objective.append(it.sum_rate_bps)
        if options.keep_iterates:
            iterates.append(it.uav_m.copy())
        xi = abs(it.sum_rate_bps - r_old) / abs(it.sum_rate_bps) if it.sum_rate_bps != 0 else 0.0
        if xi <= options.tol:
            status, reason = "converged", f"ξ = {xi:.3e} ≤ tol = {options.tol:g}"
            break
    return _finalize(scn, options, it, status, reason, k, history, objective, iterates, t_start, evidence)
