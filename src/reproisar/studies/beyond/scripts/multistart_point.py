"""Multi-start AO at one sweep point (see reproisar.studies.beyond.job.multistart_point)."""
from reproisar.studies.beyond import job as beyond

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = beyond.multistart_point(dict(sm.params.cfg), sm.wildcards.run_id, sm.output.starts, sm.output.trajectories)
    print(df.to_string(), file=log)
