"""A convex relaxation of (P1) whose optimum bounds the optimal sum rate from above.

The closed-form bounds of :mod:`reproisar.solve.bounds` give every slot its own
best case: slot n may spend the whole propulsion budget flying straight at the
HAPs' ground point p_n, whichever n it is. A real trajectory is one path for
all slots, and the HAPs moves. This bound keeps that coupling. It maximizes
over one trajectory q_1..q_N [km], one speed profile and beam centres c_n,
subject to relaxed constraints that every feasible point of (P1) satisfies:

* C1, C2, C7 exactly: ‖q_n − q_{n−1}‖ ≤ V_n δ, 0 ≤ V_n ≤ V, z_min ≤ z_n ≤ z_max;
* C3 with eq (4) replaced by its lower convex envelope P̆ ≤ P: Σ P̆(V_n) δ ≤ E;
* eq (3) relaxed from "c_n on the circle of radius z_n tan α about q_n, to the
  right of the flight direction" to the disc ‖c_n − q_n^xy‖ ≤ z_n tan α;
* C4, C5, C6 dropped (they only remove points).

The powers are handled by weak duality. For any μ ≥ 0 and any (P, ρ) with
Σ P_n δ ≤ E^s (C9) and 0 ≤ P_n ≤ P_max (C8),

    Σ R(P_n, ρ_n) ≤ μ E^s + Σ g(ρ_n; μ),   g(ρ; μ) = max_{0 ≤ P ≤ P_max} R(P, ρ) − μ δ P,

where ρ_n = ‖p_n − c_n‖ is the horizontal HAPs-to-user distance and
R(P, ρ) = B log2(1 + G P / (H² + ρ²)) (G = G_t G_r^c ρ0 / σ̃0²). g is
non-increasing in ρ, so it lies below the step function that takes g(ρ_k) on
[ρ_k, ρ_{k+1}] of a grid; every edge of the upper concave hull of that step
function is a line above g everywhere. With t_n ≤ each of a few such lines
and ρ_n ≥ ‖p_n − c_n‖ the problem is a second-order cone program, and

    Φ(μ) = μ E^s + max Σ t_n

is an upper bound on (P1) for *every* μ ≥ 0. The bound reported is the
smallest Φ over a one-dimensional search in μ (each evaluation is valid by
itself, so the search only has to be good, not exact), raised by
:data:`SOLVER_MARGIN_REL` for Clarabel's stopping tolerance.

What the relaxation gives away, and so what limits the bound: the disc of
eq (3) lets the beam lead the UAV towards the HAPs while the UAV flies
straight at it. The paper's side-looking beam (right of the flight
direction) cannot do both at once; that coupling of heading and progress is
not convex, and it is the main part of the remaining gap. Second, the rate is
not jointly concave in (P, ρ) (nearly bilinear on a weak link), so the lines
above g overestimate it where the power and the distance trade against each
other; over long apertures this costs more than the coupled geometry gains,
and the closed-form bound is then the tighter one (keeping P_n as variables
with tangent cuts in P, instead of one multiplier, gives the same values).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import cvxpy as cp
import numpy as np
from scipy.optimize import minimize_scalar

from ..core import physics as ph
from ..core.docstrings import fill
from ..core.scenario import Scenario
from .bounds import _lower_convex_envelope, _propulsion_envelope, min_distance_sq, sum_rate_upper_bound

KM = 1000.0
#: relative allowance for Clarabel's duality-gap tolerance (1e-8) added to each Φ(μ)
SOLVER_MARGIN_REL = 1e-6


class RelaxationError(RuntimeError):
    """The relaxation's solver did not report ``optimal`` at any μ: no bound is available."""


@dataclass(frozen=True)
class RelaxedBound:
    """The relaxation's bound and how it was found."""

    sum_rate_bps: float  # min over the evaluated μ of Φ(μ), with the solver margin
    mu_per_j: float  # the μ that gave it [bit/s per J]
    horizontal_distance_m: np.ndarray  # ρ_n at that μ
    evaluations: int  # solves of the cone program
    failed: int  # solves that did not end 'optimal' (not used for the bound)


@fill()
def dual_rate(scn: Scenario, horizontal_distance_m, mu_per_j: float) -> np.ndarray:
    """g(ρ; μ) = max_{0 ≤ P ≤ P_max} B log2(1 + a(ρ) P) − μ δ P [bit/s] (module docstring).

    %(scenario)s
    horizontal_distance_m : array
        ρ = ‖p_n − c_n‖ [m].
    mu_per_j : float
        Multiplier μ ≥ 0 of C9 [bit/s per J].

    Returns
    -------
    numpy.ndarray
        g(ρ; μ), the shape of ``horizontal_distance_m`` [bit/s].
    """
    rho = np.asarray(horizontal_distance_m, dtype=float)
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, scn.haps_altitude_m ** 2 + rho ** 2)
    B, dt = scn.comm_bandwidth_hz, scn.slot_s
    if mu_per_j <= 0:
        p = np.full_like(a, scn.p_max_w)
    else:
        p = np.clip(B / (mu_per_j * dt * np.log(2.0)) - 1.0 / a, 0.0, scn.p_max_w)
    return ph.achievable_rate(p * a, scn.comm_bandwidth_hz) - mu_per_j * dt * p


