"""The claim map's tables and figure from every batch (see reproisar.jobs.maps.make_map)."""
from reproisar.jobs import maps

sm = snakemake  # noqa: F821 - injected by Snakemake
o = sm.output
points = maps.make_map(maps.map_config(sm.params.cfg), sm.input.batches,
                       {"points": o.points, "coordinates": o.coordinates, "claims": o.claims, "largest": o.largest,
                        "pairs": o.pairs, "figure": [o.png, o.pdf]})
with open(sm.log[0], "w") as log:
    print(f"{len(points)} points, {int((~maps.M.no_error(points)).sum())} not judged; the most "
          f"discriminating claims holding at once: {int(points.holding.max())}", file=log)
