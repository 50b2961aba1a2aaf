"""Make the claim map just built the committed record, with the scenario sets chosen from it
(reproisar.jobs.map_summary.adopt)."""
from reproisar.jobs import map_design, map_summary

sm = snakemake  # noqa: F821 - injected by Snakemake
print(map_summary.adopt(map_design.map_config(sm.params.cfg), sm.input.points, sm.params.record,
                        dict(sm.params.sets), sm.params.fallback_dir, sm.log[0]))
