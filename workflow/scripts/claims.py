"""Evaluate the claims (see reproisar.jobs.make_claims), after verifying every run behind the tables."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
problems = pipeline.check_outputs([Path(s).parent for s in sm.input.summaries])
if problems:  # a table built from a partial run must never be judged
    raise SystemExit("claims: run outputs do not match their summaries:\n" + "\n".join(problems))
with open(sm.log[0], "w") as log:
    df = pipeline.make_claims(sm.config, Path(sm.input.tables[0]).parent, sm.output[0])
    print(df[["claim_id", "verdict", "evidence"]].to_string(), file=log)
