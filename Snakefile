# reproisar: regenerate every figure of Huang & Alouini, Sec. IV.
#   snakemake -c2            build everything (results/<set>/, recordings/<set>/, figures/<set>/)
#   snakemake -n             list the jobs
#   snakemake -c2 beyond     the studies beyond the paper (BEYOND.md)
#   snakemake -c2 channel    rain over a mission at three sites (CHANNEL.md; the optional extra itu)
# Config: config/config.yaml, its structure checked by workflow/schemas/config.schema.yaml and its meaning
# by reproisar.study.config.validate_config (both in workflow/rules/common.smk, before any job runs).


import sys

from reproisar.core.yamlfile import ScenarioError, load_yaml

try:  # Snakemake's own loader gives a traceback (or expands an alias bomb): read it safely first
    load_yaml(Path(workflow.basedir) / "config" / "config.yaml")
except ScenarioError as exc:
    print(f"error: bad config: {' '.join(str(exc).split())}", file=sys.stderr)
    sys.exit(2)


configfile: Path(workflow.basedir) / "config" / "config.yaml"


include: "workflow/rules/common.smk"
include: "workflow/rules/guard.smk"


# every other rule file, each a study's rules over {scenario_set} (a new study adds its file, no line here), and
# each study folder's (src/reproisar/studies/<name>/rules.smk, reproisar.studies)
for _rules in sorted(Path(workflow.basedir, "workflow", "rules").glob("*.smk")):
    if _rules.name not in ("common.smk", "guard.smk"):

        include: _rules


for _rules in study_rule_files():

    include: _rules


report: "workflow/report/workflow.rst"


rule all:
    default_target: True
    input:
        [f for s in SETS for f in set_targets(s)],
        "results/claims.csv",
        "results/single_haps_drop.csv",
        "results/errata/errata_effects.csv",
        "REPRODUCTION.md",
        # the study pages, the parts of REPRODUCTION.md and the map's tables are targets too: a deleted or damaged
        # one is rebuilt
        [f"report/{p}.md" for p in STUDY_PAGES],
        REPORT_PARTS,
        [f"results/maps/{t}.csv" for t in MAP_TABLES] if MAPS else [],
