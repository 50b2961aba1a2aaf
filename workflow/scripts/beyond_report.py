"""Write BEYOND.md (see reproisar.output.report.beyond_markdown)."""
from reproisar.jobs import report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    report.write_beyond(sm.input.bounds, sm.input.multistart, sm.input.crosscheck, sm.input.long_apertures,
                        sm.input.sensitivity, sm.output[0])
    print("BEYOND.md written", file=log)
