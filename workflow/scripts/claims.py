"""Judge the claims of one scenario set and write the verdicts beside each figure (see
reproisar.jobs.tables.make_claims)."""
from pathlib import Path

from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = {**sm.config, "scenario": dict(sm.params.scenario)}
with open(sm.log[0], "w") as log:
    df = tables.make_claims(cfg, Path(sm.input.tables[0]).parent, sm.output.claims,
                            Path(sm.output.verdicts[0]).parent, sm.params.scenario_set)
    print(df[["claim_id", "verdict", "evidence"]].to_string(), file=log)
