"""Imaging outputs (:mod:`reproisar.studies.imaging.compute`): the images of a run (``.npz``), its table rows and its
imaging recording, each checked on read (the figure is :mod:`.imaging_figure`, the REPRODUCTION.md section
:mod:`.pages.imaging`).

The imaging recording ``recordings/<set>/imaging/<run_id>.rrd`` has the run's recording id, so
``rerun recordings/<set>/<run_id>.rrd recordings/<set>/imaging/<run_id>.rrd`` shows the images beside
the AO run; it also holds the trajectory itself:

========================================  ==================================================
``/world/uav/trajectory``                 q_0..q_N (static)
``/world/imaging/<cpi>/aperture``         the UAV at the CPI's pulses (static)
``/world/imaging/<cpi>/targets``          the 3 × 3 point targets on the ground (static)
``/imaging/<cpi>/psf_db``                 the centre target's image |I|² [dB], a tensor (range × azimuth)
``/imaging/<cpi>/psf``                    the same as an 8-bit image (−40 dB black, 0 dB white)
========================================  ==================================================
"""

from __future__ import annotations

import io as _io
import os
import warnings
import zipfile
from pathlib import Path
from typing import Mapping

import numpy as np
import pandas as pd

from ...output.checked import atomic_write as _atomic_write
from .compute import COLUMNS, CPIS, MEASURED, PSF_FLAGS, CpiImage

#: the 8-bit image of the recording maps DB_FLOOR..0 dB to black..white
DB_FLOOR = -40.0


class ImagingOutputError(ValueError):
    """An imaging output is missing, partial or does not match its table."""


# --------------------------------------------------------------------------- images (.npz)
def write_images(images: Mapping[str, CpiImage], path: str | Path) -> Path:
    """The centre target's image and axes of every CPI, atomically."""
    arrays = {}
    for w in CPIS:
        arrays[f"{w}_image_db"] = images[w].image_db
        arrays[f"{w}_range_axis_m"] = images[w].range_axis_m
        arrays[f"{w}_azimuth_axis_m"] = images[w].azimuth_axis_m
    buf = _io.BytesIO()
    np.savez_compressed(buf, **arrays)
    _atomic_write(Path(path), buf.getvalue())
    return Path(path)


def read_images(path: str | Path, pixels: int | None = None) -> dict[str, dict[str, np.ndarray]]:
    """cpi -> {image_db, range_axis_m, azimuth_axis_m}; :class:`ImagingOutputError` names what is wrong."""
    if not Path(path).is_file():  # missing, a folder, or a FIFO (which np.load would block on)
        raise ImagingOutputError(f"{path}: missing or not a regular file; rerun it")
    try:
        with np.load(path, allow_pickle=False) as z:
            out = {w: {k: z[f"{w}_{k}"] for k in ("image_db", "range_axis_m", "azimuth_axis_m")} for w in CPIS}
    except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile, RecursionError, MemoryError) as exc:
        raise ImagingOutputError(f"{path}: not a complete image file ({type(exc).__name__}: {exc}); rerun it") from None
    for w, d in out.items():
        img = d["image_db"]
        if img.ndim != 2 or img.shape != (len(d["range_axis_m"]), len(d["azimuth_axis_m"])) or (
                pixels is not None and img.shape != (pixels, pixels)):
            raise ImagingOutputError(f"{path}: the {w} image has shape {img.shape}, its axes "
                                     f"{len(d['range_axis_m'])} × {len(d['azimuth_axis_m'])}; rerun it")
        if not np.all(np.isfinite(img)) or abs(float(img.max())) > 1e-3:
            raise ImagingOutputError(f"{path}: the {w} image is not finite or not normalised to its peak (0 dB)")
    return out


