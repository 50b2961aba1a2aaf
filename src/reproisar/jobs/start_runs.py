"""The start ensemble's runs as a workflow job: one set's claim runs solved from every start besides the
documented one, into run folders. It imports no claim (the runs do not depend on how they are judged), so editing a
criterion reruns the classification (:mod:`reproisar.jobs.start_ensemble`), not these solves."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

from ..output import io
from ..study.solving import solve_runs
from ..study.start_settings import at_start, ensemble_settings
from . import verify


def solve_starts(cfg: Mapping[str, Any], run_ids: Sequence[str], start_roots: Mapping[str, Any], manifest_path,
                 log_path) -> None:
    """Every run of ``run_ids`` (the runs of the claims' tables of the set ``cfg``) solved from each start of
    ``start_roots`` (start name → its run root) into ``<root>/<run id>/`` (the four files of a run), then the job's
    manifest ``manifest_path`` (every run verified, keyed ``<start>/<run id>``:
    :func:`reproisar.jobs.verify.write_manifest`); one line per run in ``log_path``."""
    ens = ensemble_settings(cfg)
    with open(log_path, "w") as log:
        for name, root in start_roots.items():
            s = ens.start(name)
            print(f"start {s.name}: {s.describe()}", file=log, flush=True)
            for rid, rec in solve_runs(at_start(cfg, s), list(run_ids)).items():
                io.write_run(rec, Path(root) / rid)
                print(f"  {rid}: {rec.summary['status']}, sum rate {rec.summary.get('sum_rate_bps')}, "
                      f"{rec.summary.get('iterations')} iterations", file=log, flush=True)
    verify.write_manifest({f"{name}/{rid}": (Path(root) / rid, None) for name, root in start_roots.items()
                           for rid in run_ids}, manifest_path)
