"""Write REPRODUCTION.md (see reproisar.output.report)."""
from reproisar.jobs import report

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    report.write_reproduction(sm.config, sm.input.claims, sm.input.errata, sm.output[0], dict(sm.params.sets),
                             list(sm.input.map_section), dict(zip(sm.params.sets, sm.input.certificates)),
                             table_dirs=dict(sm.params.table_dirs), single_haps_drop_csv=sm.input.drop,
                             thresholds=dict(zip(sm.params.sets, sm.input.thresholds)))
    print("REPRODUCTION.md written", file=log)
