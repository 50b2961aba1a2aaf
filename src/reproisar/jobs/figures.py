"""The figures as one workflow job: every figure drawn from its table, and nothing else (light imports)."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from ..output import io
from ..output.figures import FIGURES


def make_figures(table_dir, figure_dir, stems: Sequence[str] | None = None) -> list[str]:
    """Draw every figure of ``stems`` (default: all) as PNG and PDF from its table."""
    drawn = []
    for stem in stems or FIGURES:
        f = FIGURES[stem]
        from ..output import plotting

        getattr(plotting, f.draw)(io.read_table(Path(table_dir) / f"{f.table}.csv"),
                                  [Path(figure_dir) / f"{stem}.png", Path(figure_dir) / f"{stem}.pdf"])
        drawn.append(stem)
    return drawn


def write_captions(folder, write: bool = True) -> dict[str, str]:
    """One caption file per figure for Snakemake's HTML report, written from :data:`FIGURES` (the one
    home of the captions); returns stem -> path. Snakemake renders a caption per report item, and
    one job draws all figures, so each figure's caption is its own file. ``write=False`` (a dry run): the
    paths only, no file written."""
    out = {}
    if write:
        Path(folder).mkdir(parents=True, exist_ok=True)
    for stem, f in FIGURES.items():
        p = Path(folder) / f"{stem}.rst"
        text = (f"**{f.label}** -- {f.caption}\n\nDrawn only from ``results/<scenario set>/tables/{f.table}.csv``. "
                "The claims about this figure and their verdicts are the other item of this subcategory.\n")
        if write and (not p.is_file() or p.read_text() != text):
            p.write_text(text)
        out[stem] = str(p.resolve())
    return out
