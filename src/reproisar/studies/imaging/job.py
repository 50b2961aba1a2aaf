"""The bistatic SAR images as workflow jobs: per run, its images, table rows and imaging recording; per
scenario set, the imaging table (every run's output checked first) and the figure drawn from it."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from ...jobs.verify import Rebuild, apply_rebuilds
from ...output import io
from . import compute as si
from . import files as out
from .settings import ImagingSettings


def image_one_run(run_dir, settings: Mapping[str, Any] | None, table_csv, images_npz, recording, log) -> pd.DataFrame:
    """Image the first, middle and last CPI of the verified run in ``run_dir``; write its rows, its images
    and its imaging recording. A run without a trajectory is an error naming it (nothing to image)."""
    rec = io.read_run(run_dir)
    if len(rec.slots) == 0:
        raise SystemExit(f"{run_dir}: the run is {rec.summary['status']} ({rec.summary.get('stop_reason', '')}): "
                         "it has no trajectory to image")
    cfg = ImagingSettings.from_mapping(settings)
    images = si.image_run(rec.scenario, rec.slots, cfg)
    table = out.check_table(si.run_table(rec.run_id, images), f"{table_csv} (computed)", 9 * len(si.CPIS))
    for w in si.CPIS:
        r = images[w].rows[0]
        print(f"[{rec.run_id}] {w} CPI, slot {r['slot']}: {r['n_pulses']} pulses at {r['prf_hz']:.0f} Hz; "
              f"range {r['range_rayleigh_m']:.3g} m (paper {r['range_res_paper_m']:.3g} m), azimuth "
              f"{r['azimuth_rayleigh_m']:.3g} m (paper {r['azimuth_res_paper_m']:.3g} m)", file=log, flush=True)
    io.write_table(table, table_csv)
    out.write_images(images, images_npz)
    track = np.vstack([rec.scenario.uav_start_m, rec.slots[["x_m", "y_m", "z_m"]].to_numpy()])
    out.write_imaging_recording(recording, rec.run_id, track, images)
    return table


def make_imaging_table(run_ids: Sequence[str], tables: Sequence, images: Sequence, recordings: Sequence,
                       settings: Mapping[str, Any] | None, out_csv) -> pd.DataFrame:
    """Check every run's imaging outputs (its rows, its images, its recording read back), then write the
    set's imaging table; ``SystemExit`` naming each problem, and nothing written, if any is wrong."""
    pixels = ImagingSettings.from_mapping(settings).pixels
    frames, problems = [], []
    for rid, t, npz, rrd in zip(run_ids, tables, images, recordings):
        bad = image_problem(t, npz, rrd, pixels)  # the files, and the recording's images against the .npz
        if bad:
            problems.append(f"{bad}; rerun the imaging of this run")
            continue
        try:
            df = out.check_table(io.read_table(t), str(t), 9 * len(si.CPIS))
            if set(df.run_id) != {rid}:
                raise out.ImagingOutputError(f"{t}: holds runs {sorted(set(df.run_id))}, expected {rid!r}")
            frames.append(df)
        except (out.ImagingOutputError, OSError, pd.errors.ParserError, pd.errors.EmptyDataError) as exc:
            problems.append(str(exc))
    if problems:
        raise SystemExit("imaging check failed:\n" + "\n".join(problems))
    return io.write_table(pd.concat(frames, ignore_index=True), out_csv)


def image_problem(table_csv, images_npz, recording, pixels: int | None = None) -> str | None:
    """Why one run's imaging outputs cannot be used (a missing, edited or partial file, images of another size
    than ``pixels``, a recording whose images differ from the image file's), or None."""
    bad = io.table_problem(table_csv)
    if bad:
        return bad
    try:
        imgs = out.read_images(images_npz, pixels)
        back = out.verify_imaging_recording(recording, {w: d["image_db"].shape for w, d in imgs.items()})
    except out.ImagingOutputError as exc:
        return str(exc)
    for w, d in imgs.items():
        if not np.array_equal(back[w], d["image_db"]):
            return f"{recording}: its {w} image differs from {images_npz}'s (another run's recording, or edited)"
    return None


def corrupt_images(entries: Iterable) -> list:
    """What :func:`invalidate_corrupt_images` would rebuild (:class:`reproisar.jobs.verify.Rebuild` plans): a run's
    imaging outputs (``entries``: (table, images, recording) paths) of which one is edited, partial or swapped,
    deleting its table so that the imaging job reruns. Missing outputs Snakemake rebuilds by itself (targets)."""
    plans = []
    for table, images, recording in entries:
        if not all(Path(p).exists() for p in (table, images, recording)):
            continue
        bad = image_problem(table, images, recording)
        if bad is not None:
            plans.append(Rebuild(f"the imaging of {table}", bad, (Path(table), io.checksum_path(table)),
                                 tuple(Path(p).parent for p in (table, images, recording))))
    return plans


def invalidate_corrupt_images(entries: Iterable, out=None, dry_run: bool = False) -> list[str]:
    """Rebuild every run's imaging outputs (``entries``: (table, images, recording) paths) of which one is edited,
    partial or swapped: its table is deleted, so the imaging job reruns. Missing outputs Snakemake rebuilds by
    itself. One line each; under ``dry_run`` only named."""
    return apply_rebuilds(corrupt_images(entries), dry_run, out)

