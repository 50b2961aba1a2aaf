"""Upper bounds on the sum rate of (P1), to measure how far the AO's local answer can be from optimal.

Both bounds rest on R(n) = B log2(1 + c P_n / d_n²) being decreasing in the
HAPs-to-user distance d_n = ‖p_n − q_c^n‖ (c = G_t G_r^c ρ0 / σ̃0²): if every
feasible point has d_n ≥ d̲_n, then

    Σ R(n) ≤ Σ B log2(1 + c P_n / d̲_n²) ≤ max_{P ∈ C8, C9} Σ B log2(1 + c P_n / d̲_n²),

and the last maximum is a capped water-filling with no sensing floor (C4
relaxed). The two bounds differ only in d̲_n:

* ``nadir``: d̲_n = H (the user cannot be closer than right below the HAPs);
* ``reachable``: the beam centre of slot n is within reach(n·δ·V̄_n) of the
  UAV's start (see :func:`beam_reach_m`: path spent climbing moves the beam
  by z tan α), where V̄_n bounds the mean speed over n slots that the
  propulsion budget allows while the UAV keeps flying afterwards (C1, C2, C3;
  see :func:`max_mean_speed`), so d̲_n² = H² + max(0, ‖p_n − q_0‖_xy − that)².

``reachable`` ≤ ``nadir``; both are valid for every feasible (q, V, P).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.docstrings import fill
from ..core.scenario import Scenario
from .power import PowerCase, capped_water_filling


@dataclass(frozen=True)
class UpperBound:
    method: str
    sum_rate_bps: float
    min_distance_m: np.ndarray  # d̲_n
    power_w: np.ndarray


def _lower_convex_envelope(x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertices of the lower convex hull of the points (x, y), x sorted ascending."""
    hull: list[int] = []
    for i in range(len(x)):
        while len(hull) >= 2:
            a, b = hull[-2], hull[-1]
            if (y[b] - y[a]) * (x[i] - x[a]) >= (y[i] - y[a]) * (x[b] - x[a]):  # b not below segment a-i
                hull.pop()
            else:
                break
        hull.append(i)
    return x[hull], y[hull]


@lru_cache(maxsize=32)
def _propulsion_envelope(scn: Scenario) -> tuple[np.ndarray, np.ndarray, float]:
    """Vertices of the lower convex envelope of eq (4) on [0, V_max], and min_V P(V) [W]."""
    v = np.linspace(0.0, scn.v_max_mps, 4001)
    p = model.propulsion_power(scn, v)
    hv, hp = _lower_convex_envelope(v, p)
    return hv, hp, float(p.min())


@fill()
def max_mean_speed(scn: Scenario, n: int) -> float:
    """An upper bound on the mean speed over the first n slots that C2 and C3 allow [m/s].

    The other N − n slots need at least P_min = min_V P(V) each. With P̆ the
    lower convex envelope of eq (4) (P̆ ≤ P), Jensen gives n P̆(V̄) ≤ Σ P(V_k)
    ≤ E/δ − (N − n) P_min, so V̄ ≤ max{V ≤ V_max : P̆(V) ≤ that / n}. Using the
    envelope (not P itself) keeps the bound valid although eq (4) is not convex.

    %(scenario)s
    n : int
        The number of first slots [1].

    Returns
    -------
    float
        The bound [m/s].
    """
    hv, hp, p_min = _propulsion_envelope(scn)
    per_slot = (scn.uav_energy_j / scn.slot_s - (scn.n_slots - n) * p_min) / n
    if per_slot >= hp[-1]:
        return scn.v_max_mps
    k = int(np.argmin(hp))
    if per_slot <= hp[k]:
        return float(hv[k])
    return float(np.interp(per_slot, hp[k:], hv[k:]))  # the envelope increases after its minimum


def beam_reach_m(path_m, z0_m, z_max_m, tan_alpha, n_grid=2001):
    """How far the beam centre can get from the start's ground point with a 3D path of length L [m].

    Climbing Δz costs path but moves the beam z tan α away from the UAV:
    reach(L) = max_{0 ≤ Δz ≤ min(L, z_max − z0)} √(L² − Δz²) + (z0 + Δz) tan α.

    Parameters
    ----------
    path_m : float or array
        3D path length L [m].
    z0_m : float
        Start altitude z_0 [m].
    z_max_m : float
        Highest altitude z_max [m].
    tan_alpha : float
        tan α of the observation angle [1].
    n_grid : int, optional
        Grid points over the climb Δz [1].

    Returns
    -------
    numpy.ndarray
        The reach, the shape of ``path_m`` [m].
    """
    L = np.atleast_1d(np.asarray(path_m, dtype=float))
    frac = np.linspace(0.0, 1.0, n_grid)[None, :]
    dz = frac * np.minimum(L, z_max_m - z0_m)[:, None]
    val = np.sqrt(np.maximum(L[:, None] ** 2 - dz ** 2, 0.0)) + (z0_m + dz) * tan_alpha
    # the grid maximum can undershoot the true one by at most one grid step of the (1-Lipschitz·(1+tan α)) curve
    step = np.minimum(L, z_max_m - z0_m) / (n_grid - 1)
    return val.max(axis=1) + step * (1 + tan_alpha)


#: the entries the distance and rate bounds share (:mod:`reproisar.core.docstrings`)
_DOC = {
    "bound_method": """\
scn : Scenario
    The scenario [-].
method : str, optional
    'nadir' or 'reachable' [-].
""",
}


@fill(_DOC)
def min_distance_sq(scn: Scenario, method: str = "reachable") -> np.ndarray:
    """d̲_n² [m²] for ``method`` 'nadir' or 'reachable' (see the module docstring).

    Parameters
    ----------
    %(bound_method)s

    Returns
    -------
    numpy.ndarray, shape (N,)
        d̲_n² [m²].
    """
    H2 = scn.haps_altitude_m ** 2
    if method == "nadir":
        return np.full(scn.n_slots, H2)
    if method != "reachable":
        raise ValueError(f"method must be 'nadir' or 'reachable'; got {method!r}")
    p = scn.haps_m
    q0 = scn.uav_start_m
    n = np.arange(1, scn.n_slots + 1)
    path = n * scn.slot_s * np.array([max_mean_speed(scn, int(k)) for k in n])  # 3D path length bound L_n
    reach = beam_reach_m(path, scn.uav_z0_m, scn.z_max_m, np.tan(scn.observation_angle_rad))
    gap = np.maximum(0.0, np.hypot(p[:, 0] - q0[0], p[:, 1] - q0[1]) - reach)
    return H2 + gap ** 2


@fill(_DOC)
def sum_rate_upper_bound(scn: Scenario, method: str = "reachable") -> UpperBound:
    """Upper bound on the optimal sum rate of (P1) [bit/s] (valid for every feasible point).

    Parameters
    ----------
    %(bound_method)s

    Returns
    -------
    UpperBound
        The bound [bit/s] with its per-slot distances [m²] and powers [W].
    """
    d2 = min_distance_sq(scn, method)
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, d2)
    alloc = capped_water_filling(a, np.zeros(scn.n_slots), scn.p_max_w, scn.isarac_energy_j, scn.slot_s)
    assert alloc.case is not PowerCase.INFEASIBLE  # no floors: always feasible
    rate = float(np.sum(ph.achievable_rate(alloc.power_w * a, scn.comm_bandwidth_hz)))
    return UpperBound(method, rate, np.sqrt(d2), alloc.power_w)
