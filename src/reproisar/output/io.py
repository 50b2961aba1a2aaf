"""Files: the per-run contract (slots.csv, history.csv, scenario.json, summary.json) and the tables.

This is the only module of the library that writes files (with
:mod:`reproisar.output.recording` for the rerun recordings and
:mod:`reproisar.output.plotting` for figures). See the README, "Outputs", for the
column contract.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import pandas as pd

from ..core.scenario import Scenario
from ..study.record import RunRecord, clean_tree
from .checked import atomic_write as _atomic_write
from .checked import (
    checksum_path,  # noqa: F401 - where a table's checksum lives, for the readers of this module
    file_digest,
    file_problem,
    write_with_checksum,
)


def _csv_bytes(df: pd.DataFrame) -> bytes:
    return df.to_csv(index=False).encode()


def file_record(data: bytes, rows: int) -> dict[str, Any]:
    """What summary.json records of a table: data rows, bytes and SHA-256."""
    return {"rows": int(rows), "bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}


#: the files of a run folder whose rows, size and SHA-256 summary.json records
RECORDED_FILES = ("scenario.json", "history.csv", "slots.csv")


class RunOutputError(ValueError):
    """A run folder is incomplete or does not match what its summary.json records."""


#: summary.json's own checksum: the SHA-256 of its other keys (canonical JSON), so an edited value is caught
SELF_KEY = "summary_sha256"


def summary_checksum(summary: dict[str, Any]) -> str:
    """SHA-256 of ``summary`` without :data:`SELF_KEY`, as sorted-key JSON (floats round-trip exactly)."""
    body = {k: v for k, v in summary.items() if k != SELF_KEY}
    return hashlib.sha256(json.dumps(body, sort_keys=True, ensure_ascii=False).encode()).hexdigest()


def write_run(record: RunRecord, outdir: str | Path) -> dict[str, Path]:
    """Write scenario.json, history.csv, slots.csv and, last, summary.json into ``outdir``, each atomically.

    summary.json records the row count, size and SHA-256 of :data:`RECORDED_FILES` (``files``), so
    :func:`verify_run` can tell a truncated or edited file from the one written.
    """
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"scenario": out / "scenario.json", "summary": out / "summary.json", "history": out / "history.csv",
             "slots": out / "slots.csv"}
    paths["summary"].unlink(missing_ok=True)  # a run folder without summary.json is incomplete
    scenario_bytes = record.scenario.to_json().encode()
    _atomic_write(paths["scenario"], scenario_bytes)
    files = {"scenario.json": file_record(scenario_bytes, len(record.scenario.values()))}
    for name, df in (("history", record.history), ("slots", record.slots)):
        data = _csv_bytes(df)
        _atomic_write(paths[name], data)
        files[paths[name].name] = file_record(data, len(df))
    summary = {**clean_tree(record.summary), "files": files}
    summary[SELF_KEY] = summary_checksum(summary)
    _atomic_write(paths["summary"], json.dumps(summary, indent=2, ensure_ascii=False).encode())
    return paths


#: the largest summary.json read [bytes]: a run's summary is a few kB
MAX_SUMMARY_BYTES = 16 << 20


def verify_run(run_dir: str | Path) -> dict[str, Any]:
    """The run's summary, after checking every file it records; :class:`RunOutputError` names the file."""
    d = Path(run_dir)
    for f in ("summary.json", "scenario.json", "history.csv", "slots.csv"):
        if not (d / f).is_file() or (d / f).stat().st_size == 0:
            raise RunOutputError(f"{d / f}: missing or empty (the run did not finish; rerun it)")
    if (d / "summary.json").stat().st_size > MAX_SUMMARY_BYTES:
        raise RunOutputError(f"{d / 'summary.json'}: {(d / 'summary.json').stat().st_size} bytes, more than the "
                             f"{MAX_SUMMARY_BYTES} a run summary may have: not one this project writes; rerun the run")
    try:
        summary = json.loads((d / "summary.json").read_text(encoding="utf-8"))
    except (ValueError, UnicodeDecodeError) as exc:
        raise RunOutputError(f"{d / 'summary.json'}: not valid JSON ({exc})") from None
    except (RecursionError, MemoryError) as exc:  # a document nested too deeply, or too large, to parse
        raise RunOutputError(f"{d / 'summary.json'}: cannot be parsed ({type(exc).__name__}: nested too deeply "
                             "or too large; not a summary this project writes): rerun the run") from None
    files = summary.get("files") if isinstance(summary, dict) else None
    if not isinstance(files, dict) or set(files) != set(RECORDED_FILES):
        raise RunOutputError(f"{d / 'summary.json'}: has no checksums of {', '.join(RECORDED_FILES)} "
                             "(written by an older version, or edited; rerun the run)")
    if summary.get(SELF_KEY) != summary_checksum(summary):
        raise RunOutputError(f"{d / 'summary.json'}: its values do not match its own checksum ({SELF_KEY}): "
                             "edited, or written by an older version; rerun the run")
    for name, rec in files.items():
        size, digest = file_digest(d / name)
        try:
            ok = size == rec["bytes"] and digest == rec["sha256"]
            expected = f"{rec['bytes']} bytes ({rec['rows']} rows)"
        except (KeyError, TypeError):
            raise RunOutputError(f"{d / 'summary.json'}: malformed record of {name}; rerun the run") from None
        if not ok:
            raise RunOutputError(f"{d / name}: {size} bytes whose SHA-256 differs from the {expected} "
                                 "recorded in summary.json: truncated or edited")
    try:
        read_scenario(d / "scenario.json")
    except (ValueError, UnicodeDecodeError) as exc:
        raise RunOutputError(f"{d / 'scenario.json'}: unreadable ({exc})") from None
    return summary


