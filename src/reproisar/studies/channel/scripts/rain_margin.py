"""What a rain margin costs for one scenario set (see reproisar.studies.channel.rain_margin_job.make_rain_margin)."""
from reproisar.studies.channel import rain_margin_job as rain_margin

sm = snakemake  # noqa: F821 - injected by Snakemake
rain_margin.make_rain_margin(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.recording, sm.log[0])
