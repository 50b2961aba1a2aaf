"""The positioning-error figure as a workflow job (its own module, so that restyling it reruns only the figure,
never the study's imaging)."""

from __future__ import annotations

from ...output import io
from .figure import motion_figure


def draw_motion_figure(table_csv, out_png, scenario_set: str) -> None:
    """The figure of one set's positioning-error study, from its table (verified against its checksum)."""
    motion_figure(io.read_table(table_csv), out_png,
                  f"Positioning errors on the {scenario_set} default run's image (means over the draws)")
