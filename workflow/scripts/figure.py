"""Draw one figure from its table (see reproisar.output.figures.FIGURES)."""
from pathlib import Path

from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    tables.make_figures(Path(sm.input.table).parent, Path(sm.output.png).parent, [sm.wildcards.fig])
    print(f"{sm.wildcards.fig}: drawn from {sm.input.table}", file=log)
