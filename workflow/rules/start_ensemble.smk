# The AO's start ensemble (reproisar.study.start_ensemble): every run of every claim's table of each set solved from
# every start of start_ensemble: in the config (one job per set for the starts besides the documented one, whose
# runs are the set's own), then one job per set classifying every claim over the ensemble. The starts' job declares its
# manifest alone (a set's run ids come from its config, not from a wildcard), which the guard checks.
rule start_runs:
    """One set's claim runs solved from every start of the ensemble besides the documented one: each run's four
    files under results/<set>/starts/<start>/, and the job's manifest (every run verified, then listed)."""
    input:
        lib("start_runs.py"),
    output:
        manifest=P["starts_manifest"],
    log:
        "logs/start_runs/{scenario_set}.log",
    benchmark:
        "results/benchmarks/start_runs/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures", "ao", "start_ensemble"),
        run_ids=lambda w: CLAIM_RUNS[w.scenario_set],
        start_roots=lambda w: {st.name: start_root(w.scenario_set, st.name) for st in ENSEMBLE.others},
    script:
        "../scripts/start_runs.py"


rule start_ensemble:
    """One set's claims classified over the start ensemble (holds, fails, rests on the start, within resolution),
    every (start, run) row, and the ensemble's recording."""
    input:
        lib("start_ensemble.py"),
        unpack(ensemble_inputs),
    output:
        claims=P["ensemble"],
        runs=P["start_runs"],
        recording=P["ensemble_recording"],
    log:
        "logs/start_ensemble/{scenario_set}.log",
    benchmark:
        "results/benchmarks/start_ensemble/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures", "ao", "start_ensemble"),
        documented_root=lambda w: ROOTS[w.scenario_set]["runs"],
        start_roots=lambda w: {st.name: start_root(w.scenario_set, st.name) for st in ENSEMBLE.others},
    script:
        "../scripts/start_ensemble.py"
