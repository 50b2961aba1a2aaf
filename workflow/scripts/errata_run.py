"""Every errata variant and the table of their effects (see reproisar.jobs.runs.run_errata)."""
from pathlib import Path

from reproisar.jobs import runs

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_errata(dict(sm.params.cfg), sm.params.variants, Path(sm.output.files[0]).parents[1],
                Path(sm.output.recordings[0]).parent, sm.output.table, sm.log[0])
