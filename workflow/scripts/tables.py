"""Verify every run of one scenario set, then write its figure tables (see reproisar.jobs.tables.make_tables)."""
from pathlib import Path

from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
run_root = Path(sm.params.run_root)
recs = {str(run_root / Path(r).stem): r for r in sm.params.recordings}
with open(sm.log[0], "w") as log:
    out = tables.make_tables(dict(sm.params.cfg), run_root,
                             Path(sm.output.tables[0]).parent, sm.output.check, recs)
    print("\n".join(f"{name}: {len(df)} rows" for name, df in out.items()), file=log)
