"""The calibration search (see reproisar.jobs.calibration.run_search)."""
from reproisar.jobs import calibration

sm = snakemake  # noqa: F821 - injected by Snakemake
calibration.run_search(sm.config, sm.threads, sm.output.candidates, sm.output.compatibility, sm.output.calibrated,
                       sm.log[0])
