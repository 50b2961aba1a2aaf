"""The beyond-the-paper figures, from their tables."""
import pandas as pd

from reproisar.jobs import beyond
from reproisar.output import plotting
from reproisar.study import config

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    plotting.beyond_multistart(pd.read_csv(sm.input.multistart), pd.read_csv(sm.input.trajectories),
                               [sm.output.multistart])
    plotting.beyond_long_apertures(pd.read_csv(sm.input.long_apertures), [sm.output.long_apertures])
    points = pd.concat([pd.read_csv(p) for p in sm.input.points], ignore_index=True)
    plotting.beyond_sensitivity(points, beyond.top_sensitive_parameters(sm.input.sensitivity),
                                [sm.output.sensitivity], pd.read_csv(sm.input.default),
                                config.base_scenario(dict(sm.params.cfg)).values())
    print("beyond figures drawn", file=log)
