"""Verify every run, then write every figure table (see reproisar.jobs.tables.make_tables)."""
from pathlib import Path

from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
recs = {f"results/runs/{Path(r).stem}": r for r in sm.input.recordings}
with open(sm.log[0], "w") as log:
    out = tables.make_tables(sm.config, "results/runs", Path(sm.output.tables[0]).parent, sm.output.check, recs)
    print("\n".join(f"{name}: {len(df)} rows" for name, df in out.items()), file=log)
