"""The images an optimized trajectory forms: the bistatic SAR simulation of :mod:`reproisar.core.imaging`
on a run's own HAPs and UAV positions, first, middle and last CPI, measured against C5-C6.

Geometry of one CPI (a coherent processing interval of T_w = ``cpi_s``, Table II):

* it is centred on a slot time t_n = n δ and lies inside [0, T]: the first CPI is centred on the
  first slot with t_n ≥ T_w/2, the last on the last slot with t_n ≤ T − T_w/2, the middle one
  half-way (:func:`reproisar.studies.imaging.settings.cpi_slots`);
* the UAV moves on straight lines between its slot positions q_0, q_1, ..., q_N (the paper's
  constant velocity over a slot, eq (1)); the HAPs moves on its circle (Sec. II-B), exactly;
* the scene centre is the slot's beam centre q_c^n (eq 3) on the ground; the image axes are the
  ground projection u_r of the bistatic range gradient ∇R_b there at t_n (the bistatic range
  direction) and the ground direction u_a perpendicular to it, signed along the UAV's motion (the
  azimuth direction);
* point targets: the scene centre and a 3 × 3 grid around it, ``grid_spacing_cells`` predicted
  resolution cells apart along each axis, each imaged on its own (the system is linear);
* the paper's prediction for the slot: δ^r_n = c/(B(sin α + cos β_n)) and δ^a_n = λ z_n/(T_w V_n cos α)
  (l. 367-371), peak-to-first-null resolutions whose −3 dB width is 0.886 δ for an unweighted aperture;
  the measured resolution is the −3 dB width of the formed PSF, and ``range_ratio``, ``azimuth_ratio``
  are measured / (0.886 δ): 1 where the formula holds (the peak-to-first-null widths are kept beside,
  ``*_rayleigh_m``, though a PSF with a shoulder has no clean first null);
* a target whose formed main lobe reaches past the imaged scene (the paper's cell far smaller than what the
  aperture forms) is a finding, not a failure: its row names the axis (``psf_beyond_scene``), its measured
  columns (:data:`MEASURED`) are NaN and it does not meet d_min;
* the pixel spacing is ``pixel_fraction`` of the predicted resolutions, per axis; the scene whose
  Doppler bandwidth sets the PRF and whose bistatic range swath sets the fast-time window is the
  region the image, the grid targets and their cuts cover (``reach`` predicted cells each side),
  sampled on a 33 × 33 grid (a UAV low above its scene has the smallest range inside it). The
  echo holds the point targets only (no clutter from the rest of the footprint), so the PRF need
  only sample that region's Doppler spread: its ambiguities fall outside what is measured. A real
  radar illuminating a wider footprint needs the footprint's Doppler bandwidth (``doppler_bandwidth_hz``
  is the imaged region's).

Everything here is numbers in, numbers out (no files): :mod:`reproisar.studies.imaging.job` reads the runs
and writes the tables, the images and the recordings.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, Callable, Mapping

import numpy as np
import pandas as pd

from ...core import imaging as im
from ...core import physics as ph
from ...core.autofocus import point_autofocus
from ...core.constants import SPEED_OF_LIGHT_MPS
from ...core.scenario import Scenario
from .settings import CPIS, ImagingSettings, cpi_slots


class PsfBeyondScene(ValueError):
    """A target's formed PSF whose main lobe along ``axis`` ('range' or 'azimuth') reaches past the imaged scene:
    the paper's predicted cell is far smaller than what the aperture forms, so the PSF cannot be measured there."""

    def __init__(self, axis: str, message: str):
        super().__init__(message)
        self.axis = axis


