"""CHANNEL.md and its figure as workflow jobs (rules ``channel_figure`` and ``channel_report``): the rain study's
tables of every set read back verified, the figure drawn, the page rendered."""

from __future__ import annotations

from typing import Any, Mapping

from ...output import io
from ...output.checked import write_text_with_checksum
from ...output.markdown import render
from .channel_page import channel_context
from .rain_settings import RainSettings


def draw_channel_figure(sites_csvs: Mapping[str, Any], cdf_csvs: Mapping[str, Any], out_png) -> None:
    """The figure from each set's ``rain_sites.csv`` and ``rain_cdf.csv`` (set -> path)."""
    from .rain_figure import rain_figure

    rain_figure({s: io.read_table(p) for s, p in sites_csvs.items()},
                {s: io.read_table(p) for s, p in cdf_csvs.items()}, out_png)


def write_channel(rain_csvs: Mapping[str, Any], sites_csvs: Mapping[str, Any], margin_csvs: Mapping[str, Any],
                  settings: Mapping[str, Any] | None, out_md, claims_csvs=()) -> str:
    """CHANNEL.md from each set's ``rain.csv``, ``rain_sites.csv`` and ``rain_margin.csv`` (set -> path), with the
    future-work claims judged on rain (``claims_csvs``: each set's ``future_work_channel.csv``)."""
    ctx = channel_context({s: io.read_table(p) for s, p in rain_csvs.items()},
                          {s: io.read_table(p) for s, p in sites_csvs.items()}, RainSettings.from_mapping(settings),
                          {s: io.read_table(p) for s, p in margin_csvs.items()},
                          [io.read_table(p) for p in claims_csvs])
    return write_text_with_checksum(out_md, render("channel.md.j2", **ctx))
