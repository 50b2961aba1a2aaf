"""One set's claim runs from every other start of the ensemble (see reproisar.jobs.start_runs.solve_starts)."""
from reproisar.jobs import start_runs

sm = snakemake  # noqa: F821 - injected by Snakemake
start_runs.solve_starts(dict(sm.params.cfg), sm.params.run_ids, dict(sm.params.start_roots), sm.output.manifest,
                        sm.log[0])
