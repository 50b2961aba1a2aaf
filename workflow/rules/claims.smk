rule claims:
    """Judge every claim of Sec. IV on the tables, and write the verdicts shown beside each figure."""
    input:
        LIB["claims"],
        tables=expand("results/tables/{table}.csv", table=CLAIM_TABLES),
        check="results/check.txt",
    output:
        claims=report("results/claims.csv", caption="../report/claims.rst", category="Claims"),
        verdicts=[
            report(
                f"results/claims/{fig}.html",
                caption="../report/verdicts.rst",
                category="Figures",
                subcategory=fig,
                labels={"figure": fig, "item": "claims and verdicts"},
            )
            for fig in FIGURES
        ],
    params:
        scenario=CFG["scenario"],
    log:
        "logs/claims.log",
    benchmark:
        "results/benchmarks/claims.tsv"
    script:
        "../scripts/claims.py"


rule reproduction:
    """REPRODUCTION.md: figures, verdicts, parameters with provenance, errata and their measured effect."""
    input:
        LIB["report"],
        claims="results/claims.csv",
        errata="results/tables/errata_effects.csv",
    output:
        "REPRODUCTION.md",
    params:
        scenario=CFG["scenario"],
    log:
        "logs/reproduction.log",
    benchmark:
        "results/benchmarks/reproduction.tsv"
    script:
        "../scripts/reproduction.py"
