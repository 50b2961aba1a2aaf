"""Platform positioning errors: what the paper leaves to future work (l. 434, l. 1236, l. 1239), as error processes.

"UAV positioning errors and HAPs trajectory drift may cause bistatic range-history mismatch and motion-induced
phase errors in SAR imaging" (l. 434). A platform's true position is its planned (believed) one plus an error
e(t) = w(t) + d(t), per axis: a white part w (independent from pulse to pulse, rms ``white_sigma_m``) and a drift d,
a first-order Gauss–Markov process (rms ``drift_sigma_m``, correlation time ``drift_tau_s``: E[d(t) d(t + Δ)] =
σ² exp(−|Δ| / τ)), sampled exactly at the pulse times (:func:`gauss_markov_m`). The echoes follow the true
positions, the image is formed with the believed ones: a range error δR(t) along the line of sight is a phase
error 2π δR(t) / λ in a receiver's (one-way) range, of which only what is left after its constant and linear parts
over a CPI defocuses (the constant is a phase, the linear part shifts the peak).

:data:`POSITIONING_PRESETS` are typical accuracies of a small UAV's positioning, assumptions with their reasons (no
part of the paper). Every function is vectorized over the pulses, draws from the ``numpy.random.Generator`` it is
given (seeded by the caller), and has no state.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PositioningError:
    """One positioning error model: rms of the white and the drift parts per axis (x, y horizontal; z vertical)
    and the drift's correlation time.

    Attributes
    ----------
    white_sigma_m : (3,) tuple of float
        rms of the white part per axis [m].
    drift_sigma_m : (3,) tuple of float
        rms of the Gauss–Markov drift per axis [m].
    drift_tau_s : float
        The drift's correlation time τ > 0 [s].
    reason : str
        Where the numbers come from.
    """

    white_sigma_m: tuple[float, float, float]
    drift_sigma_m: tuple[float, float, float]
    drift_tau_s: float
    reason: str = ""

    def __post_init__(self):
        for name in ("white_sigma_m", "drift_sigma_m"):
            v = np.asarray(getattr(self, name), dtype=float)
            if v.shape != (3,) or not np.all(np.isfinite(v)) or np.any(v < 0):
                raise ValueError(f"PositioningError.{name} = {getattr(self, name)!r} must be three finite rms "
                                 "values >= 0 [m] (x, y, z)")
        if not (isinstance(self.drift_tau_s, (int, float)) and math.isfinite(self.drift_tau_s)
                and self.drift_tau_s > 0):
            raise ValueError(f"PositioningError.drift_tau_s = {self.drift_tau_s!r} must be a finite time > 0 [s] (a "
                             "drift decorrelates over a nonzero time; set drift_sigma_m to 0 for none)")


#: typical positioning accuracies of a small UAV (assumed: receiver data sheets and the survey literature; the white
#: part is the epoch-to-epoch noise, the drift the slowly varying bias of the solution)
POSITIONING_PRESETS: dict[str, PositioningError] = {
    "standalone_gnss": PositioningError(
        (0.05, 0.05, 0.1), (1.5, 1.5, 2.5), 60.0,
        "single-frequency code positioning: about 1.5 m rms horizontal and 2.5 m vertical, varying over minutes "
        "(ionosphere, multipath), a few cm of epoch noise"),
    "rtk": PositioningError(
        (0.005, 0.005, 0.01), (0.01, 0.01, 0.02), 10.0,
        "carrier-phase RTK with a fixed solution: 1 cm + 1 ppm horizontal, about twice that vertical (receiver data "
        "sheets), a few mm of epoch noise"),
    "rtk_ins": PositioningError(
        (0.001, 0.001, 0.002), (0.01, 0.01, 0.02), 10.0,
        "RTK fused with an inertial unit: the RTK bias, the epoch noise smoothed to about 1 mm by the inertial "
        "propagation between fixes"),
}


def gauss_markov_m(rng: np.random.Generator, times_s, sigma_m, tau_s) -> np.ndarray:
    """A stationary first-order Gauss–Markov process sampled at ``times_s``: d_0 ~ N(0, σ²), then
    d_{k+1} = a_k d_k + σ √(1 − a_k²) w_k with a_k = exp(−(t_{k+1} − t_k) / τ) and w_k ~ N(0, 1), the exact
    discretization of dd = −d/τ dt + σ √(2/τ) dW at any spacing (E[d_k d_l] = σ² exp(−|t_k − t_l| / τ)).

    Parameters
    ----------
    rng : numpy.random.Generator
        The seeded generator the draws come from [-].
    times_s : (K,) array
        Nondecreasing sample times [s].
    sigma_m : float or (D,) array
        rms of the process (per component) [m].
    tau_s : float
        Correlation time τ > 0 [s].

    Returns
    -------
    numpy.ndarray, shape (K,) or (K, D)
        The process at each time [m].
    """
    t = np.asarray(times_s, dtype=float)
    sigma = np.asarray(sigma_m, dtype=float)
    if tau_s <= 0 or not math.isfinite(tau_s):
        raise ValueError(f"tau_s = {tau_s!r} must be a finite time > 0 [s]")
    if np.any(np.diff(t) < 0):
        raise ValueError("times_s must be nondecreasing")
    a = np.exp(-np.diff(t) / tau_s)
    w = rng.standard_normal((len(t),) + sigma.shape)
    out = np.empty_like(w)
    out[0] = w[0]
    for k in range(1, len(t)):  # a recursion over the pulses (K of a few thousand): exact, not filtered
        out[k] = a[k - 1] * out[k - 1] + math.sqrt(1.0 - a[k - 1] ** 2) * w[k]
    return out * sigma


def position_error_m(rng: np.random.Generator, times_s, model: PositioningError) -> np.ndarray:
    """The error e(t_k) = w_k + d(t_k) of :class:`PositioningError` ``model`` at each pulse (x, y, z).

    Parameters
    ----------
    rng : numpy.random.Generator
        The seeded generator the draws come from [-].
    times_s : (K,) array
        The pulse times [s].
    model : PositioningError
        rms of the white and drift parts per axis, the drift's correlation time [-].

    Returns
    -------
    numpy.ndarray, shape (K, 3)
        The position error at each pulse [m].
    """
    t = np.asarray(times_s, dtype=float)
    white = rng.standard_normal((len(t), 3)) * np.asarray(model.white_sigma_m, dtype=float)
    return white + gauss_markov_m(rng, t, np.asarray(model.drift_sigma_m, dtype=float), model.drift_tau_s)


def residual_after_linear_m(times_s, error_m) -> np.ndarray:
    """What is left of an error after removing its least-squares constant and linear parts over the interval:
    the part that defocuses an image (the constant is a phase, the linear part shifts the peak).

    Parameters
    ----------
    times_s : (K,) array
        The pulse times of one CPI [s].
    error_m : (K,) or (K, D) array
        The error at each pulse [m].

    Returns
    -------
    numpy.ndarray, the shape of ``error_m``
        The residual [m].
    """
    t = np.asarray(times_s, dtype=float)
    e = np.asarray(error_m, dtype=float)
    basis = np.column_stack([np.ones_like(t), t - t.mean()])
    coef, *_ = np.linalg.lstsq(basis, e, rcond=None)
    return e - basis @ coef


def quadratic_edge_phase_rad(residual_m, wavelength_m, one_way: bool = True) -> float:
    """The edge phase of the best-fitting quadratic of a range residual over an aperture: π/4 is the usual limit of
    a well-focused image (δR ≤ λ/8 one-way, λ/16 two-way).

    Parameters
    ----------
    residual_m : (K,) array
        A range residual over one aperture, after :func:`residual_after_linear_m` [m].
    wavelength_m : float
        Wavelength λ [m].
    one_way : bool, optional
        The phase 2π δR/λ of a receiver's (or a transmitter's) range; else the monostatic 4π δR/λ [-].

    Returns
    -------
    float
        The quadratic's phase at the aperture's edges over its centre [rad].
    """
    r = np.asarray(residual_m, dtype=float)
    x = np.linspace(-1.0, 1.0, len(r))
    c2 = np.polyfit(x, r, 2)[0]  # r ≈ c2 x² + ... : the edge (x = ±1) over the centre is c2
    return float((2.0 if one_way else 4.0) * math.pi * abs(c2) / wavelength_m)