@fill()
def majorant_lines(scn: Scenario, mu_per_j: float, rho_max_m: float, n_grid: int = 4001):
    """Edges of a concave piecewise-linear majorant of g(·; μ) on [0, ρ_max].

    %(scenario)s
    mu_per_j : float
        Multiplier μ ≥ 0 of C9 [bit/s per J].
    rho_max_m : float
        Largest ρ [m].
    n_grid : int, optional
        Grid points on [0, ρ_max] [1].

    Returns
    -------
    tuple of three arrays
        ``(breaks_m, slopes, intercepts)``: edge j is intercepts[j] + slopes[j] ρ on [breaks[j], breaks[j+1]]
        [m, bit/s per m, bit/s].
    """
    grid = np.linspace(0.0, rho_max_m, n_grid)
    g = dual_rate(scn, grid, mu_per_j)
    xs, ys = np.repeat(grid, 2)[1:-1], np.repeat(g[:-1], 2)
    hx, neg = _lower_convex_envelope(xs, -ys)  # the upper concave hull of (x, y)
    hy = -neg
    keep = np.diff(hx) > 0
    slopes = (np.diff(hy) / np.where(keep, np.diff(hx), 1.0))[keep]
    intercepts = hy[:-1][keep] - slopes * hx[:-1][keep]
    return np.append(hx[:-1][keep], hx[-1]), slopes, intercepts


class RelaxedProblem:
    """The cone program of the module docstring, built once (DPP) for one scenario.

    Variables are scaled: positions in km, speed as V_n / V, propulsion power
    per slot in units of max P̆, the per-slot rate t_n in units of B.
    The lines bounding t_n are parameters (``n_lines`` per slot).
    """

    def __init__(self, scn: Scenario, n_lines: int = 8, n_propulsion_lines: int = 64):
        N, dt, ta = scn.n_slots, scn.slot_s, float(np.tan(scn.observation_angle_rad))
        self.scn, self.n_lines = scn, n_lines
        p, q0 = scn.haps_m / KM, scn.uav_start_m / KM
        self.start_gap_m = np.hypot(p[:, 0] - q0[0], p[:, 1] - q0[1]) * KM
        self.rho_max_m = float(self.start_gap_m.max() + N * dt * scn.v_max_mps + scn.z_max_m * ta)
        hv, hp, _ = _propulsion_envelope(scn)
        p_scale = float(hp.max())
        # C3: e_n above a subset of the envelope's edges (a max of fewer supporting lines is still ≤ P̆ ≤ P)
        edge = np.unique(np.searchsorted(hv, np.linspace(0.0, scn.v_max_mps, n_propulsion_lines), side="right") - 1)
        edge = edge[edge < len(hv) - 1]
        slopes = (hp[edge + 1] - hp[edge]) / (hv[edge + 1] - hv[edge])
        self.q = cp.Variable((N, 3))
        nu, e, c = cp.Variable(N), cp.Variable(N), cp.Variable((N, 2))
        self.rho, t = cp.Variable(N), cp.Variable(N)
        self.slope = cp.Parameter((N, n_lines))  # [B per km]
        self.icept = cp.Parameter((N, n_lines))  # [B]
        prev = cp.vstack([cp.reshape(cp.Constant(q0), (1, 3), order="C"), self.q[:-1]]) if N > 1 else q0[None, :]
        cons = [cp.norm(self.q - prev, axis=1) <= nu * (scn.v_max_mps * dt / KM),  # C1
                nu >= 0, nu <= 1,  # C2
                self.q[:, 2] >= scn.z_min_m / KM, self.q[:, 2] <= scn.z_max_m / KM,  # C7
                cp.sum(e) <= scn.uav_energy_j / (dt * p_scale),  # C3 with P̆
                cp.norm(c - self.q[:, :2], axis=1) <= ta * self.q[:, 2],  # eq (3) relaxed to a disc
                cp.norm(p[:, :2] - c, axis=1) <= self.rho, self.rho <= self.rho_max_m / KM,
                t[:, None] <= self.icept + cp.multiply(self.slope, cp.reshape(self.rho, (N, 1), order="C")
                                                       @ np.ones((1, n_lines)))]
        cons.append(e[:, None] >= (cp.reshape(nu, (N, 1), order="C") @ (slopes[None, :] * scn.v_max_mps)
                                   + (hp[edge] - slopes * hv[edge])[None, :]) / p_scale)
        self.problem = cp.Problem(cp.Maximize(cp.sum(t)), cons)
        assert self.problem.is_dcp(dpp=True)

    def solve(self, slopes: np.ndarray, intercepts: np.ndarray) -> tuple[str, float | None, np.ndarray | None]:
        """max Σ t_n [bit/s] with t_n below the given (N, n_lines) lines; returns (status, value, ρ [m])."""
        B = self.scn.comm_bandwidth_hz
        self.slope.value = slopes * KM / B
        self.icept.value = intercepts / B
        try:
            with warnings.catch_warnings():
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.solve(solver=cp.CLARABEL)
            status = str(self.problem.status)
        except cp.error.SolverError as exc:
            return f"solver_error: {exc}", None, None
        if status != cp.OPTIMAL:
            return status, None, None
        return status, float(self.problem.value) * B, np.asarray(self.rho.value) * KM

    def pick(self, breaks, slopes, intercepts, centres_m, half_width_m):
        """For each slot, the hull edges under ``n_lines`` points spread over centre ± half width."""
        frac = np.linspace(-1.0, 1.0, self.n_lines)
        pts = np.clip(np.asarray(centres_m)[:, None] + np.asarray(half_width_m)[:, None] * frac, 0.0, self.rho_max_m)
        j = np.clip(np.searchsorted(breaks, pts, side="right") - 1, 0, len(slopes) - 1)
        return slopes[j], intercepts[j]


