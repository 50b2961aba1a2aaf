"""The system model of Sec. II evaluated for one scenario and one trajectory.

These functions tie :mod:`reproisar.core.physics` to a :class:`~reproisar.core.scenario.Scenario` where a
trajectory enters (its geometry, sensing floor, SNR, resolutions, sum rate) or where the scenario's rotor
parameters make an equation (the propulsion power and its least-power speed): the power step, the trajectory
step, the benchmarks and the feasibility check all use them, so every part of the library computes a quantity the
same way. What the scenario fixes by itself is read from it once (its time grid ``scn.slot_indices``,
``scn.slot_times_s``; its fixed points ``scn.uav_start_m``, ``scn.comm_user_m``, ``scn.haps_beam_centre_m``; the
HAPs orbit ``scn.haps_m``), and the equations that take plain numbers are called in :mod:`reproisar.core.physics`
itself (the rate ``achievable_rate``, the gain per watt ``comm_gain_per_watt``, the previous positions). A function
here that only unpacks the scenario for one equation says in one line which it uses (pvlib's habit); that
equation's docstring has the parameters and units.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import physics as ph
from .scenario import Scenario


def propulsion_power(scn: Scenario, speed_mps) -> np.ndarray:
    """The UAV's propulsion power P(V) [W] of eq (4) at the speeds ``speed_mps`` [m/s] (its shape), with ``scn``'s
    rotor parameters: uses :func:`reproisar.core.physics.propulsion_power`."""
    return ph.propulsion_power(speed_mps, scn.p0_w, scn.p1_w, scn.u_tip_mps, scn.v0_mps, scn.fuselage_drag_ratio,
                               scn.air_density_kgpm3, scn.rotor_solidity, scn.rotor_disc_area_m2)


def min_power_speed(scn: Scenario) -> float:
    """The speed of least propulsion power, argmin_V P(V) over [0, V_max] (eq 4): a grid search refined
    by a bounded scalar minimization.

    Parameters
    ----------
    scn : Scenario
        The scenario, whose rotor parameters and V_max are read [-].

    Returns
    -------
    float
        The minimum-power speed [m/s].
    """
    from scipy.optimize import minimize_scalar

    v = np.linspace(0.0, scn.v_max_mps, 2001)
    i = int(np.argmin(propulsion_power(scn, v)))
    lo, hi = v[max(i - 1, 0)], v[min(i + 1, len(v) - 1)]
    if hi <= lo:
        return float(v[i])
    res = minimize_scalar(lambda s: float(propulsion_power(scn, s)), bounds=(lo, hi), method="bounded",
                          options={"xatol": 1e-9})
    return float(res.x)


@dataclass(frozen=True)
class Geometry:
    """Per-slot geometry of a bistatic trajectory (all arrays of length N)."""

    haps_m: np.ndarray  # p_n (N, 3)
    uav_m: np.ndarray  # q_n (N, 3)
    heading_rad: np.ndarray  # γ_n
    beam_m: np.ndarray  # q_c^n (N, 3)
    haps_to_beam_sq_m2: np.ndarray  # ‖p_n − q_c^n‖²
    uav_to_beam_sq_m2: np.ndarray  # ‖q_n − q_c^n‖²
    cos_beta: np.ndarray


def geometry(scn: Scenario, uav_m, heading_rad=None) -> Geometry:
    """The per-slot geometry of a bistatic trajectory: HAPs positions, beam centres (eq 3) and the
    distances and grazing angle the SAR and rate equations use.

    Parameters
    ----------
    scn : Scenario
        The scenario, whose orbit, start and look angle α place the HAPs and the beam [-].
    uav_m : (N, 3) array
        UAV positions q_1..q_N [m].
    heading_rad : (N,) array or float, optional
        Beam headings γ_n [rad]; the flight direction when omitted.

    Returns
    -------
    Geometry
        The arrays of length N (positions [m], squared distances [m²], cos β [1]).
    """
    q = np.asarray(uav_m, dtype=float)
    if q.shape != (scn.n_slots, 3):
        raise ValueError(f"trajectory must have shape (N, 3) = ({scn.n_slots}, 3); got {q.shape}")
    if heading_rad is None:
        heading_rad = ph.flight_heading(q, scn.uav_start_m)
    g = np.broadcast_to(np.asarray(heading_rad, dtype=float), (scn.n_slots,)).copy()
    p = scn.haps_m
    c = ph.beam_center(q, g, scn.observation_angle_rad)
    return Geometry(p, q, g, c, ph.squared_distance(p, c), ph.squared_distance(q, c), ph.cos_grazing_angle(p, c))


def bistatic_power_floor(scn: Scenario, geo: Geometry) -> np.ndarray:
    """The sensing floor L̃_n [W], (N,), the least transmit power meeting C4 (eq 9) on the geometry ``geo``
    (:func:`geometry`) at ``scn``'s SNR_min: uses :func:`reproisar.core.physics.bistatic_power_floor`."""
    return ph.bistatic_power_floor(geo.haps_to_beam_sq_m2, geo.uav_to_beam_sq_m2, scn.snr_min,
                                   scn.sar_link_constant)


def sar_snr(scn: Scenario, geo: Geometry, power_w) -> np.ndarray:
    """The bistatic SAR SNR_n of eq (9), linear [1], (N,), of the powers ``power_w`` [W] on the geometry ``geo``
    (:func:`geometry`) with ``scn``'s link constant: uses :func:`reproisar.core.physics.sar_snr`."""
    return ph.sar_snr(power_w, geo.haps_to_beam_sq_m2, geo.uav_to_beam_sq_m2, scn.sar_link_constant)


def range_resolution_m(scn: Scenario, geo: Geometry) -> np.ndarray:
    """The bistatic ground-range resolution δ^r_n = c / (B (sin α + cos β_n)) [m], (N,), of C5 on the geometry ``geo``
    (:func:`geometry`) with ``scn``'s α and B: uses :func:`reproisar.core.physics.range_resolution`."""
    return ph.range_resolution(geo.cos_beta, scn.observation_angle_rad, scn.signal_bandwidth_hz)


def azimuth_resolution_m(scn: Scenario, geo: Geometry, speed_mps) -> np.ndarray:
    """The azimuth resolution δ^a_n = λ z_n / (T_w V_n cos α) [m], (N,), of C6 at the altitudes of ``geo``
    (:func:`geometry`) and the speeds ``speed_mps`` [m/s], with ``scn``'s λ, T_w and α: uses
    :func:`reproisar.core.physics.azimuth_resolution`."""
    return ph.azimuth_resolution(geo.uav_m[:, 2], speed_mps, scn.wavelength_m, scn.cpi_s, scn.observation_angle_rad)


def sum_rate_bps(scn: Scenario, geo: Geometry, power_w) -> float:
    """The objective of (P1): Σ_n B log2(1 + P_n a_n), with a_n at the beam centre.

    Parameters
    ----------
    scn : Scenario
        The scenario, whose link budget gives a_n and whose B the rate [-].
    geo : Geometry
        The trajectory's geometry (:func:`geometry`), whose beam centres serve the user [-].
    power_w : (N,) array
        Transmit power P_n [W].

    Returns
    -------
    float
        The sum rate [bit/s].
    """
    a = ph.comm_gain_per_watt(scn.comm_gain_constant, geo.haps_to_beam_sq_m2)
    return float(np.sum(ph.achievable_rate(np.asarray(power_w) * np.asarray(a), scn.comm_bandwidth_hz)))
