"""One job of the claim map's robustness stage (see reproisar.jobs.maps.run_robust)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
r = int(sm.wildcards.round)
rounds, robust = map_design.in_rounds(cfg, sm.input.rounds), map_design.in_rounds(cfg, sm.input.robust, r)
maps.run_robust(cfg, r, int(sm.wildcards.job), sm.input.batches, rounds, robust, sm.output[0], sm.log[0])
