"""Certify the AO at the sweep points of Figs. 5-6 of one scenario set (see reproisar.jobs.certify)."""
from reproisar.jobs import certify, runs

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    certify.certify_set(runs.set_cfg(sm.config, sm.params), sm.params.roots["runs"], sm.output[0], log)
