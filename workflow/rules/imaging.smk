# Bistatic SAR images of each set's default run and Fig. 4 trajectories: one job per run, then the set's table
# (every run's outputs checked) and its figure.


rule imaging:
    """Form and measure the images of one run's first, middle and last CPI; its rows, images and recording."""
    input:
        lib("imaging_run.py"),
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
        "../scripts/imaging_run.py"


rule imaging_table:
    """Check every imaged run of one set (rows, images, recording read back), then write its imaging table."""
    input:
        lib("imaging_table.py"),
        unpack(imaging_inputs),
    output:
        f"{P['tables']}/imaging.csv",
    log:
        "logs/imaging_table/{scenario_set}.log",
    params:
        run_ids=imaged_runs,
        imaging=CFG["imaging"],
    script:
        "../scripts/imaging_table.py"


rule imaging_figure:
    """The images of one set (the centre target, every run and CPI), drawn from its imaging table."""
    input:
        lib("imaging_figure.py"),
        table=f"{P['tables']}/imaging.csv",
        images=imaging_images,
    output:
        png=report(
            update(f"{P['figures']}/imaging.png"),
            caption="../report/imaging.rst",
            category="Figures ({scenario_set})",
            subcategory="imaging",
            labels={"figure": "imaging", "scenario set": "{scenario_set}", "item": "figure"},
        ),
        pdf=update(f"{P['figures']}/imaging.pdf"),
    log:
        "logs/imaging_figure/{scenario_set}.log",
    params:
        run_ids=imaged_runs,
    script:
        "../scripts/imaging_figure.py"
