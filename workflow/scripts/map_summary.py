"""What the committed claim map says: its tables (see reproisar.jobs.map_summary.summarize)."""
from reproisar.jobs import map_design, map_summary

sm = snakemake  # noqa: F821 - injected by Snakemake
t = map_summary.summarize(map_design.map_config(sm.params.cfg), sm.input.record, dict(sm.params.sets),
                          {k: getattr(sm.output, k) for k in map_summary.TABLE_NAMES},
                          dict(zip(sm.params.sets, sm.input.claims)), dict(zip(sm.params.sets, sm.input.ensemble)))
with open(sm.log[0], "w") as log:
    print(f"{len(t['points'])} points; chosen: {t['chosen'].to_dict('records')}", file=log)
