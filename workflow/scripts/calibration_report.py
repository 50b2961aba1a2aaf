"""The calibration figure and CALIBRATION.md (see reproisar.jobs.calibration.write_report)."""
from reproisar.jobs import calibration

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    calibration.write_report(sm.config, sm.input.candidates, sm.input.compatibility, sm.output.figure,
                             sm.output.report, sm.input.pruning)
    print("CALIBRATION.md written", file=log)
