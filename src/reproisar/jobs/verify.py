"""Verification of run folders and recordings (light: no solver import), for the DAG build and the jobs."""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from ..core.status import NO_SOLUTION, SOLVED
from ..output import checked, io

#: what every summary.json holds, and the type of each (a summary without them is malformed, whatever its
#: self-checksum says)
SUMMARY_KEYS = {"status": str, "stop_reason": str, "files": dict}


class GuardError(RuntimeError):
    """The guard cannot invalidate a corrupt output (a folder it may not write): one line naming the file."""


@dataclass(frozen=True)
class Rebuild:
    """One output the guard found damaged: what it names (``target``), why (``problem``), the files it deletes so
    that the job writing them reruns (``delete``), and the folders that job writes (``writes``), each checked
    writable before anything is deleted."""

    target: str
    problem: str
    delete: tuple[Path, ...] = ()
    writes: tuple[Path, ...] = ()


def check_writable(plans: Iterable[Rebuild]) -> None:
    """:class:`GuardError` in one line if a folder a rebuild writes (or deletes in) exists and this user may not
    write it: checked for every plan before the guard deletes anything, since a job that cannot write its outputs
    fails after Snakemake has deleted every output of it (a sweep's valid run folders with the damaged one)."""
    seen = set()
    for plan in plans:
        for folder in (*plan.writes, *(p.parent for p in plan.delete)):
            folder = Path(folder)
            if folder in seen or not folder.exists():
                continue
            seen.add(folder)
            if not os.access(folder, os.W_OK | os.X_OK):
                raise GuardError(f"{plan.target} needs rebuilding ({plan.problem}), but {folder} is not writable: make "
                                 "it writable (chmod u+w), then run again; nothing was deleted")


def apply_rebuilds(plans: Sequence[Rebuild], dry_run: bool, out=None) -> list[str]:
    """Carry out ``plans`` after :func:`check_writable` (under ``dry_run`` only name them): one line each."""
    plans = list(plans)
    if not dry_run:
        check_writable(plans)
    lines = []
    for plan in plans:
        if dry_run:
            lines.append(f"would rebuild {plan.target} (not deleted under -n, which changes no file): {plan.problem}")
            continue
        for path in plan.delete:
            unlink_for_rebuild(Path(path))
        lines.append(f"rebuilding {plan.target}: {plan.problem}")
    for line in lines:
        print(line, file=out if out is not None else sys.stderr)
    return lines


def unlink_for_rebuild(path: Path) -> None:
    """Delete ``path`` for a rebuild, or raise :class:`GuardError` naming it (never a traceback)."""
    try:
        path.unlink(missing_ok=True)
    except OSError as exc:
        raise GuardError(f"{path} needs rebuilding but cannot be deleted ({exc.strerror or exc}): make its folder "
                         "writable, or delete it by hand") from None


def _summary_problem(d: Path, s: Mapping) -> str | None:
    """Why a summary that passed its checksum is still unusable (a key missing or of the wrong type), or None."""
    for key, kind in SUMMARY_KEYS.items():
        if not isinstance(s.get(key), kind):
            return f"{d / 'summary.json'}: {key!r} is missing or not a {kind.__name__} (malformed)"
    if s["status"] in SOLVED and not isinstance(s["files"].get("slots.csv", {}).get("rows"), int):
        return f"{d / 'summary.json'}: a solved run without the row count of slots.csv (malformed)"
    return None


def _file_problems(d: Path, recording) -> tuple[dict | None, list[str]]:
    """The run's summary (None if unreadable) and what is wrong with its files or its recording."""
    try:
        s = io.verify_run(d)
    except io.RunOutputError as exc:
        return None, [str(exc)]
    except (RecursionError, MemoryError) as exc:  # the last net: a parse no reader above caught, named here
        return None, [f"{d}: a file of this run cannot be parsed ({type(exc).__name__}); rerun the run"]
    except OSError as exc:  # a file the run's folder holds but this user may not read
        return None, [f"{exc.filename or d}: cannot be read ({exc.strerror or exc})"]
    bad = _summary_problem(d, s)
    if bad:
        return None, [bad]
    if recording is not None:
        from ..output.recording import RecordingError, verify_recording

        try:
            verify_recording(recording, s["files"]["slots.csv"]["rows"] if s["status"] in SOLVED else 0,
                             s[io.SELF_KEY])
        except RecordingError as exc:
            return s, [str(exc)]
    return s, []


def check_outputs(run_dirs: Iterable, recordings: Mapping[str, Any] | None = None) -> list[str]:
    """Problems a CI run should fail on: a missing, partial or edited file, a recording that does not
    read back with the run's slots, or an unexplained status. ``recordings``: run folder -> .rrd path."""
    problems = []
    for d in map(Path, run_dirs):
        s, bad = _file_problems(d, (recordings or {}).get(str(d)))
        problems += bad
        if s is None:
            continue
        allowed = SOLVED + NO_SOLUTION
        if s.get("options", {}).get("enforce_feasibility") is False:  # a diagnostic run (the errata's printed
            allowed += ("violates_constraints",)  # forms) may end with violations, by design: its options say so
        if s["status"] not in allowed:
            problems.append(f"{d}: status {s['status']!r}: {s['stop_reason']}")
        if s["status"] in NO_SOLUTION and not (s.get("infeasible_constraint") and s.get("evidence")):
            problems.append(f"{d}: {s['status']} without a named constraint and its evidence")
    return problems


