"""Draw one figure from its table (see reproisar.jobs.make_figure)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    pipeline.make_figure(sm.wildcards.fig, sm.input.table, [sm.output.png, sm.output.pdf])
    print(f"{sm.wildcards.fig}: drawn from {sm.input.table}", file=log)
