"""The beyond-the-paper studies as workflow jobs: multi-start, SLSQP cross-check, long apertures, sensitivity
(rules in ``rules.smk`` beside it)."""

from __future__ import annotations

from typing import Any, Iterable, Mapping

import pandas as pd

from ...output import io
from ...study import config as C
from ...study.judge import judge_scenario
from . import compute as B


def multistart_point(cfg: Mapping[str, Any], rid: str, out_csv, out_traj_csv) -> pd.DataFrame:
    """The AO from every start of :func:`reproisar.studies.beyond.compute.start_family` on the scenario of run
    ``rid``."""
    df, traj = B.multistart_rows(C.scenario_for(cfg, rid), rid, C.ao_options(cfg))
    io.write_table(traj, out_traj_csv)
    return io.write_table(df, out_csv)


def multistart_table(point_csvs: Iterable, run_dirs: Iterable, out_csv) -> pd.DataFrame:
    points = [io.read_table(p) for p in point_csvs]
    return io.write_table(B.multistart_summary(points, [io.verify_run(d)["sum_rate_bps"] for d in run_dirs]),
                          out_csv)


def crosscheck_table(cfg: Mapping[str, Any], out_csv) -> pd.DataFrame:
    scn = C.base_scenario(cfg).replace(duration_s=cfg["beyond"]["crosscheck_duration_s"])
    return io.write_table(B.crosscheck_rows(scn, C.ao_options(cfg)), out_csv)


def long_aperture_table(cfg: Mapping[str, Any], out_csv) -> pd.DataFrame:
    rows = B.aperture_timing(C.base_scenario(cfg), cfg["beyond"]["long_aperture_slots_s"], C.ao_options(cfg))
    return io.write_table(pd.DataFrame(rows), out_csv)


def sensitivity_point(cfg: Mapping[str, Any], name: str, value: float, log) -> pd.DataFrame:
    """Every claim with one assumed parameter changed, judged in this process (no run files)."""
    changed = C.validate_config({**C.without_sensitivity(cfg), "scenario": {**cfg["scenario"], name: value}})
    df, _ = judge_scenario(changed,
                           progress=lambda rid: print(f"{name}={value:g}: run {rid} done", file=log, flush=True))
    df.insert(0, "parameter", name)
    df.insert(1, "value", value)
    return df


def sensitivity_parameter(cfg: Mapping[str, Any], name: str, out_csv, log_path) -> pd.DataFrame:
    """Every value of one sensitivity parameter of the config (one workflow job), into one table."""
    with open(log_path, "w") as log:
        frames = [sensitivity_point(cfg, name, v, log) for v in cfg["beyond"]["sensitivity"][name]["values"]]
    return io.write_table(pd.concat(frames, ignore_index=True), out_csv)


def sensitivity_table(cfg: Mapping[str, Any], point_csvs: Iterable, default_claims_csv, out_csv) -> pd.DataFrame:
    points = pd.concat([io.read_table(p) for p in point_csvs], ignore_index=True)
    reasons = {p: e["reason"] for p, e in cfg["beyond"]["sensitivity"].items()}
    return io.write_table(B.sensitivity_summary(points, io.read_table(default_claims_csv), reasons), out_csv)
