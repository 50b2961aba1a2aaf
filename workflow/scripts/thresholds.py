"""One set's thresholds in the quantity that decides each claim (see reproisar.jobs.thresholds.make_thresholds)."""
from reproisar.jobs import thresholds

sm = snakemake  # noqa: F821 - injected by Snakemake
thresholds.make_thresholds(dict(sm.params.cfg), sm.input.claims, sm.output[0], sm.log[0])
