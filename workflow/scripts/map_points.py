"""Every point of the claim map in one table, and whether it is the committed record (reproisar.jobs.maps)."""
from pathlib import Path

from reproisar.jobs import map_design, map_summary, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
rounds, robust = map_design.in_rounds(cfg, sm.input.rounds), map_design.in_rounds(cfg, sm.input.robust)
points = maps.collect(cfg, sm.input.batches, rounds, robust, sm.input.dependence, sm.input.centre,
                      sm.output.points)
text = (map_summary.check(cfg, sm.output.points, sm.params.record, sm.output.check) if Path(sm.params.record).is_file()
        else f"no committed record {sm.params.record} yet: snakemake -c2 map_adopt makes this map the record")
Path(sm.output.check).write_text(text + "\n")
with open(sm.log[0], "w") as log:
    print(f"{len(points)} points; {text}", file=log)
