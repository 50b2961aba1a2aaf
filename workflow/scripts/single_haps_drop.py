"""The scale-free single-HAPs drop table (see reproisar.jobs.tables.make_single_haps_drop)."""
from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    print(tables.make_single_haps_drop(sm.output[0]).to_string(), file=log)
