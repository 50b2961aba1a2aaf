for _s in SETS:

    rule:
        """Draw every figure of one scenario set (PNG and PDF), each from its table only, in one job."""
        name:
            f"figures_{_s}"
        input:
            lib("figures.py"),
            tables=[f"{ROOTS[_s]['tables']}/{t}.csv" for t in sorted({f.table for f in FIGURES.values()})],
        output:
            png=[
                report(
                    f"{ROOTS[_s]['figures']}/{fig}.png",
                    caption=CAPTIONS[fig],
                    category=f"Figures ({_s})",
                    subcategory=fig,
                    labels={"figure": fig, "scenario set": _s, "item": "figure"},
                )
                for fig in FIGURES
            ],
            pdf=[f"{ROOTS[_s]['figures']}/{fig}.pdf" for fig in FIGURES],
        log:
            f"logs/figures_{_s}.log",
        benchmark:
            f"results/benchmarks/figures_{_s}.tsv"
        script:
            "../scripts/figures.py"
