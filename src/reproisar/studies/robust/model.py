"""Sensing constraints robust to a UAV positioning error: C4, C5 and C6 for every UAV position within a ball of
radius ε around the planned one (the paper's future work, "robust trajectory design under UAV positioning errors",
l. 1239).

The model. The planned (believed) UAV position is q_n; the true one is q_n + e with ‖e‖ ≤ ε (any direction, any
slot). The scene is where the plan puts it, the beam centre q_c^n of eq (3) at the *planned* position: the image is
formed on that ground patch whatever the UAV's error. The HAPs is where its orbit puts it. So the HAPs–scene
distance d_p = ‖p_n − q_c^n‖ and cos β_n do not move; what moves is the UAV–scene vector v = q_n − q_c^n, of length
R = z_n sec α on the plan (eq 3 puts the scene at off-nadir angle α below the UAV), to v + e.

Worst cases over the ball (each a closed form, proved in its function's docstring):

* C4, eq (9): SNR ∝ 1 / (d_p² ‖v + e‖²), and max_{‖e‖≤ε} ‖v + e‖ = R + ε (:func:`worst_slant_range_m`);
* C5: δ^r = c / (B (sin α' + cos β)) with α' the UAV's true off-nadir angle at the scene, and
  min_{‖e‖≤ε} α' = max(0, α − asin(ε / R)) (:func:`worst_off_nadir_rad`);
* C6 as printed reads the altitude, δ^a = λ z / (T_w V cos α): its worst case is z + ε; the slant reading
  λ ‖v + e‖ / (T_w V) (the same at e = 0) has the worst case λ (R + ε) / (T_w V), which is smaller, so a design
  meeting the first meets both.

The restriction this module solves. Each worst case grows with ε/R (or ε/z), and C7 gives z ≥ z_min, R ≥ z_min sec α.
So every worst case is bounded by the plan's own value times a constant, and the robust constraints follow from the
nominal ones of a **tightened scenario** (:func:`robust_scenario`), which the same AO, the same feasibility check and
the same bounds take unchanged:

* C4: R + ε ≤ R (1 + ε cos α / z_min), so SNR_min' = SNR_min (1 + ε cos α / z_min)² (:func:`c4_margin_db`);
* C5: sin α − sin α'_min ≤ Δ := sin α − sin(max(0, α − asin(ε cos α / z_min))) (asin's argument falls as R grows), so
  c / (B d_min^r') = c / (B d_min^r) + Δ (:func:`c5_range_resolution_m` at that worst angle);
* C6: z + ε ≤ z (1 + ε / z_min), so d_min^a' = d_min^a / (1 + ε / z_min) (:func:`c6_azimuth_resolution_m`).

Each bound is exact at z_n = z_min (where a sensing floor is cheapest, so where designs fly when it binds) and
conservative above it; :func:`exact_worst_residuals` gives the exact worst case of any design, so a study can measure
how much the restriction gives away (and whether the nominal design was robust already).

The ball's range (:func:`ball_limit_m`): 0 ≤ ε up to the closed-form limits past which no design can pass: C6 at V
and z_min, C4 at the least HAPs–scene distance H and the most power per slot, C5 where its worst case would need
cos β > 1. A ball may reach below the ground (ε > z_n); the positions there are impossible, and none of the worst
cases lies there (each is at or above the planned altitude, or on the cone's tangent above the scene), so the closed
forms hold for the ball's part above the ground too. The sampled check reflects a draw below the ground to above it
(:func:`ball_offsets_m`).
"""

from __future__ import annotations

import math

import numpy as np

from ...core import model
from ...core import physics as ph
from ...core.constants import SPEED_OF_LIGHT_MPS
from ...core.docstrings import fill
from ...core.errors import ScenarioError
from ...core.parameters import _assumed
from ...core.scenario import Scenario


def worst_slant_range_m(slant_range_m, ball_m):
    """The largest UAV–scene distance over a ball of positions, max_{‖e‖≤ε} ‖v + e‖ = ‖v‖ + ε (C4, C6).

    Proof: ‖v + e‖ ≤ ‖v‖ + ‖e‖ ≤ ‖v‖ + ε (triangle inequality), with equality at e = ε v / ‖v‖.

    Parameters
    ----------
    slant_range_m : array
        The planned UAV–scene distance R = ‖q_n − q_c^n‖ [m].
    ball_m : float or array
        The ball's radius ε ≥ 0 [m].

    Returns
    -------
    array
        R + ε [m].
    """
    return np.asarray(slant_range_m, dtype=float) + np.asarray(ball_m, dtype=float)


