"""Render one page of the report (see reproisar.output.pages)."""
from reproisar.jobs import report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    report.write_page(sm.wildcards.page, dict(sm.input.items()), dict(sm.params.page), sm.output[0])
    print(f"{sm.output[0]} written", file=log)