def read_run(run_dir: str | Path) -> RunRecord:
    """A verified run folder as a :class:`~reproisar.study.record.RunRecord` (:class:`RunOutputError` if
    any file is missing, partial or edited)."""
    d = Path(run_dir)
    summary = verify_run(d)
    slots, history = pd.read_csv(d / "slots.csv"), pd.read_csv(d / "history.csv")
    for name, df in (("slots.csv", slots), ("history.csv", history)):
        if len(df) != summary["files"][name]["rows"]:
            raise RunOutputError(f"{d / name}: {len(df)} rows, summary.json records {summary['files'][name]['rows']}")
    return RunRecord(summary["run_id"], read_scenario(d / "scenario.json"), summary, slots, history)


def read_summary(path: str | Path) -> dict[str, Any]:
    return json.loads(Path(path).read_text(encoding="utf-8"))


def read_scenario(path: str | Path) -> Scenario:
    return Scenario.from_json(path)


def write_table(df: pd.DataFrame, path: str | Path, checksum: bool = True) -> pd.DataFrame:
    """Write one aggregate table atomically (the one writer of results/<set>/tables and results/beyond), with
    its SHA-256 beside it (:func:`checksum_path`) so that an edit is caught by :func:`read_table` and by the
    workflow's guard (``checksum=False`` for a file committed to the repository, e.g. the claim map's record
    candidates)."""
    data = _csv_bytes(df)
    if checksum:
        write_with_checksum(path, data)
    else:
        _atomic_write(Path(path), data)
    return df


#: what a manifest records of each run: its folder and summary.json's own checksum (which pins the run's other
#: files), and, for a run with a recording, the recording's path, size and SHA-256
MANIFEST_KEYS = ("folder", "summary_sha256")
MANIFEST_RECORDING_KEYS = ("recording", "recording_bytes", "recording_sha256")


def write_manifest(entries: dict[str, dict[str, Any]], path: str | Path) -> None:
    """Write the manifest of one AO job (one sweep's runs, or one set's runs from the ensemble's other starts):
    run id -> :data:`MANIFEST_KEYS` (and :data:`MANIFEST_RECORDING_KEYS`), as JSON with its SHA-256 beside it.
    The job's one declared output: the workflow's rule is written once over wildcards, and the guard checks every
    run it lists (:func:`reproisar.jobs.verify.manifest_problem`)."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    write_with_checksum(path, (json.dumps({"runs": entries}, sort_keys=True, indent=1) + "\n").encode())


def read_manifest(path: str | Path) -> dict[str, dict[str, Any]]:
    """A manifest written by :func:`write_manifest` (run id -> what it records of the run), after checking its
    checksum and its form; :class:`RunOutputError` names the file."""
    bad = file_problem(path)
    if bad:
        raise RunOutputError(f"{bad}; rerun the job that writes it")
    try:
        runs = json.loads(Path(path).read_text(encoding="utf-8"))["runs"]
        ok = isinstance(runs, dict) and all(
            isinstance(e, dict) and all(isinstance(e.get(k), str) for k in MANIFEST_KEYS) for e in runs.values())
    except (ValueError, UnicodeDecodeError, KeyError, TypeError, RecursionError):
        ok = False
    if not ok:
        raise RunOutputError(f"{path}: not a manifest this project writes (malformed); rerun the job that writes it")
    return runs


def table_problem(path: str | Path) -> str | None:
    """Why a table written by :func:`write_table` cannot be used (missing, edited), or None
    (:func:`reproisar.output.checked.file_problem`)."""
    return file_problem(path)


def read_table(path: str | Path) -> pd.DataFrame:
    """A table written by :func:`write_table`, after checking its checksum (:class:`RunOutputError` names it)."""
    bad = table_problem(path)
    if bad:
        raise RunOutputError(f"{bad}; rerun the job that writes it")
    return pd.read_csv(path)
