"""Draw one set's imaging figure from its imaging table (see reproisar.jobs.imaging)."""
from reproisar.jobs import imaging

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    imaging.draw_imaging_figure(sm.input.table, sm.params.run_ids, sm.input.images, sm.output.png)
    print("imaging figure written", file=log)
