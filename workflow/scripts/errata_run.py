"""Every errata variant and the table of their effects (see reproisar.jobs.runs.run_errata)."""
from reproisar.jobs import runs

sm = snakemake  # noqa: F821 - injected by Snakemake
runs.run_errata(sm.config, sm.config["errata_variants"], "results/errata", "recordings", sm.output.table, sm.log[0])
