"""The paper's physics: one vectorized function per equation.

All inputs are numpy arrays (or scalars) in SI units unless a name says
otherwise; gains and losses are *linear* here (the :class:`~reproisar.core.scenario.Scenario`
converts from dB). Arrays broadcast over slots; positions are ``(..., 3)``
arrays ``[x, y, z]`` in metres, ground points ``(..., 2)`` or ``(..., 3)``.
Equation numbers refer to the paper (see the package docstring of :mod:`reproisar`).
"""

from __future__ import annotations

import numpy as np

from .constants import BOLTZMANN_JPK, FOUR_PI_CUBED, SPEED_OF_LIGHT_MPS
from .docstrings import entry, fill


# --------------------------------------------------------------------------- geometry
def haps_position(slot_index, radius_m, speed_mps, theta0_rad, altitude_m, slot_s):
    """HAPs position p_n on its circular orbit (Sec. II-B).

    p_n = [r cos(θ0 + n δ V_h / r), r sin(θ0 + n δ V_h / r), H]

    Parameters
    ----------
    slot_index : array-like of int
        Slot index n (the paper uses n = 1..N) [1].
    radius_m : float
        Orbit radius r [m].
    speed_mps : float
        HAPs speed V_h [m/s].
    theta0_rad : float
        Initial angle θ0 [rad].
    altitude_m : float
        Altitude H [m].
    slot_s : float
        Slot length δ [s].

    Returns
    -------
    numpy.ndarray, shape (len(n), 3)
        p_n [m].
    """
    n = np.asarray(slot_index, dtype=float)
    theta = theta0_rad + n * slot_s * speed_mps / radius_m
    return np.stack([radius_m * np.cos(theta), radius_m * np.sin(theta), np.full_like(theta, altitude_m)],
                    axis=-1)


def beam_center(uav_position_m, heading_rad, alpha_rad):
    """Ground point q_c^n at the centre of the UAV antenna main lobe (eq 3).

    x_c = x + z tan α sin γ,   y_c = y − z tan α cos γ   (the beam looks to the
    right of the flight direction γ, measured from the x axis).

    Parameters
    ----------
    uav_position_m : (..., 3) array
        UAV position q_n [m].
    heading_rad : (...) array
        Flight direction γ_n [rad].
    alpha_rad : float
        Observation angle α [rad].

    Returns
    -------
    (..., 3) array
        q_c^n [m], with z = 0.
    """
    q = np.asarray(uav_position_m, dtype=float)
    g = np.asarray(heading_rad, dtype=float)
    off = q[..., 2] * np.tan(alpha_rad)
    return np.stack([q[..., 0] + off * np.sin(g), q[..., 1] - off * np.cos(g), np.zeros_like(off)], axis=-1)


#: the entries of the trajectory's functions (:mod:`reproisar.core.docstrings`)
_DOC = {
    "trajectory": """\
uav_position_m : (N, 3) array
    q_1..q_N [m].
start_m : (3,) array
    q_0 [m].
""",
}


@fill(_DOC)
def previous_positions(uav_position_m, start_m):
    """q_{n−1} for n = 1..N: the start q_0 followed by q_1..q_{N−1} [m] (C1, eq 1).

    Parameters
    ----------
    %(trajectory)s

    Returns
    -------
    (N, 3) array [m]
    """
    q = np.asarray(uav_position_m, dtype=float)
    return np.vstack([np.asarray(start_m, dtype=float)[None, :], q[:-1]])


