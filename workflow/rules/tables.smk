rule tables:
    """Verify every run (files and recordings), then aggregate them into every figure table."""
    input:
        LIB["tables"],
        runs=run_files(table_runs()),
        recordings=expand("recordings/{run_id}.rrd", run_id=table_runs()),
    output:
        tables=expand("results/tables/{table}.csv", table=TABLES),
        check="results/check.txt",
    params:
        scenario=CFG["scenario"],
    log:
        "logs/tables.log",
    benchmark:
        "results/benchmarks/tables.tsv"
    script:
        "../scripts/tables.py"
