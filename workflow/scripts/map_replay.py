"""The map's first batch against the committed one (see reproisar.jobs.maps.replay)."""
from reproisar.jobs import maps

sm = snakemake  # noqa: F821 - injected by Snakemake
maps.replay(sm.input.saved, sm.input.again, sm.output[0], sm.log[0])
