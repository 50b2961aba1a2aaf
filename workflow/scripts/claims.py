"""Judge the claims of one scenario set and write the verdicts beside each figure (see
reproisar.jobs.judging.make_claims)."""
from pathlib import Path

from reproisar.jobs import judging

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = judging.make_claims(dict(sm.params.cfg), Path(sm.input.tables[0]).parent,
                             sm.output.claims, Path(sm.output.verdicts[0]).parent, sm.wildcards.scenario_set)
    print(df[["claim_id", "verdict", "evidence"]].to_string(), file=log)
