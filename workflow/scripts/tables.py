"""Verify every run of one scenario set, then write its figure tables (see reproisar.jobs.tables.make_tables)."""
from pathlib import Path

from reproisar.jobs import runs, tables

sm = snakemake  # noqa: F821 - injected by Snakemake
roots = sm.params.roots
recs = {f"{roots['runs']}/{Path(r).stem}": r for r in sm.input.recordings}
with open(sm.log[0], "w") as log:
    out = tables.make_tables(runs.set_cfg(sm.config, sm.params), roots["runs"], Path(sm.output.tables[0]).parent,
                             sm.output.check, recs)
    print("\n".join(f"{name}: {len(df)} rows" for name, df in out.items()), file=log)
