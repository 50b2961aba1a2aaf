"""One errata variant (see reproisar.jobs.ERRATA_VARIANTS)."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
pipeline.run_errata_variant(sm.config, sm.wildcards.variant, Path(sm.output.summary).parent, sm.output.recording,
                            sm.log[0])
