# reproisar: regenerate every figure of Huang & Alouini, Sec. IV.
#   snakemake -c2            build everything (results/, recordings/, figures/)
#   snakemake -n             list the jobs
# One AO run per sweep point (rule ao_run); tables aggregate runs; figures read tables only.

import re
import sys

from reproisar import jobs as pipeline
from reproisar.core.scenario import ScenarioError, load_yaml


configfile: Path(workflow.basedir) / "config" / "config.yaml"


try:
    for _f in workflow.configfiles:  # Snakemake's own YAML loading keeps the last of two equal keys silently
        load_yaml(_f)
    CFG = pipeline.validate_config(config, "config")
except (pipeline.ConfigError, ScenarioError) as exc:
    # bad input: one line naming the key, the value and the allowed range, exit code 2, no job runs
    print(f"error: bad config: {exc}", file=sys.stderr)
    sys.exit(2)
RUN_IDS = pipeline.all_run_ids(CFG)
TABLE_RUNS = pipeline.table_run_dirs(CFG)
# A run folder whose files disagree with the checksums in its summary.json (truncated, edited) or whose
# recording does not read back is invalidated here, so this invocation rebuilds it.
if workflow.is_main_process:
    pipeline.invalidate_corrupt_runs(
        [f"results/runs/{r}" for r in RUN_IDS],
        {f"results/runs/{r}": f"recordings/{r}.rrd" for r in RUN_IDS},
    )
# Snakemake tracks only the script files: the library's files are inputs so that editing them reruns what
# uses them (solver files for every rule; plotting, claims and report files only for their rules).
LIB = pipeline.library_files("solver")
LIB_PLOT = pipeline.library_files("plotting")
LIB_CLAIMS = pipeline.library_files("claims")
LIB_REPORT = pipeline.library_files("report")


include: "workflow/rules/runs.smk"
include: "workflow/rules/tables.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/errata.smk"
include: "workflow/rules/claims.smk"
include: "workflow/rules/beyond.smk"


report: "workflow/report/workflow.rst"


rule all:
    input:
        expand("figures/{fig}.{ext}", fig=pipeline.FIGURES, ext=("png", "pdf")),
        expand("results/tables/{table}.csv", table=pipeline.TABLES),
        expand("recordings/{run_id}.rrd", run_id=RUN_IDS),
        "results/check.txt",
        "results/claims.csv",
        expand("results/claims/{fig}.html", fig=pipeline.FIGURES),
        "results/tables/errata_effects.csv",
        "REPRODUCTION.md",
    default_target: True
