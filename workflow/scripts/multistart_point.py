"""Multi-start AO on one scenario (see reproisar.jobs.multistart_point)."""
from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = pipeline.multistart_point(sm.config, sm.wildcards.run_id, sm.output.starts, sm.output.trajectories)
    print(df.to_string(), file=log)
