"""Multi-start AO at one sweep point (see reproisar.jobs.beyond.multistart_point)."""
from reproisar.jobs import beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = beyond.multistart_point(dict(sm.params.cfg), sm.wildcards.run_id, sm.output.starts, sm.output.trajectories)
    print(df.to_string(), file=log)
