"""Every stage's candidates gathered, the best's inert departures pruned, the best as a scenario set
(see reproisar.jobs.calibration.gather)."""
from reproisar.jobs import calibration

sm = snakemake  # noqa: F821 - injected by Snakemake
calibration.gather(sm.config, list(sm.input.batches), sm.output.candidates, sm.output.compatibility,
                   sm.output.physical, sm.output.pruning, sm.log[0])