@fill(_DOC)
def flight_heading(uav_position_m, start_m, fallback_rad=0.0, eps_m=1e-9):
    """Flight direction γ_n of slot n: the angle of q_n − q_{n−1} from the x axis (eq 3).

    Slots with a horizontal displacement below ``eps_m`` keep the previous
    slot's heading (the first slot falls back to ``fallback_rad``).

    Parameters
    ----------
    %(trajectory)s
    fallback_rad : float
        Heading of a first slot without horizontal motion [rad].
    eps_m : float
        Smallest horizontal step that defines a direction [m].

    Returns
    -------
    (N,) array [rad]
    """
    q = np.asarray(uav_position_m, dtype=float)
    prev = previous_positions(q, start_m)
    d = q[:, :2] - prev[:, :2]
    moving = np.hypot(d[:, 0], d[:, 1]) > eps_m
    raw = np.arctan2(d[:, 1], d[:, 0])
    idx = np.where(moving, np.arange(len(q)), -1)
    idx = np.maximum.accumulate(idx)
    return np.where(idx >= 0, raw[np.maximum(idx, 0)], fallback_rad)


def squared_distance(a_m, b_m):
    """‖a − b‖² over the last axis [m²] (the distances of eq 9 and of ρ_n, Sec. II-D).

    Parameters
    ----------
    a_m : (..., 3) array
        Points [m].
    b_m : (..., 3) or (..., 2) array
        Points [m]; two coordinates mean a ground point (z = 0).

    Returns
    -------
    (...) array [m²]
    """
    a = np.asarray(a_m, dtype=float)
    b = np.asarray(b_m, dtype=float)
    if b.shape[-1] == 2:
        b = np.concatenate([b, np.zeros(b.shape[:-1] + (1,))], axis=-1)
    return np.sum((a - b) ** 2, axis=-1)


def cos_grazing_angle(haps_position_m, beam_center_m):
    """cos β_n = horizontal distance / slant range from the HAPs to the beam centre (Sec. II-B, C5).

    Parameters
    ----------
    haps_position_m : (..., 3) array
        p_n [m].
    beam_center_m : (..., 3) array
        q_c^n [m].

    Returns
    -------
    (...) array [1]
    """
    p = np.asarray(haps_position_m, dtype=float)
    c = np.asarray(beam_center_m, dtype=float)
    horiz = np.hypot(p[..., 0] - c[..., 0], p[..., 1] - c[..., 1])
    return horiz / np.sqrt(squared_distance(p, c))


# --------------------------------------------------------------------------- propulsion
#: the numpydoc entries eq (4) and its slack form share (:mod:`reproisar.core.docstrings`)
_PROPULSION_DOC = {
    "speed": entry("speed_mps", "array", "UAV speed V_n [m/s]."),
    "hover": entry("p0_w, p1_w", "float", "Blade profile and induced power in hover P0, P1 [W]."),
    "airframe": "\n".join((entry("d0", "float", "Fuselage drag ratio d0 [1]."),
                           entry("air_density_kgpm3", "float", "ϱ [kg/m³]."),
                           entry("solidity", "float", "Rotor solidity s [1]."),
                           entry("disc_area_m2", "float", "Rotor disc area A [m²]."))),
}


@fill(_PROPULSION_DOC)
def propulsion_power(speed_mps, p0_w, p1_w, u_tip_mps, v0_mps, d0, air_density_kgpm3, solidity,
                     disc_area_m2):
    """Rotary-wing propulsion power P_n(V_n) [W] (eq 4, Zeng et al. 2019).

    P = P0 (1 + 3V²/u_tip²) + ½ d0 ϱ s A V³ + P1 (√(1 + V⁴/(4v0⁴)) − V²/(2v0²))^½

    Parameters
    ----------
    %(speed)s
    %(hover)s
    u_tip_mps, v0_mps : float
        Rotor tip speed u_tip and mean induced velocity in hover v0 [m/s].
    %(airframe)s

    Returns
    -------
    array [W]
    """
    v = np.asarray(speed_mps, dtype=float)
    return propulsion_power_h(v, induced_velocity_ratio(v, v0_mps), p0_w, p1_w, u_tip_mps, d0, air_density_kgpm3,
                              solidity, disc_area_m2)


