rule figures:
    """Draw every figure of one scenario set (PNG and PDF), each from its table only, in one job. Committed
    outputs are update(): Snakemake keeps them while the job runs and restores them if it fails."""
    input:
        lib("figures.py"),
        tables=[f"{P['tables']}/{t}.csv" for t in sorted({f.table for f in FIGURES.values()})],
    output:
        png=[
            report(
                update(f"{P['figures']}/{fig}.png"),
                caption=CAPTIONS[fig],
                category="Figures ({scenario_set})",
                subcategory=fig,
                labels={"figure": fig, "scenario set": "{scenario_set}", "item": "figure"},
            )
            for fig in FIGURES
        ],
        pdf=[update(f"{P['figures']}/{fig}.pdf") for fig in FIGURES],
    log:
        "logs/figures/{scenario_set}.log",
    benchmark:
        "results/benchmarks/figures/{scenario_set}.tsv"
    script:
        "../scripts/figures.py"
