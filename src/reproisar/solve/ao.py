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

import math
import numbers
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from scipy.optimize import minimize_scalar

from ..core import model
from ..core import physics as ph
from ..core.feasibility import DEFAULT_TOL, FeasibilityReport, check_solution
from .infeasibility import Evidence, certificate, phase_one
from .power import PowerAllocation, PowerCase, capped_water_filling
from ..core.scenario import Scenario
from .trajectory import Errata, Linearization, TrajectoryProblem, max_slots, memory_estimate_bytes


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
class AOOptions:
    """Settings of Algorithm 1 (not physics: those live in the Scenario)."""

    tol: float = 1e-6
    max_iter: int = 50
    trust_region_m: float = 200.0
    trust_region_min_m: float = 0.05
    trust_region_max_m: float = 5000.0
    trust_region_grow: float = 2.0  # factor after an accepted step
    trust_region_shrink: float = 4.0  # divisor after a rejected step
    errata: Errata = Errata()
    heading_rad: float | None = None  # fixed heading γ for every slot; None: flight direction
    solver_options: dict = field(default_factory=dict)
    dpp: str = "auto"  # 'auto' | 'always' | 'never': see TrajectoryProblem.solve
    #: 'frozen' (the paper's reading: γ_n fixed inside a step) or 'linearized' (an extension: the beam
    #: centre's first-order dependence on the heading, so a fixed point is stationary for (P3))
    heading_model: str = "frozen"
    feasibility_tol: float = DEFAULT_TOL
    keep_iterates: bool = True  # keep every accepted trajectory (for the iteration timeline)
    #: False only for diagnostics (measuring what a paper-literal surrogate would return): candidates are
    #: then accepted on the objective alone and a final violation gives status 'violates_constraints'
    #: (with the report) instead of an error. Never the default.
    enforce_feasibility: bool = True

    #: the memory the trajectory step may use [GiB]; a larger problem is refused before it is built
    memory_limit_gib: float = 4.0

    def __post_init__(self) -> None:
        def real(name, lo, hi, lo_open=True):
            v = getattr(self, name)
            ok = isinstance(v, numbers.Real) and not isinstance(v, bool) and math.isfinite(v)
            ok = ok and (v > lo if lo_open else v >= lo) and v <= hi
            if not ok:
                raise ValueError(f"AOOptions.{name} = {v!r} is outside its allowed range "
                                 f"{'(' if lo_open else '['}{lo:g}, {hi:g}]")
            object.__setattr__(self, name, float(v))

        real("tol", 0.0, 0.1)
        if not (isinstance(self.max_iter, numbers.Integral) and not isinstance(self.max_iter, bool)
                and 1 <= self.max_iter <= 10_000):
            raise ValueError(f"AOOptions.max_iter = {self.max_iter!r} must be an integer in [1, 10000]")
        object.__setattr__(self, "max_iter", int(self.max_iter))
        for name in ("trust_region_m", "trust_region_min_m", "trust_region_max_m"):
            real(name, 0.0, 1e6)
        real("trust_region_grow", 1.0, 100.0, lo_open=False)
        real("trust_region_shrink", 1.0, 100.0)
        real("feasibility_tol", 0.0, 1e-2)
        real("memory_limit_gib", 0.0, 1e4)
        if self.heading_rad is not None:
            real("heading_rad", -4 * math.pi, 4 * math.pi, lo_open=False)
        if self.heading_model not in ("frozen", "linearized"):
            raise ValueError(f"AOOptions.heading_model = {self.heading_model!r} must be 'frozen' or 'linearized'")
        if self.dpp not in ("auto", "always", "never"):
            raise ValueError(f"AOOptions.dpp = {self.dpp!r} must be 'auto', 'always' or 'never'")
        if not isinstance(self.errata, Errata):
            raise ValueError(f"AOOptions.errata must be an Errata; got {self.errata!r}")
        if not isinstance(self.solver_options, dict):
            raise ValueError(f"AOOptions.solver_options must be a dict; got {self.solver_options!r}")
        for name in ("keep_iterates", "enforce_feasibility"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"AOOptions.{name} must be true or false; got {getattr(self, name)!r}")
        if not self.trust_region_min_m <= self.trust_region_m <= self.trust_region_max_m:
            raise ValueError("AOOptions trust regions must satisfy 0 < trust_region_min_m <= trust_region_m <= "
                             f"trust_region_max_m; got {self.trust_region_min_m}, {self.trust_region_m}, "
                             f"{self.trust_region_max_m}")


class ProblemTooLarge(ValueError):
    """The trajectory step of this scenario would not fit in the memory limit (bad input, not a crash)."""


def check_problem_size(scn: Scenario, options: "AOOptions") -> int:
    """Refuse, before anything is built, a scenario whose trajectory step exceeds the memory limit.

    Returns the estimated peak memory [bytes]; raises :class:`ProblemTooLarge` naming N, the estimate
    and the limit (``AOOptions.memory_limit_gib``). The estimate is
    :func:`reproisar.trajectory.memory_estimate_bytes`.
    """
    use_dpp = options.dpp == "always" or (options.dpp == "auto" and scn.n_slots <= TrajectoryProblem.DPP_MAX_SLOTS)
    need = memory_estimate_bytes(scn.n_slots, use_dpp)
    limit = options.memory_limit_gib * 2 ** 30
    if need > limit:
        n_max = max_slots(limit, use_dpp)
        raise ProblemTooLarge(
            f"N = duration_s / slot_s = {scn.duration_s:g} / {scn.slot_s:g} = {scn.n_slots} slots needs about "
            f"{need / 2 ** 30:.3g} GiB in the trajectory step (dpp={'on' if use_dpp else 'off'}), above the "
            f"memory limit of {options.memory_limit_gib:g} GiB (AOOptions.memory_limit_gib); allowed: N <= {n_max}")
    return int(need)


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


