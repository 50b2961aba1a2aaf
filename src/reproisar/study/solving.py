"""Solve runs of a configuration in this process, as records (no files): the loop the in-process judges share
(:mod:`reproisar.study.judge`, :mod:`reproisar.study.continuation`)."""

from __future__ import annotations

from typing import Any, Callable, Mapping

from ..solve.ao import run_ao
from .config import ao_options, scenario_for
from .record import RunRecord, record_of


def solve_runs(cfg: Mapping[str, Any], run_ids, progress: Callable[[str], None] | None = None
               ) -> dict[str, RunRecord]:
    """Every run of ``run_ids`` solved in this process, as records (with the per-run extras)."""
    opts = ao_options(cfg)
    out = {}
    for rid in run_ids:
        out[rid] = record_of(run_ao(scenario_for(cfg, rid), opts), rid)
        if progress is not None:
            progress(rid)
    return out
