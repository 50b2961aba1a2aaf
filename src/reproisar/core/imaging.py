"""Bistatic SAR point-target simulation: the image a trajectory forms (issue: does it meet C5-C6?).

The paper's sensing side is the echo SNR of eq (9) and two resolution formulas held below d_min by
C5-C6 (Sec. II-C, l. 367-371); its Conclusion leaves the point spread function, the peak and
integrated sidelobe ratios and motion-induced phase errors out (l. 1236). This module forms the
image instead of predicting it, with numpy only (no files, no scenario): the caller gives the
transmitter and receiver positions at each pulse.

Signal model (noise-free, one point target at a time: the system is linear, so the image of a grid
of targets is the sum of the single-target images):

* the transmitter radiates a linear-FM pulse of bandwidth B and length T_p at the carrier
  f_c = c/λ, :func:`lfm_pulse`;
* the receiver demodulates to baseband and samples the echo at f_s in a fast-time window that
  covers the bistatic range swath of the scene, :func:`simulate_echoes`; the echo of a target at
  x has the delay τ = R_b/c with the bistatic range R_b = ‖x − p_tx‖ + ‖x − p_rx‖
  (:func:`bistatic_range_m`), its amplitude ∝ 1/(‖x − p_tx‖ ‖x − p_rx‖) (the radar equation) and
  the carrier phase −2π f_c τ; stop-and-hop: both platforms are taken at the pulse's time
  (they move V τ ≈ 3 mm during the 34 µs flight at 100 m/s, the same in echo and processing);
* matched filtering in fast time (:func:`range_compress`), FFT upsampling of the compressed
  pulses, then time-domain back-projection (:func:`backproject`) onto any set of pixel
  positions: I(x) = Σ_k s_k(R_b,k(x)/c) exp(+j 2π R_b,k(x)/λ).

Sampling (:func:`doppler_bandwidth_hz`, :func:`choose_sampling`): the pulse repetition frequency
is ``azimuth_oversampling`` times the scene's bistatic Doppler bandwidth
B_D = max_k (max_x f_D − min_x f_D) with f_D = −(1/λ) dR_b/dt over the scene's corners; the
fast-time rate is ``range_oversampling`` × B and the window spans
[min_x R_b − guard, max_x R_b + guard]/c + T_p for every pulse.

Measurements (:func:`cut_metrics`): on a cut of the PSF through its peak, the −3 dB width (the
impulse-response width), the peak-to-first-null distance (the Rayleigh resolution, the
convention of c/(2B) and λR/L; for an unweighted aperture the −3 dB width is 0.886 of it), the
peak sidelobe ratio and the integrated sidelobe ratio over the cut.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import SPEED_OF_LIGHT_MPS
from .docstrings import fill

#: −3 dB width of |sinc|² over its peak-to-first-null distance (an unweighted aperture) [1]
SINC_3DB_OVER_RAYLEIGH = 0.8858929413


@dataclass(frozen=True)
class Sampling:
    """How one coherent processing interval is sampled (every field is stated in the outputs).

    Attributes
    ----------
    wavelength_m : carrier wavelength λ [m]
    bandwidth_hz : LFM bandwidth B [Hz]
    pulse_s : pulse length T_p [s]
    sample_rate_hz : fast-time complex sampling rate f_s [Hz]
    prf_hz : pulse repetition frequency [Hz]
    pulse_times_s : (K,) slow times of the pulses [s]
    doppler_bandwidth_hz : the scene's bistatic Doppler bandwidth B_D [Hz]
    swath_m : the largest bistatic-range extent of the scene over the pulses [m]
    upsample : FFT upsampling factor of the compressed pulses before interpolation [1]
    """

    wavelength_m: float
    bandwidth_hz: float
    pulse_s: float
    sample_rate_hz: float
    prf_hz: float
    pulse_times_s: np.ndarray
    doppler_bandwidth_hz: float
    swath_m: float
    upsample: int = 8


def unit_vector(v):
    """``v`` scaled to unit length along its last axis.

    Parameters
    ----------
    v : array
        Vectors along the last axis [any unit].

    Returns
    -------
    numpy.ndarray
        ``v`` / ‖v‖, the shape of ``v`` [1].
    """
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def doppler_gradient_direction(tx_of, rx_of, x, t, dt=1e-3):
    """Unit ground direction of ∇_x f_D at a point and a time: the azimuth axis of a bistatic image.

    f_D = −(1/λ) dR_b/dt, and for R = ‖x − p‖, ∇_x dR/dt = −(ṗ − (ṗ·u) u)/R with u = (x − p)/R, summed over the
    transmitter and the receiver (their velocities by central differences over ``dt``).

    Parameters
    ----------
    tx_of : callable
        Times (K,) [s] -> transmitter positions (K, 3) [m].
    rx_of : callable
        Times (K,) [s] -> receiver positions (K, 3) [m].
    x : (3,) array
        Ground point [m].
    t : float
        Time [s].
    dt : float, optional
        Central-difference step [s].

    Returns
    -------
    numpy.ndarray, shape (3,)
        Unit vector on the ground (z = 0) [1].
    """
    g = np.zeros(3)
    for track in (tx_of, rx_of):
        p = track(np.array([t]))[0]
        pdot = (track(np.array([t + dt]))[0] - track(np.array([t - dt]))[0]) / (2 * dt)
        r = np.linalg.norm(x - p)
        u = (x - p) / r
        g += (pdot - np.dot(pdot, u) * u) / r  # the gradient of f_D up to the factor 1/λ
    g[2] = 0.0
    return g / np.linalg.norm(g)


def lfm_pulse(t_s, bandwidth_hz, pulse_s):
    """Baseband linear-FM pulse exp(jπK(t − T_p/2)²) on 0 ≤ t < T_p, K = B/T_p, zero elsewhere.

    Parameters
    ----------
    t_s : array
        Fast time from the pulse's start [s].
    bandwidth_hz : float
        Swept bandwidth B [Hz].
    pulse_s : float
        Pulse length T_p [s].

    Returns
    -------
    numpy.ndarray of complex
        The pulse, the shape of ``t_s`` [1].
    """
    t = np.asarray(t_s, dtype=float)
    k = bandwidth_hz / pulse_s
    inside = (t >= 0.0) & (t < pulse_s)
    return np.where(inside, np.exp(1j * np.pi * k * (t - pulse_s / 2) ** 2), 0.0)


def bistatic_range_m(points_m, tx_m, rx_m):
    """R_b = ‖x − p_tx‖ + ‖x − p_rx‖ for every pulse and point [m].

    Parameters
    ----------
    points_m : (P, 3) array
        Points x [m].
    tx_m : (K, 3) array
        Transmitter at each pulse [m].
    rx_m : (K, 3) array
        Receiver at each pulse [m].

    Returns
    -------
    numpy.ndarray, shape (K, P)
        R_b [m].
    """
    x = np.asarray(points_m, dtype=float)
    return _distance(np.asarray(tx_m, dtype=float), x) + _distance(np.asarray(rx_m, dtype=float), x)


def _distance(a, x):
    """‖a_k − x_p‖ (K, P) [m], coordinate by coordinate (exact to ~1e-12 m at 10 km)."""
    d2 = (a[:, None, 0] - x[None, :, 0]) ** 2
    d2 += (a[:, None, 1] - x[None, :, 1]) ** 2
    d2 += (a[:, None, 2] - x[None, :, 2]) ** 2
    return np.sqrt(d2)


def doppler_bandwidth_hz(points_m, tx_m, rx_m, times_s, wavelength_m):
    """Bistatic Doppler bandwidth of a scene B_D = max_k (max_x f_D − min_x f_D) [Hz].

    f_D = −(1/λ) dR_b/dt, by central differences over ``times_s``; the spread over the scene's points
    at one instant is what the pulse rate must sample (a wider spread aliases the scene's edges onto
    each other).

    Parameters
    ----------
    points_m : (P, 3) array
        The scene's corners [m].
    tx_m : (K, 3) array
        Transmitter at ``times_s`` [m].
    rx_m : (K, 3) array
        Receiver at ``times_s`` [m].
    times_s : (K,) array
        Times, K ≥ 2 [s].
    wavelength_m : float
        Wavelength λ [m].

    Returns
    -------
    float
        B_D [Hz].
    """
    rb = bistatic_range_m(points_m, tx_m, rx_m)
    fd = -np.gradient(rb, np.asarray(times_s, dtype=float), axis=0) / wavelength_m
    return float(np.max(fd.max(axis=1) - fd.min(axis=1)))


def choose_sampling(scene_m, tx_of_t, rx_of_t, t0_s, cpi_s, wavelength_m, bandwidth_hz, pulse_s,
                    azimuth_oversampling=1.25, range_oversampling=1.25, min_pulses=16, max_pulses=20000):
    """The pulse rate, pulse times and fast-time rate of one CPI, from the geometry.

    Parameters
    ----------
    scene_m : (P, 3) array
        Points sampling the scene to image without ambiguity (its corners, and a grid inside where the bistatic
        range may be smallest) [m].
    tx_of_t : callable
        Times (K,) [s] -> transmitter positions (K, 3) [m].
    rx_of_t : callable
        Times (K,) [s] -> receiver positions (K, 3) [m].
    t0_s : float
        Start of the CPI [s].
    cpi_s : float
        Length T_w of the CPI [s].
    wavelength_m : float
        Wavelength λ [m].
    bandwidth_hz : float
        Swept bandwidth B [Hz].
    pulse_s : float
        Pulse length T_p [s].
    azimuth_oversampling : float, optional
        PRF / B_D [1].
    range_oversampling : float, optional
        f_s / B [1].
    min_pulses : int, optional
        Fewest pulses per CPI (a bound reached is an error) [1].
    max_pulses : int, optional
        Most pulses per CPI (a bound reached is an error) [1].

    Returns
    -------
    Sampling
        The pulse rate [Hz], the pulse times [s] and the fast-time rate [Hz].
    """
    probe = t0_s + np.linspace(0.0, cpi_s, 201)
    bd = doppler_bandwidth_hz(scene_m, tx_of_t(probe), rx_of_t(probe), probe, wavelength_m)
    prf = azimuth_oversampling * bd
    k = int(np.ceil(prf * cpi_s))
    if k > max_pulses:
        raise ValueError(f"the CPI needs {k} pulses (Doppler bandwidth {bd:.4g} Hz over {cpi_s} s), more than "
                         f"max_pulses = {max_pulses}: image a smaller scene")
    k = max(k, min_pulses)
    prf = k / cpi_s
    times = t0_s + (np.arange(k) + 0.5) / prf
    rb = bistatic_range_m(scene_m, tx_of_t(times), rx_of_t(times))
    swath = float(np.max(rb.max(axis=1) - rb.min(axis=1)))
    return Sampling(wavelength_m, bandwidth_hz, pulse_s, range_oversampling * bandwidth_hz, prf, times, bd, swath)


#: the entries of one CPI's pulses the imaging functions share (:mod:`reproisar.core.docstrings`)
_DOC = {
    "pulses": """\
