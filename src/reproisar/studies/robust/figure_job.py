"""The robust-trajectory figure as a workflow job (its own module, so that restyling it reruns only the figure,
never the study's solves)."""

from __future__ import annotations

from ...output import io
from .figure import robust_figure


def draw_robust_figure(table_csv, out_png, scenario_set: str) -> None:
    """The figure of one set's robust-trajectory study, from its table (verified against its checksum)."""
    robust_figure(io.read_table(table_csv), out_png,
                  f"A trajectory robust to the UAV's positioning error ({scenario_set})")
