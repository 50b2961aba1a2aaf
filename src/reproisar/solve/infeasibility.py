"""Evidence before a scenario is called infeasible: closed-form certificates and a Phase-I search.

A run is reported ``infeasible`` only with a certificate: a bound that no trajectory can beat.
When no certificate applies and the documented start heuristic
(:func:`reproisar.solve.start.initial_trajectory`) finds no feasible point, :func:`phase_one` searches
for one; if it fails too, the run is reported ``no_feasible_start`` with the smallest worst
normalized violation it reached (the number a reader needs to judge how close it came), never
``infeasible``.

Certificates (each a lower bound over every trajectory allowed by C1, C2 and C7):

* **C6 with C2 and C7** -- C6 needs V_n ≥ λ z_n / (d_min^a T_w cos α) ≥ that at z_min; above V
  no speed is allowed.
* **C3 with C6** -- the propulsion energy is at least N δ min P(V) over the speeds C6 allows at
  z_min (eq 4), so above E no trajectory is allowed.
* **C4 with C8 / C9** -- the power floor of slot n is L̃_n = SNR_min ‖p_n − q_c^n‖² ‖q_n − q_c^n‖² / K
  (eq 9). ‖q_n − q_c^n‖² = z_n² / cos² α with z_n ≥ max(z_min, z_0 − n δ V), and ‖p_n − q_c^n‖² ≥ H² + ρ_n² where
  ρ_n is the horizontal distance from p_n to the nearest beam centre reachable in n slots
  (‖q_0 − p_n‖_xy − n δ V − z_max tan α, at least 0). A floor above P_max in some slot (C8), or a
  floor energy Σ L_n δ above E^s (C9), is a certificate.

Phase I minimizes, over (q, V) inside the bounds of C2 and C7, the largest violation of C1, C3,
C5, C6 and, with the powers set to their floor L̃_n (so C4 holds), of C8 and C9 in log form. It
runs scipy's SLSQP from the start family of :data:`PHASE_ONE_STARTS` and keeps the best point,
judged by :func:`reproisar.core.feasibility.check_solution` on the original constraints. SLSQP gets the
merit's Jacobian from grouped forward differences: each violation of slot n depends on slots n and n − 1
only, so stepping one kind of variable in every other slot at once gives the whole Jacobian in eight
evaluations at any N (the same numbers as stepping one variable at a time; 4N + 1 evaluations before).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from ..core import model
from ..core import physics as ph
from ..core.feasibility import DEFAULT_TOL, check_solution
from ..core.scenario import Scenario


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


def power_floor_lower_bound_w(scn: Scenario) -> np.ndarray:
    """A lower bound on the power floor L̃_n of every slot over every allowed trajectory [W] (N,).

    Parameters
    ----------
    scn : Scenario
        The scenario [-].

    Returns
    -------
    numpy.ndarray, shape (N,)
        The bound on L̃_n [W].
    """
    p = model.haps_orbit(scn)
    q0 = model.uav_start(scn)
    n = model.slot_indices(scn)
    reach = n * scn.slot_s * scn.v_max_mps + scn.z_max_m * math.tan(scn.observation_angle_rad)
    rho = np.maximum(np.hypot(p[:, 0] - q0[0], p[:, 1] - q0[1]) - reach, 0.0)
    d_p2 = scn.haps_altitude_m ** 2 + rho ** 2
    z_low = np.maximum(scn.z_min_m, scn.uav_z0_m - n * scn.slot_s * scn.v_max_mps)  # C1, C2, C7 from z_0
    d_q2 = (z_low / math.cos(scn.observation_angle_rad)) ** 2
    return ph.bistatic_power_floor(d_p2, d_q2, scn.snr_min, scn.sar_link_constant)


def certificate(scn: Scenario) -> Evidence | None:
    """A closed-form proof that ``scn`` has no feasible point, or None (see the module docstring).

    Parameters
    ----------
    scn : Scenario
        The scenario [-].

    Returns
    -------
    Evidence or None
        The certificate, with the constraint it proves infeasible and its margin [1], or None [-].
    """
    v_c6 = _min_azimuth_speed(scn, scn.z_min_m)
    if v_c6 > scn.v_max_mps:
        return Evidence("certificate", "C6 with C2",
                        f"C6 (azimuth resolution) needs V ≥ {v_c6:.6g} m/s even at z_min = {scn.z_min_m:g} m, above "
                        f"the speed limit V = {scn.v_max_mps:g} m/s (C2)", (v_c6 - scn.v_max_mps) / scn.v_max_mps)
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


def _floor_powers(scn: Scenario, q, gamma=None):
    geo = model.geometry(scn, q, gamma)
    return model.bistatic_power_floor(scn, geo)


def _start(scn: Scenario, heading_offset_deg: float, profile: str, speed_factor: float):
    """The straight start of :func:`reproisar.solve.start.initial_trajectory`, without its feasibility check."""

    q0 = model.uav_start(scn)
    p1 = model.haps_orbit(scn)[0]
    d = p1[:2] - q0[:2]
    gamma = (math.atan2(d[1], d[0]) if math.hypot(*d) > 1e-9 else 0.0) + math.radians(heading_offset_deg)
    v = min(max(model.min_power_speed(scn) * speed_factor, _min_azimuth_speed(scn, scn.uav_z0_m)), scn.v_max_mps)
    n = model.slot_indices(scn)[:, None]
    target = {"level": scn.uav_z0_m, "descend": scn.z_min_m, "climb": scn.z_max_m}[profile]
    vh = v if profile == "level" else v / math.sqrt(2.0)
    q = q0[None, :] + n * vh * scn.slot_s * np.array([math.cos(gamma), math.sin(gamma), 0.0])
    step = n[:, 0] * vh * scn.slot_s
    q[:, 2] = (np.maximum(scn.uav_z0_m - step, target) if target < scn.uav_z0_m
               else np.minimum(scn.uav_z0_m + step, target))
    return q, np.full(scn.n_slots, v)


def _merit_functions(scn: Scenario):
    """Phase I's merit: ``unpack``, ``violations`` (the vector bounded by t), ``constraints`` (t − violations ≥ 0),
    its Jacobian ``constraints_jac`` and the ``bounds``, over x = (q [km], V/V_max, t)."""
    N = scn.n_slots
    KM = 1000.0
    q0 = model.uav_start(scn)
    vd = scn.v_max_mps * scn.slot_s
    lo = np.r_[np.tile([-np.inf, -np.inf, scn.z_min_m / KM], N), np.zeros(N), -np.inf]
    hi = np.r_[np.tile([np.inf, np.inf, scn.z_max_m / KM], N), np.ones(N), np.inf]

    def unpack(x):
        return x[: 3 * N].reshape(N, 3) * KM, x[3 * N: 4 * N] * scn.v_max_mps, x[-1]

    def slot_terms(x):
        """Every per-slot term of the violations: row n depends on slots n and n − 1 only (their positions
        through C1 and the flight heading, its own speed), as long as every horizontal step is longer than the
        heading's ε (``ph.flight_heading``)."""
        q, v, _ = unpack(x)
        prev = ph.previous_positions(q, q0)
        c1 = (np.linalg.norm(q - prev, axis=1) - v * scn.slot_s) / vd
        prop = model.propulsion_power(scn, np.maximum(v, 0.0)) * scn.slot_s / scn.uav_energy_j
        geo = model.geometry(scn, q)
        c5 = model.range_resolution_m(scn, geo) / scn.range_resolution_min_m - 1
        c6 = (scn.wavelength_m * q[:, 2] - scn.azimuth_resolution_min_m * scn.cpi_s
              * math.cos(scn.observation_angle_rad) * v) / (scn.azimuth_resolution_min_m * scn.v_max_mps)
        floor = model.bistatic_power_floor(scn, geo)
        return np.stack([c1, prop, c5, c6, floor]), float(np.hypot(*(q - prev)[:, :2].T).min())

    def assemble(terms):
        c1, prop, c5, c6, floor = terms
        c3 = float(np.sum(prop)) - 1
        c8 = np.log(floor / scn.p_max_w)
        c9 = math.log(float(np.sum(floor)) * scn.slot_s / scn.isarac_energy_j)
        return np.concatenate([c1, [c3], c5, c6, c8, [c9]])

    def violations(x):
        return assemble(slot_terms(x)[0])

    def constraints(x):  # t − violation ≥ 0
        return x[-1] - violations(x)

    def step(x):
        """scipy's 2-point step (√ε · max(1, |x|), with the sign of x), reversed where it would leave the bounds."""
        h = math.sqrt(np.finfo(float).eps) * np.where(x >= 0, 1.0, -1.0) * np.maximum(1.0, np.abs(x))
        return np.where((x + h > hi) | (x + h < lo), -h, h)

    def constraints_jac(x):
        """∂(t − violations)/∂x by forward differences, eight evaluations at any N: the variables of one kind
        (x, y, z or V) in every other slot are stepped together, since row n sees slots n and n − 1 only;
        C3 and C9, the sums over slots, follow from the per-slot terms. A horizontal step too short for a
        flight heading (which then reaches further back) falls back to one variable at a time."""
        x = np.asarray(x, dtype=float)
        f0, shortest = slot_terms(x)
        n_rows = 4 * N + 2
        h = step(x)
        jac = np.zeros((n_rows, x.size))
        jac[:, -1] = 1.0
        if shortest <= 1e-9 + 2.0 * abs(h[: 3 * N]).max() * KM:  # a stop within reach of the step: dense
            v0 = assemble(f0)
            for j in range(x.size - 1):
                xj = x.copy()
                xj[j] += h[j]
                jac[:, j] = -(assemble(slot_terms(xj)[0]) - v0) / h[j]
            return jac
        slots = np.arange(N)
        floor0 = f0[4]
        for kind in range(4):
            for parity in (0, 1):
                group = slots[slots % 2 == parity]
                cols = 3 * group + kind if kind < 3 else 3 * N + group
                xj = x.copy()
                xj[cols] += h[cols]
                d = (slot_terms(xj)[0] - f0)  # (5, N)
                for rows_of, owner in ((slots, slots), (slots[1:], slots[:-1])):  # row m from slot m and m − 1
                    sel = owner % 2 == parity
                    m, s = rows_of[sel], owner[sel]
                    col = 3 * s + kind if kind < 3 else 3 * N + s
                    dd = d[:, m] / h[col]
                    jac[m, col] = -dd[0]  # C1
                    jac[N, col] -= dd[1]  # C3: Σ of the per-slot propulsion terms
                    jac[N + 1 + m, col] = -dd[2]  # C5
                    jac[2 * N + 1 + m, col] = -dd[3]  # C6
                    jac[3 * N + 1 + m, col] = -dd[4] / floor0[m]  # C8 = log(L_n / P_max)
                    jac[-1, col] -= dd[4] / floor0.sum()  # C9 = log(Σ L_n δ / E^s)
        return jac

    bounds = ([(None, None), (None, None), (scn.z_min_m / KM, scn.z_max_m / KM)] * N + [(0.0, 1.0)] * N
              + [(None, None)])
    return unpack, violations, constraints, constraints_jac, bounds


