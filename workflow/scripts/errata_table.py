"""Table of the errata runs (see reproisar.jobs.table_errata)."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.table_errata([Path(s).parent for s in sm.input.summaries], sm.output[0])
    print(df.to_string(), file=log)
