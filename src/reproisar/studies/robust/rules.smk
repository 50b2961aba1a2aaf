# A trajectory robust to the UAV's positioning error (reproisar.studies.robust): one job per set solves the default
# scenario again for every ball radius of the config's robust section and images the most robust design; the
# report's page and figure read the tables. Included by the Snakefile with every study's rules.
_ROBUST_DIR = Path(workflow.current_basedir)


STUDY_SET_TARGETS.append(
    lambda s: [
        f"results/{s}/robust.csv",
        f"results/{s}/robust_motion_errors.csv",
        f"results/{s}/robust_motion_tolerances.csv",
        f"{ROOTS[s]['recordings']}/robust.rrd",
        f"{ROOTS[s]['figures']}/robust.png",
        f"{ROOTS[s]['figures']}/robust.pdf",
    ]
)


rule robust:
    """One set's robust designs: C4-C6 for every UAV position within each ball of the default run's plan, verified
    on the exact worst case and at sampled positions, certified, and the most robust one imaged."""
    input:
        lib(_ROBUST_DIR / "scripts" / "robust.py"),
        files=run_manifest("default"),
    output:
        table="results/{scenario_set}/robust.csv",
        image="results/{scenario_set}/robust_motion_errors.csv",
        image_tolerances="results/{scenario_set}/robust_motion_tolerances.csv",
        recording=f"{P['recordings']}/robust.rrd",
    log:
        "logs/robust/{scenario_set}.log",
    benchmark:
        "results/benchmarks/robust/{scenario_set}.tsv"
    params:
        cfg=set_job_config("ao", "robust", "motion_errors", "imaging"),
        run_dir=run_dir("default"),
    script:
        "scripts/robust.py"


rule robust_figure:
    """One set's robust-trajectory figure: the price against the ball radius and the worst margin over the ball."""
    input:
        lib(_ROBUST_DIR / "scripts" / "robust_figure.py"),
        table="results/{scenario_set}/robust.csv",
    output:
        png=report(
            update(f"{P['figures']}/robust.png"),
            caption="caption.rst",
            category="Figures ({scenario_set})",
            subcategory="robust trajectory",
            labels={"figure": "robust", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/robust.pdf"),
    log:
        "logs/robust_figure/{scenario_set}.log",
    script:
        "scripts/robust_figure.py"
