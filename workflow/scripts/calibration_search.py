"""The calibration search (see reproisar.jobs.calibration.run_search)."""
from reproisar.jobs import calibration

if __name__ == "__main__":  # the search's worker processes re-import this file: only the parent runs it
    sm = snakemake  # noqa: F821 - injected by Snakemake
    calibration.run_search(sm.config, sm.threads, sm.output.candidates, sm.output.compatibility,
                           sm.output.physical, sm.log[0])
