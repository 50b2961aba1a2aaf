# Whether each set's verdicts rest on the AO's start (reproisar.study.start_control): one job per set judges every
# claim from two other starts; the report's page reads the table.


rule start_control:
    """One set's claims judged again with the AO started from the start heuristic's heading turned by 120° and
    240°, against the set's verdicts."""
    input:
        lib("start_control.py"),
        claims=P["claims"],
    output:
        "results/{scenario_set}/start_control.csv",
    log:
        "logs/start_control/{scenario_set}.log",
    benchmark:
        "results/benchmarks/start_control/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures", "ao"),
    script:
        "../scripts/start_control.py"
