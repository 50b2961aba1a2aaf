"""Draw every figure from its table (see reproisar.jobs.figures.make_figures)."""
from pathlib import Path

from reproisar.jobs import figures

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    drawn = figures.make_figures(Path(sm.input.tables[0]).parent, Path(sm.output.png[0]).parent)
    print("drawn: " + ", ".join(drawn), file=log)
