"""Judge the claims and write the verdicts beside each figure (see reproisar.jobs.tables.make_claims)."""
from pathlib import Path

from reproisar.jobs import tables

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    df = tables.make_claims(sm.config, Path(sm.input.tables[0]).parent, sm.output.claims,
                            Path(sm.output.verdicts[0]).parent)
    print(df[["claim_id", "verdict", "evidence"]].to_string(), file=log)
