"""The beyond-the-paper figures, from their tables (see reproisar.studies.beyond.figure_job)."""
from reproisar.studies.beyond import figure_job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    figure_job.draw_figures(dict(sm.input), dict(sm.output), dict(sm.params.cfg))
    print("beyond figures drawn", file=log)
