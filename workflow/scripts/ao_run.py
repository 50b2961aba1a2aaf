"""One batch of AO runs of one scenario set (see reproisar.jobs.runs.run_batch)."""
from reproisar.jobs import runs

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_batch(runs.set_cfg(sm.config, sm.params), sm.params.run_ids, sm.params.roots["runs"],
               sm.params.roots["recordings"], sm.log[0])
