"""The fading study of one scenario set (see reproisar.studies.channel.fading_job.make_fading)."""
from reproisar.studies.channel import fading_job as fading

sm = snakemake  # noqa: F821 - injected by Snakemake
fading.make_fading(sm.params.run_dirs, dict(sm.params.tables_of), sm.params.settings, sm.output.table,
                   sm.output.sweep, sm.log[0])
