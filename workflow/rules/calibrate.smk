# The calibration search (not part of the default target): snakemake -c2 calibrate
# Every candidate is judged in one process; the criteria (reproisar.study.criteria) were fixed before it ran.
# snakemake -c2 calibration_replay: the search's first generation again, against the committed candidates.


rule calibration_search:
    """The seeded search over the assumptions: every candidate with every verdict and margin."""
    input:
        lib("calibration_search.py"),
    output:
        candidates="results/calibration/candidates.csv",
        compatibility="results/calibration/compatibility.csv",
        physical="results/calibration/physical.yaml",
    log:
        "logs/calibration_search.log",
    benchmark:
        "results/benchmarks/calibration_search.tsv"
    threads: 2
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
