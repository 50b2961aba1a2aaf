"""A back-projection autofocus: the phase error of each pulse estimated from a strong point scatterer and removed
(the paper's future work: positioning errors "can be partly mitigated by motion compensation, calibration, and
autofocus processing", l. 434).

Back-projection forms I(x) = (1/K) Σ_k c_k(x) with c_k(x) = s_k(R_b,k(x)/c) exp(+j 2π R_b,k(x)/λ)
(:func:`reproisar.core.imaging.backproject`). With the planned positions and a point target at x, every c_k(x) has
the same phase. A position error δR_k along the line of sight (the bistatic range) adds −2π δR_k/λ to pulse k's
echo phase, so the phase of c_k(x) is that error, up to a constant. This is the phase-gradient idea of Wahl et al.
(IEEE TAES 1994) in the back-projection domain (as in Evers and Jackson, IEEE TCI 2019, restricted here to a
per-pulse phase). The scatterer's planned position is known (a calibration reflector, or the point the beam was
planned on), so the estimate φ_k = arg c_k(x) is taken there whole, its linear part included: the corrected image
is focused at the planned position, the peak's shift by the error's linear part removed too. (Removing an
estimated linear part instead, as PGA does for a scatterer of unknown position, leaves a white error's spurious
slope in the data: it moved the peak out of the scene in trials.) Each pulse's compressed data is multiplied by
exp(−j φ_k), and the step is repeated.

What it can and cannot do: it corrects a phase, not a range. Where the error's residual reaches a range
resolution cell, the samples c_k(x) reads are off the compressed pulse's peak (their amplitude falls, their phase
is the sidelobe's) and the estimate fails. It needs one dominant scatterer at a known position; clutter and
several comparable scatterers are not modelled. It never sees the true positions. No files, no scenario.
"""

from __future__ import annotations

import numpy as np

from .constants import SPEED_OF_LIGHT_MPS
from .imaging import Sampling, bistatic_range_m


def pulse_contributions(compressed, smp: Sampling, window_start_s, tx_m, rx_m, pixel_m) -> np.ndarray:
    """Each pulse's term c_k(x) of the back-projection at one pixel (their mean is
    :func:`reproisar.core.imaging.backproject` at that pixel) [1].

    Parameters
    ----------
    compressed : (K, M) complex array
        The range-compressed, upsampled pulses (:func:`reproisar.core.imaging.range_compress`) [1].
    smp : Sampling
        The CPI's sampling [-].
    window_start_s : (K,) array
        Each pulse's window start [s].
    tx_m, rx_m : (K, 3) arrays
        The transmitter and receiver at each pulse (the planned positions) [m].
    pixel_m : (3,) array
        The pixel x [m].

    Returns
    -------
    numpy.ndarray of complex, shape (K,)
        c_k(x) [1].
    """
    d = np.pad(np.asarray(compressed), ((0, 0), (1, 2)))
    k_all, n_up = compressed.shape
    fs_up = smp.sample_rate_hz * smp.upsample
    rb = bistatic_range_m(np.asarray(pixel_m, dtype=float)[None, :], tx_m, rx_m)[:, 0]
    pos = np.clip((rb / SPEED_OF_LIGHT_MPS - np.asarray(window_start_s)) * fs_up + 1.0, 0.0, n_up + 1.0)
    i0 = pos.astype(np.int64)
    w = pos - i0
    rows = np.arange(k_all)
    s = d[rows, i0] + w * (d[rows, i0 + 1] - d[rows, i0])
    return s * np.exp(2j * np.pi * rb / smp.wavelength_m)


def point_autofocus(compressed, smp: Sampling, window_start_s, tx_m, rx_m, pixel_m, iterations: int = 4
                    ) -> tuple[np.ndarray, np.ndarray]:
    """The compressed pulses with their phase error estimated at the scatterer's planned position ``pixel_m`` and
    removed, ``iterations`` times (see the module docstring), and the total phase removed from each pulse [rad].

    Parameters
    ----------
    compressed : (K, M) complex array
        The range-compressed, upsampled pulses [1].
    smp : Sampling
        The CPI's sampling [-].
    window_start_s : (K,) array
        Each pulse's window start [s].
    tx_m, rx_m : (K, 3) arrays
        The planned transmitter and receiver positions at each pulse [m].
    pixel_m : (3,) array
        Where the scatterer was planned [m].
    iterations : int, optional
        Estimation steps (each on the data the step before corrected) [1].

    Returns
    -------
    tuple of numpy.ndarray
        (the corrected pulses (K, M) [1], the phase removed from each pulse (K,) [rad]).
    """
    if iterations < 1:
        raise ValueError(f"iterations = {iterations!r}: must be at least 1")
    data = np.array(compressed, dtype=complex, copy=True)
    total = np.zeros(data.shape[0])
    for _ in range(iterations):
        c = pulse_contributions(data, smp, window_start_s, tx_m, rx_m, pixel_m)
        phi = np.angle(c * np.exp(-1j * np.angle(np.sum(c))))  # the constant carries nothing
        data *= np.exp(-1j * phi)[:, None]
        total += phi
    return data, total
