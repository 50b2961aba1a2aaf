"""The claims as workflow jobs: every claim of Sec. IV judged on one scenario set's tables, the verdicts beside
each figure, and every set's verdicts in one table. Apart from the tables job, so that a criterion's edit
reruns the verdicts and never a table or a solve."""

from __future__ import annotations

import html
from pathlib import Path
from typing import Any, Mapping

import pandas as pd

from ..output import io
from ..output.checked import write_text_with_checksum
from ..output.figures import FIGURES
from ..study.claims import CLAIM_TABLES, evaluate


def verdicts_html(claims: pd.DataFrame, stem: str) -> str:
    """The claims about one figure as a small HTML table (a report item beside the figure)."""
    label = FIGURES[stem].label
    sub = claims[claims.figure == label]
    colors = {"reproduced": "#1a7f37", "not reproduced": "#cf222e", "not testable": "#9a6700"}
    rows = "".join(
        f"<tr><td><b style='color:{colors.get(r.verdict, '#000')}'>{html.escape(r.verdict)}</b></td>"
        f"<td>{html.escape(r.claim)}</td><td>{html.escape(r.evidence)}</td><td>{html.escape(r.criterion)}</td></tr>"
        for r in sub.itertuples())
    return (f"<html><body style='font-family:sans-serif'><h3>{html.escape(label)}: claims and verdicts</h3>"
            + ("<p>No quantitative claim.</p>" if sub.empty else
               "<table border='1' cellpadding='4' style='border-collapse:collapse'><tr><th>verdict</th>"
               f"<th>claim</th><th>evidence</th><th>criterion</th></tr>{rows}</table>") + "</body></html>")


def make_claims(cfg: Mapping[str, Any], table_dir, out_csv, verdict_dir=None, scenario_set: str = "link_budget"
                ) -> pd.DataFrame:
    """Every claim of Sec. IV judged on the tables in ``table_dir``; with ``verdict_dir``, also the
    verdicts of each figure as ``<verdict_dir>/<stem>.html``."""
    tables = {n: io.read_table(Path(table_dir) / f"{n}.csv") for n in CLAIM_TABLES
              if (Path(table_dir) / f"{n}.csv").is_file()}
    df = evaluate(tables)
    df.insert(0, "scenario_set", scenario_set)
    io.write_table(df, out_csv)
    if verdict_dir is not None:
        for stem in FIGURES:
            write_text_with_checksum(Path(verdict_dir) / f"{stem}.html", verdicts_html(df, stem))
    return df


def merge_claims(set_csvs, out_csv) -> pd.DataFrame:
    """Every scenario set's claims in one table (the ``scenario_set`` column tells them apart)."""
    return io.write_table(pd.concat([io.read_table(p) for p in set_csvs], ignore_index=True), out_csv)
