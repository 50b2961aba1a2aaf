"""One AO run: the installed library does everything (see reproisar.jobs.run_point)."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
pipeline.run_point(sm.config, sm.wildcards.run_id, Path(sm.output.summary).parent, sm.output.recording,
                   log_path=sm.log[0])
