"""What a fade margin costs for one scenario set (see reproisar.studies.channel.fade_margin_job.make_fade_margin)."""
from reproisar.studies.channel import fade_margin_job as fade_margin

sm = snakemake  # noqa: F821 - injected by Snakemake
fade_margin.make_fade_margin(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.recording, sm.log[0])
