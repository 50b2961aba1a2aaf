"""AO time vs N (see reproisar.studies.beyond.job.long_aperture_table)."""
from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    print(beyond.long_aperture_table(dict(sm.params.cfg), sm.output[0]).to_string(), file=log)
