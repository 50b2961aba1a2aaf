# AO runs: one job per sweep of a scenario set (a cluster profile spreads them over machines), and the errata runs.


# One job per sweep of a scenario set (reproisar.study.config.run_batches: the runs that change one parameter,
# and the default run alone), each run with its own four files and recording: the interpreter and imports are
# paid once per sweep. The rules are defined in a loop because a job's outputs (the sweep's run ids) come from
# the set's config, not from a wildcard.
for _s in SETS:
    for _b, _ids in BATCHES[_s].items():

        rule:
            """One sweep's AO runs of one scenario set: each run's folder (slots, history, scenario, summary) and
            its rerun recording."""
            name:
                f"ao_runs_{_s}_{_b}".replace("-", "_")
            input:
                lib("ao_runs.py"),
            output:
                files=run_files(_ids, ROOTS[_s]["runs"]),
                recordings=[f"{ROOTS[_s]['recordings']}/{r}.rrd" for r in _ids],
            log:
                f"logs/ao_runs/{_s}/{_b}.log",
            benchmark:
                f"results/benchmarks/ao_runs/{_s}/{_b}.tsv"
            resources:
                mem_mb=batch_mem_mb(_s, _ids),
            params:
                cfg=job_config("scenario", "figures", "ao", scenario_set=_s),
                run_ids=_ids,
                run_dirs=[f"{ROOTS[_s]['runs']}/{r}" for r in _ids],
            script:
                "../scripts/ao_runs.py"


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
        cfg=job_config("scenario", "ao", "errata_variants"),
        variants=ERRATA,
    script:
        "../scripts/errata_run.py"
