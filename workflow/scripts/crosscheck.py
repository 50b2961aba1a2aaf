"""SLSQP cross-check of the trajectory subproblem (see reproisar.jobs.beyond.crosscheck_table)."""
from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    print(beyond.crosscheck_table(dict(sm.params.cfg), sm.output[0]).T.to_string(), file=log)
