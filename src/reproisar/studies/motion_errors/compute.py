"""What platform positioning errors do to the image an optimized trajectory forms (the paper's future work: "UAV
positioning errors and HAPs trajectory drift may cause bistatic range-history mismatch and motion-induced phase
errors in SAR imaging", l. 434; "practical image quality further depends on ... motion-induced phase errors caused by
UAV positioning and trajectory uncertainties", l. 1236).

For one solved run (a set's default run) and one CPI (the middle one), the centre target is imaged again and again
(:func:`reproisar.studies.imaging.compute.image_cpi` with ``errors``: the echoes follow the true positions, planned +
error, the image is formed with the planned ones), for every error rms σ of a log-spaced grid, each error kind (white:
per pulse; drift: a first-order Gauss–Markov process of correlation time ``drift_tau_s``; :mod:`reproisar.core.motion`),
each platform (the UAV alone, the HAPs alone) and ``draws`` seeded draws; every draw's seed is ``(seed, kind, platform,
σ index, draw)``, so a row can be drawn again. Each draw is imaged three ways
(:data:`reproisar.studies.motion_errors.settings.AUTOFOCUS_MODES`): without autofocus, and with the point autofocus of
:mod:`reproisar.core.autofocus` estimated on the centre target, measured on that target (the best case) and on another
target of the scene's grid with the same correction (how far the correction carries).

The tolerances (:func:`tolerances`), criteria fixed before any sweep was run: at each σ, a draw **fails C5–C6's
promise** when the centre target's −3 dB width exceeds d_min along either axis or its main lobe reaches past the
imaged scene, and **loses 1 dB of PSLR** when its azimuth PSLR is more than 1 dB above the error-free image's (or its
PSF reaches past the scene). σ* of a criterion is the smallest σ of the grid at which more than half of the draws
fail it; its interval is the grid step below it (the largest σ under it at which at most half fail) and a Wilson 95 %
interval of the failing share at σ*. A grid where no σ fails says so (σ* beyond the grid's largest).
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import pandas as pd

from ...core import motion
from ...core.scenario import Scenario
from ...study.intervals import wilson_interval
from ..imaging.compute import image_cpi, platform_tracks
from ..imaging.settings import ImagingSettings, cpi_slots
from .settings import (
    AUTOFOCUS_ITERATIONS,
    AUTOFOCUS_MODES,
    CONFIDENCE,
    PSLR_LOSS_DB,
    TRANSFER_TARGET,
    MotionSettings,
)

KINDS = ("white", "drift")
PLATFORMS = ("uav", "haps")
#: the columns of a set's table (results/<set>/motion_errors.csv)
COLUMNS = ("run_id", "cpi", "kind", "platform", "sigma_m", "draw", "seed", "autofocus", "target", "drift_tau_s",
           "los_residual_rms_m",
           "edge_phase_rad", "pslr_azimuth_db", "pslr_range_db", "islr_azimuth_db", "azimuth_width_3db_m",
           "range_width_3db_m", "peak_loss_db", "psf_beyond_scene", "meets_d_min", "fails_d_min",
           "loses_pslr", "clean_pslr_azimuth_db", "d_min_azimuth_m", "d_min_range_m", "wavelength_m")


def error_model(kind: str, sigma_m: float, drift_tau_s: float) -> motion.PositioningError:
    """The error of ``kind`` ('white' or 'drift') with rms ``sigma_m`` on each axis."""
    zero, each = (0.0, 0.0, 0.0), (sigma_m,) * 3
    return motion.PositioningError(each if kind == "white" else zero, zero if kind == "white" else each, drift_tau_s)


def degradation(scn: Scenario, slots: pd.DataFrame, run_id: str, settings: MotionSettings = MotionSettings(),
                imaging: ImagingSettings = ImagingSettings(), platforms: Sequence[str] = PLATFORMS) -> pd.DataFrame:
    """One row per (kind, platform of ``platforms``, σ, draw, autofocus mode) of a solved run (``slots``: its
    slots.csv; a platform's draws have the same seeds whichever others are asked),
    :data:`COLUMNS`: the centre target of the CPI ``settings.cpi`` without autofocus, then the point autofocus
    estimated on the centre target (:func:`reproisar.core.autofocus.point_autofocus`) measured on it ('reference',
    the best case) and on :data:`TRANSFER_TARGET` ('transferred'); each target's error-free image's PSLR and peak
    beside its rows. The autofocus never sees the true positions."""
    bad = sorted(set(platforms) - set(PLATFORMS))
    if bad:
        raise ValueError(f"platforms: unknown {bad}; expected some of {list(PLATFORMS)}")
    both = ("centre", TRANSFER_TARGET)
    clean = {r["target"]: r for r in image_cpi(scn, slots, settings.cpi, imaging, only=both).rows}
    for t in both:
        if clean[t].get("psf_beyond_scene", "no") != "no":
            raise ValueError(f"{run_id}: the error-free {t} target's PSF reaches past the scene: nothing to degrade")
    tx_of, rx_of = platform_tracks(scn, slots[["x_m", "y_m", "z_m"]].to_numpy(dtype=float))
    row = slots.iloc[cpi_slots(scn)[settings.cpi] - 1]
    centre = np.array([row["beam_x_m"], row["beam_y_m"], 0.0])
    rows = []
    for ki, kind in enumerate(KINDS):
        for pi, plat in enumerate(PLATFORMS):
            if plat not in platforms:
                continue
            for si, sigma in enumerate(settings.sigmas_m):
                model = error_model(kind, sigma, settings.drift_tau_s)
                for d in range(settings.draws):
                    seed = [settings.seed, ki, pi, si, d]
                    drawn = {}

                    def errors(t, seed=seed, model=model, plat=plat, drawn=drawn):
                        e = motion.position_error_m(np.random.default_rng(seed), t, model)
                        drawn["t"], drawn["e"] = t, e
                        zero = np.zeros_like(e)
                        return (zero, e) if plat == "uav" else (e, zero)

                    got = image_cpi(scn, slots, settings.cpi, imaging, errors=errors, only=both,
                                    autofocus=AUTOFOCUS_ITERATIONS, plain_too=True).rows  # one set of echoes
                    plain = [r for r in got if not r["focused"]]
                    focused = {r["target"]: r for r in got if r["focused"]}
                    track = (rx_of if plat == "uav" else tx_of)(drawn["t"])
                    los = (track - centre) / np.linalg.norm(track - centre, axis=1)[:, None]
                    resid = motion.residual_after_linear_m(drawn["t"], np.sum(drawn["e"] * los, axis=1))
                    common = {"run_id": run_id, "cpi": settings.cpi, "kind": kind, "platform": plat, "sigma_m": sigma,
                              "draw": d, "seed": "/".join(map(str, seed)), "drift_tau_s": settings.drift_tau_s,
                              "los_residual_rms_m": float(np.sqrt(np.mean(resid ** 2))),
                              "edge_phase_rad": motion.quadratic_edge_phase_rad(resid, scn.wavelength_m),
                              "d_min_azimuth_m": scn.azimuth_resolution_min_m,
                              "d_min_range_m": scn.range_resolution_min_m, "wavelength_m": scn.wavelength_m}
                    for mode, r in zip(AUTOFOCUS_MODES, (plain[0], focused["centre"], focused[TRANSFER_TARGET])):
                        rows.append({**common, **_measured(r, clean[r["target"]]), "autofocus": mode,
                                     "target": r["target"]})
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _measured(r, clean) -> dict:
    """A target's row of :func:`reproisar.studies.imaging.compute.image_cpi` as the study's columns, against its
    error-free image ``clean``."""
    beyond = r.get("psf_beyond_scene", "no") != "no"
    pslr = float(r.get("pslr_azimuth_db", math.nan))
    peak = r.get("peak_amplitude")
    return {"pslr_azimuth_db": pslr, "pslr_range_db": float(r.get("pslr_range_db", math.nan)),
            "islr_azimuth_db": float(r.get("islr_azimuth_db", math.nan)),
            "azimuth_width_3db_m": float(r.get("azimuth_width_3db_m", math.nan)),
            "range_width_3db_m": float(r.get("range_width_3db_m", math.nan)),
            "peak_loss_db": (20 * math.log10(clean["peak_amplitude"] / peak) if peak else math.nan),
            "psf_beyond_scene": r.get("psf_beyond_scene", "no"), "meets_d_min": bool(r["meets_d_min"]),
            "fails_d_min": not bool(r["meets_d_min"]),
            "loses_pslr": bool(beyond or pslr - clean["pslr_azimuth_db"] > PSLR_LOSS_DB),
            "clean_pslr_azimuth_db": clean["pslr_azimuth_db"]}


def tolerances(df: pd.DataFrame, criteria: Sequence[str] = ("fails_d_min", "loses_pslr")) -> pd.DataFrame:
    """σ* per (run, kind, platform, autofocus mode, criterion) of a :func:`degradation` table: the smallest σ at which
    more than half
    of the draws fail the criterion, the grid step below it, and the Wilson 95 % interval of the failing share there
    (σ* NaN, and ``beyond_grid`` true, when no σ of the grid fails); with the λ/8 of the one-way phase limit."""
    out = []
    keys = ["run_id", "kind", "platform", *(["autofocus"] if "autofocus" in df else [])]
    for key, g in df.groupby(keys, sort=False):
        rid, kind, plat = key[:3]
        mode = key[3] if len(key) > 3 else "none"
        by = g.groupby("sigma_m")
        for crit in criteria:
            k, n = by[crit].sum().astype(int), by[crit].count().astype(int)
            failing = (k / n > 0.5)
            sig = failing[failing].index.min() if failing.any() else math.nan
            below = failing.index[failing.index < sig] if failing.any() else failing.index
            lo, hi = (wilson_interval(int(k.loc[sig]), int(n.loc[sig]), CONFIDENCE) if failing.any()
                      else (math.nan, math.nan))
            out.append({"run_id": rid, "kind": kind, "platform": plat, "autofocus": mode, "criterion": crit,
                        "sigma_star_m": sig,
                        "sigma_below_m": float(below.max()) if len(below) else math.nan,
                        "share_failing": float(k.loc[sig] / n.loc[sig]) if failing.any() else math.nan,
                        "share_low": lo, "share_high": hi, "beyond_grid": not failing.any(),
                        "draws": int(n.iloc[0]), "lambda_over_8_m": float(g.wavelength_m.iloc[0]) / 8})
    return pd.DataFrame(out)
