"""Spread and best of the multi-start runs (see reproisar.jobs.beyond.multistart_table)."""
from pathlib import Path

from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = beyond.multistart_table(sm.input.points, [Path(d) for d in sm.params.run_dirs], sm.output[0])
    print(df.to_string(), file=log)