def worst_off_nadir_rad(off_nadir_rad, slant_range_m, ball_m):
    """The smallest off-nadir angle of the UAV seen from the scene over a ball of positions (C5).

    min_{‖e‖≤ε} ∠(v + e, vertical) = max(0, α − asin(min(1, ε / R))).

    Proof: the directions of v + e over the ball fill the cone of half-angle asin(ε / R) about v (ε < R; the
    tangent from the scene to the ball's sphere); the angle to the vertical falls along the great circle through v
    and the vertical, to α − asin(ε / R) (at the tangent point, e = ε (−(ε/R) u + √(1 − (ε/R)²) w) with u = v/R and w
    the unit zenith direction across u), or to 0 if the cone holds the vertical. For ε ≥ R the ball holds the
    scene's zenith direction.

    Parameters
    ----------
    off_nadir_rad : float or array
        The planned off-nadir angle α [rad].
    slant_range_m : array
        The planned UAV–scene distance R > 0 [m].
    ball_m : float or array
        The ball's radius ε ≥ 0 [m].

    Returns
    -------
    array
        The worst off-nadir angle [rad].
    """
    ratio = np.minimum(1.0, np.asarray(ball_m, dtype=float) / np.asarray(slant_range_m, dtype=float))
    return np.maximum(0.0, np.asarray(off_nadir_rad, dtype=float) - np.arcsin(ratio))


def c4_margin_db(ball_m, z_min_m, alpha_rad):
    """The SNR margin that makes C4 hold over the ball at every allowed altitude, 20 log10(1 + ε cos α / z_min) [dB].

    Proof: the worst UAV–scene distance is R + ε (:func:`worst_slant_range_m`); with R = z sec α ≥ z_min sec α (C7),
    R + ε = R (1 + ε / R) ≤ R (1 + ε cos α / z_min), so SNR at the worst position ≥ SNR(plan) / (1 + ε cos α / z_min)².

    Parameters
    ----------
    ball_m : float or array
        ε ≥ 0 [m].
    z_min_m : float
        z_min > 0 [m].
    alpha_rad : float
        α [rad].

    Returns
    -------
    array
        The margin [dB].
    """
    return 20.0 * np.log10(1.0 + np.asarray(ball_m, dtype=float) * math.cos(alpha_rad) / z_min_m)


def c5_range_resolution_m(range_resolution_min_m, bandwidth_hz, alpha_rad, worst_alpha_rad):
    """The range resolution to ask of the plan so that C5 holds wherever the UAV's off-nadir angle falls from α to
    ``worst_alpha_rad`` [m].

    C5 at the worst angle reads sin α' + cos β ≥ c / (B d_min^r); with Δ = sin α − sin α' it follows from the plan's C5
    with c / (B d_min^r') = c / (B d_min^r) + Δ. At the ball's worst angle at z_min (:func:`worst_off_nadir_rad` with
    R = z_min sec α) it holds at every allowed altitude: asin(ε / R) falls as R grows.

    Parameters
    ----------
    range_resolution_min_m : float
        d_min^r [m].
    bandwidth_hz : float
        B [Hz].
    alpha_rad : float
        The planned off-nadir angle α [rad].
    worst_alpha_rad : float or array
        The smallest off-nadir angle to allow for, ≤ α [rad].

    Returns
    -------
    array
        d_min^r' ≤ d_min^r [m].
    """
    delta = math.sin(alpha_rad) - np.sin(np.asarray(worst_alpha_rad, dtype=float))
    return SPEED_OF_LIGHT_MPS / (SPEED_OF_LIGHT_MPS / range_resolution_min_m + bandwidth_hz * delta)


