"""SLSQP cross-check of the trajectory subproblem (see reproisar.jobs.crosscheck_table)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.crosscheck_table(sm.config, sm.params.duration_s, sm.output[0])
    print(df.T.to_string(), file=log)
