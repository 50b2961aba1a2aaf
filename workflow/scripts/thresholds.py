"""One set's thresholds in the quantity that decides each claim (see reproisar.jobs.thresholds.make_thresholds)."""
from reproisar.jobs import thresholds
from reproisar.study import config as C

sm = snakemake  # noqa: F821 - injected by Snakemake
thresholds.make_thresholds(C.set_cfg(sm.config, sm.params.assumptions), sm.input.claims, sm.output[0], sm.log[0])