def c6_azimuth_resolution_m(azimuth_resolution_min_m, ball_m, z_min_m):
    """The azimuth resolution to ask of the plan so that C6 holds over the ball at every allowed altitude,
    d_min^a / (1 + ε / z_min) [m].

    Proof: C6 as printed at the true altitude z + e_z ≤ z + ε = z (1 + ε / z) ≤ z (1 + ε / z_min) (C7); its slant
    reading λ (R + ε) / (T_w V) is smaller still (ε ≤ ε sec α).

    Parameters
    ----------
    azimuth_resolution_min_m : float
        d_min^a [m].
    ball_m : float or array
        ε ≥ 0 [m].
    z_min_m : float
        z_min > 0 [m].

    Returns
    -------
    array
        d_min^a' ≤ d_min^a [m].
    """
    return azimuth_resolution_min_m / (1.0 + np.asarray(ball_m, dtype=float) / z_min_m)


def ball_limit_m(scn: Scenario) -> tuple[float, str]:
    """The largest ball a robust design can have and what sets it: (ε_max [m], reason).

    * C6 at the fastest speed and the lowest altitude: λ (z_min + ε) ≤ d_min^a T_w V cos α;
    * C4 at the least HAPs–scene distance H and the most power a slot can have, min(P_max, E^s / T):
      SNR_min H² (z_min sec α + ε)² ≤ min(P_max, E^s / T) · (eq 9's constant);
    * C5: where c / (B d_min^r) > 1, sin α'_min ≥ c / (B d_min^r) − 1 (cos β ≤ 1), i.e. at the largest R = z_max sec α
      (the mildest worst case) ε ≤ z_max sec α sin(α − asin(c / (B d_min^r) − 1)).

    These are necessary for the exact worst cases: above them no design meets C4–C6 over the ball; below, one may or
    may not (and the tightened scenario of :func:`robust_scenario`, exact only at z_min,
    may fail earlier).

    Parameters
    ----------
    scn : Scenario
        The nominal scenario, whose C4–C6 the ball must keep [-].

    Returns
    -------
    tuple of float and str
        ε_max [m] and the limit that sets it.
    """
    a, z0 = scn.observation_angle_rad, scn.z_min_m
    limits = {"C6 at V and z_min": scn.azimuth_resolution_min_m * scn.cpi_s * scn.v_max_mps * math.cos(a)
              / scn.wavelength_m - z0}
    p_slot = min(scn.p_max_w, scn.isarac_energy_j / scn.duration_s)
    limits["C4 at P_max, E^s/T and H"] = (math.sqrt(p_slot * scn.sar_link_constant / scn.snr_min)
                                          / scn.haps_altitude_m - z0 / math.cos(a))
    need = SPEED_OF_LIGHT_MPS / (scn.signal_bandwidth_hz * scn.range_resolution_min_m) - 1.0
    if need > 0:  # the mildest worst case is at the largest R, z_max sec α
        limits["C5 (cos β ≤ 1) at z_max"] = (scn.z_max_m / math.cos(a) * math.sin(a - math.asin(min(1.0, need)))
                                             if need < math.sin(a) else -math.inf)
    reason = min(limits, key=limits.get)
    return max(limits[reason], 0.0), reason  # 0: only the nominal problem (ε = 0) is left


@fill()
def check_ball(scn: Scenario, ball_m, name: str = "ball_m") -> float:
    """``ball_m`` as a float if 0 ≤ ε ≤ :func:`ball_limit_m`, else :class:`ScenarioError` in one line naming it, its
    value and the allowed range.

    %(scenario)s
    ball_m : float
        ε [m].
    name : str, optional
        The name the error gives it [-].

    Returns
    -------
    float
        ε [m].
    """
    lim, reason = ball_limit_m(scn)
    if isinstance(ball_m, bool) or not isinstance(ball_m, (int, float)) or not math.isfinite(ball_m):
        raise ScenarioError(f"{name} = {ball_m!r}: must be a ball radius in [0, {lim:.6g}] m")
    if not 0.0 <= ball_m <= lim:
        raise ScenarioError(f"{name} = {ball_m!r} m: must lie in [0, {lim:.6g}] m (set by {reason}; beyond it no "
                            "design meets the robust C4–C6)")
    return float(ball_m)


