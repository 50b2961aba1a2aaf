"""One stage's points of the calibration search (see reproisar.jobs.calibration.write_population)."""
from reproisar.jobs import calibration

sm = snakemake  # noqa: F821 - injected by Snakemake
calibration.write_population(sm.config, int(sm.wildcards.stage), list(sm.input.batches), sm.output[0])
