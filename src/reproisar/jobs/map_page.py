"""The claim map's figures and report section, from the tables :func:`reproisar.jobs.map_summary.summarize` wrote
(each read back and verified) and the committed record: a job of its own, so that a failing check of the record or
the scenario sets never deletes the committed page and figures, and restyling them reruns only this job."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ..output import io
from ..output.checked import write_text_with_checksum
from ..output.maps_figure import boundaries_figure, verdict_count
from ..output.maps_report import map_section
from ..study import map_findings as F
from ..study import map_refine as R
from .map_summary import TABLE_NAMES, with_holding


def _strings_back(df: pd.DataFrame) -> pd.DataFrame:
    """A text column's empty strings, which a CSV reads back as NaN, as empty strings again."""
    text = df.select_dtypes("object").columns
    return df.assign(**{c: df[c].fillna("") for c in text})


def draw(cfg: Mapping[str, Any], record_csv, table_csvs: Mapping[str, Any], outputs: Mapping[str, Any]) -> str:
    """The verdict-count and boundary figures and the report section (``outputs``: verdict_count,
    boundaries_figure, page); returns the section's Markdown."""
    missing = sorted(set(TABLE_NAMES) - set(table_csvs))
    if missing:
        raise ValueError(f"map page: the tables {missing} are not given")
    t = {name: _strings_back(io.read_table(table_csvs[name])) for name in TABLE_NAMES}
    points = io.read_table(record_csv)
    t["points"] = with_holding(points)
    n_disc = len(R.discriminating())
    placed = t["points"][t["points"].stage != "dependence"]  # the dependence moves sit on design points
    verdict_count(placed, n_disc, outputs["verdict_count"])
    boundaries_figure(placed, t["boundaries"], outputs["boundaries_figure"])
    text = map_section(t, cfg["maps"], points, n_disc, F.NEAR_K)
    return write_text_with_checksum(outputs["page"], text)
