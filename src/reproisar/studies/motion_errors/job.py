"""The positioning-error study of one scenario set as a workflow job (:mod:`reproisar.studies.motion_errors.compute`):
the set's default run in, one row per (kind, platform, σ, draw) out."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ..imaging.settings import ImagingSettings
from .compute import degradation, tolerances
from .settings import MotionSettings


def make_motion_errors(run_dir, imaging: Mapping[str, Any] | None, motion: Mapping[str, Any] | None, out_csv,
                       tolerances_csv, log_path) -> pd.DataFrame:
    """The degradation table of the run in ``run_dir`` (verified first), written to ``out_csv``, and its tolerances
    σ* (:func:`reproisar.studies.motion_errors.compute.tolerances`) to ``tolerances_csv``; its size and cost are a
    line of ``log_path``."""
    import time

    run = io.read_run(run_dir)
    t = time.process_time()
    df = degradation(run.scenario, run.slots, run.run_id, MotionSettings.from_mapping(motion),
                     ImagingSettings.from_mapping(imaging))
    with open(log_path, "w") as log:
        print(f"{run.run_id}: {len(df)} images with positioning errors in {time.process_time() - t:.1f} CPU-s",
              file=log)
    io.write_table(tolerances(df), tolerances_csv)
    return io.write_table(df, out_csv)
