"""One point of a set's continuation along the user SNR (see reproisar.jobs.continuation.make_point)."""
from reproisar.jobs import continuation
from reproisar.study import config as C

sm = snakemake  # noqa: F821 - injected by Snakemake
continuation.make_point(C.set_cfg(sm.config, sm.params.assumptions), int(sm.wildcards.step), list(sm.params.tables),
                        sm.output.point, list(sm.output.tables), sm.log[0])
