"""Algorithm 1: alternating optimization of power (Prop. 1) and trajectory (P8).

Each iteration k:

1. capped water-filling at the current trajectory q^(k−1) → P^(k);
2. (P8) around q^(k−1) at the powers P^(k) → candidate q^(k), V^(k);
3. the candidate's headings are recomputed from its flight direction, and the
   **true** objective of (P1) and the **original** constraints C1–C9 are
   evaluated; the candidate is accepted only if the solver said ``optimal``,
   it is feasible and its true sum rate is not lower than that of
   (q^(k−1), P^(k)). Otherwise the trust region shrinks (÷ ``trust_region_shrink``, 4) and P8 is
   solved again; it grows (× ``trust_region_grow``, 2) after an accepted step.

So the objective history is nondecreasing by construction. The loop stops
when ξ = |R^(k) − R^(k−1)| / R^(k) ≤ ``tol`` (status ``converged``), when no
improving step exists down to the smallest trust region (``converged``, with
that stop reason), or at ``max_iter`` (``iteration_cap``).

Tolerance: the paper's 10⁻¹⁰ (Algorithm 1 reuses the symbol δ for it) is
below what an interior-point solve delivers -- Clarabel's default relative gap
is 1e-8 -- so successive objectives differ by solver noise long before that.
The default here is 1e-6.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.feasibility import FeasibilityReport, check_solution
from ..core.scenario import Scenario
from .infeasibility import Evidence, certificate, phase_one
from .options import AOOptions, Errata, ProblemTooLarge, check_problem_size  # noqa: F401 - re-exported
from .power import PowerAllocation, PowerCase, capped_water_filling
from .start import ScenarioInfeasible, initial_trajectory, min_power_speed  # noqa: F401 - re-exported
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
    #: why: 'accepted', 'accepted_infeasible' (diagnostic runs only), 'rejected_solver',
    #: 'rejected_infeasible' or 'rejected_worse'
    outcome: str = "accepted"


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
    a = model.comm_gain_per_watt(scn, geo.haps_to_beam_sq_m2)
    return geo, a, model.bistatic_power_floor(scn, geo)


def _water_fill(scn: Scenario, a, floor) -> PowerAllocation:
    return capped_water_filling(a, floor, scn.p_max_w, scn.isarac_energy_j, scn.slot_s)


def _h_of(scn: Scenario, speed):
    return ph.induced_velocity_ratio(speed, scn.v0_mps)


def run_ao(scn: Scenario, options: AOOptions = AOOptions(),
           progress: Callable[[IterationRecord], None] | None = None,
           initial: tuple[np.ndarray, np.ndarray] | None = None,
           problem: TrajectoryProblem | None = None) -> AOResult:
    """Run Algorithm 1 on ``scn``; see the module docstring.

    ``progress`` is called with each :class:`IterationRecord` as it happens.
    ``initial`` overrides the initial (q, V) (it is checked like any iterate).
    ``problem`` reuses an already built :class:`TrajectoryProblem` for ``scn``.
    The returned solution has passed :func:`~reproisar.feasibility.check_solution`;
    a violation raises :class:`~reproisar.feasibility.FeasibilityError`.
    """
    check_problem_size(scn, options)
    t_start = time.perf_counter()
    fixed = options.heading_rad
    heading_of = (lambda q: np.full(scn.n_slots, float(fixed))) if fixed is not None else (
        lambda q: ph.flight_heading(q, model.uav_start(scn)))
    evidence = None
    try:
        if initial is None:
            cert = certificate(scn)
            if cert is not None:
                return AOResult(scn, options, "infeasible", cert.message, 0, (), (), (),
                                time.perf_counter() - t_start, infeasible_constraint=cert.constraint, evidence=cert)
            try:
                q, V = initial_trajectory(scn, fixed)
            except ScenarioInfeasible as exc:
                if fixed is not None:  # phase I steers the heading freely; with a fixed one, report the start
                    raise
                evidence = phase_one(scn, options.feasibility_tol)
                if evidence.start_point is None:
                    return AOResult(scn, options, "no_feasible_start", f"start heuristic: {exc}; {evidence.message}",
                                    0, (), (), (), time.perf_counter() - t_start,
                                    infeasible_constraint=evidence.constraint, evidence=evidence)
                q, V = evidence.start_point
        else:
            q, V = (np.asarray(initial[0], float), np.asarray(initial[1], float))
        geo, a, floor = _true_state(scn, q, heading_of(q))
        alloc = _water_fill(scn, a, floor)
        if alloc.case is PowerCase.INFEASIBLE:
            raise ScenarioInfeasible("C4 with C8" if alloc.infeasibility.slots_above_pmax else "C4 with C9",
                                     f"initial trajectory: {alloc.infeasibility.message()}")
        rep = check_solution(scn, q, V, alloc.power_w, geo.heading_rad, options.feasibility_tol)
        if not rep.feasible:
            raise ScenarioInfeasible(",".join(rep.violated()), f"initial trajectory: {rep.summary()}")
    except ScenarioInfeasible as exc:
        return AOResult(scn, options, "no_feasible_start", str(exc), 0, (), (), (), time.perf_counter() - t_start,
                        infeasible_constraint=exc.constraint)

    prob = problem if problem is not None else TrajectoryProblem(scn, options.errata, options.solver_options,
                                                                   options.dpp, options.heading_model)
    gamma = heading_of(q)
    geo, a, floor = _true_state(scn, q, gamma)
    alloc = _water_fill(scn, a, floor)
    P = alloc.power_w
    R = model.sum_rate_bps(scn, geo, P)
    objective = [R]
    iterates = [q.copy()]
    history: list[IterationRecord] = []
    tr = options.trust_region_m
    status, reason = "iteration_cap", f"reached max_iter = {options.max_iter}"
    k = 0
    for k in range(1, options.max_iter + 1):
        # 1. power at q^(k-1)
        new_alloc = _water_fill(scn, a, floor)
        if new_alloc.case is not PowerCase.INFEASIBLE:
            R_wf = model.sum_rate_bps(scn, geo, new_alloc.power_w)
            if R_wf >= R:  # never lose to round-off in the water level
                alloc, P, R = new_alloc, new_alloc.power_w, R_wf
        # 2.-3. trajectory, safeguarded
        accepted = False
        attempt = 0
        while True:
            attempt += 1
            lin = Linearization(q, V, _h_of(scn, V), gamma, P)
            step = prob.solve(lin, tr)
            note, cand_R, ok, outcome = "", None, False, "rejected_solver"
            if step.status != "optimal":
                note = f"solver status {step.status}"
            else:
                g_new = heading_of(step.uav_m)
                geo_n, a_n, floor_n = _true_state(scn, step.uav_m, g_new)
                cand_R = model.sum_rate_bps(scn, geo_n, P)
                rep = check_solution(scn, step.uav_m, step.speed_mps, P, g_new, options.feasibility_tol)
                if not rep.feasible and options.enforce_feasibility:
                    note, outcome = "candidate " + rep.summary(), "rejected_infeasible"
                elif cand_R < R:
                    note, outcome = f"true objective decreased by {R - cand_R:.6g} bit/s", "rejected_worse"
                else:
                    ok, outcome = True, "accepted" if rep.feasible else "accepted_infeasible"
                    if not rep.feasible:
                        note = "accepted although " + rep.summary()
            if ok:
                q, V, gamma = step.uav_m, step.speed_mps, g_new
                geo, a, floor = geo_n, a_n, floor_n
                R_old, R = R, cand_R
                accepted = True
            history.append(IterationRecord(k, attempt, R, cand_R, step.surrogate_bps, step.status, step.compile_s,
                                           step.solve_s, ok, tr, note, outcome))
            if progress is not None:
                progress(history[-1])
            if ok:
                tr = min(tr * options.trust_region_grow, options.trust_region_max_m)
                break
            tr /= options.trust_region_shrink
            if tr < options.trust_region_min_m:
                tr = options.trust_region_min_m
                break
        if not accepted:
            if R > objective[-1]:  # the power step alone still improved the objective
                objective.append(R)
                iterates.append(q.copy())
            tried = [r for r in history if r.iteration == k]
            if all(r.solver_status != "optimal" for r in tried):
                status, reason = "solver_failure", ("(P8) did not reach status optimal at any trust region in "
                                                    f"iteration {k} (last: {tried[-1].solver_status}); the "
                                                    "returned iterate is the last accepted one")
            else:
                status, reason = "converged", ("no improving feasible step down to the smallest trust region "
                                               f"({options.trust_region_min_m} m): stationary to solver precision")
            break
        objective.append(R)
        if options.keep_iterates:
            iterates.append(q.copy())
        xi = abs(R - R_old) / abs(R) if R != 0 else 0.0
        if xi <= options.tol:
            status, reason = "converged", f"ξ = {xi:.3e} ≤ tol = {options.tol:g}"
            break

    # final evaluation with the original functions, and the independent check
    rep = check_solution(scn, q, V, P, gamma, options.feasibility_tol)
    if options.enforce_feasibility:
        rep.raise_if_infeasible()
    elif not rep.feasible:
        status, reason = "violates_constraints", f"diagnostic run (enforce_feasibility=False): {rep.summary()}"
    snr = model.sar_snr(scn, geo, P)
    res = AOResult(
        scn, options, status, reason, k, tuple(history), tuple(objective), tuple(iterates),
        time.perf_counter() - t_start, uav_m=q, speed_mps=V, heading_rad=gamma, beam_m=geo.beam_m, haps_m=geo.haps_m,
        power_w=P, sar_snr=snr, range_resolution_m=model.range_resolution_m(scn, geo),
        azimuth_resolution_m=model.azimuth_resolution_m(scn, geo, V), propulsion_w=model.propulsion_power(scn, V),
        rate_bps=model.rate_bps(scn, P, a), sum_rate_bps=R, power_case=alloc.case.value,
        floor_energy_ratio=float(np.sum(floor) * scn.slot_s / scn.isarac_energy_j), feasibility=rep,
        evidence=evidence)
    return res
