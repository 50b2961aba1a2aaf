"""Capped water-filling (Proposition 1) for the power subproblem (P̃2).

    max_P  Σ_n log(1 + a_n P_n)   s.t.  L_n ≤ P_n ≤ P_max,   Σ_n P_n δ ≤ E^s

The exact solver :func:`capped_water_filling` finds the water level μ from the
2N sorted breakpoints of S(μ) = Σ_n [μ − 1/a_n]_{L_n}^{P_max} in O(N log N);
:func:`capped_water_filling_bisection` is the paper's bisection (footnote to
Prop. 1) kept for comparison, and :func:`capped_water_filling_cvxpy` the same
problem through cvxpy + Clarabel (the reference the tests compare against).

Multipliers and KKT residuals refer to the objective Σ ln(1 + a_n P_n); for
the rate objective Σ B log2(1 + a_n P_n) multiply them by B / ln 2.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property

import numpy as np

from ..core.docstrings import fill
from .water_level import anchored_level, bisect_level, solve_in_frame, water_level


class PowerCase(str, Enum):
    """Which case of Proposition 1 holds."""

    ENERGY_ACTIVE = "energy_active"  # case 1: Σ P δ = E^s, water level μ finite
    ALL_AT_PMAX = "all_at_pmax"  # case 2: N P_max δ ≤ E^s, every P_n = P_max
    INFEASIBLE = "infeasible"  # case 3 (or some L_n > P_max)


@dataclass(frozen=True)
class KKTCertificate:
    """Residuals of the KKT conditions, relative to max_n a_n/(1+a_n P_n) (dimensionless).

    ``primal`` : largest bound/energy violation, relative to P_max (resp. E^s);
    ``dual``   : most negative multiplier (0 when all are ≥ 0);
    ``stationarity`` : max_n |a_n/(1+a_n P_n) − λδ + ν_n − ξ_n|;
    ``complementarity`` : max of |ν_n (P_n − L_n)|, |ξ_n (P_max − P_n)|, |λ (E^s − Σ P δ)|, each scaled.
    """

    primal: float
    dual: float
    stationarity: float
    complementarity: float

    def worst(self) -> float:
        return max(self.primal, self.dual, self.stationarity, self.complementarity)

    def holds(self, tol: float = 1e-9) -> bool:
        return self.worst() <= tol


@dataclass(frozen=True)
class InfeasibilityReport:
    """Why (P̃2) has no feasible point: slots whose floor exceeds P_max, and/or the energy shortfall."""

    slots_above_pmax: tuple[int, ...]
    floor_energy_j: float
    budget_j: float

    @property
    def shortfall_j(self) -> float:
        """Energy the floors need beyond the budget, Σ L_n δ − E^s [J] (≤ 0 when the budget suffices)."""
        return self.floor_energy_j - self.budget_j

    def message(self) -> str:
        parts = []
        if self.slots_above_pmax:
            s = list(self.slots_above_pmax)
            shown = ", ".join(map(str, s[:10])) + (" ..." if len(s) > 10 else "")
            parts.append(f"C8 with C4: sensing floor L_n > P_max in {len(s)} slot(s) (0-based: {shown})")
        if self.shortfall_j > 0:
            parts.append(
                f"C9 with C4: sensing floors need Σ L_n δ = {self.floor_energy_j:.6g} J > E^s = "
                f"{self.budget_j:.6g} J (shortfall {self.shortfall_j:.6g} J)"
            )
        return "; ".join(parts)


@dataclass(frozen=True)
class PowerAllocation:
    """Result of the power subproblem. ``power_w`` is None when infeasible (never NaN).

    ``kkt`` (the :class:`KKTCertificate`) is computed on first access, so that
    the solve itself stays O(N log N) with a small constant.
    """

    case: PowerCase
    power_w: np.ndarray | None
    water_level_w: float | None  # μ; +inf in case 2 (energy multiplier zero); None if infeasible
    energy_multiplier: float | None  # λ̃ δ in the ln-objective normalization (= 1/μ); 0 in case 2
    infeasibility: InfeasibilityReport | None
    floor_energy_ratio: float  # Σ L_n δ / E^s
    problem: tuple = field(repr=False, compare=False)  # (a, L, P_max, E^s, δ) for the certificate
    kkt_rtol: float = field(default=1e-12, repr=False, compare=False)

    @property
    def feasible(self) -> bool:
        return self.case is not PowerCase.INFEASIBLE

    @cached_property
    def kkt(self) -> KKTCertificate | None:
        if self.power_w is None:
            return None
        return kkt_certificate(*self.problem, self.power_w, self.energy_multiplier, rtol=self.kkt_rtol)


def _validate(a, lower, p_max, energy_j, slot_s):
    a = np.asarray(a, dtype=float)
    if a.ndim != 1 or a.size == 0:
        raise ValueError(f"gains a_n must be a non-empty 1-D array; got shape {a.shape}")
    lower = np.asarray(lower, dtype=float)
    if lower.shape != a.shape:
        lower = np.broadcast_to(lower, a.shape).copy()
    amin, lmin = a.min(), lower.min()
    if not (amin > 0 and np.isfinite(a.max())):  # also catches NaN
        bad = int(np.flatnonzero(~(np.isfinite(a) & (a > 0)))[0])
        raise ValueError(f"gains a_n must be finite and > 0 [1/W]; a[{bad}] = {a[bad]!r}")
    if not (lmin >= 0 and np.isfinite(lower.max())):
        bad = int(np.flatnonzero(~(np.isfinite(lower) & (lower >= 0)))[0])
        raise ValueError(f"power floors L_n must be finite and >= 0 W; L[{bad}] = {lower[bad]!r}")
    for name, v in (("p_max_w", p_max), ("energy_j", energy_j), ("slot_s", slot_s)):
        if isinstance(v, bool) or not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be finite and > 0; got {v!r}")
    return a, lower, float(p_max), float(energy_j), float(slot_s)


def _infeasibility(lower, p_max, energy_j, slot_s):
    above = tuple(int(i) for i in np.flatnonzero(lower > p_max))
    floor_e = float(np.sum(lower) * slot_s)
    if above or floor_e > energy_j:
        return InfeasibilityReport(above, floor_e, energy_j)
    return None


#: the entries of (P̃2) every power solver shares (:mod:`reproisar.core.docstrings`)
_DOC = {
    "power_problem": """\
