"""AO time vs N (see reproisar.jobs.long_aperture_table)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.long_aperture_table(sm.config, sm.params.slots, sm.output[0])
    print(df.to_string(), file=log)
