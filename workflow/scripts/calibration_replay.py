"""The search's first generation again, against the committed candidates (see reproisar.jobs.calibration.replay)."""
import sys

from reproisar.jobs import calibration

if __name__ == "__main__":  # the search's worker processes re-import this file: only the parent runs it
    sm = snakemake  # noqa: F821 - injected by Snakemake
    sys.exit(calibration.replay(sm.config, sm.threads, sm.input.committed, sm.output[0], sm.log[0]))
