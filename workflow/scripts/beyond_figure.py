"""One beyond-the-paper figure, from its table(s)."""
import pandas as pd

from reproisar import jobs as pipeline
from reproisar.output import plotting

sm = snakemake  # noqa: F821 - injected by Snakemake
with open(sm.log[0], "w") as log:
    if sm.rule == "multistart_figure":
        plotting.beyond_multistart(pd.read_csv(sm.input.multistart), pd.read_csv(sm.input.trajectories), sm.output)
    elif sm.rule == "long_apertures_figure":
        plotting.beyond_long_apertures(pd.read_csv(sm.input.long_apertures), sm.output)
    else:
        points = pd.concat([pd.read_csv(p) for p in sm.input.points], ignore_index=True)
        plotting.beyond_sensitivity(points, pipeline.top_sensitive_parameters(sm.input.sensitivity), sm.output,
                                    pd.read_csv(sm.input.default),
                                    pipeline.base_scenario(pipeline.validate_config(sm.config)).values())
    print(f"{sm.rule}: {sm.output[0]}", file=log)
