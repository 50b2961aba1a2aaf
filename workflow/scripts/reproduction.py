"""Write REPRODUCTION.md (see reproisar.report)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    pipeline.write_reproduction(sm.config, sm.input.claims, sm.input.errata, sm.output[0])
    print("REPRODUCTION.md written", file=log)
