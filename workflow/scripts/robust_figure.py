"""Draw one set's robust-trajectory figure from its table (see reproisar.jobs.robust_figure)."""
from reproisar.jobs import robust_figure

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    robust_figure.draw_robust_figure(sm.input.table, sm.output.png, sm.wildcards.scenario_set)
    print("robust figure written", file=log)
