"""One set's thresholds in the quantity that decides each claim (studies.thresholds.job.make_thresholds)."""
from reproisar.studies.thresholds import job

sm = snakemake  # noqa: F821 - injected by Snakemake
job.make_thresholds(dict(sm.params.cfg), sm.input.claims, sm.output[0], sm.log[0])
