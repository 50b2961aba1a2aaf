"""Draw one set's positioning-error figure from its table (see reproisar.studies.motion_errors.figure_job)."""
from reproisar.studies.motion_errors import figure_job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    figure_job.draw_motion_figure(sm.input.table, sm.output.png, sm.wildcards.scenario_set)
    print("motion figure written", file=log)
