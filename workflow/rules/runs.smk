# AO runs in batches of CFG["workflow"]["batch"] sweep points: one job per batch (batch: 1 for a cluster).
for _i, _ids in enumerate(BATCHES):

    rule:
        name:
            f"ao_batch_{_i}"
        input:
            LIB["runs"],
        output:
            files=run_files(_ids),
            recordings=[f"recordings/{r}.rrd" for r in _ids],
        params:
            run_ids=_ids,
            scenario=CFG["scenario"],
            ao=CFG["ao"],
        resources:
            mem_mb=batch_mem_mb(_ids),
        log:
            f"logs/ao_run/batch_{_i}.log",
        benchmark:
            f"results/benchmarks/ao_run/batch_{_i}.tsv"
        script:
            "../scripts/ao_run.py"


rule errata:
    """Every errata variant (the default scenario with one printed form) and the table of their effects."""
    input:
        LIB["runs"],
    output:
        files=run_files(ERRATA, "results/errata"),
        recordings=expand("recordings/errata_{variant}.rrd", variant=ERRATA),
        table="results/tables/errata_effects.csv",
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
        variants=ERRATA,
    log:
        "logs/errata.log",
    benchmark:
        "results/benchmarks/errata.tsv"
    script:
        "../scripts/errata_run.py"