def robust_scenario(scn: Scenario, ball_m: float) -> Scenario:
    """The tightened scenario whose nominal C4–C6 imply C4–C6 over a ball of radius ε around every planned UAV
    position (the module docstring): SNR_min raised by :func:`c4_margin_db`, d_min^r and d_min^a lowered by
    :func:`c5_range_resolution_m` and :func:`c6_azimuth_resolution_m`; every other parameter unchanged.

    Parameters
    ----------
    scn : Scenario
        The nominal scenario [-].
    ball_m : float
        ε in [0, :func:`ball_limit_m`] [m].

    Returns
    -------
    Scenario
        The tightened scenario (the three parameters' provenance names the ball) [-].
    """
    eps = check_ball(scn, ball_m)
    if eps == 0.0:
        return scn
    a, z0 = scn.observation_angle_rad, scn.z_min_m
    new = {"snr_min_db": scn.snr_min_db + float(c4_margin_db(eps, z0, a)),
           "range_resolution_min_m": float(c5_range_resolution_m(
               scn.range_resolution_min_m, scn.signal_bandwidth_hz, a, worst_off_nadir_rad(a, z0 / math.cos(a), eps))),
           "azimuth_resolution_min_m": float(c6_azimuth_resolution_m(scn.azimuth_resolution_min_m, eps, z0))}
    values = {k: v for k, v in scn.values().items() if scn.provenance[k].kind != "derived"}
    prov = {k: p for k, p in scn.provenance.items() if k in values}
    for k in new:
        prov[k] = _assumed(f"{scn.provenance[k].kind} value {getattr(scn, k):.10g} tightened for a UAV position "
                           f"error ball of {eps:g} m (reproisar.studies.robust.model)")
    return Scenario(provenance=prov, allow_unphysical=scn.allow_unphysical, **{**values, **new})


def sensing_at(scn: Scenario, uav_m, speed_mps, power_w, heading_rad, true_uav_m) -> dict[str, np.ndarray]:
    """C4, C5 and C6 of (P1) with the UAV at ``true_uav_m`` and the scene and HAPs where the plan (``uav_m``,
    ``heading_rad``) puts them, as normalized violations (≤ 0 where met; the forms of
    :mod:`reproisar.core.feasibility`); C6 is the larger of its printed (altitude) and slant readings.

    Parameters
    ----------
    scn : Scenario
        The nominal scenario [-].
    uav_m : (N, 3) array
        Planned UAV positions q_n [m].
    speed_mps, power_w : (N,) arrays
        Speeds V_n [m/s] and powers P_n [W].
    heading_rad : (N,) array
        Beam headings γ_n [rad].
    true_uav_m : (N, 3) or (N, M, 3) array
        True UAV positions [m] (M of them per slot).

    Returns
    -------
    dict of str to ndarray
        'C4', 'C5', 'C6' -> shape (N,) or (N, M) [1].
    """
    geo = model.geometry(scn, uav_m, heading_rad)
    t = np.asarray(true_uav_m, dtype=float)
    extra = (slice(None),) + (None,) * (t.ndim - 2)
    v = t - geo.beam_m[extra]
    r = np.linalg.norm(v, axis=-1)
    off_nadir = np.arctan2(np.hypot(v[..., 0], v[..., 1]), v[..., 2])
    P = np.asarray(power_w, dtype=float)[extra]
    V = np.asarray(speed_mps, dtype=float)[extra]
    snr = ph.sar_snr(P, geo.haps_to_beam_sq_m2[extra], r ** 2, scn.sar_link_constant)
    d_r, d_a = scn.range_resolution_min_m, scn.azimuth_resolution_min_m
    with np.errstate(divide="ignore", invalid="ignore"):
        printed = ph.azimuth_resolution(t[..., 2], V, scn.wavelength_m, scn.cpi_s, scn.observation_angle_rad)
        slant = scn.wavelength_m * r / (scn.cpi_s * V)
    return {"C4": (scn.snr_min - snr) / scn.snr_min,
            "C5": (ph.range_resolution(geo.cos_beta[extra], off_nadir, scn.signal_bandwidth_hz) - d_r) / d_r,
            "C6": (np.maximum(printed, slant) - d_a) / d_a}


