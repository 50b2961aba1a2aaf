# Small-scale fading on the rate each design delivers (reproisar.study.fading): one job per set reads its default run
# and its Fig. 5-6 sweep runs; the report's page reads the tables.


rule fading:
    """One set's designs under Rician fading: the ergodic and outage sum rates against the LoS rate (exact, slot by
    slot), and the default run's sweep over K with its Monte Carlo check."""
    input:
        lib("fading.py"),
        files=fading_inputs,
    output:
        table="results/{scenario_set}/fading.csv",
        sweep="results/{scenario_set}/fading_k_sweep.csv",
    log:
        "logs/fading/{scenario_set}.log",
    benchmark:
        "results/benchmarks/fading/{scenario_set}.tsv"
    params:
        run_dirs=lambda w: [f"{ROOTS[w.scenario_set]['runs']}/{r}" for r in FADING_RUNS[w.scenario_set]],
        tables_of=lambda w: FADING_TABLES[w.scenario_set],
        settings=CFG["fading"],
    script:
        "../scripts/fading.py"


rule fading_figure:
    """One set's fading figure: the default design against K, and Fig. 5's designs under the elevation model."""
    input:
        lib("fading_figure.py"),
        table="results/{scenario_set}/fading.csv",
        sweep="results/{scenario_set}/fading_k_sweep.csv",
    output:
        png=report(
            update(f"{P['figures']}/fading.png"),
            caption="../report/fading.rst",
            category="Figures ({scenario_set})",
            subcategory="fading",
            labels={"figure": "fading", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/fading.pdf"),
    log:
        "logs/fading_figure/{scenario_set}.log",
    script:
        "../scripts/fading_figure.py"


rule fade_margin:
    """One set's robust designs: the default scenario solved again with the depth of each outage probability's fade
    as a margin on the user's channel gain, against the nominal design (price and gain, judged at the resolution)."""
    input:
        lib("fade_margin.py"),
        files=run_manifest("default"),
    output:
        table="results/{scenario_set}/fade_margin.csv",
        recording=f"{P['recordings']}/fade_margin.rrd",
    log:
        "logs/fade_margin/{scenario_set}.log",
    benchmark:
        "results/benchmarks/fade_margin/{scenario_set}.tsv"
    params:
        cfg=set_job_config("ao", "fading"),
        run_dir=run_dir("default"),
    script:
        "../scripts/fade_margin.py"
