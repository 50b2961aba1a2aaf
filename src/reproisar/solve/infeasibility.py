"""Evidence before a scenario is called infeasible: closed-form certificates and a Phase-I search.

A run is reported ``infeasible`` only with a certificate: a bound that no trajectory can beat.
When no certificate applies and the documented start heuristic
(:func:`reproisar.solve.start.initial_trajectory`) finds no feasible point, :func:`phase_one` searches
for one; if it fails too, the run is reported ``no_feasible_start`` with the smallest worst
normalized violation it reached (the number a reader needs to judge how close it came), never
``infeasible``.

Certificates (each a lower bound over every trajectory allowed by C1, C2 and C7):

* **C6 with C1, C2 and C7 at slot 1** -- C6 needs V_n ≥ c z_n with c = λ / (d_min^a T_w cos α), and
  z_n ≥ z_min (C7); in slot 1, C1 also gives z_1 ≥ z_0 − V_1 δ, so V_1 ≥ c (z_0 − V_1 δ), i.e.
  V_1 ≥ c z_0 / (1 + c δ). Above V (C2) no first slot is allowed. (The bound at z_min holds in every slot.)
* **C3 with C6** -- the propulsion energy is at least N δ min P(V) over the speeds C6 allows at
  z_min (eq 4), so above E no trajectory is allowed.
* **C4 with C8 / C9** -- the power floor of slot n is L̃_n = SNR_min ‖p_n − q_c^n‖² ‖q_n − q_c^n‖² / K
  (eq 9). ‖q_n − q_c^n‖² = z_n² / cos² α with z_n ≥ max(z_min, z_0 − n δ V), and ‖p_n − q_c^n‖² ≥ H² + ρ_n² where
  ρ_n is the horizontal distance from p_n to the nearest beam centre reachable in n slots
  (‖q_0 − p_n‖_xy − n δ V − z_max tan α, at least 0). A floor above P_max in some slot (C8), or a
  floor energy Σ L_n δ above E^s (C9), is a certificate.

Phase I judges the straight starts of :data:`PHASE_ONE_STARTS`, then refines the best three by an SCA:
phase I's form of (P8) (:class:`reproisar.solve.trajectory.TrajectoryProblem` with ``phase_one=True``)
minimizes the largest normalized violation w of C1, C3, C5, C6, C8 and C9 over the trajectory, the speeds
and the powers, with C4's surrogate met exactly, inside a trust region. A step is kept when it lowers the
largest violation other than C4's, judged by :func:`reproisar.core.feasibility.check_solution` on the
original constraints with the powers at their floor L̃_n (so C4 holds). Each solve is a cone program of
(P8)'s size solved by Clarabel, so phase I's cost grows like (P8)'s; its work bound is a count of solves.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.docstrings import fill
from ..core.feasibility import DEFAULT_TOL, check_solution
from ..core.scenario import Scenario
from .options import AOOptions


@dataclass(frozen=True)
class Evidence:
    """Why a scenario has no solution: ``kind`` is 'certificate' or 'phase_one'."""

    kind: str
    constraint: str  # the constraint(s) named, e.g. 'C4 with C9'
    message: str
    worst_violation: float  # certificate: the normalized amount by which the bound fails; phase I: best reached
    starts: int = 0  # phase I: how many starts were searched
    start_point: tuple[np.ndarray, np.ndarray] | None = None  # phase I: a feasible (q, V) when one was found

    def as_dict(self) -> dict:
        return {"kind": self.kind, "constraint": self.constraint, "message": self.message,
                "worst_violation": float(self.worst_violation), "starts": self.starts}


def _min_azimuth_speed(scn: Scenario, z_m: float) -> float:
    return scn.min_speed_for_azimuth_per_m * z_m


@fill()
def power_floor_lower_bound_w(scn: Scenario) -> np.ndarray:
    """A lower bound on the power floor L̃_n of every slot over every allowed trajectory [W] (N,).

    %(scenario)s

    Returns
    -------
    numpy.ndarray, shape (N,)
        The bound on L̃_n [W].
    """
    p = scn.haps_m
    q0 = scn.uav_start_m
    n = scn.slot_indices
    reach = n * scn.slot_s * scn.v_max_mps + scn.z_max_m * math.tan(scn.observation_angle_rad)
    rho = np.maximum(np.hypot(p[:, 0] - q0[0], p[:, 1] - q0[1]) - reach, 0.0)
    d_p2 = scn.haps_altitude_m ** 2 + rho ** 2
    z_low = np.maximum(scn.z_min_m, scn.uav_z0_m - n * scn.slot_s * scn.v_max_mps)  # C1, C2, C7 from z_0
    d_q2 = (z_low / math.cos(scn.observation_angle_rad)) ** 2
    return ph.bistatic_power_floor(d_p2, d_q2, scn.snr_min, scn.sar_link_constant)


@fill()
def first_slot_speed_bound_mps(scn: Scenario) -> float:
    """The least speed C6 and C1 allow in slot 1: V_1 ≥ max(c z_min, c z_0 / (1 + c δ)) [m/s].

    C6 is λ z_1 ≤ d_min^a T_w cos α V_1, i.e. V_1 ≥ c z_1 with c = λ / (d_min^a T_w cos α); C1 bounds the
    descent of slot 1 by its own speed, z_1 ≥ z_0 − V_1 δ, and C7 gives z_1 ≥ z_min.

    %(scenario)s

    Returns
    -------
    float
        The bound on V_1 [m/s].
    """
    c = scn.min_speed_for_azimuth_per_m
    return max(c * scn.z_min_m, c * scn.uav_z0_m / (1.0 + c * scn.slot_s))


@fill()
def certificate(scn: Scenario) -> Evidence | None:
    """A closed-form proof that ``scn`` has no feasible point, or None (see the module docstring).

    %(scenario)s

    Returns
    -------
    Evidence or None
        The certificate, with the constraint it proves infeasible and its margin [1], or None [-].
    """
    v_c6 = _min_azimuth_speed(scn, scn.z_min_m)
    if v_c6 > scn.v_max_mps * (1 + DEFAULT_TOL):  # check_solution accepts C6 within DEFAULT_TOL
        return Evidence("certificate", "C6 with C2",
                        f"C6 (azimuth resolution) needs V ≥ {v_c6:.6g} m/s even at z_min = {scn.z_min_m:g} m, above "
                        f"the speed limit V = {scn.v_max_mps:g} m/s (C2)", (v_c6 - scn.v_max_mps) / scn.v_max_mps)
    v_first = first_slot_speed_bound_mps(scn)
    if v_first > scn.v_max_mps * (1 + DEFAULT_TOL):
        return Evidence("certificate", "C6 with C1 and C2",
                        f"C6 (azimuth resolution) with C1 needs V_1 ≥ c z_0 / (1 + c δ) = {v_first:.6g} m/s in the "
                        f"first slot (c = {scn.min_speed_for_azimuth_per_m:.6g} s⁻¹, z_0 = {scn.uav_z0_m:g} m, "
                        f"δ = {scn.slot_s:g} s: the UAV cannot descend far enough in one slot), above the speed "
                        f"limit V = {scn.v_max_mps:g} m/s (C2)", (v_first - scn.v_max_mps) / scn.v_max_mps)
    # eq (4) has one minimum (V*), so its least value over [v_c6, V] is at V* clipped to the interval: exact,
    # not the smallest value of a grid (which overestimates it and could call a feasible scenario infeasible)
    v_best = min(max(model.min_power_speed(scn), v_c6), scn.v_max_mps)
    e_min = float(scn.n_slots * scn.slot_s * model.propulsion_power(scn, v_best))
    if e_min > scn.uav_energy_j * (1 + DEFAULT_TOL):
        return Evidence("certificate", "C3 with C6",
                        f"C3: the least propulsion energy of any trajectory meeting C6, N δ min P(V) = {e_min:.6g} J, "
                        f"exceeds E = {scn.uav_energy_j:.6g} J", (e_min - scn.uav_energy_j) / scn.uav_energy_j)
    kappa = scn.range_cos_beta_min
    if kappa > 1 + DEFAULT_TOL:
        return Evidence("certificate", "C5",
                        f"C5 (range resolution) needs cos β_n ≥ κ = c/(B d_min^r) − sin α = {kappa:.6g} > 1, which no "
                        f"geometry meets (B = {scn.signal_bandwidth_hz:g} Hz, "
                        f"d_min^r = {scn.range_resolution_min_m:g} m)",
                        kappa - 1)
    floor = power_floor_lower_bound_w(scn)
    if floor.max() > scn.p_max_w * (1 + DEFAULT_TOL):
        n = int(np.argmax(floor))
        return Evidence("certificate", "C4 with C8",
                        f"C4: at the closest geometry any trajectory can reach, slot {n + 1} needs at least "
                        f"{floor[n]:.6g} W for SNR_min = {scn.snr_min_db:g} dB, above P_max = {scn.p_max_w:g} W (C8)",
                        (floor[n] - scn.p_max_w) / scn.p_max_w)
    e_floor = float(floor.sum() * scn.slot_s)
    if e_floor > scn.isarac_energy_j * (1 + DEFAULT_TOL):
        return Evidence("certificate", "C4 with C9",
                        f"C4: at the closest geometry any trajectory can reach, the sensing floors need at least "
                        f"Σ L_n δ = {e_floor:.6g} J for SNR_min = {scn.snr_min_db:g} dB, above E^s = "
                        f"{scn.isarac_energy_j:.6g} J (C9)", (e_floor - scn.isarac_energy_j) / scn.isarac_energy_j)
    return None


# ----------------------------------------------------------------------------- phase I
#: the documented starts of the Phase-I search: (heading offset from the direction to the HAPs [deg],
#: altitude profile, speed factor × the minimum-power speed)
PHASE_ONE_STARTS = tuple((h, prof, f) for prof in ("level", "descend", "climb") for h in (0, 90, 180, 270)
                         for f in (1.0, 3.0))
#: phase I's SCA stops once every normalized violation but C4's (which the floor powers meet) is below −this:
#: a start with a margin, not one on the boundary of the feasible set [1]
PHASE_ONE_MARGIN = 1e-3
#: phase I's trust region: the AO's default radii [m] and factors (AOOptions)
_TRUST = AOOptions()


def _floor_powers(scn: Scenario, q, gamma=None):
    geo = model.geometry(scn, q, gamma)
    return model.bistatic_power_floor(scn, geo)


def _start(scn: Scenario, heading_offset_deg: float, profile: str, speed_factor: float):
    """The straight start of :func:`reproisar.solve.start.initial_trajectory`, without its feasibility check."""

    q0 = scn.uav_start_m
    p1 = scn.haps_m[0]
    d = p1[:2] - q0[:2]
    gamma = (math.atan2(d[1], d[0]) if math.hypot(*d) > 1e-9 else 0.0) + math.radians(heading_offset_deg)
    v = min(max(model.min_power_speed(scn) * speed_factor, _min_azimuth_speed(scn, scn.uav_z0_m)), scn.v_max_mps)
    n = scn.slot_indices[:, None]
    target = {"level": scn.uav_z0_m, "descend": scn.z_min_m, "climb": scn.z_max_m}[profile]
    vh = v if profile == "level" else v / math.sqrt(2.0)
    q = q0[None, :] + n * vh * scn.slot_s * np.array([math.cos(gamma), math.sin(gamma), 0.0])
    step = n[:, 0] * vh * scn.slot_s
    q[:, 2] = (np.maximum(scn.uav_z0_m - step, target) if target < scn.uav_z0_m
               else np.minimum(scn.uav_z0_m + step, target))
    return q, np.full(scn.n_slots, v)


def _floor_check(scn: Scenario, q, v, tol: float):
    """C1–C9 at the floor powers (so C4 holds) and the flight headings: the report, the worst constraint and the
    merit, the worst normalized violation other than C4's."""
    rep = check_solution(scn, q, v, np.minimum(_floor_powers(scn, q), np.finfo(float).max), None, tol)
    worst = max(rep.violation, key=rep.violation.get)
    merit = max(val for name, val in rep.violation.items() if name != "C4")
    return rep, worst, merit


