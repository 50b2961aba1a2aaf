"""Draw one set's imaging figure from its imaging table (see reproisar.studies.imaging.figure_job)."""
from reproisar.studies.imaging import figure_job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    figure_job.draw_imaging_figure(sm.input.table, sm.params.run_ids, sm.input.images, sm.output.png)
    print("imaging figure written", file=log)
