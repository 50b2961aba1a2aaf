"""Independent feasibility check against the *original* constraints C1–C9 of (P1).

No surrogate is used here: the check recomputes the geometry, the SAR SNR
(eq 9), the resolutions, the true propulsion power (eq 4) and the energies
from the returned trajectory, speeds, headings and powers.

Tolerance
---------
Every constraint is written as a normalized violation v ≤ 0 and accepted when
v ≤ ``tol`` (default :data:`DEFAULT_TOL` = 1e-6):

====  =================================================  ==================
C1    (‖q_n − q_{n−1}‖ − V_n δ) / (V δ)                  per slot
C2    max(−V_n, V_n − V) / V                             per slot
C3    (Σ P(V_n) δ − E) / E                               total
C4    (SNR_min − SNR_n) / SNR_min                        per slot (linear)
C5    (δ_n^r − d_min^r) / d_min^r                        per slot
C6    (δ_n^a − d_min^a) / d_min^a                        per slot
C7    max(z_min − z_n, z_n − z_max) / (z_max − z_min)    per slot
C8    max(−P_n, P_n − P_max) / P_max                     per slot
C9    (Σ P_n δ − E^s) / E^s                              total
====  =================================================  ==================

1e-6 is two orders above what Clarabel's default feasibility tolerance
(1e-8 on the scaled problem) leaves, and far below any physically visible
difference. C3 is written with ≤ (the paper's strict "<" cannot be checked
in floating point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import model
from . import physics as ph
from .docstrings import fill
from .scenario import Scenario

DEFAULT_TOL = 1e-6

CONSTRAINT_NAMES = {
    "C1": "mobility ‖q_n − q_{n−1}‖ ≤ V_n δ",
    "C2": "speed 0 ≤ V_n ≤ V",
    "C3": "UAV propulsion energy Σ P_n δ ≤ E",
    "C4": "SAR SNR(n) ≥ SNR_min",
    "C5": "range resolution δ_n^r ≤ d_min^r",
    "C6": "azimuth resolution δ_n^a ≤ d_min^a",
    "C7": "altitude z_min ≤ z_n ≤ z_max",
    "C8": "transmit power 0 ≤ P_t(n) ≤ P_max",
    "C9": "ISARAC energy Σ P_t(n) δ ≤ E^s",
}


class FeasibilityError(RuntimeError):
    """A solution violates an original constraint beyond the tolerance."""

    def __init__(self, report: "FeasibilityReport"):
        self.report = report
        super().__init__(report.summary())


@dataclass(frozen=True)
class FeasibilityReport:
    """Worst normalized violation per constraint and the slot where it occurs (None for totals)."""

    violation: dict[str, float]
    worst_slot: dict[str, int | None]
    tol: float

    @property
    def feasible(self) -> bool:
        return all(v <= self.tol for v in self.violation.values())

    def violated(self) -> list[str]:
        return [k for k, v in self.violation.items() if v > self.tol]

    def summary(self) -> str:
        if self.feasible:
            worst = max(self.violation, key=self.violation.get)
            return f"feasible (worst normalized violation {self.violation[worst]:.2e} in {worst}, tol {self.tol:g})"
        parts = []
        for k in self.violated():
            s = self.worst_slot[k]
            where = f" at slot {s}" if s is not None else ""
            parts.append(f"{k} ({CONSTRAINT_NAMES[k]}) violated by {self.violation[k]:.3e} (normalized){where}")
        return "infeasible: " + "; ".join(parts)

    def raise_if_infeasible(self) -> "FeasibilityReport":
        if not self.feasible:
            raise FeasibilityError(self)
        return self


def _worst(v: np.ndarray) -> tuple[float, int]:
    v = np.asarray(v, dtype=float)
    v = np.where(np.isnan(v), np.inf, v)
    i = int(np.argmax(v))
    return float(v[i]), i


#: the constraints summed over the slots (one residual each); the others have one residual per slot
TOTALS = ("C3", "C9")


#: the design (q, V, P, γ) every check of C1–C9 reads (:mod:`reproisar.core.docstrings`)
_DOC = {
    "design": """\
scn : Scenario
    The scenario [-].
uav_m : (N, 3) array
    UAV positions q_n [m].
speed_mps : (N,) array
    Speed variables V_n [m/s].
power_w : (N,) array
    Transmit powers P_n [W].
heading_rad : (N,) array, optional
    Beam headings γ_n [rad]; by default the flight direction of ``uav_m`` (eq 3).
