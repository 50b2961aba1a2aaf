"""The claim map's first batch again, against the committed record (see reproisar.jobs.map_summary.replay)."""
from reproisar.jobs import map_summary

sm = snakemake  # noqa: F821 - injected by Snakemake
map_summary.replay(sm.input.record, sm.input.again, sm.output[0], sm.log[0])
