rule claims:
    """Judge every claim of Sec. IV on the tables (a verdict never fails the workflow)."""
    input:
        LIB_CLAIMS,
        tables=expand("results/tables/{table}.csv", table=pipeline.CLAIM_TABLES),
        summaries=sorted({f"{d}/summary.json" for t in pipeline.CLAIM_TABLES for d in TABLE_RUNS[t]}),
    output:
        report("results/claims.csv", caption="../report/claims.rst", category="Claims"),
    log:
        "logs/claims.log",
    benchmark:
        "results/benchmarks/claims.tsv"
    script:
        "../scripts/claims.py"


rule verdicts:
    """The claims about one figure, shown beside it in the HTML report."""
    input:
        LIB,
        claims="results/claims.csv",
    output:
        report(
            "results/claims/{fig}.html",
            caption="../report/verdicts.rst",
            category="Figures",
            subcategory="{fig}",
            labels={"figure": "{fig}", "item": "claims and verdicts"},
        ),
    wildcard_constraints:
        fig="|".join(pipeline.FIGURES),
    log:
        "logs/verdicts/{fig}.log",
    benchmark:
        "results/benchmarks/verdicts/{fig}.tsv"
    script:
        "../scripts/verdicts.py"


rule reproduction:
    """REPRODUCTION.md: figures, verdicts, parameters with provenance, errata and their measured effect."""
    input:
        LIB_REPORT,
        claims="results/claims.csv",
        errata="results/tables/errata_effects.csv",
    output:
        "REPRODUCTION.md",
    log:
        "logs/reproduction.log",
    benchmark:
        "results/benchmarks/reproduction.tsv"
    script:
        "../scripts/reproduction.py"
