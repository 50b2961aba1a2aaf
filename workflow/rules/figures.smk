rule figure:
    """Draw one figure (PNG and PDF) from its table only."""
    input:
        LIB["plotting"],
        table=lambda wc: f"results/tables/{FIGURES[wc.fig].table}.csv",
    output:
        png=report(
            "figures/{fig}.png",
            caption="../report/figure.rst",
            category="Figures",
            subcategory="{fig}",
            labels={"figure": "{fig}", "item": "figure"},
        ),
        pdf="figures/{fig}.pdf",
    params:
        label=lambda wc: FIGURES[wc.fig].label,
        caption=lambda wc: FIGURES[wc.fig].caption,
    wildcard_constraints:
        fig="|".join(FIGURES),
    log:
        "logs/figure/{fig}.log",
    benchmark:
        "results/benchmarks/figure/{fig}.tsv"
    script:
        "../scripts/figure.py"
