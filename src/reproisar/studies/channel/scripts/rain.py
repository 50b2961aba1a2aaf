"""One set's designs under the rain of each site (see reproisar.studies.channel.rain_job.make_rain)."""
from reproisar.studies.channel.rain_job import make_rain

sm = snakemake  # noqa: F821 - injected by Snakemake
make_rain(sm.params.run_dirs, sm.params.tables_of, sm.params.settings, sm.output.table, sm.output.sites, sm.output.cdf,
          sm.log[0])
