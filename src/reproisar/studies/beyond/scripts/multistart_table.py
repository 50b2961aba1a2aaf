"""Spread and best of the multi-start runs (see reproisar.studies.beyond.job.multistart_table)."""
from pathlib import Path

from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = beyond.multistart_table(sm.input.points, [Path(d) for d in sm.params.run_dirs], sm.output[0])
    print(df.to_string(), file=log)
