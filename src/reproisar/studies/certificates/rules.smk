# How far from optimal the AO can be: at every sweep point of Figs. 5-6 of each scenario set, the AO with
# linearized headings beside the paper's, the closed-form and the convex-relaxation upper bounds, and the
# certified gap (reproisar.studies.certificates). One job per set; report/certificates.md and REPRODUCTION.md
# report the gaps. Included by the Snakefile with every study's rules.
from reproisar.studies.certificates.compute import certified_points

_CERTIFICATES_DIR = Path(workflow.current_basedir)


STUDY_SET_TARGETS.append(lambda s: [ROOTS[s]["certificates"]])


rule certify:
    input:
        lib(_CERTIFICATES_DIR / "scripts" / "certify.py"),
        # the manifests of the sweep points the set certifies (Figs. 5-6)
        runs=lambda w: sweep_manifests(
            w.scenario_set, sorted({rid for _, rid in certified_points(SET_CFG[w.scenario_set])})
        ),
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
        "scripts/certify.py"
