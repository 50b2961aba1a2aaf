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
        cfg=set_job_config("scenario", "figures"),
    script:
        "../scripts/claims.py"


rule claims:
    """Every set's verdicts in one table, with a scenario_set column and each claim's class over the start
    ensemble."""
    input:
        lib("claims_merge.py"),
        sets=[ROOTS[s]["claims"] for s in SETS],
        ensembles=[ROOTS[s]["ensemble"] for s in SETS],
    output:
        report("results/claims.csv", caption="../report/claims.rst", category="Claims"),
    log:
        "logs/claims.log",
    script:
        "../scripts/claims_merge.py"


rule future_work:
    """The paper's future-work sentences judged on one set's study tables (positioning errors, fading, the fade
    margin): results/<set>/future_work.csv."""
    input:
        lib("future_work.py"),
        tables=lambda w: list(future_work_tables("default", w.scenario_set).values()),
    output:
        "results/{scenario_set}/future_work.csv",
    log:
        "logs/future_work/{scenario_set}.log",
    params:
        tables=lambda w: future_work_tables("default", w.scenario_set),
        claim_ids=FUTURE_WORK_CLAIMS["default"],
    script:
        "../scripts/future_work.py"


rule future_work_channel:
    """The paper's future-work sentences on rain judged on one set's rain table (the optional extra)."""
    input:
        lib("future_work.py"),
        tables=lambda w: list(future_work_tables("channel", w.scenario_set).values()),
    output:
        "results/{scenario_set}/future_work_channel.csv",
    log:
        "logs/future_work_channel/{scenario_set}.log",
    params:
        tables=lambda w: future_work_tables("channel", w.scenario_set),
        claim_ids=FUTURE_WORK_CLAIMS["channel"],
    script:
        "../scripts/future_work.py"


rule report_page:
    """One page of the report, from its template and its study's tables: a study page (report/<page>.md) or a
    part of REPRODUCTION.md (results/report/<page>.md)."""
    input:
        unpack(page_inputs),
    output:
        update("{folder}/{page}.md"),
    log:
        "logs/report/{folder}/{page}.log",
    benchmark:
        "results/benchmarks/report/{folder}/{page}.tsv"
    wildcard_constraints:
        folder="report|results/report",
        page="|".join(RENDERED_PAGES),
    params:
        page=page_params,
    script:
        "../scripts/report_page.py"


rule reproduction:
    """REPRODUCTION.md: the summary and the figure-by-figure pages, concatenated (nothing rendered here)."""
    input:
        lib("reproduction.py"),
        parts=REPORT_PARTS,
        pages=[f"report/{p}.md" for p in STUDY_PAGES],
    output:
        update("REPRODUCTION.md"),
    log:
        "logs/reproduction.log",
    benchmark:
        "results/benchmarks/reproduction.tsv"
    script:
        "../scripts/reproduction.py"