def induced_velocity_ratio(speed_mps, v0_mps):
    """h(V) with h² = √(1 + V⁴/(4v0⁴)) − V²/(2v0²) (eq 20); h ∈ (0, 1], h(0) = 1.

    Computed as h² = 1 / (√(1 + x²) + x), x = V²/(2v0²), which is the same
    number without cancellation at high speed.

    Parameters
    ----------
    speed_mps : array
        V_n [m/s].
    v0_mps : float
        Mean rotor induced velocity in hover v0 [m/s].

    Returns
    -------
    array [1]
    """
    x = np.asarray(speed_mps, dtype=float) ** 2 / (2.0 * v0_mps ** 2)
    return np.sqrt(1.0 / (np.sqrt(1.0 + x ** 2) + x))


@fill(_PROPULSION_DOC)
def propulsion_power_h(speed_mps, h, p0_w, p1_w, u_tip_mps, d0, air_density_kgpm3, solidity, disc_area_m2):
    """Propulsion power with the induced term's slack, P̃_n(V_n, h_n) [W] (text after eq 21).

    P̃ = P0 (1 + 3V²/u_tip²) + ½ d0 ϱ s A V³ + P1 h

    Equals eq (4) when h = h(V) (eq 20) and is jointly convex in (V ≥ 0, h).

    Parameters
    ----------
    %(speed)s
    h : array
        The slack h_n of eq (20) [1].
    %(hover)s
    u_tip_mps : float
        Rotor tip speed u_tip [m/s].
    %(airframe)s

    Returns
    -------
    array [W]
    """
    v = np.asarray(speed_mps, dtype=float)
    return (p0_w * (1.0 + 3.0 * v ** 2 / u_tip_mps ** 2)
            + 0.5 * d0 * air_density_kgpm3 * solidity * disc_area_m2 * v ** 3 + p1_w * np.asarray(h))


# --------------------------------------------------------------------------- SAR
#: the receiver's entries eq (9)'s noise term and link constant share
_SAR_DOC = {"receiver": "\n".join((entry("receiver_temperature_k", "float", "Receiver temperature T_b [K]."),
                                   entry("noise_figure", "float", "F_n, linear [1]."),
                                   entry("receiver_bandwidth_hz", "float", "B_r [Hz]."),
                                   entry("system_loss", "float", "L_s, linear [1].")))}


@fill(_SAR_DOC)
def sar_noise_power(receiver_temperature_k, noise_figure, receiver_bandwidth_hz, system_loss):
    """The SAR receiver's noise-and-loss term K T_b F_n B_r L_s of eq (9) [W].

    Parameters
    ----------
    %(receiver)s

    Returns
    -------
    float [W]
    """
    return BOLTZMANN_JPK * receiver_temperature_k * noise_figure * receiver_bandwidth_hz * system_loss


@fill(_SAR_DOC)
def sar_link_constant(g_t, g_r, wavelength_m, rcs_m2, processing_gain, receiver_temperature_k, noise_figure,
                      receiver_bandwidth_hz, system_loss):
    """The constant of the bistatic radar equation: G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s) (eq 9).

    Parameters
    ----------
    g_t, g_r : float
        Transmit and receive antenna gains, linear [1].
    wavelength_m : float
        Carrier wavelength λ [m].
    rcs_m2 : float
        Radar cross section σ0 [m²].
    processing_gain : float
        SAR processing gain A_p [1].
    %(receiver)s

    Returns
    -------
    float [m⁴/W]
        SNR = P_t · this / (‖p − q_c‖² ‖q − q_c‖²).
    """
    noise_w = sar_noise_power(receiver_temperature_k, noise_figure, receiver_bandwidth_hz, system_loss)
    return g_t * g_r * wavelength_m ** 3 * rcs_m2 * processing_gain / (FOUR_PI_CUBED * noise_w)


