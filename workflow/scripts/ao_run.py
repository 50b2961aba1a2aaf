"""One batch of AO runs (see reproisar.jobs.runs.run_batch)."""
from reproisar.jobs import runs

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_batch(sm.config, sm.params.run_ids, "results/runs", "recordings", sm.log[0])
