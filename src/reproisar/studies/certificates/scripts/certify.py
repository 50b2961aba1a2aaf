"""Certify the AO at the sweep points of Figs. 5-6 of one scenario set (see reproisar.studies.certificates.job)."""
from pathlib import Path

from reproisar.studies.certificates import job as certify

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    certify.certify_set(dict(sm.params.cfg), Path(sm.params.run_root),
                        sm.output[0], log)