def _refine(scn: Scenario, q, v, tol: float, maxiter: int, tick):
    """Phase I's SCA from (q, V): at most ``maxiter`` solves of phase I's form of (P8), each step kept only if
    it lowers the merit of :func:`_floor_check` (its trust region then grows, else it shrinks). Stops when the
    merit reaches −:data:`PHASE_ONE_MARGIN`, when the trust region falls below its smallest value, or at
    ``maxiter``. Returns (q, V, report, worst, solves, whether it stopped at ``maxiter``)."""
    from .compiled import problem_for  # cvxpy is imported only when phase I runs
    from .trajectory import Linearization

    prob = problem_for(scn, phase_one=True)
    rep, worst, merit = _floor_check(scn, q, v, tol)
    tr = _TRUST.trust_region_m
    solves = 0
    while merit > -PHASE_ONE_MARGIN and tr >= _TRUST.trust_region_min_m:
        if solves >= maxiter:
            return q, v, rep, worst, solves, True
        lin = Linearization(q, v, ph.induced_velocity_ratio(v, scn.v0_mps), ph.flight_heading(q, scn.uav_start_m),
                            np.full(scn.n_slots, scn.p_max_w))
        step = prob.solve(lin, tr)
        solves += 1
        tick(solves)
        if step.uav_m is not None:  # 'optimal' or 'optimal_inaccurate': the check below judges it
            vv = np.clip(step.speed_mps, 0.0, scn.v_max_mps)
            rep_c, worst_c, merit_c = _floor_check(scn, step.uav_m, vv, tol)
            if merit_c < merit:
                q, v, rep, worst, merit = step.uav_m, vv, rep_c, worst_c, merit_c
                tr = min(tr * _TRUST.trust_region_grow, _TRUST.trust_region_max_m)
                continue
        tr /= _TRUST.trust_region_shrink
    return q, v, rep, worst, solves, False


