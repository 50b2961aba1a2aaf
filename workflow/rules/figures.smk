rule figures:
    """Draw every figure (PNG and PDF), each from its table only, in one job."""
    input:
        LIB["plotting"],
        tables=expand("results/tables/{table}.csv", table=sorted({f.table for f in FIGURES.values()})),
    output:
        png=[
            report(
                f"figures/{fig}.png",
                caption=CAPTIONS[fig],
                category="Figures",
                subcategory=fig,
                labels={"figure": fig, "item": "figure"},
            )
            for fig in FIGURES
        ],
        pdf=expand("figures/{fig}.pdf", fig=FIGURES),
    log:
        "logs/figures.log",
    benchmark:
        "results/benchmarks/figures.tsv"
    script:
        "../scripts/figures.py"