def _last_unit(x):
    """The gradient of Phase I's objective t (the last variable)."""
    g = np.zeros_like(x)
    g[-1] = 1.0
    return g


def _worst(scn: Scenario, q, v, tol: float):
    rep = check_solution(scn, q, v, np.minimum(_floor_powers(scn, q), np.finfo(float).max), None, tol)
    worst = max(rep.violation, key=rep.violation.get)
    return rep, worst


def phase_one(scn: Scenario, tol: float = DEFAULT_TOL, refine: int = 3, maxiter: int = 100,
              progress=None) -> Evidence:
    """Search for a feasible (q, V): every start of :data:`PHASE_ONE_STARTS`, then SLSQP from the best.

    Every start is judged by :func:`~reproisar.core.feasibility.check_solution` at the floor powers; the
    ``refine`` starts with the smallest worst violation are then refined by SLSQP on the Phase-I
    merit (``maxiter`` iterations each). Returns an :class:`Evidence` of kind 'phase_one': with
    ``start_point`` set (worst violation ≤ ``tol``) when a feasible point was found, else with the
    smallest worst normalized violation reached and its constraint.

    Work bound: ``refine`` × ``maxiter`` SLSQP iterations, a count and not a time, so that the evidence
    (and every result built on it) is the same on every machine; a refinement that reaches ``maxiter``
    is said to in the evidence. ``progress`` (a callable taking one line of text) hears of each stage, and
    of each SLSQP run every 5 s (the only use of the clock).

    Parameters
    ----------
    scn : Scenario
        The scenario [-].
    tol : float, optional
        Feasibility tolerance on each normalized violation [1].
    refine : int, optional
        Starts refined by SLSQP [1].
    maxiter : int, optional
        SLSQP iterations per refined start [1].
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
    unpack, violations, constraints, constraints_jac, bounds = _merit_functions(scn)
    n_starts = len(PHASE_ONE_STARTS)
    best = (math.inf, "", None)
    scored = []
    for k, (h, prof, f) in enumerate(PHASE_ONE_STARTS, start=1):
        q, v = _start(scn, h, prof, f)
        with np.errstate(all="ignore"):
            rep, worst = _worst(scn, q, v, tol)
        if rep.violation[worst] <= tol:
            return Evidence("phase_one", "", f"phase I: start {k} of {n_starts} (heading {h:+d}°, {prof}, "
                            f"×{f:g} speed) is feasible", rep.violation[worst], k, (q, v))
        scored.append((rep.violation[worst], worst, q, v))
        best = min(best, (rep.violation[worst], worst, (q, v)), key=lambda b: b[0])
    scored.sort(key=lambda r: r[0])
    say(f"phase I: {n_starts} starts infeasible (best worst violation {best[0]:.3e} in {best[1]}); SLSQP from the "
        f"best {refine} ({4 * scn.n_slots + 1} variables, at most {maxiter} iterations each)")
    at_bound = 0
    for j, (_, _, q, v) in enumerate(scored[:refine], start=1):
        last = [time.perf_counter(), 0]

        def tick(*_args, j=j, last=last):
            last[1] += 1
            now = time.perf_counter()
            if now - last[0] >= 5.0:
                last[0] = now
                say(f"phase I: SLSQP {j} of {refine}, iteration {last[1]} of at most {maxiter}, "
                    f"{now - t0:.0f} s")
        x0 = np.concatenate([q.ravel() / 1000.0, v / scn.v_max_mps, [0.0]])
        with np.errstate(all="ignore"):
            x0[-1] = float(np.nanmax(violations(x0)))
            if not math.isfinite(x0[-1]):
                continue
            res = minimize(lambda x: x[-1], x0, jac=_last_unit, method="SLSQP", bounds=bounds, callback=tick,
                           constraints=[{"type": "ineq", "fun": constraints, "jac": constraints_jac}],
                           options={"maxiter": maxiter})
            at_bound += int(res.nit >= maxiter)
            qq, vv, _ = unpack(res.x)
            if not np.all(np.isfinite(qq)):
                continue
            vv = np.clip(vv, 0.0, scn.v_max_mps)
            rep, worst = _worst(scn, qq, vv, tol)
        if rep.violation[worst] < best[0]:
            best = (rep.violation[worst], worst, (qq, vv))
        if best[0] <= tol:
            return Evidence("phase_one", "", f"phase I: SLSQP from the {n_starts} starts' best found a feasible "
                            "start", best[0], n_starts, best[2])
    bound = f", {at_bound} of them stopped at the iteration bound of {maxiter}" if at_bound else ""
    return Evidence("phase_one", best[1] or "initial trajectory",
                    f"phase I ({n_starts} starts, SLSQP from the best {refine}{bound}) reached a worst normalized "
                    "violation "
                    f"of {best[0]:.3e} in {best[1] or '?'} (tol {tol:g}); no certificate of infeasibility applies, "
                    "so the scenario may still be feasible", best[0], n_starts)
