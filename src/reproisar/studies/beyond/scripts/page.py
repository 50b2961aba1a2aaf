"""Write BEYOND.md (see reproisar.studies.beyond.page and beyond.md.j2)."""
from reproisar.studies.beyond import page_job

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    tables = ("bounds", "multistart", "crosscheck", "long", "sensitivity")
    page_job.write_beyond({k: sm.input[k] for k in tables}, sm.output[0])
    print("BEYOND.md written", file=log)
