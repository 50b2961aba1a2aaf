for _s in SETS:

    rule:
        """Judge every claim of Sec. IV on one scenario set's tables, with the verdicts beside each figure."""
        name:
            f"claims_{_s}"
        input:
            lib("claims.py"),
            tables=[f"{ROOTS[_s]['tables']}/{t}.csv" for t in CLAIM_TABLES],
            check=ROOTS[_s]["check"],
        output:
            claims=f"results/claims/{_s}.csv",
            verdicts=[
                report(
                    f"{ROOTS[_s]['verdicts']}/{fig}.html",
                    caption="../report/verdicts.rst",
                    category=f"Figures ({_s})",
                    subcategory=fig,
                    labels={"figure": fig, "scenario set": _s, "item": "claims and verdicts"},
                )
                for fig in FIGURES
            ],
        log:
            f"logs/claims_{_s}.log",
        benchmark:
            f"results/benchmarks/claims_{_s}.tsv"
        params:
            scenario_set=_s,
            scenario=SET_CFG[_s]["scenario"],
        script:
            "../scripts/claims.py"


rule claims:
    """Every set's verdicts in one table, with a scenario_set column."""
    input:
        lib("claims_merge.py"),
        sets=expand("results/claims/{s}.csv", s=SETS),
    output:
        report("results/claims.csv", caption="../report/claims.rst", category="Claims"),
    log:
        "logs/claims.log",
    script:
        "../scripts/claims_merge.py"


rule reproduction:
    """REPRODUCTION.md: figures, both sets' verdicts side by side, parameters with provenance, errata."""
    input:
        lib("reproduction.py"),
        claims="results/claims.csv",
        errata="results/tables/errata_effects.csv",
        certificates=[ROOTS[s]["certificates"] for s in SETS],
        derivation=[f"{ROOTS[s]['tables']}/{t}.csv" for s in SETS for t in ("single_haps_drop", "fig9_single_haps")],
    output:
        "REPRODUCTION.md",
    log:
        "logs/reproduction.log",
    benchmark:
        "results/benchmarks/reproduction.tsv"
    params:
        table_dirs={s: ROOTS[s]["tables"] for s in SETS},
        scenario=CFG["scenario"],
        sets={s: SET_CFG[s]["scenario"] for s in SETS},
        findings={s: S.search_findings(CFG, s, workflow.basedir) for s in SETS},
    script:
        "../scripts/reproduction.py"
