"""Assumption x claim table (see reproisar.jobs.beyond.sensitivity_table)."""
from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    print(beyond.sensitivity_table(sm.config, sm.input.points, sm.input.default, sm.output[0]).to_string(), file=log)
