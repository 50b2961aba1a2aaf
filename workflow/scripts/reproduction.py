"""Write REPRODUCTION.md: the rendered summary and figure pages, concatenated (see reproisar.output.pages)."""
from reproisar.jobs import reproduction

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    reproduction.concatenate(sm.input.parts, sm.output[0])
    print("REPRODUCTION.md written", file=log)
