"""Fail the workflow if a run is missing, partial or edited, its recording does not read back, or its status is unexplained."""
from pathlib import Path

from reproisar import jobs as pipeline

sm = snakemake  # noqa: F821 - injected by Snakemake
dirs = [Path(s).parent for s in sm.input.summaries]
problems = pipeline.check_outputs(dirs, dict(zip(map(str, dirs), sm.input.recordings)))
with open(sm.log[0], "w") as log:
    print("\n".join(problems) or f"{len(dirs)} runs complete", file=log)
if problems:
    raise SystemExit("run check failed:\n" + "\n".join(problems))
Path(sm.output[0]).write_text(pipeline.run_status_report(dirs))
