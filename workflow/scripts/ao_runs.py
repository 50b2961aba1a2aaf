"""One sweep's AO runs of one scenario set, in one process (see reproisar.jobs.runs.run_batch)."""
from reproisar.jobs import runs

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_batch(dict(sm.params.cfg), sm.params.run_ids, sm.params.run_dirs,
               sm.params.recordings, sm.output.manifest, sm.log[0])