def corrupt_runs(run_dirs: Iterable, recordings: Mapping[str, Any] | None = None,
                 downstream: str | Path | None = None, writes: Mapping[str, Sequence] | None = None) -> list[Rebuild]:
    """What :func:`invalidate_corrupt_runs` would rebuild: a plan per run folder that is missing (after the runs'
    first consumer ``downstream`` was built), partial, edited, or whose recording fails verification; when any,
    ``downstream`` is deleted too. ``writes``: run folder -> the folders its job writes (the sweep's run folders
    and recordings; default: the run's folder, its parent and its recording's folder)."""
    plans = []
    built = downstream is not None and Path(downstream).exists()
    for d in map(Path, run_dirs):
        rec = (recordings or {}).get(str(d))
        folders = tuple(map(Path, (writes or {}).get(str(d)) or
                            (d, d.parent, *((Path(rec).parent,) if rec is not None else ()))))
        if not (d / "summary.json").exists():
            if built:  # deleted or partial after the tables were built: Snakemake alone would not notice
                plans.append(Rebuild(str(d), "summary.json or the folder is missing", (), folders))
            continue
        _, bad = _file_problems(d, rec if rec is not None and Path(rec).exists() else None)
        if bad:
            plans.append(Rebuild(str(d), bad[0], (d / "summary.json",), folders))
    if plans and built:
        plans.append(Rebuild(str(downstream), f"built from the runs rebuilt ({len(plans)})", (Path(downstream),)))
    return plans


def write_manifest(runs: Mapping[str, tuple[Any, Any]], path) -> None:
    """Verify every run of ``runs`` (run id -> (its folder, its recording or None): the files its summary.json
    records, and the recording read back with the run's slots) and write the job's manifest
    (:func:`reproisar.output.io.write_manifest`); :class:`~reproisar.output.io.RunOutputError` naming the first
    problem, and no manifest, if any run is not as written."""
    entries = {}
    for rid, (folder, rec) in runs.items():
        s, bad = _file_problems(Path(folder), rec)
        if bad or s is None:
            raise io.RunOutputError(bad[0] if bad else f"{folder}: unreadable")
        entry = {"folder": str(folder), "summary_sha256": s[io.SELF_KEY]}
        if rec is not None:
            size, digest = checked.file_digest(rec)
            entry.update(recording=str(rec), recording_bytes=size, recording_sha256=digest)
        entries[rid] = entry
    io.write_manifest(entries, path)


def manifest_problem(path, folders: Sequence) -> str | None:
    """Why the manifest ``path`` no longer says what its runs hold, or None: unreadable or edited, not listing
    exactly the run ``folders`` its job writes, or a run whose summary.json (its checksum) or recording differs
    from the one the manifest recorded (rewritten by hand or by another job, swapped, deleted). The run's other
    files are checked against its summary.json by :func:`corrupt_runs`."""
    try:
        runs = io.read_manifest(path)
    except io.RunOutputError as exc:
        return str(exc)
    except OSError as exc:
        return f"{path}: cannot be read ({exc.strerror or exc})"
    listed = sorted(e["folder"] for e in runs.values())
    if listed != sorted(map(str, folders)):
        return f"{path}: lists other runs than its job writes (the config changed its sweep)"
    for rid, e in runs.items():
        summary = Path(e["folder"]) / "summary.json"
        try:
            own = io.read_summary(summary).get(io.SELF_KEY) if summary.is_file() else None
        except (OSError, ValueError, UnicodeDecodeError, AttributeError, RecursionError):
            own = None
        if own != e["summary_sha256"]:
            return f"{path}: run {rid}'s summary.json is missing or not the one this manifest records"
        if "recording" in e:
            rec = Path(e["recording"])
            try:
                size, digest = checked.file_digest(rec) if rec.is_file() else (None, None)
            except OSError:
                size, digest = None, None
            if (size, digest) != (e.get("recording_bytes"), e.get("recording_sha256")):
                return f"{path}: run {rid}'s recording {rec} is missing or not the one this manifest records"
    return None


