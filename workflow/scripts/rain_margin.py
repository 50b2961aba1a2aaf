"""What a rain margin costs for one scenario set (see reproisar.jobs.rain_margin.make_rain_margin)."""
from reproisar.jobs import rain_margin

sm = snakemake  # noqa: F821 - injected by Snakemake
rain_margin.make_rain_margin(dict(sm.params.cfg), sm.params.run_dir, sm.output.table, sm.output.recording, sm.log[0])
