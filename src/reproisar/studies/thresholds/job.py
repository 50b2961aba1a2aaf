"""What each claim a set does not reproduce needs in the quantity that decides it (:mod:`reproisar.studies.thresholds`),
as one workflow job per set: the set's verdicts in, one row per claim out, each claim bisected in this process."""

from __future__ import annotations

from typing import Any, Callable, Mapping

import pandas as pd

from ...output import io
from ...study.judge import judge_claims
from . import compute as T


def cached_judge() -> Callable[[Mapping[str, Any], str], str]:
    """A judge for :func:`reproisar.studies.thresholds.compute.thresholds` that solves each (scenario, table) once: the
    claims along one coordinate share the points of its path (the scan, the box's end)."""
    cache: dict = {}
    return lambda cfg, claim_id: judge_claims(cfg, [claim_id], cache)[claim_id].verdict


def make_thresholds(cfg: Mapping[str, Any], claims_csv, out_csv, log_path) -> pd.DataFrame:
    """The thresholds table of the set ``cfg`` from its verdicts (``claims_csv``), written to ``out_csv``; every
    evaluation is a line of ``log_path``."""
    claims = io.read_table(claims_csv)
    verdicts = dict(zip(claims.claim_id, claims.verdict))
    with open(log_path, "w") as log:
        df = T.thresholds(cfg, verdicts, cached_judge(), progress=lambda line: print(line, file=log, flush=True))
        print(f"{len(df)} claims, {int(df.evaluations.sum())} evaluations", file=log)
    return io.write_table(df, out_csv)
