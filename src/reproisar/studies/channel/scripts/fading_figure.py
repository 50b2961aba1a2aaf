"""Draw one set's fading figure from its tables (see reproisar.studies.channel.fading_figure_job)."""
from reproisar.studies.channel import fading_figure_job as fading_figure

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    fading_figure.draw_fading_figure(sm.input.table, sm.input.sweep, sm.output.png, sm.wildcards.scenario_set)
    print("fading figure written", file=log)
