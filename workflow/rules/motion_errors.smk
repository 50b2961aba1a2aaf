# Positioning errors on the image (reproisar.study.motion_errors): one job per set images its default run's centre
# target under every error of the sweep; the report's page reads the table.


rule motion_errors:
    """One set's default run imaged with the echoes from the true positions (planned + error) and the image from
    the planned ones, for every error rms, kind, platform and draw of the config's motion_errors."""
    input:
        lib("motion_errors.py"),
        files=[f"{P['runs']}/default/{f}" for f in RUN_FILES],
    output:
        table="results/{scenario_set}/motion_errors.csv",
        tolerances="results/{scenario_set}/motion_tolerances.csv",
    log:
        "logs/motion_errors/{scenario_set}.log",
    benchmark:
        "results/benchmarks/motion_errors/{scenario_set}.tsv"
    params:
        imaging=CFG["imaging"],
        motion=CFG["motion_errors"],
    script:
        "../scripts/motion_errors.py"
