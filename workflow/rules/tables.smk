rule tables:
    """Verify every run of one scenario set (files and recordings), then aggregate them into its tables."""
    input:
        lib("tables.py"),
        unpack(table_inputs),
    output:
        tables=[f"{P['tables']}/{t}.csv" for t in TABLES],
        check=P["check"],
    log:
        "logs/tables/{scenario_set}.log",
    benchmark:
        "results/benchmarks/tables/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures"),
        run_root=lambda w: ROOTS[w.scenario_set]["runs"],
        recordings=table_recordings,
    script:
        "../scripts/tables.py"


rule single_haps_drop:
    """The largest single-HAPs rate drop before infeasibility per (kappa, spread): scale-free, one for all sets."""
    input:
        lib("single_haps_drop.py"),
    output:
        "results/single_haps_drop.csv",
    log:
        "logs/single_haps_drop.log",
    benchmark:
        "results/benchmarks/single_haps_drop.tsv"
    script:
        "../scripts/single_haps_drop.py"
