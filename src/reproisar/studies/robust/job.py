"""The robust-trajectory study of one scenario set as a workflow job (:mod:`reproisar.studies.robust.compute`): the
set's default run in (verified), one row per ball radius out, and the most robust design imaged under the UAV's
positioning errors."""

from __future__ import annotations

import time
from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...study.config import ao_options
from ..imaging.settings import ImagingSettings
from ..motion_errors.compute import tolerances
from ..motion_errors.settings import MotionSettings
from .compute import imaged_ball, robust_image, robust_table
from .settings import RobustSettings


def make_robust(cfg: Mapping[str, Any], run_dir, out_csv, image_csv, image_tolerances_csv, recording,
                log_path) -> pd.DataFrame:
    """The robust designs of the set ``cfg`` (its ao, robust, motion_errors and imaging sections) against its
    default run in ``run_dir``, written to ``out_csv``; every verified design's trajectory to ``recording`` (the
    nominal one beside them, the most robust one on the slot timeline); the most robust design's positioning-error
    rows to ``image_csv`` and their σ* to ``image_tolerances_csv``; one line per ball and the costs in
    ``log_path``."""
    from ...output.recording import write_trajectory_groups
    from ...study.run_extras import slots_frame

    try:
        nominal = io.read_run(run_dir)
    except io.RunOutputError as exc:
        raise SystemExit(f"robust: {exc}") from None
    settings = RobustSettings.from_mapping(cfg["robust"])
    with open(log_path, "w") as log:
        t = time.process_time()
        df, designs = robust_table(nominal, ao_options(cfg), settings,
                                   progress=lambda line: print(line, file=log, flush=True))
        print(f"{len(df)} balls in {time.process_time() - t:.1f} CPU-s", file=log, flush=True)
        ball = imaged_ball(df, designs)
        if ball is None:
            rows = pd.DataFrame(columns=["run_id", "ball_m"])
            tol = pd.DataFrame(columns=["run_id", "ball_m"])
            print("no robust design beyond ε = 0 was solved: nothing imaged", file=log)
        else:
            t = time.process_time()
            rows = robust_image(nominal.scenario, designs[ball], f"robust_{ball:g}m",
                                MotionSettings.from_mapping(cfg["motion_errors"]),
                                ImagingSettings.from_mapping(cfg["imaging"])).assign(ball_m=ball)
            tol = tolerances(rows).assign(ball_m=ball)
            print(f"ε = {ball:g} m imaged: {len(rows)} images in {time.process_time() - t:.1f} CPU-s", file=log)
    members = {"nominal": nominal.slots[["x_m", "y_m", "z_m"]].to_numpy(float),
               **{f"ball_{b:g}m": res.uav_m for b, res in designs.items()}}
    top = {"robust": f"ball_{ball:g}m"} if ball is not None else {"robust": "nominal"}
    write_trajectory_groups({"robust": members}, top, slots_frame(designs[ball]) if ball is not None else nominal.slots,
                            nominal.scenario, recording, "designs",
                            f"{len(designs)} verified robust designs of {len(df)} balls; on the timeline: "
                            + (f"the design of ε = {ball:g} m" if ball is not None else "the nominal design"))
    io.write_table(rows, image_csv)
    io.write_table(tol, image_tolerances_csv)
    return io.write_table(df, out_csv)
