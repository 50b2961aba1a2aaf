# Rain over a mission (reproisar.study.rain): not part of the default target, it needs the optional extra itu
# (ITU-Rpy). `snakemake -c2 channel` builds CHANNEL.md: one job per set reads its default run and its Fig. 5-6
# sweep runs (the fading study's designs) and puts them under each site's P.1853 rain series.


rule rain:
    """One set's designs under the rain of each site: the mission sum rate's mean, 1 % quantile and worst, and the
    outage time; each site's exceedance curve (P.618 and the series); the default design's distribution."""
    input:
        lib("rain.py"),
        files=fading_inputs,
    output:
        table="results/{scenario_set}/rain.csv",
        sites="results/{scenario_set}/rain_sites.csv",
        cdf="results/{scenario_set}/rain_cdf.csv",
    log:
        "logs/rain/{scenario_set}.log",
    benchmark:
        "results/benchmarks/rain/{scenario_set}.tsv"
    params:
        run_dirs=lambda w: [f"{ROOTS[w.scenario_set]['runs']}/{r}" for r in FADING_RUNS[w.scenario_set]],
        tables_of=lambda w: FADING_TABLES[w.scenario_set],
        settings=CFG.get("rain"),
    script:
        "../scripts/rain.py"


rule rain_margin:
    """One set's rain-robust designs: the default scenario solved again with a fade margin that keeps its rate in
    each site's P.618 rain at 0.1 % and 0.01 %, verified and certified, against the nominal design under the series."""
    input:
        lib("rain_margin.py"),
        files=run_manifest("default"),
    output:
        table="results/{scenario_set}/rain_margin.csv",
        recording=f"{P['recordings']}/rain_margin.rrd",
    log:
        "logs/rain_margin/{scenario_set}.log",
    benchmark:
        "results/benchmarks/rain_margin/{scenario_set}.tsv"
    params:
        cfg=set_job_config("ao", "rain"),
        run_dir=run_dir("default"),
    script:
        "../scripts/rain_margin.py"


rule channel_figure:
    """The rain figure: each site's A(p), and each set's default design over the series."""
    input:
        lib("channel_figure.py"),
        sites=[f"results/{s}/rain_sites.csv" for s in SETS],
        cdf=[f"results/{s}/rain_cdf.csv" for s in SETS],
    output:
        png=update("figures/channel/rain.png"),
        pdf=update("figures/channel/rain.pdf"),
    log:
        "logs/channel_figure.log",
    params:
        sets=list(SETS),
    script:
        "../scripts/channel_figure.py"


rule future_work_channel:
    """The paper's future-work sentences on rain judged on one set's rain table (the optional extra)."""
    input:
        lib("future_work.py"),
        tables=lambda w: list(future_work_tables("channel", w.scenario_set).values()),
    output:
        "results/{scenario_set}/future_work_channel.csv",
    log:
        "logs/future_work_channel/{scenario_set}.log",
    params:
        tables=lambda w: future_work_tables("channel", w.scenario_set),
        claim_ids=FUTURE_WORK_CLAIMS["channel"],
    script:
        "../scripts/future_work.py"


rule channel_report:
    """CHANNEL.md from every set's rain tables."""
    input:
        lib("channel_report.py"),
        template=template("channel.md.j2"),
        rain=[f"results/{s}/rain.csv" for s in SETS],
        sites=[f"results/{s}/rain_sites.csv" for s in SETS],
        margin=[f"results/{s}/rain_margin.csv" for s in SETS],
        claims=[f"results/{s}/future_work_channel.csv" for s in SETS],
        figure="figures/channel/rain.png",
    output:
        update("CHANNEL.md"),
    log:
        "logs/channel_report.log",
    params:
        sets=list(SETS),
        settings=CFG.get("rain"),
    script:
        "../scripts/channel_report.py"


rule channel:
    """The channel the paper leaves out: snakemake -c2 channel (needs the optional extra itu)."""
    input:
        "CHANNEL.md",
        [f"{ROOTS[s]['recordings']}/rain_margin.rrd" for s in SETS],