""",
}


@fill(_DOC)
def residuals(scn: Scenario, uav_m, speed_mps, power_w, heading_rad=None, smooth: bool = False
              ) -> dict[str, np.ndarray]:
    """The normalized violation of each constraint C1–C9 of (P1), per slot (C3, C9: one value): ≤ 0 where met.

    The one home of (P1)'s constraints as numbers: :func:`check_solution` takes their worst, and the SLSQP
    cross-check of (P3) (:mod:`reproisar.studies.beyond.compute`) their negatives with ``smooth``.

    Parameters
    ----------
    %(design)s
    smooth : bool, optional
        [-] Write C4 and C6 in forms with the same sign that are smooth where a gradient method needs them:
        C4 as ln(SNR_min / SNR_n) (+inf where SNR_n ≤ 0) instead of the linear ratio, C6 as
        (λ z_n − d_min^a T_w cos α V_n) / (d_min^a V), without the resolution's pole at V_n = 0.

    Returns
    -------
    dict of str to ndarray
        Constraint name -> its normalized violations [1], in the forms of the module docstring's table.
    """
    q = np.asarray(uav_m, dtype=float)
    V = np.asarray(speed_mps, dtype=float)
    P = np.asarray(power_w, dtype=float)
    geo = model.geometry(scn, q, heading_rad)
    step = np.linalg.norm(q - ph.previous_positions(q, scn.uav_start_m), axis=1)
    e_uav = float(np.sum(model.propulsion_power(scn, np.maximum(V, 0.0))) * scn.slot_s)
    snr = model.sar_snr(scn, geo, P)
    z, d_a = q[:, 2], scn.azimuth_resolution_min_m
    out = {
        "C1": (step - V * scn.slot_s) / (scn.v_max_mps * scn.slot_s),
        "C2": np.maximum(-V, V - scn.v_max_mps) / scn.v_max_mps,
        "C3": np.array([(e_uav - scn.uav_energy_j) / scn.uav_energy_j]),
        "C4": _log_ratio(scn.snr_min, snr) if smooth else (scn.snr_min - snr) / scn.snr_min,
        "C5": (model.range_resolution_m(scn, geo) - scn.range_resolution_min_m) / scn.range_resolution_min_m,
    }
    if smooth:
        out["C6"] = (scn.wavelength_m * z - d_a * scn.cpi_s * np.cos(scn.observation_angle_rad) * V) \
            / (d_a * scn.v_max_mps)
    else:
        with np.errstate(invalid="ignore", divide="ignore"):
            out["C6"] = (model.azimuth_resolution_m(scn, geo, V) - d_a) / d_a
    out["C7"] = np.maximum(scn.z_min_m - z, z - scn.z_max_m) / (scn.z_max_m - scn.z_min_m)
    return {**out, **_power_residuals(scn, P)}


def _log_ratio(floor: float, value: np.ndarray) -> np.ndarray:
    """ln(floor / value), +inf where value ≤ 0 (no SNR at all: violated)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(value > 0, np.log(floor / np.where(value > 0, value, 1.0)), np.inf)


def _power_residuals(scn: Scenario, P: np.ndarray) -> dict[str, np.ndarray]:
    """C8 per slot and C9 (one value) of the powers ``P`` [W], as in :func:`residuals`."""
    return {"C8": np.maximum(-P, P - scn.p_max_w) / scn.p_max_w,
            "C9": np.array([float(np.sum(P) * scn.slot_s - scn.isarac_energy_j) / scn.isarac_energy_j])}


def _report(res: dict[str, np.ndarray], tol: float) -> "FeasibilityReport":
    """Each constraint's worst residual and its slot (None for the totals of :data:`TOTALS`)."""
    worst = {name: _worst(r) for name, r in res.items()}
    return FeasibilityReport({n: w for n, (w, _) in worst.items()},
                             {n: None if n in TOTALS else i for n, (_, i) in worst.items()}, tol)


@fill(_DOC)
def check_solution(scn: Scenario, uav_m, speed_mps, power_w, heading_rad=None, tol: float = DEFAULT_TOL
                   ) -> FeasibilityReport:
    """Check (q, V, P, γ) against C1–C9 of (P1): the worst of each constraint's :func:`residuals`; see the
    module docstring for the tolerance.

    Parameters
    ----------
    %(design)s
    tol : float, optional
        Tolerance on each normalized violation [1].

    Returns
    -------
    FeasibilityReport
        The worst normalized violation of each constraint and its slot [-].
    """
    N = scn.n_slots
    for name, arr, shape in (("uav_m", uav_m, (N, 3)), ("speed_mps", speed_mps, (N,)), ("power_w", power_w, (N,))):
        if np.shape(arr) != shape:
            raise ValueError(f"{name} must have shape {shape}; got {np.shape(arr)}")
    return _report(residuals(scn, uav_m, speed_mps, power_w, heading_rad), tol)


@fill()
def check_power_only(scn: Scenario, power_w, sensing_snr=None, tol: float = DEFAULT_TOL) -> FeasibilityReport:
    """Check a power-only benchmark: C8, C9 and, if ``sensing_snr`` is given, its SNR ≥ SNR_min (as C4).

    %(scenario)s
    power_w : (N,) array
        Transmit powers P_n [W].
    sensing_snr : (N,) array, optional
        The sensing SNR of each slot, linear [1].
    tol : float, optional
        Tolerance on each normalized violation [1].

    Returns
    -------
    FeasibilityReport
        The worst normalized violation of C8, C9 (and C4) [-].
    """
    P = np.asarray(power_w, dtype=float)
    if P.shape != (scn.n_slots,):
        raise ValueError(f"power_w must have shape ({scn.n_slots},); got {P.shape}")
    res = {} if sensing_snr is None else {"C4": (scn.snr_min - np.asarray(sensing_snr, float)) / scn.snr_min}
    return _report({**res, **_power_residuals(scn, P)}, tol)