class ScenarioInfeasible(Exception):
    """No feasible initial point: ``constraint`` names the binding constraint(s)."""

    def __init__(self, constraint: str, message: str):
        self.constraint = constraint
        super().__init__(message)


def min_power_speed(scn: Scenario) -> float:
    """argmin_V P(V) over [0, V_max] [m/s] (eq 4)."""
    v = np.linspace(0.0, scn.v_max_mps, 2001)
    i = int(np.argmin(model.propulsion_power(scn, v)))
    lo, hi = v[max(i - 1, 0)], v[min(i + 1, len(v) - 1)]
    if hi <= lo:
        return float(v[i])
    res = minimize_scalar(lambda s: float(model.propulsion_power(scn, s)), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-9})
    return float(res.x)


def initial_trajectory(scn: Scenario, heading_rad: float | None = None, heading_offset_rad: float = 0.0,
                       speed_factor: float = 1.0, profile: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """A feasible start for Algorithm 1, or :class:`ScenarioInfeasible` naming the constraint.

    Construction (documented assumption of this reproduction, the paper gives
    none): straight flight from q_0 towards the HAPs ground track at the first
    slot (rotated by ``heading_offset_rad``; or along a fixed ``heading_rad``),
    at ``speed_factor`` times the speed of minimum propulsion power, raised to
    what C6 needs at z_0. ``profile``: 'level' (constant z_0), 'descend' (to
    z_min at 45°), 'climb' (to z_max at 45°), or 'auto' (level, else descend
    if C4 fails at z_0). Every candidate is checked against C1–C9 with the
    water-filling powers.
    """
    if profile not in ("auto", "level", "descend", "climb"):
        raise ValueError(f"profile must be 'auto', 'level', 'descend' or 'climb'; got {profile!r}")
    if not speed_factor > 0:
        raise ValueError(f"speed_factor must be > 0; got {speed_factor!r}")
    q0 = model.uav_start(scn)
    p1 = model.haps_orbit(scn)[0]
    if heading_rad is None:
        d = p1[:2] - q0[:2]
        gamma = (float(np.arctan2(d[1], d[0])) if np.hypot(*d) > 1e-9 else 0.0) + heading_offset_rad
    else:
        gamma = float(heading_rad)
    v_mp = min_power_speed(scn)
    v_c6 = scn.min_speed_for_azimuth_per_m * max(scn.uav_z0_m, scn.z_max_m if profile == "climb" else 0.0)
    v = min(max(v_mp * speed_factor, v_c6 * (1 + 1e-9)), scn.v_max_mps)
    if v_c6 > scn.v_max_mps:
        raise ScenarioInfeasible("C6 with C2", f"C6 (azimuth resolution) needs V ≥ {v_c6:.6g} m/s at z0 = "
                                 f"{scn.uav_z0_m} m, above the speed limit V = {scn.v_max_mps} m/s (C2)")
    N, d_s = scn.n_slots, scn.slot_s
    e = float(N * d_s * model.propulsion_power(scn, v))
    if e > scn.uav_energy_j:
        raise ScenarioInfeasible("C3 with C6", f"C3: even at the minimum-power speed meeting C6 ({v:.4g} m/s) "
                                 f"the propulsion energy N δ P(V) = {e:.6g} J exceeds E = {scn.uav_energy_j:.6g} J")
    n = np.arange(1, N + 1)[:, None]
    direction = np.array([np.cos(gamma), np.sin(gamma), 0.0])

    def sloped(target_z):
        vh = v / np.sqrt(2.0)
        q = q0[None, :] + n * vh * d_s * direction
        step = n[:, 0] * vh * d_s
        q[:, 2] = (np.maximum(scn.uav_z0_m - step, target_z) if target_z < scn.uav_z0_m
                   else np.minimum(scn.uav_z0_m + step, target_z))
        return q

    level = q0[None, :] + n * v * d_s * direction
    candidates = {"level": [level], "descend": [sloped(scn.z_min_m)], "climb": [sloped(scn.z_max_m)],
                  "auto": [level] + ([sloped(scn.z_min_m)] if scn.uav_z0_m > scn.z_min_m else [])}[profile]
    last = None
    for q in candidates:
        speed = np.full(N, v)
        geo = model.geometry(scn, q, heading_rad)
        floor = model.bistatic_power_floor(scn, geo)
        alloc = capped_water_filling(model.comm_gain_per_watt(scn, geo.haps_to_beam_sq_m2), floor, scn.p_max_w,
                                     scn.isarac_energy_j, scn.slot_s)
        if alloc.case is PowerCase.INFEASIBLE:
            last = alloc.infeasibility.message()
            continue
        rep = check_solution(scn, q, speed, alloc.power_w, geo.heading_rad)
        if rep.feasible:
            return q, speed
        last = rep.summary()
    raise ScenarioInfeasible("C4" if last and "C4" in last else "initial trajectory",
                             f"no feasible initial trajectory: {last}")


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
