rule verdicts:
    """Judge every claim of Sec. IV on one scenario set's tables, with the verdicts beside each figure."""
    input:
        lib("claims.py"),
        tables=[f"{P['tables']}/{t}.csv" for t in CLAIM_TABLES],
        check=P["check"],
    output:
        claims=P["claims"],
        verdicts=[
            report(
                f"{P['verdicts']}/{fig}.html",
                caption="../report/verdicts.rst",
                category="Figures ({scenario_set})",
                subcategory=fig,
                labels={"figure": fig, "scenario set": "{scenario_set}", "item": "claims and verdicts"},
            )
            for fig in FIGURES
        ],
    log:
        "logs/verdicts/{scenario_set}.log",
    benchmark:
        "results/benchmarks/verdicts/{scenario_set}.tsv"
    params:
        assumptions=set_params,
    script:
        "../scripts/claims.py"


rule claims:
    """Every set's verdicts in one table, with a scenario_set column."""
    input:
        lib("claims_merge.py"),
        sets=[ROOTS[s]["claims"] for s in SETS],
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
        errata="results/errata/errata_effects.csv",
        certificates=[ROOTS[s]["certificates"] for s in SETS],
        drop="results/single_haps_drop.csv",
        fig9=[f"{ROOTS[s]['tables']}/{t}.csv" for s in SETS for t in ("fig9_single_haps", "consistency", "imaging")],
        thresholds=[f"{ROOTS[s]['thresholds']}.csv" for s in SETS],
        map_section=MAP_SECTION,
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
    script:
        "../scripts/reproduction.py"
