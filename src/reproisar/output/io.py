"""Run outputs: the per-run file contract (slots.csv, history.csv, scenario.json, summary.json).

This is the only module of the library that writes files (with
:mod:`reproisar.recording` for the rerun recordings and
:mod:`reproisar.plotting` for figures). See the README, "Outputs", for the
column contract.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import pandas as pd

from .. import __version__

from ..core import model
from ..solve.ao import AOResult
from ..core.scenario import Scenario

#: slots.csv columns, in order (units in the names)
SLOT_COLUMNS = (
    "slot", "t_s", "x_m", "y_m", "z_m", "speed_mps", "ground_speed_mps", "heading_rad", "beam_x_m", "beam_y_m",
    "haps_x_m", "haps_y_m", "haps_z_m", "power_w", "sensing_floor_w", "sar_snr_db", "range_res_m",
    "azimuth_res_m", "propulsion_w", "rate_bps",
)


def slots_frame(res: AOResult) -> pd.DataFrame:
    """One row per slot of a feasible AO result (raises if the run was infeasible)."""
    if res.uav_m is None:
        raise ValueError(f"run is {res.status}: {res.stop_reason}; it has no slots")
    scn = res.scenario
    q = res.uav_m
    prev = np.vstack([model.uav_start(scn)[None, :], q[:-1]])
    geo = model.geometry(scn, q, res.heading_rad)
    return pd.DataFrame({
        "slot": model.slot_indices(scn),
        "t_s": model.slot_times_s(scn),
        "x_m": q[:, 0], "y_m": q[:, 1], "z_m": q[:, 2],
        "speed_mps": res.speed_mps,
        "ground_speed_mps": np.linalg.norm(q - prev, axis=1) / scn.slot_s,
        "heading_rad": res.heading_rad,
        "beam_x_m": res.beam_m[:, 0], "beam_y_m": res.beam_m[:, 1],
        "haps_x_m": res.haps_m[:, 0], "haps_y_m": res.haps_m[:, 1], "haps_z_m": res.haps_m[:, 2],
        "power_w": res.power_w,
        "sensing_floor_w": model.bistatic_power_floor(scn, geo),
        "sar_snr_db": 10 * np.log10(res.sar_snr),
        "range_res_m": res.range_resolution_m,
        "azimuth_res_m": res.azimuth_resolution_m,
        "propulsion_w": res.propulsion_w,
        "rate_bps": res.rate_bps,
    }, columns=list(SLOT_COLUMNS))


def history_frame(res: AOResult) -> pd.DataFrame:
    """One row per solve of (P8) (accepted or rejected)."""
    return pd.DataFrame([{
        "iteration": h.iteration, "attempt": h.attempt, "objective_bps": h.objective_bps,
        "candidate_bps": h.candidate_bps, "surrogate_bps": h.surrogate_bps, "solver_status": h.solver_status,
        "accepted": h.accepted, "trust_region_m": h.trust_region_m, "compile_s": h.compile_s, "solve_s": h.solve_s,
        "outcome": h.outcome, "note": h.note} for h in res.history],
        columns=["iteration", "attempt", "objective_bps", "candidate_bps", "surrogate_bps", "solver_status",
                 "accepted", "trust_region_m", "compile_s", "solve_s", "outcome", "note"])


def _clean(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return str(x)  # 'inf': JSON has no infinity, and we never write NaN
    if isinstance(x, (np.floating, np.integer)):
        return _clean(x.item())
    return x


def summary_dict(res: AOResult, run_id: str) -> dict[str, Any]:
    o = res.options
    return {
        "run_id": run_id,
        "library_version": __version__,
        "status": res.status,
        "stop_reason": res.stop_reason,
        "infeasible_constraint": res.infeasible_constraint,
        "evidence": None if res.evidence is None else res.evidence.as_dict(),
        "sum_rate_bps": res.sum_rate_bps,
        "iterations": res.iterations,
        "p8_solves": len(res.history),
        "objective_history_bps": list(res.objective_history_bps),
        "power_case": res.power_case,
        "floor_energy_ratio": res.floor_energy_ratio,
        "feasibility": None if res.feasibility is None else {
            "feasible": res.feasibility.feasible, "tol": res.feasibility.tol,
            "worst_normalized_violation": {k: _clean(v) for k, v in res.feasibility.violation.items()}},
        "timings_s": {"wall": res.wall_s, "compile": res.compile_s, "solve": res.solve_s},
        "options": {"tol": o.tol, "max_iter": o.max_iter, "trust_region_m": o.trust_region_m,
                    "trust_region_grow": o.trust_region_grow, "trust_region_shrink": o.trust_region_shrink,
                    "memory_limit_gib": o.memory_limit_gib,
                    "heading_rad": o.heading_rad, "heading_model": o.heading_model, "dpp": o.dpp,
                    "errata": vars(o.errata).copy(),
                    "enforce_feasibility": o.enforce_feasibility},
        "history": [{k: _clean(v) for k, v in row.items()} for row in history_frame(res).to_dict("records")],
    }


def _atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary name in the same folder, then rename."""
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    with open(tmp, "wb") as fh:
        fh.write(data)
        fh.flush()
        os.fsync(fh.fileno())
    os.replace(tmp, path)


