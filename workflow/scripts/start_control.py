"""One set's verdicts judged from other AO starts (see reproisar.jobs.start_control.make_start_control)."""
from reproisar.jobs import start_control

sm = snakemake  # noqa: F821 - injected by Snakemake
start_control.make_start_control(dict(sm.params.cfg), sm.input.claims, sm.output[0], sm.log[0])
