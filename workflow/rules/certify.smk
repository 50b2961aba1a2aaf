# How far from optimal the AO can be: at every sweep point of Figs. 5-6 of each scenario set, the AO with
# linearized headings beside the paper's, the closed-form and the convex-relaxation upper bounds, and the
# certified gap (reproisar.study.certify). One job per set; REPRODUCTION.md reports the gaps.


rule certify:
    input:
        lib("certify.py"),
        runs=certify_inputs,
    output:
        P["certificates"],
    log:
        "logs/certify/{scenario_set}.log",
    benchmark:
        "results/benchmarks/certify/{scenario_set}.tsv"
    params:
        cfg=set_job_config("scenario", "figures", "ao"),
        run_root=lambda w: ROOTS[w.scenario_set]["runs"],
    script:
        "../scripts/certify.py"
