"""What a rain margin costs for one scenario set (see reproisar.jobs.rain.make_rain_margin)."""
from reproisar.jobs import rain

sm = snakemake  # noqa: F821 - injected by Snakemake
rain.make_rain_margin(dict(sm.params.cfg), sm.params.run_dir, sm.output[0], sm.log[0])
