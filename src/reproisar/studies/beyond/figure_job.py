"""The figures of BEYOND.md as a workflow job (rule ``beyond_figures``): each drawn from its table, read verified."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...study.config import base_scenario
from . import figure

#: how many parameters the sensitivity figure shows: the first ones of the sensitivity table (most flips first)
SENSITIVITY_SHOWN = 2


def draw_figures(inputs: Mapping[str, Any], outputs: Mapping[str, Any], cfg: Mapping[str, Any]) -> None:
    """The three figures (``outputs``: multistart, long_apertures, sensitivity) from the tables of ``inputs``
    (multistart, trajectories, long_apertures, sensitivity, points: the sensitivity points' tables, default: the
    link-budget set's claims), the default scenario's values from ``cfg``."""
    figure.multistart(io.read_table(inputs["multistart"]), io.read_table(inputs["trajectories"]),
                      [outputs["multistart"]])
    figure.long_apertures(io.read_table(inputs["long_apertures"]), [outputs["long_apertures"]])
    points = pd.concat([io.read_table(p) for p in inputs["points"]], ignore_index=True)
    shown = io.read_table(inputs["sensitivity"]).head(SENSITIVITY_SHOWN).parameter.tolist()
    figure.sensitivity(points, shown, [outputs["sensitivity"]], io.read_table(inputs["default"]),
                       base_scenario(cfg).values())
