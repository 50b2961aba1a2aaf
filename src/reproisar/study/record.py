"""One AO run as data: the per-slot table, the per-solve history and the summary (no files here).

:func:`reproisar.study.run_extras.record_of` turns an :class:`~reproisar.solve.ao.AOResult` into a
:class:`RunRecord` (with the solver: it lives apart, so that reading a table never imports it); the
workflow writes it with :func:`reproisar.output.io.write_run` and reads it back with
:func:`reproisar.output.io.read_run`, and the table builders of :mod:`reproisar.study.tables`
aggregate records, whether they come from files or from memory (the sensitivity study and the
claim map judge claims without writing a run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ..core.scenario import Scenario

#: slots.csv columns, in order (units in the names)
SLOT_COLUMNS = (
    "slot", "t_s", "x_m", "y_m", "z_m", "speed_mps", "ground_speed_mps", "heading_rad", "beam_x_m", "beam_y_m",
    "haps_x_m", "haps_y_m", "haps_z_m", "power_w", "sensing_floor_w", "sar_snr_db", "range_res_m",
    "azimuth_res_m", "propulsion_w", "rate_bps",
)


def _clean(x: Any) -> Any:
    if isinstance(x, float) and not math.isfinite(x):
        return str(x)  # 'inf': JSON has no infinity, and we never write NaN
    if isinstance(x, (np.floating, np.integer)):
        return _clean(x.item())
    return x


def clean_tree(x: Any) -> Any:
    """``x`` with numpy scalars as Python numbers and non-finite floats as strings (JSON-able, no NaN)."""
    if isinstance(x, Mapping):
        return {k: clean_tree(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [clean_tree(v) for v in x]
    return _clean(x)


@dataclass(frozen=True)
class RunRecord:
    """One run as the tables see it: id, scenario, summary (with the extras), slots and history."""

    run_id: str
    scenario: Scenario
    summary: dict[str, Any]
    slots: pd.DataFrame
    history: pd.DataFrame