def platform_tracks(scn: Scenario, uav_m: np.ndarray):
    """``tx(t)``, ``rx(t)`` [m] at any times t [s] in [0, T]: the HAPs on its circle, the UAV on straight
    lines through q_0, ..., q_N at t = 0, δ, ..., N δ."""
    q = np.vstack([scn.uav_start_m, np.asarray(uav_m, dtype=float)])
    tq = np.arange(len(q)) * scn.slot_s

    def tx(t):
        return _tx_at(scn, t)

    def rx(t):
        t = np.asarray(t, dtype=float)
        return np.stack([np.interp(t, tq, q[:, i]) for i in range(3)], axis=-1)

    return tx, rx


@dataclass
class CpiImage:
    """One CPI: a row per target and the centre target's image."""

    rows: list[dict[str, Any]]
    image_db: np.ndarray  # (pixels, pixels) |I|² over its peak [dB], axis 0 range, axis 1 azimuth
    range_axis_m: np.ndarray  # pixel offsets along u_r [m]
    azimuth_axis_m: np.ndarray  # pixel offsets along u_a [m]
    aperture_m: np.ndarray  # UAV positions at the pulses (K, 3) [m]
    targets_m: np.ndarray  # (9, 3) [m]


def image_cpi(scn: Scenario, slots: pd.DataFrame, which: str, settings: ImagingSettings = ImagingSettings(),
              errors: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None,
              centre_only: bool = False, autofocus: int = 0, only: tuple[str, ...] | None = None,
              plain_too: bool = False) -> CpiImage:
    """Simulate, form and measure the images of the CPI ``which`` (one of :data:`CPIS`) of a solved run.

    ``slots`` is the run's per-slot table (``slots.csv``); the predicted resolutions are its
    ``range_res_m`` and ``azimuth_res_m`` at the CPI's centre slot.

    ``errors`` (pulse times [s] -> the HAPs' and the UAV's position errors (K, 3) each [m]) makes the echoes
    follow the true positions (planned + error) while the image is formed with the planned ones
    (:mod:`reproisar.core.motion`); the sampling is chosen on the planned tracks. ``centre_only``: the centre
    target alone, no image (its row's ``peak_amplitude`` is the azimuth cut's peak, 1 for a focused target).
    ``only``: the labels of the targets measured ('centre', 'r+1a+1', ...; ``centre_only`` is ('centre',)), and no
    image (the image is formed only when every target is measured).
    ``autofocus``: that many steps of the point autofocus (:func:`reproisar.core.autofocus.point_autofocus`) on the
    centre target's pulses, at its planned position (the scene's reference scatterer); the phase it removes is
    removed from every target's pulses before their images are formed (0: none). The centre target's row is then
    the best case (the scatterer the estimate was taken on), another target's the correction carried across the
    scene. ``plain_too``: the centre target is also measured without the correction (its row first, ``focused``
    false), from the same echoes.
    """
    n = cpi_slots(scn)[which]
    row = slots.iloc[n - 1]
    uav = slots[["x_m", "y_m", "z_m"]].to_numpy(dtype=float)
    tx_of, rx_of = platform_tracks(scn, uav)
    tc = n * scn.slot_s
    t0 = tc - scn.cpi_s / 2
    centre = np.array([row["beam_x_m"], row["beam_y_m"], 0.0])
    p_tx, p_rx = tx_of(np.array([tc]))[0], rx_of(np.array([tc]))[0]
    grad = im.unit_vector(centre - p_tx) + im.unit_vector(centre - p_rx)
    g_h = math.hypot(grad[0], grad[1])
    u_r = np.array([grad[0] / g_h, grad[1] / g_h, 0.0])
    u_a = np.array([-u_r[1], u_r[0], 0.0])
    v = rx_of(np.array([tc + 1e-3]))[0] - rx_of(np.array([tc - 1e-3]))[0]
    if np.dot(u_a, v) < 0:
        u_a = -u_a
    dr, da = float(row["range_res_m"]), float(row["azimuth_res_m"])
    if not (np.isfinite(dr) and np.isfinite(da) and dr > 0 and da > 0):
        raise ValueError(f"slot {n}: predicted resolutions ({dr}, {da}) m are not finite: the UAV does not move")
    bw = scn.signal_bandwidth_hz
    pulse_s = settings.time_bandwidth / bw
    s = settings.grid_spacing_cells
    offsets = [(i * s * dr, j * s * da) for i in (0, -1, 1) for j in (0, -1, 1)]
    targets = np.array([centre + a * u_r + b * u_a for a, b in offsets])
    half_px = settings.pixels / 2 * settings.pixel_fraction
    reach = max(half_px, s + settings.cut_half_cells + 4)  # the image, and the grid targets' cuts [cells]
    ext_r, ext_a = reach * dr, reach * da
    # the scene on a 33 × 33 grid: the bistatic range is convex in x, so its largest value over the scene is at
    # a corner, but the smallest (and the Doppler spread) may be inside it (a UAV above its own scene)
    gs = np.linspace(-1.0, 1.0, 33)
    scene = np.array([centre + a * ext_r * u_r + b * ext_a * u_a for a in gs for b in gs])
    smp = im.choose_sampling(scene, tx_of, rx_of, t0, scn.cpi_s, scn.wavelength_m, bw, pulse_s,
                             settings.azimuth_oversampling, settings.range_oversampling,
                             max_pulses=settings.max_pulses)
    tx, rx = tx_of(smp.pulse_times_s), rx_of(smp.pulse_times_s)
    start, n_samples, keep = im.fast_time_window(scene, tx, rx, smp,
                                                 scene_spacing_m=math.hypot(ext_r, ext_a) * (gs[1] - gs[0]))
    e_tx, e_rx = (0.0, 0.0) if errors is None else errors(smp.pulse_times_s)
    tx_true, rx_true = tx + e_tx, rx + e_rx

    compressed: dict[tuple, np.ndarray] = {}

    def raw(target):  # each target's echoes simulated and compressed once
        key = tuple(np.round(target, 9))
        if key not in compressed:
            compressed[key] = im.range_compress(im.simulate_echoes(target, tx_true, rx_true, smp, start, n_samples),
                                                smp, keep)
        return compressed[key]

    focus = (np.exp(-1j * point_autofocus(raw(targets[0]), smp, start, tx, rx, targets[0], autofocus)[1])[:, None]
             if autofocus else None)

    def data(target, corrected=True):
        return raw(target) if focus is None or not corrected else raw(target) * focus

    # The iso-range lines are perpendicular to u_r, the iso-Doppler lines to the Doppler gradient u_d; in a
    # bistatic geometry they need not be perpendicular to each other (skew ε). The range response is measured
    # along an iso-Doppler line e_r (where the azimuth response is constant) and reported along u_r (× cos ε,
    # the distance between the iso-range contours); the azimuth response along the iso-range line u_a.
    u_d = im.doppler_gradient_direction(tx_of, rx_of, centre, tc)
    e_r = np.array([-u_d[1], u_d[0], 0.0])
    e_r = e_r if np.dot(e_r, u_r) >= 0 else -e_r
    cos_skew = float(np.dot(e_r, u_r))

    def line(d, peak, direction, spacing, m, cell, axis):
        """A cut of 2m + 1 samples; widened 4× (same samples) while the main lobe reaches its ends: the
        formed PSF may be far wider than predicted (:class:`PsfBeyondScene` once it reaches past the scene)."""
        k = np.arange(-m, m + 1)
        while True:
            vals = im.backproject(d, smp, start, tx, rx, peak + (k * spacing)[:, None] * direction)
            try:
                return im.cut_metrics(vals, spacing)
            except ValueError as exc:
                if "main lobe reaches" not in str(exc):  # not a wide PSF (no energy: the target was not imaged)
                    raise ValueError(f"{which} CPI, slot {n}: {exc}") from None
                if 4 * m * spacing > reach * cell:
                    raise PsfBeyondScene(axis, f"{which} CPI, slot {n}: {exc}; the PSF is wider than the imaged "
                                         f"scene ({reach:g} predicted cells of {cell:.3g} m each side) along "
                                         f"{np.round(direction, 3).tolist()}") from None
                spacing *= 4.0

    def measure(d, peak, direction, cell, axis):
        """A coarse cut (±4 predicted cells), then a fine one through its peak: 1/16 of the smaller of the
        predicted and the coarse width per sample, ``cut_half_cells`` cells or 12 measured widths each side."""
        m = int(round(4.0 / settings.pixel_fraction))
        coarse = line(d, peak, direction, 4.0 * cell / m, m, cell, axis)
        spacing = min(settings.cut_fraction * cell, coarse.rayleigh_m / 16)
        reach = max(settings.cut_half_cells * cell, 12 * coarse.rayleigh_m)
        fine = line(d, peak + coarse.peak_offset_m * direction, direction, spacing, int(min(reach / spacing, 1200)),
                    cell, axis)
        return replace(fine, peak_offset_m=coarse.peak_offset_m + fine.peak_offset_m)  # from ``peak``

    def cuts(d, target, refine):
        """Both responses through the PSF peak (the coarse pass of each locates it first); ``refine``: the
        range response once more through the peak the azimuth cut found (the centre target)."""
        peak = np.array(target, dtype=float)
        mr = measure(d, peak, e_r, dr / cos_skew, "range")
        peak = peak + mr.peak_offset_m * e_r
        ma = measure(d, peak, u_a, da, "azimuth")
        peak = peak + ma.peak_offset_m * u_a
        if refine:
            mr = measure(d, peak, e_r, dr / cos_skew, "range")
            peak = peak + mr.peak_offset_m * e_r
        return mr, ma, peak

    rows, image_db = [], None
    g = np.arange(settings.pixels) - settings.pixels // 2
    axis_r, axis_a = g * settings.pixel_fraction * dr, g * settings.pixel_fraction * da
    aperture = rx
    common = _cpi_columns(scn, which, n, t0, smp, centre, p_tx, p_rx, g_h, dr, da, settings, rx_of)
    wanted = ("centre",) if centre_only else only
    todo = []  # (label, offsets, target, corrected): the centre also uncorrected when ``plain_too``
    for (a, b), target in zip(offsets, targets):
        label = "centre" if (a, b) == (0.0, 0.0) else f"r{int(np.sign(a)):+d}a{int(np.sign(b)):+d}"
        if wanted is None or label in wanted:
            if plain_too and autofocus and label == "centre":
                todo.append((label, a, b, target, False))
            todo.append((label, a, b, target, True))
    for label, a, b, target, corrected in todo:
        d = data(target, corrected)
        try:
            mr, ma, peak = cuts(d, target, refine=label == "centre")
            cut_u_r = measure(d, peak, u_r, dr, "range").width_3db_m
        except PsfBeyondScene as exc:  # a finding, not a failure: the row says which axis, its numbers are NaN
            rows.append({**common, "target": label, "offset_range_m": a, "offset_azimuth_m": b,
                         **dict.fromkeys(MEASURED, math.nan), "skew_deg": math.degrees(math.acos(min(1.0, cos_skew))),
                         "meets_d_min": False, "psf_beyond_scene": exc.axis,
                         "focused": bool(autofocus and corrected)})
            peak = None
        if label == "centre" and not centre_only and only is None:
            pix = target + (axis_r[:, None, None] * u_r + axis_a[None, :, None] * u_a).reshape(-1, 3)
            img = np.abs(im.backproject(d, smp, start, tx, rx, pix)).reshape(settings.pixels, settings.pixels) ** 2
            image_db = (10 * np.log10(np.maximum(img / img.max(), 1e-12))).astype(np.float32)
            i, j = np.unravel_index(int(np.argmax(img)), img.shape)
            peak_px = max(abs(axis_r[i]) / (settings.pixel_fraction * dr),
                          abs(axis_a[j]) / (settings.pixel_fraction * da))
        if peak is None:
            continue
        off = peak - target
        if label != "centre" or centre_only or only is not None:
            peak_px = max(abs(np.dot(off, u_r)) / (settings.pixel_fraction * dr),
                          abs(np.dot(off, u_a)) / (settings.pixel_fraction * da))
        rows.append({
            **common, "target": label, "offset_range_m": a, "offset_azimuth_m": b,
            "range_width_3db_m": mr.width_3db_m * cos_skew, "azimuth_width_3db_m": ma.width_3db_m,
            "range_rayleigh_m": mr.rayleigh_m * cos_skew, "azimuth_rayleigh_m": ma.rayleigh_m,
            "range_ratio": mr.width_3db_m * cos_skew / (im.SINC_3DB_OVER_RAYLEIGH * dr),
            "azimuth_ratio": ma.width_3db_m / (im.SINC_3DB_OVER_RAYLEIGH * da),
            "range_cut_width_3db_m": cut_u_r, "skew_deg": math.degrees(math.acos(min(1.0, cos_skew))),
            "pslr_range_db": mr.pslr_db, "pslr_azimuth_db": ma.pslr_db,
            "islr_range_db": mr.islr_db, "islr_azimuth_db": ma.islr_db,
            "peak_offset_range_m": float(np.dot(off, u_r)), "peak_offset_azimuth_m": float(np.dot(off, u_a)),
            "peak_offset_px": float(peak_px),
            "meets_d_min": bool(mr.width_3db_m * cos_skew <= scn.range_resolution_min_m
                                and ma.width_3db_m <= scn.azimuth_resolution_min_m),
            "psf_beyond_scene": "no", "peak_amplitude": ma.peak, "focused": bool(autofocus and corrected),
        })
    return CpiImage(rows, image_db, axis_r, axis_a, aperture, targets)


