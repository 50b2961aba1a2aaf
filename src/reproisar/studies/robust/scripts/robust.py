"""One set's robust trajectories (see reproisar.studies.robust.job.make_robust)."""
from reproisar.studies.robust import job

sm = snakemake  # noqa: F821 - injected by Snakemake
job.make_robust(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.image, sm.output.image_tolerances,
                   sm.output.recording, sm.log[0])