def _csv_bytes(df: pd.DataFrame) -> bytes:
    return df.to_csv(index=False).encode()


def file_record(data: bytes, rows: int) -> dict[str, Any]:
    """What summary.json records of a table: data rows, bytes and SHA-256."""
    return {"rows": int(rows), "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}


#: the files of a run folder whose rows, size and SHA-256 summary.json records
RECORDED_FILES = ("scenario.json", "history.csv", "slots.csv")


class RunOutputError(ValueError):
    """A run folder is incomplete or does not match what its summary.json records."""


def write_run(res: AOResult, outdir: str | Path, run_id: str, extras: Mapping[str, Any] | None = None
              ) -> dict[str, Path]:
    """Write scenario.json, history.csv, slots.csv and, last, summary.json into ``outdir``, each atomically.

    summary.json records the row count, size and SHA-256 of :data:`RECORDED_FILES` (``files``), so :func:`verify_run` can tell a truncated or edited table from the one written.
    ``extras`` adds JSON-able entries to the summary (e.g. per-run baselines and bounds).
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"scenario": out / "scenario.json", "summary": out / "summary.json", "history": out / "history.csv",
             "slots": out / "slots.csv"}
    paths["summary"].unlink(missing_ok=True)  # a run folder without summary.json is incomplete
    scenario_bytes = res.scenario.to_json().encode()
    _atomic_write(paths["scenario"], scenario_bytes)
    hist = history_frame(res)
    # an infeasible run still has a (header-only) table, so downstream rules find it
    slots = slots_frame(res) if res.uav_m is not None else pd.DataFrame(columns=list(SLOT_COLUMNS))
    files = {"scenario.json": file_record(scenario_bytes, len(res.scenario.values()))}
    for name, df in (("history", hist), ("slots", slots)):
        data = _csv_bytes(df)
        _atomic_write(paths[name], data)
        files[paths[name].name] = file_record(data, len(df))
    summary = summary_dict(res, run_id)
    summary["files"] = files
    if extras:
        summary.update({k: _clean_tree(v) for k, v in extras.items()})
    _atomic_write(paths["summary"], json.dumps(summary, indent=2, ensure_ascii=False).encode())
    return paths


def _clean_tree(x: Any) -> Any:
    if isinstance(x, Mapping):
        return {k: _clean_tree(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean_tree(v) for v in x]
    return _clean(x)


def verify_run(run_dir: str | Path) -> dict[str, Any]:
    """The run's summary, after checking every file it records; :class:`RunOutputError` names the file."""
    d = Path(run_dir)
    for f in ("summary.json", "scenario.json", "history.csv", "slots.csv"):
        if not (d / f).is_file() or (d / f).stat().st_size == 0:
            raise RunOutputError(f"{d / f}: missing or empty (the run did not finish; rerun it)")
    try:
        summary = json.loads((d / "summary.json").read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise RunOutputError(f"{d / 'summary.json'}: not valid JSON ({exc})") from None
    files = summary.get("files") if isinstance(summary, dict) else None
    if not isinstance(files, dict) or set(files) != set(RECORDED_FILES):
        raise RunOutputError(f"{d / 'summary.json'}: has no checksums of {', '.join(RECORDED_FILES)} "
                             "(written by an older version, or edited; rerun the run)")
    for name, rec in files.items():
        data = (d / name).read_bytes()
        if len(data) != rec["bytes"] or hashlib.sha256(data).hexdigest() != rec["sha256"]:
            raise RunOutputError(f"{d / name}: {len(data)} bytes whose SHA-256 differs from the {rec['bytes']} "
                                 f"bytes ({rec['rows']} rows) recorded in summary.json: truncated or edited")
    try:
        read_scenario(d / "scenario.json")
    except (ValueError, UnicodeDecodeError) as exc:
        raise RunOutputError(f"{d / 'scenario.json'}: unreadable ({exc})") from None
    return summary


def read_summary(path: str | Path) -> dict[str, Any]:
    return json.loads(Path(path).read_text(encoding="utf-8"))


def read_scenario(path: str | Path) -> Scenario:
    return Scenario.from_json(path)


def write_table(df: pd.DataFrame, path: str | Path) -> pd.DataFrame:
    """Write one aggregate table atomically (the one writer of results/tables and results/beyond)."""
    _atomic_write(Path(path), _csv_bytes(df))
    return df
