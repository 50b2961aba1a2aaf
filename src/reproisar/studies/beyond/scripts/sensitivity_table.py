"""Assumption x claim table (see reproisar.studies.beyond.job.sensitivity_table)."""
from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = beyond.sensitivity_table(dict(sm.params.cfg), sm.input.points, sm.input.default, sm.output[0])
    print(df.to_string(), file=log)