tx_m : (K, 3) array
    Transmitter at each pulse [m].
rx_m : (K, 3) array
    Receiver at each pulse [m].
smp : Sampling
    The CPI's sampling (:func:`choose_sampling`) [-].
""",
}


@fill(_DOC)
def fast_time_window(scene_m, tx_m, rx_m, smp: Sampling, guard_samples=32, scene_spacing_m=0.0):
    """Each pulse's fast-time window: its start [s], its length [samples] and the number of compressed
    samples that hold the scene (the ``keep`` of :func:`range_compress`).

    The window holds the scene's bistatic delays ± a guard, plus the pulse length. ``scene_spacing_m``
    is how far apart the points sampling the scene are: a point between them has a bistatic range
    within twice that of a sampled one (the gradient of R_b is at most 2), so the guard grows by it.

    Parameters
    ----------
    scene_m : (P, 3) array
        Points sampling the scene [m].
    %(pulses)s
    guard_samples : int, optional
        Guard on each side of the scene's delays [samples].
    scene_spacing_m : float, optional
        Spacing of the points sampling the scene [m].

    Returns
    -------
    tuple
        The windows' starts (K,) [s], their length [samples] and the compressed samples that hold the scene [samples].
    """
    rb = bistatic_range_m(scene_m, tx_m, rx_m)
    guard = guard_samples + int(np.ceil(2 * scene_spacing_m / SPEED_OF_LIGHT_MPS * smp.sample_rate_hz))
    start = rb.min(axis=1) / SPEED_OF_LIGHT_MPS - guard / smp.sample_rate_hz
    span = (rb.max(axis=1) - rb.min(axis=1)).max() / SPEED_OF_LIGHT_MPS
    keep = int(np.ceil(span * smp.sample_rate_hz)) + 2 * guard
    return start, keep + int(np.ceil(smp.pulse_s * smp.sample_rate_hz)), keep


@fill(_DOC)
def simulate_echoes(target_m, tx_m, rx_m, smp: Sampling, window_start_s, n_samples):
    """Baseband echoes of one point target, one row per pulse (K, n_samples) [1].

    s_k(t) = a_k · pulse(t − τ_k) · exp(−j 2π f_c τ_k), t = window_start_k + m / f_s, τ_k = R_b,k / c,
    a_k = R_ref² / (‖x − p_tx,k‖ ‖x − p_rx,k‖) with R_ref the mean of the two ranges (the radar
    equation's amplitude, normalised near 1).

    Parameters
    ----------
    target_m : (3,) array
        The point target x [m].
    %(pulses)s
    window_start_s : (K,) array
        Each pulse's window start [s].
    n_samples : int
        Window length [samples].

    Returns
    -------
    numpy.ndarray of complex, shape (K, n_samples)
        The echoes [1].
    """
    x = np.asarray(target_m, dtype=float).reshape(1, 3)
    r_tx = _distance(np.asarray(tx_m, dtype=float), x)[:, 0]
    r_rx = _distance(np.asarray(rx_m, dtype=float), x)[:, 0]
    tau = (r_tx + r_rx) / SPEED_OF_LIGHT_MPS
    amp = (np.mean(r_tx) * np.mean(r_rx)) / (r_tx * r_rx)
    t = window_start_s[:, None] + np.arange(n_samples)[None, :] / smp.sample_rate_hz
    carrier = np.exp(-2j * np.pi * (SPEED_OF_LIGHT_MPS / smp.wavelength_m) * tau)
    return (amp * carrier)[:, None] * lfm_pulse(t - tau[:, None], smp.bandwidth_hz, smp.pulse_s)


def range_compress(echoes, smp: Sampling, keep):
    """Matched filter in fast time, then FFT upsampling by ``smp.upsample``.

    The output sample j of row k is the compressed pulse at the delay window_start_k + j / (f_s ·
    upsample) (the filter is aligned on the pulse's start); only the first ``keep`` samples at f_s
    (the scene's delays) are upsampled.

    Parameters
    ----------
    echoes : (K, M) complex array
        The echoes of :func:`simulate_echoes` [1].
    smp : Sampling
        The CPI's sampling (:func:`choose_sampling`) [-].
    keep : int
        Samples at f_s that hold the scene [samples].

    Returns
    -------
    numpy.ndarray of complex, shape (K, keep · upsample)
        Normalised to a unit peak for an isolated target [1].
    """
    k, m = echoes.shape
    n_ref = int(np.ceil(smp.pulse_s * smp.sample_rate_hz))
    ref = lfm_pulse(np.arange(n_ref) / smp.sample_rate_hz, smp.bandwidth_hz, smp.pulse_s)
    nfft = 1 << int(np.ceil(np.log2(m + n_ref)))
    spec = np.fft.fft(echoes, nfft, axis=1) * np.conj(np.fft.fft(ref, nfft))[None, :]
    comp = np.fft.ifft(spec, axis=1)[:, :keep] / n_ref
    return _fft_upsample(comp, smp.upsample)


def _fft_upsample(x, factor):
    """Band-limited interpolation of each row by zero-padding its spectrum in the middle."""
    n = x.shape[1]
    spec = np.fft.fft(x, axis=1)
    padded = np.zeros((x.shape[0], n * factor), dtype=complex)
    h = (n + 1) // 2
    padded[:, :h] = spec[:, :h]
    padded[:, n * factor - (n - h):] = spec[:, h:]
    return np.fft.ifft(padded, axis=1) * factor


def backproject(compressed, smp: Sampling, window_start_s, tx_m, rx_m, pixels_m, chunk=64):
    """Time-domain back-projection I(x) = (1/K) Σ_k s_k(R_b,k(x)/c) exp(+j 2π R_b,k(x)/λ).

    ``compressed`` is the output of :func:`range_compress` (K rows); ``compressed`` may also be a
    tuple of such arrays (several targets' data back-projected with one geometry). Linear
    interpolation between the upsampled samples; a pixel whose delay falls outside a pulse's
    window gets nothing from that pulse.

    Parameters
    ----------
    compressed : (K, M) complex array, or a tuple of them
        The output of :func:`range_compress` [1].
    smp : Sampling
        The CPI's sampling (:func:`choose_sampling`) [-].
    window_start_s : (K,) array
        Each pulse's window start [s].
    tx_m : (K, 3) array
        Transmitter at each pulse [m].
    rx_m : (K, 3) array
        Receiver at each pulse [m].
    pixels_m : (P, 3) array
        The image's pixels [m].
    chunk : int, optional
        Pulses back-projected at once (memory against speed) [1].

    Returns
    -------
    numpy.ndarray of complex, shape (P,) (or a tuple of them)
        The image, 1 at a focused isolated target's peak [1].
    """
    datas = compressed if isinstance(compressed, tuple) else (compressed,)
    px = np.asarray(pixels_m, dtype=float)
    fs_up = smp.sample_rate_hz * smp.upsample
    k_all, n_up = datas[0].shape
    # zeros around every row (one before, two after): a delay outside the window reads zeros (no mask)
    datas_p = [np.pad(d, ((0, 0), (1, 2))) for d in datas]
    out = [np.zeros(len(px), dtype=complex) for _ in datas]
    tx, rx = np.asarray(tx_m, dtype=float), np.asarray(rx_m, dtype=float)
    for a in range(0, k_all, chunk):
        b = min(a + chunk, k_all)
        rb = bistatic_range_m(px, tx[a:b], rx[a:b])
        pos = np.clip((rb / SPEED_OF_LIGHT_MPS - window_start_s[a:b, None]) * fs_up + 1.0, 0.0, n_up + 1.0)
        i0 = pos.astype(np.int64)
        w = pos - i0
        phase = np.exp(2j * np.pi * rb / smp.wavelength_m)
        for o, d in zip(out, datas_p):
            rows = d[a:b]
            s0 = np.take_along_axis(rows, i0, axis=1)
            s1 = np.take_along_axis(rows, i0 + 1, axis=1)
            s0 += w * (s1 - s0)
            s0 *= phase
            o += s0.sum(axis=0)
    out = [o / k_all for o in out]
    return tuple(out) if isinstance(compressed, tuple) else out[0]


@dataclass(frozen=True)
class CutMetrics:
    """Measurements on one cut of a PSF through its peak (lengths along the cut)."""

    width_3db_m: float  # −3 dB (half-power) width of the main lobe [m]
    rayleigh_m: float  # mean peak-to-first-null distance [m]
    pslr_db: float  # largest sidelobe over the peak [dB]
    islr_db: float  # sidelobe energy over main-lobe energy, on the cut [dB]
    peak_offset_m: float  # the peak's position along the cut (0 = the cut's centre) [m]
    peak: float = float("nan")  # the cut's largest magnitude, before its normalization [1]


def cut_metrics(values, spacing_m) -> CutMetrics:
    """−3 dB width, Rayleigh width, PSLR and ISLR of a PSF cut sampled every ``spacing_m`` [m].

    The main lobe runs from the peak past the half-power points to the first local minimum on each
    side (a shoulder above −3 dB belongs to it); a cut whose main lobe reaches its end raises
    ValueError (the cut is too short for the lobe).

    Parameters
    ----------
    values : (M,) array
        A PSF cut, magnitude [1].
    spacing_m : float
        Sample spacing [m].

    Returns
    -------
    CutMetrics
        −3 dB and Rayleigh widths [m], PSLR and ISLR [dB], the peak's offset [m] and magnitude [1].
    """
    p = np.abs(np.asarray(values)) ** 2
    n = len(p)
    i = int(np.argmax(p))
    if p[i] <= 0.0:
        raise ValueError("the cut holds no energy: the target was not imaged")
    peak_value = float(np.sqrt(p[i]))
    p = p / p[i]

    def half_power(step):  # from the peak to the first sample below 1/2 (a shoulder above it is main lobe)
        j = i
        while 0 <= j + step < n and p[j + step] >= 0.5:
            j += step
        if not 0 <= j + step < n:
            raise ValueError(f"the main lobe reaches the end of the cut ({n} samples of {spacing_m:.3g} m)")
        return j, j + step * (p[j] - 0.5) / (p[j] - p[j + step])

    def first_null(j, step):  # from the half-power sample on to the first local minimum
        while 0 <= j + step < n and p[j + step] < p[j]:
            j += step
        if not 0 < j < n - 1:
            raise ValueError(f"the main lobe reaches the end of the cut ({n} samples of {spacing_m:.3g} m)")
        return j

    (jl, xl), (jr, xr) = half_power(-1), half_power(1)
    left, right = first_null(jl - 1, -1), first_null(jr + 1, 1)
    width = (xr - xl) * spacing_m
    peak = i + _parabolic_offset(p, i)
    rayleigh = 0.5 * (_null(p, right) - _null(p, left)) * spacing_m
    main = p[left:right + 1].sum()
    side = np.concatenate([p[:left], p[right + 1:]])
    return CutMetrics(float(width), float(rayleigh), float(10 * np.log10(side.max())),
                      float(10 * np.log10(side.sum() / main)), float((peak - (n - 1) / 2) * spacing_m), peak_value)


def _parabolic_offset(p, i):
    """Sub-sample offset of the vertex of the parabola through p[i−1], p[i], p[i+1]."""
    if i == 0 or i == len(p) - 1:
        return 0.0
    den = p[i - 1] - 2 * p[i] + p[i + 1]
    return 0.0 if den == 0 else 0.5 * (p[i - 1] - p[i + 1]) / den


def _null(p, j):
    """A local minimum's position refined by a parabola through its neighbours [samples]."""
    return j + _parabolic_offset(p, j)
