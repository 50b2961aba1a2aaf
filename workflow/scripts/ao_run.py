"""One AO run of one scenario set (see reproisar.jobs.runs.run_one)."""
from pathlib import Path

from reproisar.jobs import runs
from reproisar.study import config as C

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_one(C.set_cfg(sm.config, sm.params.assumptions), sm.wildcards.run_id, Path(sm.output.files[0]).parent,
             sm.output.recording, sm.log[0])
