"""Draw one set's positioning-error figure from its table (see reproisar.jobs.motion_figure)."""
from reproisar.jobs import motion_figure

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    motion_figure.draw_motion_figure(sm.input.table, sm.output.png, sm.wildcards.scenario_set)
    print("motion figure written", file=log)
