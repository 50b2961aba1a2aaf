"""AO runs as workflow jobs: one run per job (a sweep point of one scenario set), written and verified."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from ..core.scenario import Scenario
from ..output import io
from ..solve.ao import AOOptions, AOResult, IterationRecord, run_ao
from ..study import config as C
from ..study.errata import table_errata
from ..study.run_extras import record_of
from . import verify


def progress_printer(stream=None, prefix: str = "") -> Callable[[IterationRecord], None]:
    """A progress callback printing one line per (P8) solve."""

    def _p(r: IterationRecord) -> None:
        s = stream if stream is not None else sys.stdout
        tag = "accepted" if r.accepted else "rejected"
        cand = "-" if r.candidate_bps is None else f"{r.candidate_bps / 1e6:.6f}"
        print(f"{prefix}iter {r.iteration:3d}.{r.attempt}  sum rate {r.objective_bps / 1e6:.6f} Mbit/s  "
              f"candidate {cand}  {r.solver_status:8s} {tag}  trust region {r.trust_region_m:8.3g} m  "
              f"solve {r.solve_s * 1e3:6.1f} ms  {r.note}", file=s, flush=True)

    return _p


def run_scenario(scn: Scenario, options: AOOptions, outdir: str | Path, recording_path: str | Path | None,
                 rid: str, log=None, extras: bool = True) -> AOResult:
    """Run the AO on ``scn``; write the run folder (with the per-run baselines and bounds when ``extras``)
    and the recording. Runs without a solution are written too."""
    from ..output.recording import write_recording

    out = log if log is not None else sys.stdout
    print(f"[{rid}] scenario (N = {scn.n_slots} slots):\n{scn.table()}\n", file=out, flush=True)
    res = run_ao(scn, options, progress=progress_printer(out, f"[{rid}] "),
                 phase_progress=lambda line: print(f"[{rid}] {line}", file=out, flush=True))
    rate = "-" if res.sum_rate_bps is None else f"{res.sum_rate_bps / 1e6:.6f} Mbit/s"
    print(f"[{rid}] {res.status}: {res.stop_reason}; sum rate {rate}; {res.iterations} iterations, "
          f"{len(res.history)} P8 solves, {res.wall_s:.3f} s", file=out, flush=True)
    if res.feasibility is not None:
        print(f"[{rid}] feasibility check: {res.feasibility.summary()}", file=out, flush=True)
    io.write_run(record_of(res, rid, extras), outdir)
    if recording_path is not None:
        write_recording(res, recording_path, rid, io.read_summary(Path(outdir) / "summary.json")[io.SELF_KEY])
    return res


def run_batch(cfg: Mapping[str, Any], run_ids: Sequence[str], run_dirs: Sequence, recording_paths: Sequence,
              manifest_path, log_path) -> None:
    """Run each of ``run_ids`` of a scenario set's config (one batch of :func:`reproisar.study.config.run_batches`)
    into its ``run_dirs`` entry (its four files) and its ``recording_paths`` entry, one after another in this
    process, then write the sweep's manifest ``manifest_path`` (every run verified and read back:
    :func:`reproisar.jobs.verify.write_manifest`); every run's lines in ``log_path`` start with its id."""
    known = C.all_run_ids(cfg)
    bad = [r for r in run_ids if r not in known]
    if bad:
        raise ValueError(f"run id(s) {bad} are not runs of this scenario set; expected some of {known}")
    with open(log_path, "w") as log:
        for rid, run_dir, rec in zip(run_ids, run_dirs, recording_paths, strict=True):
            run_scenario(C.scenario_for(cfg, rid), C.ao_options(cfg), run_dir, rec, rid, log)
    verify.write_manifest({rid: (d, rec) for rid, d, rec in zip(run_ids, run_dirs, recording_paths)}, manifest_path)


def run_errata(cfg: Mapping[str, Any], variants: Sequence[str], run_root, recording_root, table_csv,
               log_path) -> None:
    """Every errata variant (``run_root/<variant>/``, ``recording_root/<variant>.rrd``), then the table of what
    each printed form changes."""
    with open(log_path, "w") as log:
        for v in variants:
            scn, opts = C.errata_options(cfg, v)
            run_scenario(scn, opts, Path(run_root) / v, Path(recording_root) / f"{v}.rrd", f"errata_{v}", log,
                         extras=False)
        io.write_table(table_errata([io.read_run(Path(run_root) / v) for v in variants]), table_csv)
