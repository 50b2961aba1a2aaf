"""One set's positioning-error sweep (see reproisar.studies.motion_errors.job.make_motion_errors)."""
from pathlib import Path

from reproisar.studies.motion_errors import job

sm = snakemake  # noqa: F821 - injected by Snakemake
job.make_motion_errors(Path(sm.params.run_dir), sm.params.imaging, sm.params.motion,
                       sm.output.table, sm.output.tolerances, sm.log[0])
