"""Whether each scenario set's verdicts rest on the AO's start (:mod:`reproisar.study.start_control`), as one
workflow job per set: the set's claims in, one row per claim out, every other start's runs solved in this
process."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ..output import io
from ..study import start_control
from ..study.config import validate_config
from ..study.judge import judge_scenario


def make_start_control(cfg: Mapping[str, Any], claims_csv, out_csv, log_path) -> pd.DataFrame:
    """The start-control table of the set ``cfg`` (its scenario, figures and AO sections) against its verdicts
    (``claims_csv``), written to ``out_csv``; each start's count of changed verdicts is a line of ``log_path``."""
    claims = io.read_table(claims_csv)
    with open(log_path, "w") as log:
        df = start_control.start_control(cfg, claims, lambda c: judge_scenario(validate_config(c, "start control"))[0],
                             progress=lambda line: print(line, file=log, flush=True))
        print(f"{int(df.rests_on_start.sum())} of {len(df)} verdicts rest on the start", file=log)
    return io.write_table(df, out_csv)
