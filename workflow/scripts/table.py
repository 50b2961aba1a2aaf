"""Aggregate runs into one figure table (see reproisar.jobs.make_table)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.make_table(sm.wildcards.table, sm.config, sm.params.run_dirs, sm.output[0])
    print(f"{sm.wildcards.table}: {len(df)} rows from {len(sm.params.run_dirs)} runs", file=log)