def _tx_at(scn: Scenario, t):
    return ph.haps_position(np.asarray(t, dtype=float) / scn.slot_s, scn.haps_radius_m, scn.haps_speed_mps,
                            scn.haps_theta0_rad, scn.haps_altitude_m, scn.slot_s)


def _cpi_columns(scn, which, n, t0, smp, centre, p_tx, p_rx, g_h, dr, da, settings, rx_of):
    """The columns every target of one CPI shares: where, the paper's prediction, the sampling."""
    cos_bistatic = float(np.dot(im.unit_vector(p_tx - centre), im.unit_vector(p_rx - centre)))
    t = smp.pulse_times_s
    q = rx_of(t)
    vel = np.diff(q, axis=0) / np.diff(t)[:, None]
    speed = np.linalg.norm(vel, axis=1)
    heading = np.unwrap(np.arctan2(vel[:, 1], vel[:, 0]))
    tx = _tx_at(scn, t)

    def swept_deg(p):  # the angle the line of sight to the scene centre sweeps over the CPI
        u0, u1 = im.unit_vector(p[0] - centre), im.unit_vector(p[-1] - centre)
        return math.degrees(math.acos(max(-1.0, min(1.0, float(np.dot(u0, u1))))))

    rx_deg = swept_deg(q)
    return {
        "cpi": which, "slot": n, "t_start_s": t0, "t_end_s": t0 + scn.cpi_s,
        "range_res_paper_m": dr, "azimuth_res_paper_m": da,
        "range_res_gradient_m": SPEED_OF_LIGHT_MPS / (scn.signal_bandwidth_hz * g_h),
        "range_gradient": g_h,
        "paper_gradient": float(np.sin(scn.observation_angle_rad) + ph.cos_grazing_angle(p_tx, centre)),
        "d_min_range_m": scn.range_resolution_min_m, "d_min_azimuth_m": scn.azimuth_resolution_min_m,
        "bistatic_angle_deg": math.degrees(math.acos(max(-1.0, min(1.0, cos_bistatic)))),
        "uav_speed_min_mps": float(speed.min()), "uav_speed_max_mps": float(speed.max()),
        "heading_change_deg": float(np.degrees(heading.max() - heading.min())),
        "aperture_angle_deg": rx_deg, "haps_aperture_angle_deg": swept_deg(tx),
        # k-space curvature of the aperture over the bandwidth: (1 − cos(Δθ/2)) f_c / B; near or above 1 the
        # angular diversity, not B, sets the range response (a wide-angle aperture)
        "wide_angle_index": (1 - math.cos(math.radians(rx_deg) / 2)) * SPEED_OF_LIGHT_MPS
        / (scn.wavelength_m * scn.signal_bandwidth_hz),
        "prf_hz": smp.prf_hz, "n_pulses": len(t), "sample_rate_hz": smp.sample_rate_hz, "pulse_s": smp.pulse_s,
        "doppler_bandwidth_hz": smp.doppler_bandwidth_hz, "swath_m": smp.swath_m,
        "pixel_range_m": settings.pixel_fraction * dr, "pixel_azimuth_m": settings.pixel_fraction * da,
    }


