"""One job of the claim map's dependence stage (see reproisar.jobs.maps.run_dependence)."""
from reproisar.jobs import map_design, maps

sm = snakemake  # noqa: F821 - injected by Snakemake
maps.run_dependence(map_design.map_config(sm.params.cfg), int(sm.wildcards.job), sm.input.batches, sm.output[0],
                    sm.log[0])
