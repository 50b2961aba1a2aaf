"""Say whether the search reproduced the committed config/physical.yaml (see reproisar.jobs.calibration)."""
import contextlib
import sys

from reproisar.jobs.calibration import main_check

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log, contextlib.redirect_stdout(log):
    code = main_check(sm.input.generated, sm.params.committed)
    print(f"exit code {code}")
with open(sm.log[0]) as log:
    sys.stdout.write(log.read())
sys.exit(code)
