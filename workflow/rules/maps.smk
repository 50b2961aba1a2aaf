# The claim map (snakemake -c2 maps; not part of the default target): a scrambled Sobol design over the six
# effective coordinates of reproisar.study.maps (config `maps`), judged on every claim in batch jobs whose points
# follow from their index alone, then bisection rounds along each claim's boundary and the robustness of the
# largest holding sets (reproisar.study.map_refine), each a fixed number of jobs whose points follow from the
# stages before them. `snakemake -c2 map_adopt` makes the map the committed record (config/map_points.csv) and
# writes the scenario sets chosen from it; the default target reads only that record (rules map_summary, map_page).
rule map_batch:
    """One batch of the map's design: every point's coordinates, raw parameters, verdicts and margins."""
    input:
        lib("map_batch.py"),
    output:
        "results/maps/batches/batch_{batch}.csv",
    log:
        "logs/maps/batch_{batch}.log",
    benchmark:
        "results/benchmarks/maps/batch_{batch}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_batch.py"


rule map_refine:
    """One job of a bisection round: the midpoints of its active boundary pairs."""
    input:
        lib("map_refine.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
        rounds=map_rounds_before,
    output:
        "results/maps/refine/round_{round}_job_{job}.csv",
    log:
        "logs/maps/refine_{round}_{job}.log",
    benchmark:
        "results/benchmarks/maps/refine_{round}_{job}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_refine.py"


rule map_robust:
    """One job of a robustness round: its share of that round's candidates' neighbours."""
    input:
        lib("map_robust.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
        rounds=expand("results/maps/refine/round_{r}_job_{j}.csv", r=MAP_ROUNDS, j=MAP_JOBS),
        robust=map_robust_before,
    output:
        "results/maps/robust/round_{round}_job_{job}.csv",
    log:
        "logs/maps/robust_{round}_{job}.log",
    benchmark:
        "results/benchmarks/maps/robust_{round}_{job}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_robust.py"


rule map_dependence:
    """One job of the dependence stage: design points with one raw parameter no coordinate carries moved."""
    input:
        lib("map_dependence.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
    output:
        "results/maps/dependence/job_{job}.csv",
    log:
        "logs/maps/dependence_{job}.log",
    benchmark:
        "results/benchmarks/maps/dependence_{job}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_dependence.py"


rule map_centre:
    """One job of the centre stage: its share of the robustness candidates judged over the start ensemble and
    under the round-off control, and of the held-back points measured as they are."""
    input:
        lib("map_centre.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
        rounds=expand("results/maps/refine/round_{r}_job_{j}.csv", r=MAP_ROUNDS, j=MAP_JOBS),
        robust=expand("results/maps/robust/round_{r}_job_{j}.csv", r=MAP_ROBUST_ROUNDS, j=MAP_JOBS),
    output:
        "results/maps/centre/job_{job}.csv",
    log:
        "logs/maps/centre_{job}.log",
    benchmark:
        "results/benchmarks/maps/centre_{job}.tsv"
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_centre.py"


rule map_points:
    """Every point of the map, each once, then whether it is the committed record."""
    input:
        lib("map_points.py"),
        batches=expand("results/maps/batches/batch_{batch}.csv", batch=MAP_BATCHES),
        rounds=expand("results/maps/refine/round_{r}_job_{j}.csv", r=MAP_ROUNDS, j=MAP_JOBS),
        robust=expand("results/maps/robust/round_{r}_job_{j}.csv", r=MAP_ROBUST_ROUNDS, j=MAP_JOBS),
        dependence=expand("results/maps/dependence/job_{j}.csv", j=MAP_JOBS),
        centre=expand("results/maps/centre/job_{j}.csv", j=MAP_JOBS),
    output:
        points="results/maps/points.csv",
        check="results/maps/check.txt",
    log:
        "logs/maps/points.log",
    params:
        cfg=MAP_CFG,
        record=MAP_RECORD,
    script:
        "../scripts/map_points.py"


rule maps:
    """The claim map: snakemake -c2 maps."""
    input:
        rules.map_points.output,


rule map_adopt:
    """Make the map just built the committed record and write the scenario sets chosen from it (config/)."""
    input:
        lib("map_adopt.py"),
        points="results/maps/points.csv",
    log:
        "logs/maps/adopt.log",
    params:
        cfg=MAP_CFG,
        record=MAP_RECORD,
        sets=MAP_SETS,
        # a set the config does not name goes into the working directory's config/ (the checkout's own when
        # run there), never into the checkout of a workflow run elsewhere with --directory
        fallback_dir="config",
    script:
        "../scripts/map_adopt.py"


rule map_summary:
    """What the committed map says, as tables: each claim's region and boundaries, the largest sets and their
    robustness, every pair, the chosen points (checked against the scenario sets' files)."""
    input:
        lib("map_summary.py"),
        record=MAP_RECORD,
        sets=list(MAP_SETS.values()),
        claims=[ROOTS[s]["claims"] for s in MAP_SETS],
        ensemble=[ROOTS[s]["ensemble"] for s in MAP_SETS],
    output:
        **{t: f"results/maps/{t}.csv" for t in MAP_TABLES},
    log:
        "logs/maps/summary.log",
    benchmark:
        "results/benchmarks/maps/summary.tsv"
    params:
        cfg=MAP_CFG,
        sets=MAP_SETS,
    script:
        "../scripts/map_summary.py"


rule map_page:
    """The map's figures and report section, from its tables: a job of its own, so a failing check above never
    deletes the committed page and figures."""
    input:
        lib("map_page.py"),
        **rules.map_summary.output,
        template=[template("maps.md.j2"), template("macros.md.j2")],
        record=MAP_RECORD,
    output:
        verdict_count=[update(f) for f in multiext("figures/maps/verdict_count", ".png", ".pdf")],
        boundaries_figure=[update(f) for f in multiext("figures/maps/boundaries", ".png", ".pdf")],
        page=update("report/maps.md"),
    log:
        "logs/maps/page.log",
    params:
        cfg=MAP_CFG,
    script:
        "../scripts/map_page.py"


rule map_replay:
    """The map's first batch judged again against the committed record: CI fails if a verdict, an error or a
    number differs (numbers to 1e-6 relative), naming the first point and column."""
    input:
        lib("map_replay.py"),
        record=MAP_RECORD,
        again="results/maps/batches/batch_0.csv",
    output:
        "results/maps/replay.txt",
    log:
        "logs/maps/replay.log",
    script:
        "../scripts/map_replay.py"
