"""What a fade margin costs for one scenario set (see reproisar.jobs.fade_margin.make_fade_margin)."""
from reproisar.jobs import fade_margin

sm = snakemake  # noqa: F821 - injected by Snakemake
fade_margin.make_fade_margin(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.recording, sm.log[0])
