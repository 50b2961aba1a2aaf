"""Image one run: first, middle and last CPI (see reproisar.studies.imaging.job.image_one_run)."""
from pathlib import Path

from reproisar.studies.imaging import job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    job.image_one_run(Path(sm.params.run_dir), sm.params.imaging, sm.output.table, sm.output.images,
                      sm.output.recording, log)
