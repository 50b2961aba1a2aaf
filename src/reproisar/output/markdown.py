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


def template_folders() -> list:
    """Where the report's templates lie: ``output/templates/`` and every study folder (:mod:`reproisar.studies`)."""
    from pathlib import Path

    from ..study.study_folders import template_folders as study_folders

    return [Path(__file__).parent / "templates", *study_folders()]


def template_path(template: str):
    """The file of the report template ``template`` (the first of :func:`template_folders` that holds it)."""
    for folder in template_folders():
        if (folder / template).is_file():
            return folder / template
    raise FileNotFoundError(f"no report template {template!r} in {', '.join(map(str, template_folders()))}")


def render(template: str, **context) -> str:
    """The report template ``template`` (:func:`template_path`) filled with ``context`` (Jinja2; an undefined name
    is an error, never an empty string). The prose lives in the templates; every number comes in ``context``."""
    import jinja2

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(template_folders()),
                             undefined=jinja2.StrictUndefined, keep_trailing_newline=True, trim_blocks=True,
                             lstrip_blocks=True)
    return env.get_template(template).render(**context)
