# What each claim a set does not reproduce would need along the user SNR (reproisar.study.continuation):
# one job per point of the walk of extra_loss_db solves the claims' tables there; one job per set judges them
# (an edited criterion reruns the judging only); REPRODUCTION.md reads the set's table.


rule continuation_point:
    """The claims' tables of one set at one extra loss of the walk."""
    input:
        lib("continuation_point.py"),
    output:
        point=f"{P['continuation']}/point_{{step}}/point.json",
        tables=[f"{P['continuation']}/point_{{step}}/{t}.csv" for t in CLAIM_TABLES],
    log:
        "logs/continuation/{scenario_set}/point_{step}.log",
    benchmark:
        "results/benchmarks/continuation/{scenario_set}/point_{step}.tsv"
    params:
        assumptions=set_params,
        ao=CFG["ao"],
        continuation=CFG["continuation"],
        tables=list(CLAIM_TABLES),
    script:
        "../scripts/continuation_point.py"


rule continuation:
    """One set's walk: every point judged, every verdict and margin."""
    input:
        lib("continuation.py"),
        points=continuation_points,
        tables=continuation_tables,
    output:
        f"{P['continuation']}.csv",
    log:
        "logs/continuation/{scenario_set}.log",
    script:
        "../scripts/continuation.py"
