"""Draw one set's imaging figure from its imaging table (see reproisar.jobs.imaging_figure)."""
from reproisar.jobs import imaging_figure

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    imaging_figure.draw_imaging_figure(sm.input.table, sm.params.run_ids, sm.input.images, sm.output.png)
    print("imaging figure written", file=log)
