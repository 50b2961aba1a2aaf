"""One job of the claim map's robustness stage (see reproisar.jobs.maps.run_robust)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
cfg = map_design.map_config(sm.params.cfg)
jobs = int(cfg["maps"]["jobs"])
rounds = [sm.input.rounds[k * jobs:(k + 1) * jobs] for k in range(len(sm.input.rounds) // jobs)]
r = int(sm.wildcards.round)
robust = [sm.input.robust[k * jobs:(k + 1) * jobs] for k in range(r)]
maps.run_robust(cfg, r, int(sm.wildcards.job), sm.input.batches, rounds, robust, sm.output[0], sm.log[0])
