"""One set's robust trajectories (see reproisar.jobs.robust.make_robust)."""
from reproisar.jobs import robust

sm = snakemake  # noqa: F821 - injected by Snakemake
robust.make_robust(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.image, sm.output.image_tolerances,
                   sm.output.recording, sm.log[0])