@fill()
def relaxed_upper_bound(scn: Scenario, n_lines: int = 8, max_evals: int = 14) -> RelaxedBound:
    """Upper bound on the optimal sum rate of (P1) from the convex relaxation [bit/s].

    Each evaluation of Φ(μ) solves the cone program twice: with lines spread
    between the closed-form lower bound on ρ_n and the start's distance, then
    with lines around the first solution's ρ_n. Both are valid bounds; the
    smaller counts. μ is searched on a log scale around the water level of the
    closed-form bound; μ = 0 (every slot at P_max) is evaluated too.

    Raises
    ------
    RelaxationError
        If no solve ended ``optimal``.

    %(scenario)s
    n_lines : int, optional
        Lines of the majorant per solve [1].
    max_evals : int, optional
        Most evaluations of Φ(μ) [1].

    Returns
    -------
    RelaxedBound
        The bound [bit/s] with the multiplier [bit/s per J] that gives it.
    """
    prob = RelaxedProblem(scn, n_lines)
    lo = np.sqrt(np.maximum(min_distance_sq(scn, "reachable") - scn.haps_altitude_m ** 2, 0.0))
    hi = prob.start_gap_m + scn.uav_z0_m * np.tan(scn.observation_angle_rad)
    found: list[tuple[float, float, np.ndarray]] = []
    counts = {"evaluations": 0, "failed": 0}

    def phi(mu: float) -> float:
        breaks, sl, ic = majorant_lines(scn, mu, prob.rho_max_m)
        best, rho_best = np.inf, None
        centres, widths = 0.5 * (lo + hi), 0.5 * (hi - lo) + 1.0
        for _ in range(2):
            _, val, rho = prob.solve(*prob.pick(breaks, sl, ic, centres, widths))
            counts["evaluations"] += 1
            if val is None:
                counts["failed"] += 1
                break
            bound = val * (1 + SOLVER_MARGIN_REL) + mu * scn.isarac_energy_j
            if bound < best:
                best, rho_best = bound, rho
            centres, widths = rho, np.maximum(0.02 * rho, 5.0)
        if rho_best is not None:
            found.append((best, mu, rho_best))
        return best if np.isfinite(best) else 1e300

    mu0 = _water_level_mu(scn)
    phi(0.0)
    minimize_scalar(lambda x: phi(float(np.exp(x))), bounds=(np.log(mu0) - 4.0, np.log(mu0) + 2.0),
                    method="bounded", options={"maxiter": max_evals, "xatol": 1e-3})
    if not found:
        raise RelaxationError(f"the relaxation's solver ended non-optimal at all {counts['evaluations']} solves")
    best, mu, rho = min(found, key=lambda f: f[0])
    return RelaxedBound(best, mu, rho, counts["evaluations"], counts["failed"])


def _water_level_mu(scn: Scenario) -> float:
    """μ at the water level of the capped water-filling on the closed-form bound's distances [bit/s per J]."""
    ub = sum_rate_upper_bound(scn, "reachable")
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, ub.min_distance_m ** 2)
    level = float(np.max(ub.power_w + 1.0 / a))
    return scn.comm_bandwidth_hz / (np.log(2.0) * level * scn.slot_s)
