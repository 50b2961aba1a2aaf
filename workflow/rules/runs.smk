wildcard_constraints:
    run_id=r"default|[a-z0-9_]+=-?[0-9.e+]+",


rule ao_run:
    """One AO run (Algorithm 1) of the scenario named by run_id, with its rerun recording."""
    input:
        LIB,
    output:
        slots="results/runs/{run_id}/slots.csv",
        history="results/runs/{run_id}/history.csv",
        scenario="results/runs/{run_id}/scenario.json",
        summary="results/runs/{run_id}/summary.json",
        recording="recordings/{run_id}.rrd",
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
    log:
        "logs/ao_run/{run_id}.log",
    benchmark:
        "results/benchmarks/ao_run/{run_id}.tsv"
    script:
        "../scripts/ao_run.py"


rule check_runs:
    """Fail if any run is missing a file or ended with an unexplained status."""
    input:
        LIB,
        summaries=expand("results/runs/{run_id}/summary.json", run_id=RUN_IDS),
        recordings=expand("recordings/{run_id}.rrd", run_id=RUN_IDS),
    output:
        "results/check.txt",
    log:
        "logs/check_runs.log",
    benchmark:
        "results/benchmarks/check_runs.tsv"
    script:
        "../scripts/check_runs.py"
