"""Markdown helpers shared by the generated reports (no results here, only formatting)."""

from __future__ import annotations

import pandas as pd


def md_table(df: pd.DataFrame) -> str:
    """A pipe table of ``df`` (cells with ``|`` escaped, newlines flattened)."""
    cols = list(df.columns)
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(str(r[c]).replace("|", "\\|").replace("\n", " ") for c in cols) + " |")
    return "\n".join(lines)


def fmt_rate(x) -> str:
    """A rate in Mbit/s with six decimals, '-' when missing."""
    return "-" if pd.isna(x) else f"{x / 1e6:.6f}"
