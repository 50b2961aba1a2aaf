"""Write BEYOND.md (see reproisar.output.beyond_report and templates/beyond.md.j2)."""
from reproisar.jobs import beyond_report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    tables = ("bounds", "multistart", "crosscheck", "long", "sensitivity")
    beyond_report.write_beyond({k: sm.input[k] for k in tables}, sm.output[0])
    print("BEYOND.md written", file=log)