def stale_manifests(manifests: Mapping[str, Sequence], rebuilt: Iterable[str] = (),
                    downstream: str | Path | None = None) -> list[Rebuild]:
    """A plan per manifest of ``manifests`` (path -> the run folders its job writes) that is stale: one of its
    runs is ``rebuilt`` (a plan of :func:`corrupt_runs`), or :func:`manifest_problem`. The manifest is each job's
    one declared output, so deleting it is what makes Snakemake rerun the job. A manifest missing (or deleted
    here) while ``downstream`` (its first consumer's output) exists deletes ``downstream`` too: Snakemake does not
    rebuild a missing intermediate file while what was built from it is up to date."""
    rebuilt, plans = set(map(str, rebuilt)), []
    for path, folders in manifests.items():
        writes = (Path(path).parent, *(Path(f) for f in folders), *(Path(f).parent for f in folders))
        hit = sorted(set(map(str, folders)) & rebuilt)
        if not Path(path).exists():
            missing = True
        elif hit:
            plans.append(Rebuild(str(path), f"its run {hit[0]} is rebuilt", (Path(path), checked.checksum_path(path)),
                                 writes))
            missing = True
        else:
            bad = manifest_problem(path, folders)
            if bad:
                plans.append(Rebuild(str(path), bad, (Path(path), checked.checksum_path(path)), writes))
            missing = bad is not None
        if missing and downstream is not None and Path(downstream).exists() and not any(
                p.target == str(downstream) for p in plans):
            plans.append(Rebuild(str(downstream), f"built from a manifest rebuilt ({path})", (Path(downstream),)))
    return plans


def invalidate_corrupt_runs(run_dirs: Iterable, recordings: Mapping[str, Any] | None = None, out=None,
                            dry_run: bool = False, downstream: str | Path | None = None) -> list[str]:
    """Make this ``snakemake`` invocation rebuild every run folder that is missing, partial, edited, or whose
    recording fails verification; one line per run.

    A corrupt run's summary.json is deleted. Snakemake does not rebuild a missing intermediate file while
    what was built from it is up to date, so when any run needs rebuilding and ``downstream`` (the file the
    runs' first consumer writes, e.g. the set's check.txt) exists, it is deleted too: the chain from the runs
    reruns. ``dry_run`` (``snakemake -n``): delete nothing, only name them."""
    return apply_rebuilds(corrupt_runs(run_dirs, recordings, downstream), dry_run, out)


def table_folders(root) -> list[Path]:
    """Every folder under ``root`` that holds a table (a ``.csv``), the run folders (``runs/<run id>/`` and the start
    ensemble's ``starts/<start>/<run id>/``, whose files summary.json checks) aside: where the guard looks for edited
    tables."""
    root = Path(root)
    if not root.is_dir():
        return []
    return sorted({p.parent for p in root.rglob("*.csv")
                   if not {"runs", "starts"} & set(p.relative_to(root).parts[:-1])})


def edited_tables(folders: Iterable) -> list[Rebuild]:
    """What :func:`invalidate_edited_tables` would rebuild: a plan per table of ``folders`` that disagrees with its
    checksum (or has none), deleting the table and its checksum."""
    plans = []
    for folder in map(Path, folders):
        for table in sorted(folder.glob("*.csv")) if folder.is_dir() else ():
            try:
                bad = io.table_problem(table)
            except OSError as exc:
                raise GuardError(f"{table}: cannot be read ({exc.strerror or exc}), so the guard cannot tell "
                                 "whether it was edited: make it readable") from None
            if bad is not None:
                plans.append(Rebuild(str(table), bad, (table, io.checksum_path(table)), (folder,)))
    return plans


def invalidate_edited_tables(folders: Iterable, out=None, dry_run: bool = False) -> list[str]:
    """Make this ``snakemake`` invocation rebuild every table in ``folders`` whose content no longer matches the
    checksum :func:`reproisar.output.io.write_table` wrote beside it (or that has none): the table and its
    checksum are deleted, so the job that writes it reruns, and everything built from it. One line each;
    under ``dry_run`` only named."""
    return apply_rebuilds(edited_tables(folders), dry_run, out)


def damaged_committed(files: Iterable) -> list[Rebuild]:
    """A plan per committed output of ``files`` that disagrees with its checksum (truncated, edited) or has none:
    it and its checksum are deleted, so that the job writing it (a target) rebuilds it. A missing one is left to
    Snakemake (a missing target)."""
    plans = []
    for f in map(Path, files):
        try:
            bad = checked.file_problem(f)
        except OSError as exc:
            raise GuardError(f"{f}: cannot be read ({exc.strerror or exc}), so the guard cannot tell whether it "
                             "was damaged: make it readable") from None
        if bad is not None and f.exists():
            plans.append(Rebuild(str(f), bad, (f, checked.checksum_path(f)), (f.parent,)))
    return plans


def run_status_report(run_dirs: Iterable) -> str:
    """One line per run: id, status, sum rate, iterations, stop reason."""
    lines = [f"{'run_id':28s} {'status':14s} {'sum_rate_Mbps':>14s} {'iters':>5s}  reason"]
    for d in run_dirs:
        s = io.verify_run(d)
        rate = "-" if s["sum_rate_bps"] is None else f"{s['sum_rate_bps'] / 1e6:.6f}"
        lines.append(f"{s['run_id']:28s} {s['status']:14s} {rate:>14s} {s['iterations']:5d}  {s['stop_reason']}")
    return "\n".join(lines) + "\n"