def sar_snr(transmit_power_w, haps_to_scene_sq_m2, uav_to_scene_sq_m2, sar_link_constant_m4pw):
    """Bistatic SAR echo SNR at the UAV (eq 9), linear.

    SNR = P_t G_t G_r λ³ σ0 A_p / ((4π)³ ‖p−q_c‖² ‖q−q_c‖² K T_b F_n B_r L_s)

    Parameters
    ----------
    transmit_power_w : array
        HAPs transmit power P_t(n) [W].
    haps_to_scene_sq_m2, uav_to_scene_sq_m2 : array
        ‖p_n − q_c^n‖² and ‖q_n − q_c^n‖² [m²].
    sar_link_constant_m4pw : float
        :func:`sar_link_constant` [m⁴/W].

    Returns
    -------
    array [1]
    """
    return (np.asarray(transmit_power_w, dtype=float) * sar_link_constant_m4pw
            / (np.asarray(haps_to_scene_sq_m2) * np.asarray(uav_to_scene_sq_m2)))


def bistatic_power_floor(haps_to_scene_sq_m2, uav_to_scene_sq_m2, snr_min, sar_link_constant_m4pw):
    """Sensing-induced power floor L̃_n [W] (Prop. 1): the P_t that makes eq (9) equal SNR_min.

    L̃_n = ‖p−q_c‖² ‖q−q_c‖² SNR_min / (G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s))

    Parameters
    ----------
    haps_to_scene_sq_m2, uav_to_scene_sq_m2 : array
        ‖p_n − q_c^n‖² and ‖q_n − q_c^n‖² [m²].
    snr_min : float
        SNR_min, linear [1].
    sar_link_constant_m4pw : float
        :func:`sar_link_constant` [m⁴/W].

    Returns
    -------
    array [W]
    """
    return np.asarray(haps_to_scene_sq_m2) * np.asarray(uav_to_scene_sq_m2) * snr_min / sar_link_constant_m4pw


def monostatic_snr(transmit_power_w, haps_to_scene_m, sar_link_constant_m4pw):
    """Single-HAPs (monostatic) echo SNR_H(n), linear (Sec. IV-B).

    SNR_H = P_t G_t G_H^r λ³ σ0 A_p / ((4π)³ d_H⁴ K T_b F_n B_r L_s)

    Parameters
    ----------
    transmit_power_w : array
        HAPs transmit power P_t(n) [W].
    haps_to_scene_m : array
        Distance d_H from the HAPs to the scene [m].
    sar_link_constant_m4pw : float
        :func:`sar_link_constant` with G_r = G_H^r [m⁴/W].

    Returns
    -------
    array [1]
    """
    return np.asarray(transmit_power_w, dtype=float) * sar_link_constant_m4pw / np.asarray(haps_to_scene_m) ** 4


def monostatic_power_floor(haps_to_scene_m, snr_min, sar_link_constant_m4pw):
    """Single-HAPs sensing power floor L_H,n [W] (Sec. IV-B, Appendix B).

    L_H,n = SNR_min (4π)³ d_H⁴ K T_b F_n B_r L_s / (G_t G_H^r λ³ σ0 A_p)

    Parameters
    ----------
    haps_to_scene_m : array
        Distance d_H from the HAPs to the scene [m].
    snr_min : float
        SNR_min, linear [1].
    sar_link_constant_m4pw : float
        :func:`sar_link_constant` with G_r = G_H^r [m⁴/W].

    Returns
    -------
    array [W]
    """
    return snr_min * np.asarray(haps_to_scene_m, dtype=float) ** 4 / sar_link_constant_m4pw


def range_resolution(cos_beta, alpha_rad, bandwidth_hz):
    """Bistatic range resolution δ_n^r = c / (B (sin α + cos β_n)) (Sec. II-C, C5).

    Parameters
    ----------
    cos_beta : array
        cos β_n [1] (:func:`cos_grazing_angle`).
    alpha_rad : float
        Observation angle α [rad].
    bandwidth_hz : float
        Waveform bandwidth B [Hz].

    Returns
    -------
    array [m]
    """
    return SPEED_OF_LIGHT_MPS / (bandwidth_hz * (np.sin(alpha_rad) + np.asarray(cos_beta, dtype=float)))


