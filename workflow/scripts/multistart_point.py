"""Multi-start AO on the scenarios of one job (see reproisar.jobs.beyond.multistart_batch)."""
from pathlib import Path

from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    for df in beyond.multistart_batch(sm.config, sm.params.run_ids, Path(sm.output.starts[0]).parent):
        print(df.to_string(), file=log)
