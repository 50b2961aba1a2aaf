"""One job of a bisection round of the claim map (see reproisar.jobs.maps.run_refine)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
r = int(sm.wildcards.round)
rounds = map_design.in_rounds(cfg, sm.input.rounds, r)
maps.run_refine(cfg, r, int(sm.wildcards.job), sm.input.batches, rounds, sm.output[0], sm.log[0])
