# The channel the paper leaves out (reproisar.studies.channel), included by the Snakefile with every study's rules.
# Small-scale fading on the rate each design delivers: one job per set reads its default run and its Fig. 5-6 sweep
# runs; the report's page reads the tables (the default target). Rain over a mission: not part of the default
# target, it needs the optional extra itu (ITU-Rpy); `snakemake -c2 channel` builds CHANNEL.md: one job per set
# reads the same designs and puts them under each site's P.1853 rain series.
from reproisar.studies.channel import RAIN_FIGURES

_CHANNEL_DIR = Path(workflow.current_basedir)


#: scenario set -> run id -> the figure table of the designs the fading study reads (the default run, Figs. 5-6)
FADING_TABLES = {
    s: {
        "default": "default",
        **{
            r: t
            for t in ("fig5_sum_rate_vs_T", "fig6_sum_rate_vs_pmax")
            for r in TABLES[t].run_ids(SET_CFG[s])
            if r != "default"
        },
    }
    for s in SETS
}
FADING_RUNS = {s: list(FADING_TABLES[s]) for s in SETS}


STUDY_SET_TARGETS.append(
    lambda s: [
        f"results/{s}/fading.csv",
        f"results/{s}/fading_k_sweep.csv",
        f"results/{s}/fade_margin.csv",
        f"{ROOTS[s]['recordings']}/fade_margin.rrd",
        f"{ROOTS[s]['figures']}/fading.png",
        f"{ROOTS[s]['figures']}/fading.pdf",
    ]
)


rule fading:
    """One set's designs under Rician fading: the ergodic and outage sum rates against the LoS rate (exact, slot by
    slot), and the default run's sweep over K with its Monte Carlo check."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "fading.py"),
        # the manifests of the designs the study reads
        files=lambda w: sweep_manifests(w.scenario_set, FADING_RUNS[w.scenario_set]),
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
        "scripts/fading.py"


rule fading_figure:
    """One set's fading figure: the default design against K, and Fig. 5's designs under the elevation model."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "fading_figure.py"),
        table="results/{scenario_set}/fading.csv",
        sweep="results/{scenario_set}/fading_k_sweep.csv",
    output:
        png=report(
            update(f"{P['figures']}/fading.png"),
            caption="fading_caption.rst",
            category="Figures ({scenario_set})",
            subcategory="fading",
            labels={"figure": "fading", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/fading.pdf"),
    log:
        "logs/fading_figure/{scenario_set}.log",
    script:
        "scripts/fading_figure.py"


rule fade_margin:
    """One set's robust designs: the default scenario solved again with the depth of each outage probability's fade
    as a margin on the user's channel gain, against the nominal design (price and gain, judged at the resolution)."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "fade_margin.py"),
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
        "scripts/fade_margin.py"


rule rain:
    """One set's designs under the rain of each site: the mission sum rate's mean, 1 % quantile and worst, and the
    outage time; each site's exceedance curve (P.618 and the series); the default design's distribution."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "rain.py"),
        # the manifests of the designs the study reads
        files=lambda w: sweep_manifests(w.scenario_set, FADING_RUNS[w.scenario_set]),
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
        "scripts/rain.py"


rule rain_margin:
    """One set's rain-robust designs: the default scenario solved again with a fade margin that keeps its rate in
    each site's P.618 rain at 0.1 % and 0.01 %, verified and certified, against the nominal design under the series."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "rain_margin.py"),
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
        "scripts/rain_margin.py"


rule channel_figure:
    """The rain figure: each site's A(p), and each set's default design over the series."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "channel_figure.py"),
        sites=[f"results/{s}/rain_sites.csv" for s in SETS],
        cdf=[f"results/{s}/rain_cdf.csv" for s in SETS],
    output:
        png=update(RAIN_FIGURES[0]),
        pdf=update(RAIN_FIGURES[1]),
    log:
        "logs/channel_figure.log",
    params:
        sets=list(SETS),
    script:
        "scripts/channel_figure.py"


rule channel_report:
    """CHANNEL.md from every set's rain tables."""
    input:
        lib(_CHANNEL_DIR / "scripts" / "channel_report.py"),
        template=template("channel.md.j2"),
        rain=[f"results/{s}/rain.csv" for s in SETS],
        sites=[f"results/{s}/rain_sites.csv" for s in SETS],
        margin=[f"results/{s}/rain_margin.csv" for s in SETS],
        claims=[f"results/{s}/future_work_channel.csv" for s in SETS],
        figure=RAIN_FIGURES[0],
    output:
        update("CHANNEL.md"),
    log:
        "logs/channel_report.log",
    params:
        sets=list(SETS),
        settings=CFG.get("rain"),
    script:
        "scripts/channel_report.py"


rule channel:
    """The channel the paper leaves out: snakemake -c2 channel (needs the optional extra itu)."""
    input:
        "CHANNEL.md",
        [f"{ROOTS[s]['recordings']}/rain_margin.rrd" for s in SETS],
