# AO runs in batches of CFG["workflow"]["batch"] sweep points: one job per batch (batch: 1 for a cluster),
# for every scenario set.
for _s in SETS:
    for _i, _ids in enumerate(BATCHES[_s]):

        rule:
            name:
                f"ao_batch_{_s}_{_i}"
            input:
                lib("ao_run.py"),
            output:
                files=run_files(_ids, ROOTS[_s]["runs"]),
                recordings=[f"{ROOTS[_s]['recordings']}/{r}.rrd" for r in _ids],
            log:
                f"logs/ao_run/{_s}_batch_{_i}.log",
            benchmark:
                f"results/benchmarks/ao_run/{_s}_batch_{_i}.tsv"
            resources:
                mem_mb=batch_mem_mb(SET_CFG[_s], _ids),
            params:
                scenario_set=_s,
                run_ids=_ids,
                roots=ROOTS[_s],
                scenario=SET_CFG[_s]["scenario"],
                figures=SET_CFG[_s]["figures"],
                ao=CFG["ao"],
            script:
                "../scripts/ao_run.py"


rule errata:
    """Every errata variant (the link-budget scenario with one printed form) and the table of their effects."""
    input:
        lib("errata_run.py"),
    output:
        files=run_files(ERRATA, "results/errata"),
        recordings=expand("recordings/errata_{variant}.rrd", variant=ERRATA),
        table="results/tables/errata_effects.csv",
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
