"""The imaging figure as a workflow job (its own module, so that restyling it reruns only the figure, never an
imaging run or table)."""

from __future__ import annotations

from typing import Sequence

from ...output import io
from . import files as out
from .figure import imaging_figure


def draw_imaging_figure(table_csv, run_ids: Sequence[str], images: Sequence, out_png) -> None:
    """The figure of one set's images, from its imaging table and the images it checked."""
    table = out.check_table(io.read_table(table_csv), str(table_csv))
    imaging_figure(table, {rid: out.read_images(p) for rid, p in zip(run_ids, images)}, out_png)
