"""One batch of the claim map judged (see reproisar.jobs.map_design.run_batch)."""
from reproisar.jobs import map_design

sm = snakemake  # noqa: F821 - injected by Snakemake
map_design.run_batch(map_design.map_config(sm.params.cfg), int(sm.wildcards.batch), sm.output[0], sm.log[0])
