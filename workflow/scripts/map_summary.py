"""The claim map's tables and figure from every batch (see reproisar.jobs.maps.make_map)."""
from reproisar.jobs import maps
from reproisar.study import config as C

sm = snakemake  # noqa: F821 - injected by Snakemake
p, o = sm.params, sm.output
cfg = C.validate_config({"scenario": p.scenario, "figures": p.figures, "ao": p.ao, "calibration": p.calibration,
                         "maps": p.maps}, "the map's config")
points = maps.make_map(cfg, sm.input.batches, {"points": o.points, "coordinates": o.coordinates, "claims": o.claims,
                                               "largest": o.largest, "pairs": o.pairs, "figure": [o.png, o.pdf]})
with open(sm.log[0], "w") as log:
    print(f"{len(points)} points, {int((~maps.M.no_error(points)).sum())} not judged; the most "
          f"discriminating claims holding at once: {int(points.holding.max())}", file=log)
