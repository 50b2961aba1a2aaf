# AO runs: one job per run of a scenario set (a cluster profile spreads them over machines), and the errata runs.


rule ao_run:
    """One AO run of one scenario set: its folder (slots, history, scenario, summary) and its rerun recording."""
    input:
        lib("ao_run.py"),
    output:
        files=[f"{P['runs']}/{{run_id}}/{f}" for f in RUN_FILES],
        recording=f"{P['recordings']}/{{run_id}}.rrd",
    log:
        "logs/ao_run/{scenario_set}/{run_id}.log",
    benchmark:
        "results/benchmarks/ao_run/{scenario_set}/{run_id}.tsv"
    resources:
        mem_mb=run_mem_mb,
    params:
        assumptions=run_params,
        ao=CFG["ao"],
    script:
        "../scripts/ao_run.py"


rule errata:
    """Every errata variant (the link-budget scenario with one printed form) and the table of their effects."""
    input:
        lib("errata_run.py"),
    output:
        files=run_files(ERRATA, "results/errata/runs"),
        recordings=expand("recordings/errata/{variant}.rrd", variant=ERRATA),
        table="results/errata/errata_effects.csv",
    log:
        "logs/errata.log",
    benchmark:
        "results/benchmarks/errata.tsv"
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
        variants=ERRATA,
    script:
        "../scripts/errata_run.py"
