"""All claims under one changed assumption (see reproisar.jobs.beyond.sensitivity_point)."""
from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
beyond.sensitivity_point(sm.config, sm.wildcards.point, sm.output[0], sm.log[0])
