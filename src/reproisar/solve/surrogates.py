"""The first-order surrogates of the SCA trajectory step (Sec. III, eqs 20-28): each a lower bound of the
function it replaces (or, for C̃4, an upper bound of its left side), tight at the linearization point. Pure
numpy; (P8) in :mod:`reproisar.solve.trajectory` builds its constraints from the same expressions and the
property tests check the bounds here."""

from __future__ import annotations

import math

import numpy as np

from ..core import physics as ph
from ..core.docstrings import fill
from ..core.scenario import Scenario

#: the geometry the C4 surrogates share (:mod:`reproisar.core.docstrings`)
_DOC = {
    "geometry": """\
haps_m : (N, 3) array
    HAPs positions p_n [m].
uav_m : (N, 3) array
    UAV positions q_n [m].
heading_rad : (N,) array
    Headings γ_n [rad].
alpha_rad : float
    Observation angle α [rad].
""",
    "rate": """\
scn : Scenario
    The scenario [-].
power_w : float or array
    Transmit power P_n [W].
""",
}


@fill(_DOC)
def rate_slope(scn: Scenario, power_w, haps_to_beam_sq_m2):
    """N^(k)(n) = B log2(e) P c / (D⁴ + D² P c), c = G_t G_r^c ρ0 / σ̃0² [bit/s per m²] (text after P3).

    Minus the derivative of R(n) with respect to D² = ‖p_n − q_c^n‖²; with
    M^(k)(n) = R(n) at D², R̃ = M − N (D² − D_k²) ≤ R (R is convex in D²).

    Parameters
    ----------
    %(rate)s
    haps_to_beam_sq_m2 : float or array
        D_k² = ‖p_n − q_c^n‖² [m²].

    Returns
    -------
    numpy.ndarray
        N^(k)(n) [bit/s per m²].
    """
    d2 = np.asarray(haps_to_beam_sq_m2, float)
    pc = np.asarray(power_w, float) * scn.comm_gain_constant
    return scn.comm_bandwidth_hz * math.log2(math.e) * pc / (d2 ** 2 + d2 * pc)


@fill(_DOC)
def rate_surrogate(scn: Scenario, power_w, ref_sq_m2, new_sq_m2):
    """R̃(n) = M − N (D² − D_k²) [bit/s]: the first-order lower bound of R(n) in D² (before P4).

    Parameters
    ----------
    %(rate)s
    ref_sq_m2 : float or array
        D_k², where it is expanded [m²].
    new_sq_m2 : float or array
        D² [m²].

    Returns
    -------
    numpy.ndarray
        R̃(n) [bit/s].
    """
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, ref_sq_m2)
    m = ph.achievable_rate(power_w * a, scn.comm_bandwidth_hz)
    return m - rate_slope(scn, power_w, ref_sq_m2) * (np.asarray(new_sq_m2) - np.asarray(ref_sq_m2))


def g4_linearization(h_k, speed_k_mps, h, speed_mps, v0_mps):
    """g̃4 = h_k² + V_k²/v0² + 2h_k (h − h_k) + 2V_k/v0² (V − V_k): first-order lower bound of g4 (C̃3b).

    Parameters
    ----------
    h_k : float or array
        h at the expansion point [1].
    speed_k_mps : float or array
        V_k at the expansion point [m/s].
    h : float or array
        h [1].
    speed_mps : float or array
        V [m/s].
    v0_mps : float
        Mean rotor induced velocity v0 [m/s].

    Returns
    -------
    numpy.ndarray
        g̃4 [1].
    """
    return (h_k ** 2 + speed_k_mps ** 2 / v0_mps ** 2 + 2 * h_k * (h - h_k)
            + 2 * speed_k_mps / v0_mps ** 2 * (speed_mps - speed_k_mps))


@fill(_DOC)
def g5_sq_gradient(haps_m, uav_m, heading_rad, alpha_rad, paper_form: bool = False):
    """∇_q ‖p_n − q_c^n‖² at fixed heading (Appendix A), shape (N, 3).

    [2(x_c − x_p), 2(y_c − y_p), 2 tan α ((x_c − x_p) sin γ − (y_c − y_p) cos γ)];
    ``paper_form`` returns eq (28) as printed (without the factor 2).

    Parameters
    ----------
    %(geometry)s
    paper_form : bool, optional
        Eq (28) as printed (without the factor 2) [-].

    Returns
    -------
    numpy.ndarray, shape (N, 3)
        The gradient [m].
    """
    c = ph.beam_center(uav_m, heading_rad, alpha_rad)
    ex = c[:, 0] - haps_m[:, 0]
    ey = c[:, 1] - haps_m[:, 1]
    ta = math.tan(alpha_rad)
    g = np.stack([ex, ey, ta * (ex * np.sin(heading_rad) - ey * np.cos(heading_rad))], axis=1)
    return g if paper_form else 2.0 * g


@fill(_DOC)
def c4_surrogate_lhs(haps_m, uav_m, heading_rad, alpha_rad, lin_uav_m, paper_gradient: bool = False):
    """(g5 + g6)² − g̃5² − g̃6² [m²] at ``uav_m``, linearized at ``lin_uav_m`` (C̃4; both at the same heading).

    With the corrected gradient this upper-bounds (g5+g6)² − g5² − g6² = 2 g5 g6.

    Parameters
    ----------
    %(geometry)s
    lin_uav_m : (N, 3) array
        Where it is linearized [m].
    paper_gradient : bool, optional
        Use eq (28) as printed [-].

    Returns
    -------
    numpy.ndarray, shape (N,)
        The left-hand side [m²].
    """
    c = ph.beam_center(uav_m, heading_rad, alpha_rad)
    g5sq = ph.squared_distance(haps_m, c)
    c6 = 1.0 / math.cos(alpha_rad)
    g6 = c6 * uav_m[:, 2]
    ck = ph.beam_center(lin_uav_m, heading_rad, alpha_rad)
    g5sq_k = ph.squared_distance(haps_m, ck)
    grad = g5_sq_gradient(haps_m, lin_uav_m, heading_rad, alpha_rad, paper_gradient)
    g5sq_lin = g5sq_k + np.sum(grad * (uav_m - lin_uav_m), axis=1)
    zk = lin_uav_m[:, 2]
    g6sq_lin = c6 ** 2 * (zk ** 2 + 2 * zk * (uav_m[:, 2] - zk))
    return (np.sqrt(g5sq) + g6) ** 2 - g5sq_lin - g6sq_lin
