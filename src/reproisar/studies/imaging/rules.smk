# Bistatic SAR images of each set's default run and Fig. 4 trajectories (reproisar.studies.imaging): one job per
# run, then the set's table (every run's outputs checked) and its figure. Included by the Snakefile with every
# study's rules.
from reproisar.studies.imaging.guard import run_files as _imaging_files

_IMAGING_DIR = Path(workflow.current_basedir)
#: scenario set -> the runs whose bistatic SAR images are formed (the default run and Fig. 4's)
IMAGED = {s: C.imaged_run_ids(SET_CFG[s]) for s in SETS}
#: one set's imaged runs' rows, images and imaging recordings (the table's inputs)
_imaging_inputs = lambda wildcards: dict(
    zip(
        ("tables", "images", "recordings"),
        map(list, zip(*(_imaging_files(ROOTS[wildcards.scenario_set], r) for r in IMAGED[wildcards.scenario_set]))),
    )
)


STUDY_SET_TARGETS.append(
    lambda s: [f"{ROOTS[s]['tables']}/imaging.csv"]
    + expand(f"{ROOTS[s]['figures']}/imaging.{{ext}}", ext=("png", "pdf"))
    # every imaged run's files, which the guard checks, are targets, so that a deleted or invalidated one is rebuilt
    # (Snakemake does not rebuild a missing intermediate file while what was built from it is up to date)
    + [f for r in IMAGED[s] for f in _imaging_files(ROOTS[s], r)]
)


rule imaging:
    """Form and measure the images of one run's first, middle and last CPI; its rows, images and recording."""
    input:
        lib(_IMAGING_DIR / "scripts" / "imaging_run.py"),
        files=run_manifest(None),
    output:
        table=f"{P['imaging']}/{{run_id}}.csv",
        images=f"{P['imaging']}/{{run_id}}.npz",
        recording=f"{P['recordings']}/imaging/{{run_id}}.rrd",
    log:
        "logs/imaging/{scenario_set}/{run_id}.log",
    benchmark:
        "results/benchmarks/imaging/{scenario_set}/{run_id}.tsv"
    params:
        imaging=CFG["imaging"],
        run_dir=run_dir(None),
    script:
        "scripts/imaging_run.py"


rule imaging_table:
    """Check every imaged run of one set (rows, images, recording read back), then write its imaging table."""
    input:
        lib(_IMAGING_DIR / "scripts" / "imaging_table.py"),
        unpack(_imaging_inputs),
    output:
        f"{P['tables']}/imaging.csv",
    log:
        "logs/imaging_table/{scenario_set}.log",
    params:
        run_ids=lambda wildcards: IMAGED[wildcards.scenario_set],
        imaging=CFG["imaging"],
    script:
        "scripts/imaging_table.py"


rule imaging_figure:
    """The images of one set (the centre target, every run and CPI), drawn from its imaging table."""
    input:
        lib(_IMAGING_DIR / "scripts" / "imaging_figure.py"),
        table=f"{P['tables']}/imaging.csv",
        images=lambda wildcards: _imaging_inputs(wildcards)["images"],
    output:
        png=report(
            update(f"{P['figures']}/imaging.png"),
            caption="caption.rst",
            category="Figures ({scenario_set})",
            subcategory="imaging",
            labels={"figure": "imaging", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/imaging.pdf"),
    log:
        "logs/imaging_figure/{scenario_set}.log",
    params:
        run_ids=lambda wildcards: IMAGED[wildcards.scenario_set],
    script:
        "scripts/imaging_figure.py"
