# AO runs: one job per sweep of a scenario set (a cluster profile spreads them over machines), and the errata runs.


# One job per sweep of a scenario set (reproisar.study.config.run_batches: the runs that change one parameter,
# and the default run alone), each run with its own four files and recording: the interpreter and imports are
# paid once per sweep. A sweep's runs come from the set's config, not from a wildcard, so the job declares one
# output, the sweep's manifest (every run verified and read back, then listed with its checksums); the rules that
# read runs take the manifests as inputs (sweep_manifests, common.smk) and the guard checks every run a manifest
# lists (reproisar.jobs.verify.stale_manifests).
rule ao_runs:
    """One sweep's AO runs of one scenario set: each run's folder (slots, history, scenario, summary), its rerun
    recording, and the sweep's manifest."""
    input:
        lib("ao_runs.py"),
    output:
        manifest=f"{P['sweeps']}/{{sweep}}.json",
    log:
        "logs/ao_runs/{scenario_set}/{sweep}.log",
    benchmark:
        "results/benchmarks/ao_runs/{scenario_set}/{sweep}.tsv"
    resources:
        mem_mb=lambda w: batch_mem_mb(w.scenario_set, BATCHES[w.scenario_set][w.sweep]),
    params:
        cfg=set_job_config("scenario", "figures", "ao"),
        run_ids=lambda w: BATCHES[w.scenario_set][w.sweep],
        run_dirs=lambda w: [f"{ROOTS[w.scenario_set]['runs']}/{r}" for r in BATCHES[w.scenario_set][w.sweep]],
        recordings=lambda w: [
            f"{ROOTS[w.scenario_set]['recordings']}/{r}.rrd" for r in BATCHES[w.scenario_set][w.sweep]
        ],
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