def image_run(scn: Scenario, slots: pd.DataFrame, settings: ImagingSettings = ImagingSettings()
              ) -> dict[str, CpiImage]:
    """The first, middle and last CPI of a solved run (``slots``: its slots.csv)."""
    if len(slots) != scn.n_slots:
        raise ValueError(f"the run has {len(slots)} slots, its scenario {scn.n_slots}: nothing to image")
    return {w: image_cpi(scn, slots, w, settings) for w in CPIS}


#: columns of the imaging table, in order (units in the names)
COLUMNS = (
    "run_id", "cpi", "slot", "t_start_s", "t_end_s", "target", "offset_range_m", "offset_azimuth_m",
    "range_res_paper_m", "azimuth_res_paper_m", "range_rayleigh_m", "azimuth_rayleigh_m", "range_ratio",
    "azimuth_ratio", "range_width_3db_m", "azimuth_width_3db_m", "range_cut_width_3db_m", "skew_deg",
    "d_min_range_m", "d_min_azimuth_m",
    "meets_d_min", "psf_beyond_scene", "pslr_range_db", "pslr_azimuth_db", "islr_range_db", "islr_azimuth_db",
    "peak_offset_range_m", "peak_offset_azimuth_m", "peak_offset_px", "range_res_gradient_m", "range_gradient",
    "paper_gradient", "bistatic_angle_deg", "uav_speed_min_mps", "uav_speed_max_mps", "heading_change_deg",
    "aperture_angle_deg", "haps_aperture_angle_deg", "wide_angle_index",
    "prf_hz", "n_pulses", "sample_rate_hz", "pulse_s", "doppler_bandwidth_hz", "swath_m", "pixel_range_m",
    "pixel_azimuth_m",
)


#: the values of ``psf_beyond_scene``: measured, or the axis along which the main lobe reaches past the scene
PSF_FLAGS = ("no", "range", "azimuth")

#: the columns measured on a target's PSF: NaN on a row whose PSF reaches past the imaged scene
#: (``psf_beyond_scene`` 'range' or 'azimuth'; 'no' where it was measured), and ``meets_d_min`` is then false
MEASURED = ("range_rayleigh_m", "azimuth_rayleigh_m", "range_ratio", "azimuth_ratio", "range_width_3db_m",
            "azimuth_width_3db_m", "range_cut_width_3db_m", "pslr_range_db", "pslr_azimuth_db", "islr_range_db",
            "islr_azimuth_db", "peak_offset_range_m", "peak_offset_azimuth_m", "peak_offset_px")


def run_table(run_id: str, images: Mapping[str, CpiImage]) -> pd.DataFrame:
    """One row per (CPI, target) of one run, :data:`COLUMNS`."""
    rows = [{"run_id": run_id, **r} for w in CPIS for r in images[w].rows]
    return pd.DataFrame(rows, columns=list(COLUMNS))
