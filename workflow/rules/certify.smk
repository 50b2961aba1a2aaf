# How far from optimal the AO can be: at every sweep point of Figs. 5-6 of each scenario set, the AO with
# linearized headings beside the paper's, the closed-form and the convex-relaxation upper bounds, and the
# certified gap (reproisar.study.certify). One job per set; REPRODUCTION.md reports the gaps.
for _s in SETS:

    rule:
        name:
            f"certify_{_s}"
        input:
            lib("certify.py"),
            runs=run_files(certify_runs(_s), ROOTS[_s]["runs"]),
        output:
            ROOTS[_s]["certificates"],
        log:
            f"logs/certify_{_s}.log",
        benchmark:
            f"results/benchmarks/certify_{_s}.tsv"
        params:
            roots=ROOTS[_s],
            scenario=SET_CFG[_s]["scenario"],
            figures=SET_CFG[_s]["figures"],
        script:
            "../scripts/certify.py"