def azimuth_resolution(altitude_m, speed_mps, wavelength_m, cpi_s, alpha_rad):
    """Azimuth resolution δ_n^a = λ z_n / (T_w V_n cos α) (Sec. II-C, C6); inf at V = 0.

    Parameters
    ----------
    altitude_m : array
        z_n [m].
    speed_mps : array
        V_n [m/s].
    wavelength_m : float
        λ [m].
    cpi_s : float
        Coherent processing interval T_w [s].
    alpha_rad : float
        α [rad].

    Returns
    -------
    array [m]
    """
    v = np.asarray(speed_mps, dtype=float)
    with np.errstate(divide="ignore"):
        return wavelength_m * np.asarray(altitude_m, dtype=float) / (cpi_s * v * np.cos(alpha_rad))


# --------------------------------------------------------------------------- communication
def channel_gain(distance_sq_m2, rho0, extra_loss_db=0.0):
    """LoS channel power gain ρ_n of the HAPs–user link (eq 10 and the Remark of Sec. II).

    ρ_n = ρ0 / ‖p_n − q_c^n‖² · 10^(−(L_atm + L_add)/10), with no small-scale fading (|h_n|² = 1).

    Parameters
    ----------
    distance_sq_m2 : array
        ‖p_n − q_c^n‖² [m²].
    rho0 : float
        The gain at 1 m, linear [m²].
    extra_loss_db : float or array
        L_atm + L_add [dB]; 0 is free space (eq 10).

    Returns
    -------
    array [1]
    """
    return rho0 / np.asarray(distance_sq_m2, dtype=float) * 10.0 ** (-np.asarray(extra_loss_db, dtype=float) / 10.0)


def user_snr(transmit_power_w, channel_gain_lin, g_t, g_r_c, noise_power_w):
    """Received SNR at the ground user ψ_n, linear (Sec. II-D).

    ψ_n = P_t G_t G_r^c ρ_n / σ̃0²

    Parameters
    ----------
    transmit_power_w : array
        HAPs transmit power P_t(n) [W].
    channel_gain_lin : array
        ρ_n (:func:`channel_gain`) [1].
    g_t, g_r_c : float
        HAPs transmit gain and user receive gain, linear [1].
    noise_power_w : float
        The user's noise power σ̃0² [W].

    Returns
    -------
    array [1]
    """
    return np.asarray(transmit_power_w, dtype=float) * g_t * g_r_c * np.asarray(channel_gain_lin) / noise_power_w


def comm_gain_per_watt(comm_gain_constant, haps_to_user_sq_m2):
    """The communication gain per watt a_n = G_t G_r^c ρ0 / (‖p_n − user‖² σ̃0²) (Prop. 1; Appendix B for a_H,n):
    the user's SNR per watt of transmit power.

    Parameters
    ----------
    comm_gain_constant : float
        G_t G_r^c ρ0 / σ̃0², the scenario's link budget to the user at 1 m
        (:attr:`reproisar.core.scenario.Scenario.comm_gain_constant`) [m²/W].
    haps_to_user_sq_m2 : float or array
        Squared HAPs-to-user distance ‖p_n − user‖² [m²].

    Returns
    -------
    array [1/W]
    """
    return comm_gain_constant / np.asarray(haps_to_user_sq_m2, dtype=float)


def achievable_rate(snr, bandwidth_hz):
    """Achievable rate R(n) = B log2(1 + ψ_n) [bit/s] (Sec. II-D, the objective of P1).

    Parameters
    ----------
    snr : array
        ψ_n, linear [1].
    bandwidth_hz : float
        B [Hz].

    Returns
    -------
    array [bit/s]
    """
    # log1p: exact for ψ below the double epsilon, where log2(1 + ψ) would round to 0 (a very weak link)
    return bandwidth_hz * np.log1p(np.asarray(snr, dtype=float)) / np.log(2.0)
