for _s in SETS:

    rule:
        """Verify every run of one scenario set (files and recordings), then aggregate them into its tables."""
        name:
            f"tables_{_s}"
        input:
            lib("tables.py"),
            runs=run_files(table_runs(_s), ROOTS[_s]["runs"]),
            recordings=[f"{ROOTS[_s]['recordings']}/{r}.rrd" for r in table_runs(_s)],
        output:
            tables=[f"{ROOTS[_s]['tables']}/{t}.csv" for t in TABLES],
            check=ROOTS[_s]["check"],
        log:
            f"logs/tables_{_s}.log",
        benchmark:
            f"results/benchmarks/tables_{_s}.tsv"
        params:
            scenario_set=_s,
            roots=ROOTS[_s],
            scenario=SET_CFG[_s]["scenario"],
            figures=SET_CFG[_s]["figures"],
        script:
            "../scripts/tables.py"