def exact_worst_residuals(scn: Scenario, uav_m, speed_mps, power_w, heading_rad, ball_m: float
                          ) -> dict[str, np.ndarray]:
    """The exact worst case over the ball of C4, C5 and C6 per slot (the closed forms of the module docstring at each
    slot's own R and z, not the z_min bounds of :func:`robust_scenario`), as normalized violations.

    Parameters
    ----------
    scn : Scenario
        The nominal scenario [-].
    uav_m : (N, 3) array
        Planned UAV positions [m].
    speed_mps, power_w, heading_rad : (N,) arrays
        V_n [m/s], P_n [W], γ_n [rad].
    ball_m : float
        ε ≥ 0 [m].

    Returns
    -------
    dict of str to ndarray
        'C4', 'C5', 'C6' -> shape (N,) [1].
    """
    geo = model.geometry(scn, uav_m, heading_rad)
    r = np.sqrt(geo.uav_to_beam_sq_m2)
    snr = ph.sar_snr(power_w, geo.haps_to_beam_sq_m2, worst_slant_range_m(r, ball_m) ** 2, scn.sar_link_constant)
    alpha = worst_off_nadir_rad(scn.observation_angle_rad, r, ball_m)
    d_r, d_a = scn.range_resolution_min_m, scn.azimuth_resolution_min_m
    with np.errstate(divide="ignore", invalid="ignore"):
        az = ph.azimuth_resolution(np.asarray(uav_m, float)[:, 2] + ball_m, speed_mps, scn.wavelength_m, scn.cpi_s,
                                   scn.observation_angle_rad)
    return {"C4": (scn.snr_min - snr) / scn.snr_min,
            "C5": (ph.range_resolution(geo.cos_beta, alpha, scn.signal_bandwidth_hz) - d_r) / d_r,
            "C6": (az - d_a) / d_a}


def ball_offsets_m(scn: Scenario, uav_m, heading_rad, ball_m: float, rng: np.random.Generator, samples: int
                   ) -> np.ndarray:
    """Offsets e in the ball of radius ε for every slot, shape (N, samples + 3, 3): ``samples`` drawn uniformly in
    the ball (``rng``; a draw below the ground reflected across the planned altitude, which keeps it in the ball),
    then each slot's three worst positions: away from the scene (C4, C6's slant reading), straight up (C6
    as printed), and the cone's tangent point towards the scene's zenith (C5; straight above the scene where the ball
    reaches the vertical).

    Parameters
    ----------
    scn : Scenario
        The scenario that places the HAPs and the scene [-].
    uav_m : (N, 3) array
        The plan's UAV positions, the balls' centres [m].
    heading_rad : (N,) array
        The plan's beam headings γ_n, which place the scene [rad].
    ball_m : float
        ε ≥ 0 [m].
    rng : numpy.random.Generator
        The draws' generator [-].
    samples : int
        Uniform draws per slot [1].

    Returns
    -------
    numpy.ndarray
        The offsets [m].
    """
    geo = model.geometry(scn, uav_m, heading_rad)
    n = scn.n_slots
    g = rng.standard_normal((n, samples, 3))
    g /= np.linalg.norm(g, axis=-1, keepdims=True)
    uniform = g * (ball_m * rng.random((n, samples, 1)) ** (1.0 / 3.0))
    q = np.asarray(uav_m, dtype=float)
    below = q[:, None, 2] + uniform[..., 2] < 0.0  # an impossible position: reflected to above the planned altitude
    uniform[..., 2] = np.where(below, -uniform[..., 2], uniform[..., 2])
    v = geo.uav_m - geo.beam_m
    u = v / np.linalg.norm(v, axis=1, keepdims=True)
    up = np.broadcast_to([0.0, 0.0, 1.0], (n, 3))
    w = up - np.sum(up * u, axis=1, keepdims=True) * u  # the zenith's component across the line of sight
    norm = np.linalg.norm(w, axis=1, keepdims=True)
    w = np.where(norm > 0, w / np.where(norm > 0, norm, 1.0), 0.0)
    # the cone's tangent point towards the zenith: e ⊥ (v + e), e = ε (−(ε/R) u + √(1 − (ε/R)²) w)
    s = np.minimum(1.0, ball_m / np.linalg.norm(v, axis=1, keepdims=True))
    towards_zenith = (-s * u + np.sqrt(1.0 - s ** 2) * w) * ball_m
    # where the cone holds the vertical (R sin α ≤ ε), the point straight above the scene: e = −(v's horizontal part)
    horizontal = np.concatenate([-v[:, :2], np.zeros((n, 1))], axis=1)
    holds_vertical = np.linalg.norm(horizontal, axis=1, keepdims=True) <= ball_m
    towards_zenith = np.where(holds_vertical, horizontal, towards_zenith)
    worst = np.stack([u * ball_m, up * ball_m, towards_zenith], axis=1)
    return np.concatenate([uniform, worst], axis=1)
