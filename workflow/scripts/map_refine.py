"""One job of a bisection round of the claim map (see reproisar.jobs.maps.run_refine)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
r, jobs = int(sm.wildcards.round), int(cfg["maps"]["jobs"])
rounds = [sm.input.rounds[k * jobs:(k + 1) * jobs] for k in range(r)]
maps.run_refine(cfg, r, int(sm.wildcards.job), sm.input.batches, rounds, sm.output[0], sm.log[0])