a : (N,) array
    Gain per watt a_n > 0 [1/W].
lower_w : (N,) array or float
    Sensing floors L̃_n [W].
p_max_w : float
    Peak power P_max [W].
energy_j : float
    Energy budget E^s [J].
slot_s : float
    Slot length δ [s].
""",
    "gain_floors_cap": """\
a : (N,) array
    Gain per watt a_n > 0 [1/W].
lower : (N,) array
    Sensing floors L̃_n [W].
p_max : float
    Peak power P_max [W].
""",
}


@fill(_DOC)
def kkt_certificate(a, lower, p_max, energy_j, slot_s, power_w, energy_multiplier, rtol=1e-12):
    """KKT residuals of an allocation for (P̃2); see :class:`KKTCertificate`.

    Bound multipliers are assigned only where the bound is active (within
    ``rtol``·P_max), so a wrong water level shows up as a stationarity or a
    dual-feasibility residual.

    Parameters
    ----------
    %(gain_floors_cap)s
    energy_j : float
        Energy budget E^s [J].
    slot_s : float
        Slot length δ [s].
    power_w : (N,) array
        The allocation P_n [W].
    energy_multiplier : float
        The multiplier of C9 [bit/s per J].
    rtol : float, optional
        Relative tolerance of an active bound [1].

    Returns
    -------
    KKTCertificate
        The stationarity, feasibility and complementarity residuals [bit/s per W, W, J].
    """
    a = np.asarray(a, float)
    P = np.asarray(power_w, float)
    lower = np.broadcast_to(np.asarray(lower, float), a.shape)
    lam = float(energy_multiplier)
    g = a / (1.0 + a * P)
    scale = float(np.max(g))
    at_lo = P <= lower + rtol * p_max
    at_hi = P >= p_max - rtol * p_max
    nu = np.where(at_lo & ~at_hi, lam - g, 0.0)
    xi = np.where(at_hi & ~at_lo, g - lam, 0.0)
    both = at_lo & at_hi  # L_n = P_max: the slot is fixed, any split of the multipliers works
    nu = np.where(both, np.maximum(lam - g, 0.0), nu)
    xi = np.where(both, np.maximum(g - lam, 0.0), xi)
    stat = np.abs(g - lam + nu - xi)
    primal = max(float(np.max(lower - P, initial=0.0)) / p_max, float(np.max(P - p_max, initial=0.0)) / p_max,
                 max(0.0, float(np.sum(P) * slot_s - energy_j)) / energy_j)
    dual = max(0.0, -min(float(np.min(nu)), float(np.min(xi)), lam)) / scale
    slack_e = energy_j - float(np.sum(P) * slot_s)
    comp = max(float(np.max(np.abs(nu * (P - lower)))) / (scale * p_max),
               float(np.max(np.abs(xi * (p_max - P)))) / (scale * p_max),
               abs(lam * slack_e) / (scale * energy_j))
    return KKTCertificate(primal, dual, float(np.max(stat)) / scale, comp)


@fill(_DOC)
def water_level_sum(mu, a, lower, p_max):
    """S(μ) = Σ_n [μ − 1/a_n]_{L_n}^{P_max} [W] (Prop. 1); vectorized over μ.

    Parameters
    ----------
    mu : float or array
        Water level μ [W].
    %(gain_floors_cap)s

    Returns
    -------
    numpy.ndarray
        S(μ), the shape of ``mu`` [W].
    """
    mu = np.asarray(mu, dtype=float)
    inv = 1.0 / np.asarray(a, float)
    return np.sum(np.clip(mu[..., None] - inv, np.asarray(lower, float), p_max), axis=-1)


def _finish(a, lower, p_max, energy_j, slot_s, mu, inv=None, mu_frame=None):
    """The allocation at water level ``mu``; with ``inv`` (1/a_n in a shifted frame) and ``mu_frame`` (the level
    in that frame) the powers are formed there, without the cancellation of μ − 1/a_n."""
    if np.isinf(mu):
        P = np.full(a.shape, p_max)
        lam = 0.0
        case = PowerCase.ALL_AT_PMAX
    else:
        P = np.clip((mu_frame - inv) if inv is not None else (mu - 1.0 / a), lower, p_max)
        # μ − 1/a_n cancels when 1/a_n ≫ P_n (a weak link): put the round-off back on the slots strictly
        # inside their bounds, so that Σ P δ = E^s holds to the last bits rather than to ulp(1/a)/P
        inside = (P > lower) & (P < p_max)
        if inside.any():
            P[inside] += (energy_j / slot_s - float(P.sum())) / int(inside.sum())
            P = np.clip(P, lower, p_max)
        lam = 1.0 / mu
        case = PowerCase.ENERGY_ACTIVE
    return PowerAllocation(case, P, float(mu), lam, None, float(lower.sum()) * slot_s / energy_j,
                           (a, lower, p_max, energy_j, slot_s))


def _precheck(a, lower, p_max, energy_j, slot_s):
    a, lower, p_max, energy_j, slot_s = _validate(a, lower, p_max, energy_j, slot_s)
    rep = _infeasibility(lower, p_max, energy_j, slot_s)
    if rep is not None:
        return (a, lower, p_max, energy_j, slot_s), PowerAllocation(
            PowerCase.INFEASIBLE, None, None, None, rep, float(np.sum(lower) * slot_s / energy_j),
            (a, lower, p_max, energy_j, slot_s))
    if a.size * p_max * slot_s <= energy_j:
        return (a, lower, p_max, energy_j, slot_s), _finish(a, lower, p_max, energy_j, slot_s, np.inf)
    return (a, lower, p_max, energy_j, slot_s), None


def capped_water_filling(a, lower_w, p_max_w, energy_j, slot_s):
    """Exact capped water-filling of Proposition 1 in O(N log N).

    Parameters
    ----------
    a : (N,) array
        Gain per watt a_n > 0 [1/W].
    lower_w : (N,) array or float
        Sensing floors L̃_n ≥ 0 (0 for no sensing) [W].
    p_max_w : float
        Peak power P_max (C8) [W].
    energy_j : float
        Energy budget E^s (C9) [J].
    slot_s : float
        Slot length δ [s].

    Returns
    -------
    PowerAllocation
        The powers [W] and the case: ENERGY_ACTIVE (Σ P δ = E^s), ALL_AT_PMAX, or INFEASIBLE (with an
        :class:`InfeasibilityReport`: slots with L_n > P_max and the energy shortfall [J]).
    """
    (a, lower, p_max, energy_j, slot_s), done = _precheck(a, lower_w, p_max_w, energy_j, slot_s)
    if done is not None:
        return done
    target = energy_j / slot_s  # E_cap
    inv = 1.0 / a
    mu = water_level(inv, lower, p_max, target)  # fast, but cancels when the 1/a_n span many magnitudes
    r = int(np.argmin(np.abs(inv + 0.5 * (lower + p_max) - mu)))
    eps = 8.0 * a.size * float(np.spacing(float(np.max(np.abs(inv))) + p_max))
    frame = solve_in_frame(a, r, lower, p_max, target, eps) or anchored_level(a, inv, lower, p_max, target)
    if frame is None:  # no frame held up (round-off at a breakpoint): the direct search, round-off put back
        return _finish(a, lower, p_max, energy_j, slot_s, mu)
    r, shifted, mu_r = frame
    return _finish(a, lower, p_max, energy_j, slot_s, float(inv[r]) + mu_r, shifted, mu_r)


@fill(_DOC)
def capped_water_filling_bisection(a, lower_w, p_max_w, energy_j, slot_s, rtol=1e-13, max_iter=200):
    """The paper's bisection on S(μ) = E^s/δ (footnote to Prop. 1); O(N log(1/ε)).

    Parameters
    ----------
    %(power_problem)s
    rtol : float, optional
        Relative width at which the bisection stops [1].
    max_iter : int, optional
        Most halvings [1].

    Returns
    -------
    PowerAllocation
        The powers [W] and the case [-].
    """
    (a, lower, p_max, energy_j, slot_s), done = _precheck(a, lower_w, p_max_w, energy_j, slot_s)
    if done is not None:
        return done
    mu = bisect_level(1.0 / a, lower, p_max, energy_j / slot_s, rtol, max_iter)
    return _finish(a, lower, p_max, energy_j, slot_s, mu)


class ReferenceSolverError(RuntimeError):
    """The cvxpy/Clarabel reference did not deliver an ``optimal`` answer (``status`` says what it did)."""

    def __init__(self, status: str, message: str):
        self.status = status
        super().__init__(message)


@fill(_DOC)
def capped_water_filling_cvxpy(a, lower_w, p_max_w, energy_j, slot_s, **solver_options):
    """(P̃2) through cvxpy + Clarabel, the reference implementation for the tests and benchmark.

    Variables are scaled to P / min(P_max, E^s/(Nδ)); returns a :class:`PowerAllocation` (the
    case is read off the solution; KKT from the solver's dual of C9).
    Raises :class:`ReferenceSolverError` (with the status) if Clarabel raises or does not report
    ``optimal`` with either tolerance set: a reference that failed is never compared against.

    Parameters
    ----------
    %(power_problem)s
    **solver_options : keyword arguments
        Clarabel's options [-].

    Returns
    -------
    PowerAllocation
        The powers [W], the case and the KKT residuals from the solver's dual [-].
    """
    import cvxpy as cp

    (a, lower, p_max, energy_j, slot_s), done = _precheck(a, lower_w, p_max_w, energy_j, slot_s)
    if done is not None and done.case is PowerCase.INFEASIBLE:
        return done
    scale = min(p_max, energy_j / (slot_s * a.size))  # typical power: keeps x = P/scale of order 1
    x = cp.Variable(a.size)
    c9 = cp.sum(x) <= energy_j / (slot_s * scale)
    prob = cp.Problem(cp.Maximize(cp.sum(cp.log1p(cp.multiply(a * scale, x)))),
                      [x >= lower / scale, x <= p_max / scale, c9])
    tight = {"tol_gap_abs": 1e-9, "tol_gap_rel": 1e-9, "tol_feas": 1e-9, **solver_options}
    for opts in (tight, solver_options):  # tight tolerances first; Clarabel's defaults if they stall
        with warnings.catch_warnings():  # "may be inaccurate": the status below is what we act on
            warnings.filterwarnings("ignore", message="Solution may be inaccurate")
            try:
                prob.solve(solver=cp.CLARABEL, **opts)
            except cp.error.SolverError as exc:
                raise ReferenceSolverError("solver_error", f"Clarabel raised on the power subproblem: {exc}") from exc
        if prob.status == cp.OPTIMAL:
            break
    else:
        raise ReferenceSolverError(str(prob.status),
                                   f"cvxpy/Clarabel returned status {prob.status!r} for the power subproblem")
    P = np.clip(np.asarray(x.value, float) * scale, lower, p_max)
    lam = float(c9.dual_value) / scale  # = λ̃δ: dual of Σx ≤ E^s/(δ scale), per watt
    case = PowerCase.ALL_AT_PMAX if done is not None else PowerCase.ENERGY_ACTIVE
    return PowerAllocation(case, P, 1.0 / lam if lam > 0 else float("inf"), lam, None,
                           float(np.sum(lower) * slot_s / energy_j), (a, lower, p_max, energy_j, slot_s), kkt_rtol=1e-7)
