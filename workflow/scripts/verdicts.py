"""The verdicts about one figure as an HTML report item."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    pipeline.write_verdicts_html(sm.input.claims, sm.wildcards.fig, sm.output[0])
    print(f"verdicts for {sm.wildcards.fig}", file=log)
