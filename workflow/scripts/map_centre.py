"""One job of the claim map's centre stage (see reproisar.jobs.maps.run_centre)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
rounds, robust = map_design.in_rounds(cfg, sm.input.rounds), map_design.in_rounds(cfg, sm.input.robust)
maps.run_centre(cfg, int(sm.wildcards.job), sm.input.batches, rounds, robust, sm.output[0], sm.log[0])