@fill()
def phase_one(scn: Scenario, tol: float = DEFAULT_TOL, refine: int = 3, maxiter: int = 100,
              progress=None) -> Evidence:
    """Search for a feasible (q, V): every start of :data:`PHASE_ONE_STARTS`, then phase I's SCA from the best.

    Every start is judged by :func:`~reproisar.core.feasibility.check_solution` at the floor powers; the
    ``refine`` starts with the smallest worst violation are then refined by the SCA of phase I's form of (P8)
    (:class:`~reproisar.solve.trajectory.TrajectoryProblem` with ``phase_one=True``, solved by Clarabel: the
    largest normalized violation minimized over the same surrogates), at most ``maxiter`` solves each.
    Returns an :class:`Evidence` of kind 'phase_one': with ``start_point`` set (worst violation ≤ ``tol``)
    when a feasible point was found, else with the smallest worst normalized violation reached and its
    constraint.

    Work bound: ``refine`` × ``maxiter`` solves of a problem of (P8)'s size, a count and not a time, so
    that the evidence (and every result built on it) is the same on every machine; a refinement that
    reaches ``maxiter`` is said to in the evidence. ``progress`` (a callable taking one line of text) hears
    of each stage, and of each refinement every 5 s (the only use of the clock).

    %(scenario)s
    tol : float, optional
        Feasibility tolerance on each normalized violation [1].
    refine : int, optional
        Starts refined by the SCA [1].
    maxiter : int, optional
        Solves per refined start [1].
    progress : callable, optional
        Called with a line of text per stage [-].

    Returns
    -------
    Evidence
        Of kind 'phase_one': a feasible start point, or the smallest worst normalized violation reached [1] and
        its constraint.
    """
    say = progress if progress is not None else (lambda _msg: None)
    t0 = time.perf_counter()
    n_starts = len(PHASE_ONE_STARTS)
    best = (math.inf, "", None)
    scored = []
    for k, (h, prof, f) in enumerate(PHASE_ONE_STARTS, start=1):
        q, v = _start(scn, h, prof, f)
        with np.errstate(all="ignore"):
            rep, worst, _ = _floor_check(scn, q, v, tol)
        if rep.violation[worst] <= tol:
            return Evidence("phase_one", "", f"phase I: start {k} of {n_starts} (heading {h:+d}°, {prof}, "
                            f"×{f:g} speed) is feasible", rep.violation[worst], k, (q, v))
        scored.append((rep.violation[worst], k, q, v))
        best = min(best, (rep.violation[worst], worst, (q, v)), key=lambda b: b[0])
    scored.sort(key=lambda r: (r[0], r[1]))
    say(f"phase I: {n_starts} starts infeasible (best worst violation {best[0]:.3e} in {best[1]}); the SCA from "
        f"the best {refine} (phase I's form of (P8), at most {maxiter} solves each)")
    at_bound = 0
    for j, (_, _, q, v) in enumerate(scored[:refine], start=1):
        last = [time.perf_counter()]

        def tick(solves, j=j, last=last):
            now = time.perf_counter()
            if now - last[0] >= 5.0:
                last[0] = now
                say(f"phase I: SCA {j} of {refine}, solve {solves} of at most {maxiter}, {now - t0:.0f} s")
        with np.errstate(all="ignore"):
            qq, vv, rep, worst, _, stopped = _refine(scn, q, v, tol, maxiter, tick)
        at_bound += int(stopped)
        if rep.violation[worst] < best[0]:
            best = (rep.violation[worst], worst, (qq, vv))
        if best[0] <= tol:
            return Evidence("phase_one", "", f"phase I: the SCA from the {n_starts} starts' best found a feasible "
                            "start", best[0], n_starts, best[2])
    bound = f", {at_bound} of them stopped at the work bound of {maxiter} solves" if at_bound else ""
    return Evidence("phase_one", best[1] or "initial trajectory",
                    f"phase I ({n_starts} starts, the SCA from the best {refine}{bound}) reached a worst normalized "
                    "violation "
                    f"of {best[0]:.3e} in {best[1] or '?'} (tol {tol:g}); no certificate of infeasibility applies, "
                    "so the scenario may still be feasible", best[0], n_starts)
