"""One batch of a stage's candidates judged (see reproisar.jobs.calibration.run_batch)."""
from reproisar.jobs import calibration

sm = snakemake  # noqa: F821 - injected by Snakemake
calibration.run_batch(sm.config, sm.input.population, int(sm.wildcards.batch), sm.output[0], sm.log[0])
