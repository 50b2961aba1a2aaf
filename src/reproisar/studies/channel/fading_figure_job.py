"""The fading figure as a workflow job (its own module, so that restyling it reruns only the figure, never the
study's table)."""

from __future__ import annotations

from ...output import io
from .fading_figure import fading_figure


def draw_fading_figure(table_csv, sweep_csv, out_png, scenario_set: str) -> None:
    """The figure of one set's fading study, from its two tables (each verified against its checksum)."""
    fading_figure(io.read_table(table_csv), io.read_table(sweep_csv), out_png,
                  f"Rician fading on the {scenario_set} designs (shares of the LoS sum rate)")
