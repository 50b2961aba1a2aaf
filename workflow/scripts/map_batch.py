"""One batch of the claim map judged (see reproisar.jobs.maps.run_batch)."""
from reproisar.jobs import maps
from reproisar.study import config as C

sm = snakemake  # noqa: F821 - injected by Snakemake
p = sm.params
cfg = C.validate_config({"scenario": p.scenario, "figures": p.figures, "ao": p.ao, "calibration": p.calibration,
                         "maps": p.maps}, "the map's config")
maps.run_batch(cfg, int(sm.wildcards.batch), sm.output[0], sm.log[0])
