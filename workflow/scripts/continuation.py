"""A set's continuation walk judged from its points (see reproisar.jobs.judging.make_continuation)."""
from reproisar.jobs import judging
from reproisar.study.claims import CLAIM_TABLES

sm = snakemake  # noqa: F821 - injected by Snakemake
n = len(CLAIM_TABLES)
tables = [list(sm.input.tables)[i * n:(i + 1) * n] for i in range(len(sm.input.points))]
with open(sm.log[0], "w") as log:
    df = judging.make_continuation(list(sm.input.points), tables, sm.output[0])
    print(f"continuation: {len(df)} points", file=log)
