"""SLSQP cross-check of the trajectory subproblem (see reproisar.studies.beyond.job.crosscheck_table)."""
from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    print(beyond.crosscheck_table(dict(sm.params.cfg), sm.output[0]).T.to_string(), file=log)
