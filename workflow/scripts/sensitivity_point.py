"""All claims under one changed assumption (see reproisar.jobs.sensitivity_point)."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
pipeline.sensitivity_point(sm.config, sm.wildcards.point, Path(sm.output[0]).parent, sm.output[0])
Path(sm.log[0]).write_text(f"{sm.wildcards.point}: claims in {sm.output[0]}\n")
