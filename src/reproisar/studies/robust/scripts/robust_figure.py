"""Draw one set's robust-trajectory figure from its table (see reproisar.studies.robust.figure_job)."""
from reproisar.studies.robust import figure_job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    figure_job.draw_robust_figure(sm.input.table, sm.output.png, sm.wildcards.scenario_set)
    print("robust figure written", file=log)
