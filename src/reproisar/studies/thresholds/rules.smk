# What each claim a set does not reproduce needs, in the quantity that decides it (reproisar.studies.thresholds.compute):
# one job per set bisects each such claim along its coordinate through the box; REPRODUCTION.md reads the table.
# Included by the Snakefile with every study's rules.
_THRESHOLDS_DIR = Path(workflow.current_basedir)


STUDY_SET_TARGETS.append(lambda s: [f"{ROOTS[s]['thresholds']}.csv"])


rule thresholds:
    """One set's thresholds: each claim it does not reproduce, along the coordinate that decides it."""
    input:
        lib(_THRESHOLDS_DIR / "scripts" / "thresholds.py"),
        claims=P["claims"],
    output:
        f"{P['thresholds']}.csv",
    log:
        "logs/thresholds/{scenario_set}.log",
    benchmark:
        "results/benchmarks/thresholds/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures", "ao", "box"),
    script:
        "scripts/thresholds.py"
