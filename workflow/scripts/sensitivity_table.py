"""Assumption x claim table (see reproisar.jobs.sensitivity_table)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.sensitivity_table(sm.input.points, sm.input.default, sm.output[0])
    print(df.to_string(), file=log)
