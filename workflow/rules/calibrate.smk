# The calibration search (not part of the default target): snakemake -c2 calibrate
# A chain of stages (differential evolution's generations, then the best's neighbourhood): each stage's points
# come from the candidates of the stages before it (calibration_population), and are judged in batch jobs
# (calibration_batch) that a cluster profile spreads over machines. The criteria (reproisar.study.criteria)
# were fixed before it ran.
# snakemake -c2 calibration_replay: the search's first generation again, against the committed candidates.


rule calibration_population:
    """One stage's points, from the seed and the saved candidates of the stages before it."""
    input:
        lib("calibration_population.py"),
        batches=calibration_batches_before,
    output:
        f"{SEARCH}/stage_{{stage}}/population.csv",
    log:
        "logs/calibration/stage_{stage}/population.log",
    params:
        scenario=CFG["scenario"],
        figures=CFG["figures"],
        calibration=CFG["calibration"],
    script:
        "../scripts/calibration_population.py"


rule calibration_batch:
    """One batch of a stage's candidates, every verdict and margin."""
    input:
        lib("calibration_batch.py"),
        population=f"{SEARCH}/stage_{{stage}}/population.csv",
    output:
        f"{SEARCH}/stage_{{stage}}/batch_{{batch}}.csv",
    log:
        "logs/calibration/stage_{stage}/batch_{batch}.log",
    benchmark:
        "results/benchmarks/calibration/stage_{stage}/batch_{batch}.tsv"
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
        figures=CFG["figures"],
        calibration=CFG["calibration"],
    script:
        "../scripts/calibration_batch.py"


rule calibration_search:
    """Every candidate with every verdict and margin, the compatibility of the claims, the best's departures that
    change no verdict reset (pruning.csv) and the best as a set."""
    input:
        lib("calibration_search.py"),
        batches=calibration_all_batches,
    output:
        candidates="results/calibration/candidates.csv",
        compatibility="results/calibration/compatibility.csv",
        physical="results/calibration/physical.yaml",
        pruning="results/calibration/pruning.csv",
    log:
        "logs/calibration_search.log",
    benchmark:
        "results/benchmarks/calibration_search.tsv"
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
        figures=CFG["figures"],
        calibration=CFG["calibration"],
    script:
        "../scripts/calibration_search.py"


rule calibration_report:
    input:
        lib("calibration_report.py"),
        candidates="results/calibration/candidates.csv",
        compatibility="results/calibration/compatibility.csv",
        pruning="results/calibration/pruning.csv",
    output:
        figure=report("figures/calibration/map.png", category="Calibration"),
        report="CALIBRATION.md",
    log:
        "logs/calibration_report.log",
    script:
        "../scripts/calibration_report.py"


rule calibrate:
    """Build the calibration and say whether it reproduces the committed config/physical.yaml."""
    input:
        generated="results/calibration/physical.yaml",
        report="CALIBRATION.md",
    log:
        "logs/calibrate.log",
    params:
        committed=Path(workflow.basedir) / "config" / "physical.yaml",
    script:
        "../scripts/calibration_check.py"


rule calibration_replay:
    """The search's first generation from its seed, compared with the committed candidates (a quick check)."""
    input:
        lib("calibration_replay.py"),
        committed="config/physical_candidates.csv",
    output:
        "results/calibration/replay/candidates.csv",
    log:
        "logs/calibration_replay.log",
    threads: 2
    params:
        scenario=CFG["scenario"],
        ao=CFG["ao"],
        calibration=CFG["calibration"],
    script:
        "../scripts/calibration_replay.py"
