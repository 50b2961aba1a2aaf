"""The HAPs beam's ground coverage, drawn in Fig. 2 (the paper gives no beamwidth: an approximation)."""

from __future__ import annotations

import numpy as np


def half_power_beamwidth_rad(gain_lin):
    """Half-power beamwidth of a symmetric pencil beam from its gain [rad].

    Kraus' approximation G ≈ 41253 / θ²_3dB [deg²] (θ in degrees), a pencil-beam formula: it gives 180° at
    G = 41253 / 180² ≈ 1.27 (1.05 dBi), and a gain at or below that has no half-power cone narrower than a
    half-space, so the width is capped at π. It draws the HAPs beam coverage of Fig. 2 and places the scene
    against the footprint; no physical check depends on it (the paper gives no beamwidth).

    Parameters
    ----------
    gain_lin : float or array
        Antenna gain, linear [1].

    Returns
    -------
    float or array [rad]
        θ_3dB, in (0, π].
    """
    return np.minimum(np.deg2rad(np.sqrt(41253.0 / np.asarray(gain_lin, dtype=float))), np.pi)


def cone_ground_footprint(apex_m, aim_m, half_angle_rad, n_points=181):
    """Ground intersection (z = 0) of the cone with apex ``apex_m`` aimed at ground point ``aim_m`` [m].

    Parameters
    ----------
    apex_m : (3,) array
        The cone's apex (the antenna) [m].
    aim_m : (2,) or (3,) array
        The ground point it aims at [m].
    half_angle_rad : float
        Half angle of the cone, below the aim's elevation [rad].
    n_points : int, optional
        Vertices of the polygon [1].

    Returns
    -------
    numpy.ndarray, shape (n_points, 2)
        A closed polygon on the ground [m].
    """
    apex = np.asarray(apex_m, dtype=float)
    aim = np.asarray(aim_m, dtype=float)
    aim = np.r_[aim[:2], 0.0]
    axis = aim - apex
    axis /= np.linalg.norm(axis)
    ref = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(axis, ref)
    u /= np.linalg.norm(u)
    v = np.cross(axis, u)
    phi = np.linspace(0, 2 * np.pi, n_points)
    dirs = (np.cos(half_angle_rad) * axis[None, :]
            + np.sin(half_angle_rad) * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v))
    if np.any(dirs[:, 2] >= 0):
        raise ValueError("the cone does not intersect the ground everywhere (half angle too wide)")
    t = -apex[2] / dirs[:, 2]
    return (apex[None, :] + t[:, None] * dirs)[:, :2]


def off_boresight_rad(apex_m, aim_m, points_m):
    """Angle at ``apex_m`` between the boresight towards ground point ``aim_m`` and each of ``points_m`` [rad].

    ``apex_m`` (N, 3) or (3,), ``aim_m`` (2,) or (3,) on the ground, ``points_m`` (N, 2) or (N, 3) on the
    ground (z = 0). A point lies inside the half-power footprint of :func:`cone_ground_footprint` when
    this angle is at most half of :func:`half_power_beamwidth_rad`.

    Parameters
    ----------
    apex_m : (N, 3) or (3,) array
        The antenna [m].
    aim_m : (2,) or (3,) array
        The boresight's ground point [m].
    points_m : (N, 2) or (N, 3) array
        Ground points (z = 0) [m].

    Returns
    -------
    numpy.ndarray, shape (N,)
        The angles [rad].
    """
    apex = np.atleast_2d(np.asarray(apex_m, dtype=float))
    aim = np.r_[np.asarray(aim_m, dtype=float)[:2], 0.0]
    pts = np.atleast_2d(np.asarray(points_m, dtype=float))
    pts = np.c_[pts[:, :2], np.zeros(len(pts))]
    a, b = aim[None, :] - apex, pts - apex
    cos = np.sum(a * b, axis=1) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
    return np.arccos(np.clip(cos, -1.0, 1.0))
