"""All claims under each value of one assumed parameter (see reproisar.studies.beyond.job.sensitivity_parameter)."""
from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
beyond.sensitivity_parameter(dict(sm.params.cfg), sm.wildcards.parameter, sm.output[0], sm.log[0])