def check_table(df: pd.DataFrame, origin: str, rows: int | None = None) -> pd.DataFrame:
    """An imaging table has :data:`COLUMNS`, (when given) ``rows`` rows and finite numbers, except the
    :data:`MEASURED` columns of a row whose PSF reaches past the imaged scene (NaN there, and nowhere else)."""
    if list(df.columns) != list(COLUMNS):
        raise ImagingOutputError(f"{origin}: columns differ from reproisar.studies.imaging.compute.COLUMNS; rerun it")
    if rows is not None and len(df) != rows:
        raise ImagingOutputError(f"{origin}: {len(df)} rows, expected {rows} (3 CPIs × 9 targets)")
    flag = df["psf_beyond_scene"].astype(str)
    if not flag.isin(PSF_FLAGS).all():
        raise ImagingOutputError(f"{origin}: psf_beyond_scene holds {sorted(set(flag) - set(PSF_FLAGS))}, "
                                 f"expected one of {list(PSF_FLAGS)}; rerun it")
    beyond = (flag != "no").to_numpy()
    vals = df.select_dtypes("number")
    finite = np.isfinite(vals.to_numpy(dtype=float))
    measured = np.isin(vals.columns, MEASURED)
    unmeasured = ~finite[beyond][:, measured] if beyond.any() else np.zeros((0, 0), bool)
    if not (finite[~beyond].all() and finite[beyond][:, ~measured].all() and not (~unmeasured).any()):
        raise ImagingOutputError(f"{origin}: holds a NaN or an infinite value where a number belongs; rerun it")
    if beyond.any() and df.loc[beyond, "meets_d_min"].astype(bool).any():
        raise ImagingOutputError(f"{origin}: a target whose PSF reaches past the scene is said to meet d_min; rerun it")
    return df


# --------------------------------------------------------------------------- recording
def write_imaging_recording(path: str | Path, run_id: str, uav_with_start_m: np.ndarray,
                            images: Mapping[str, CpiImage]) -> Path:
    """The trajectory, each CPI's aperture and targets, and each CPI's image (tensor and 8-bit image)."""
    import rerun as rr

    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    tmp = final.with_name(f".{final.name}.tmp{os.getpid()}")
    try:  # a full disk, a failed read-back: no temporary file left behind
        rec = rr.RecordingStream("reproisar", recording_id=run_id)
        rec.save(str(tmp))
        rec.log("/world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        rec.log("/world/uav/trajectory", rr.LineStrips3D([uav_with_start_m], colors=[[30, 30, 30]]), static=True)
        for w in CPIS:
            c = images[w]
            rec.log(f"/world/imaging/{w}/aperture", rr.LineStrips3D([c.aperture_m], colors=[[250, 150, 0]],
                                                                       radii=[1.5]), static=True)
            rec.log(f"/world/imaging/{w}/targets", rr.Points3D(c.targets_m, colors=[[230, 30, 30]], radii=[0.5]),
                    static=True)
            rec.log(f"/imaging/{w}/psf_db", rr.Tensor(c.image_db, dim_names=["range", "azimuth"]), static=True)
            gray = np.clip((c.image_db - DB_FLOOR) / -DB_FLOOR * 255, 0, 255).astype(np.uint8)
            rec.log(f"/imaging/{w}/psf", rr.Image(gray), static=True)
        rec.flush()
        rec.disconnect()
        back = verify_imaging_recording(tmp, {w: images[w].image_db.shape for w in CPIS})
        for w in CPIS:
            if not np.array_equal(back[w], images[w].image_db):
                raise ImagingOutputError(f"{tmp}: the {w} image read back differs from the one logged")
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    os.replace(tmp, final)
    return final


def verify_imaging_recording(path: str | Path, shapes: Mapping[str, tuple[int, int]]) -> dict[str, np.ndarray]:
    """Read the recording back: every CPI's tensor is there with the expected shape; returns them (cpi ->
    image [dB]) for a caller to compare with the run's images."""
    from rerun.chunk import RrdReader

    path = Path(path)
    if not path.is_file() or path.stat().st_size == 0:
        raise ImagingOutputError(f"{path}: missing or empty recording")
    found = {}
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            for chunk in RrdReader(str(path)).store().stream().to_chunks():
                ent = str(chunk.entity_path)
                if ent.endswith("/psf_db"):
                    for col, vals in chunk.to_record_batch().to_pydict().items():
                        if col.endswith(":data"):
                            t = vals[0][0]
                            shape = tuple(int(x) for x in t["shape"])
                            found[ent] = np.asarray(t["buffer"], dtype=np.float32).reshape(shape)
    except Exception as exc:  # noqa: BLE001 - any decoding failure means a corrupt file
        raise ImagingOutputError(f"{path}: does not decode as a rerun recording ({type(exc).__name__}: "
                                 f"{exc})") from None
    out = {}
    for w, shape in shapes.items():
        got = found.get(f"/imaging/{w}/psf_db")
        if got is None or got.shape != tuple(shape):
            raise ImagingOutputError(f"{path}: /imaging/{w}/psf_db has shape {None if got is None else got.shape}, "
                                     f"expected {tuple(shape)}")
        out[w] = got
    return out
