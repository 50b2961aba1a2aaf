# Positioning errors on the image (reproisar.studies.motion_errors): one job per set images its default run's centre
# target under every error of the sweep; the report's page and figure read the table. Included by the Snakefile
# with every study's rules.
_MOTION_DIR = Path(workflow.current_basedir)


STUDY_SET_TARGETS.append(
    lambda s: [
        f"results/{s}/motion_errors.csv",
        f"results/{s}/motion_tolerances.csv",
        f"{ROOTS[s]['figures']}/motion_errors.png",
        f"{ROOTS[s]['figures']}/motion_errors.pdf",
    ]
)


rule motion_errors:
    """One set's default run imaged with the echoes from the true positions (planned + error) and the image from
    the planned ones, for every error rms, kind, platform and draw of the config's motion_errors."""
    input:
        lib(_MOTION_DIR / "scripts" / "motion_errors.py"),
        files=run_manifest("default"),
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
        run_dir=run_dir("default"),
    script:
        "scripts/motion_errors.py"


rule motion_figure:
    """One set's positioning-error figure: PSLR and width against σ, with and without autofocus."""
    input:
        lib(_MOTION_DIR / "scripts" / "motion_figure.py"),
        table="results/{scenario_set}/motion_errors.csv",
    output:
        png=report(
            update(f"{P['figures']}/motion_errors.png"),
            caption="caption.rst",
            category="Figures ({scenario_set})",
            subcategory="positioning errors",
            labels={"figure": "motion_errors", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/motion_errors.pdf"),
    log:
        "logs/motion_figure/{scenario_set}.log",
    script:
        "scripts/motion_figure.py"
