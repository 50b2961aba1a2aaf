"""One set's positioning-error sweep (see reproisar.jobs.motion_errors.make_motion_errors)."""
from pathlib import Path

from reproisar.jobs import motion_errors

sm = snakemake  # noqa: F821 - injected by Snakemake
motion_errors.make_motion_errors(Path(sm.params.run_dir), sm.params.imaging, sm.params.motion,
                                 sm.output.table, sm.output.tolerances, sm.log[0])
