# Beyond the paper: how good is the AO's answer, and how much do the conclusions depend on the
# assumptions. Not part of the default target: `snakemake -c2 beyond`, or one of its parts:
#   upper bound:     part of the default target (results/link_budget/tables/fig5_*.csv, fig6_*.csv, Figs. 5-6)
#   multi-start:     snakemake -c2 figures/beyond/multistart.png
#   second solver:   snakemake -c2 results/beyond/crosscheck.csv
#   sensitivity:     snakemake -c2 figures/beyond/sensitivity.png
#   long apertures:  snakemake -c2 figures/beyond/long_apertures.png
# Every setting (grid, slots, cross-check size, sensitivity ranges) is in config/config.yaml, "beyond".
# The study's folder is reproisar.studies.beyond; the Snakefile includes this file with every study's rules.
import re

from reproisar.studies.beyond import FIGURES as BEYOND_FIGURES

_BEYOND_DIR = Path(workflow.current_basedir)

MULTISTART_IDS = C.grid_run_ids(CFG, CFG["beyond"]["multistart_grid"])
SENSITIVITY_PARAMS = list(CFG["beyond"]["sensitivity"])
LB = ROOTS[S.LINK_BUDGET]


rule multistart_point:
    """The AO from several starts at one sweep point of the link-budget set."""
    input:
        lib(_BEYOND_DIR / "scripts" / "multistart_point.py"),
    output:
        starts="results/beyond/multistart/{run_id}.csv",
        trajectories="results/beyond/multistart/{run_id}_trajectories.csv",
    log:
        "logs/multistart/{run_id}.log",
    benchmark:
        "results/benchmarks/multistart/{run_id}.tsv"
    wildcard_constraints:
        run_id="|".join(map(re.escape, MULTISTART_IDS)),
    params:
        cfg=job_config("scenario", "figures", "ao"),
    script:
        "scripts/multistart_point.py"


rule multistart_table:
    input:
        lib(_BEYOND_DIR / "scripts" / "multistart_table.py"),
        points=expand("results/beyond/multistart/{run_id}.csv", run_id=MULTISTART_IDS),
        runs=sweep_manifests(S.LINK_BUDGET, MULTISTART_IDS),
    output:
        "results/beyond/multistart.csv",
    log:
        "logs/multistart_table.log",
    benchmark:
        "results/benchmarks/multistart_table.tsv"
    params:
        run_dirs=[f"{LB['runs']}/{r}" for r in MULTISTART_IDS],
    script:
        "scripts/multistart_table.py"


rule crosscheck:
    """(P3) by SLSQP from the AO's answer and from its start, on a short aperture."""
    input:
        lib(_BEYOND_DIR / "scripts" / "crosscheck.py"),
    output:
        "results/beyond/crosscheck.csv",
    log:
        "logs/crosscheck.log",
    benchmark:
        "results/benchmarks/crosscheck.tsv"
    params:
        cfg=job_config("scenario", "ao", beyond={"crosscheck_duration_s": CFG["beyond"]["crosscheck_duration_s"]}),
    script:
        "scripts/crosscheck.py"


rule long_apertures:
    """AO time vs N; runs alone (all cores reserved) so that the timings are not shared."""
    input:
        lib(_BEYOND_DIR / "scripts" / "long_apertures.py"),
    output:
        "results/beyond/long_apertures.csv",
    log:
        "logs/long_apertures.log",
    benchmark:
        "results/benchmarks/long_apertures.tsv"
    threads: 128  # more than any machine: Snakemake lowers it to the cores given, so this job runs alone
    params:
        cfg=job_config("scenario", "ao", beyond={"long_aperture_slots_s": CFG["beyond"]["long_aperture_slots_s"]}),
    script:
        "scripts/long_apertures.py"


rule sensitivity_parameter:
    """Every claim with one assumed parameter changed, for each of its values (runs, tables and claims in
    one process, no run files)."""
    input:
        lib(_BEYOND_DIR / "scripts" / "sensitivity_point.py"),
    output:
        "results/beyond/sensitivity/{parameter}.csv",
    log:
        "logs/sensitivity/{parameter}.log",
    benchmark:
        "results/benchmarks/sensitivity/{parameter}.tsv"
    wildcard_constraints:
        parameter="|".join(SENSITIVITY_PARAMS),
    params:
        # the grids too: every claim is judged at each value, so a grid edit reruns it
        cfg=lambda wc: job_config(
            "scenario",
            "figures",
            "ao",
            beyond={"sensitivity": {wc.parameter: CFG["beyond"]["sensitivity"][wc.parameter]}},
        ),
    script:
        "scripts/sensitivity_point.py"


rule sensitivity_table:
    input:
        lib(_BEYOND_DIR / "scripts" / "sensitivity_table.py"),
        points=expand("results/beyond/sensitivity/{parameter}.csv", parameter=SENSITIVITY_PARAMS),
        default=LB["claims"],
    output:
        "results/beyond/sensitivity.csv",
    log:
        "logs/sensitivity_table.log",
    benchmark:
        "results/benchmarks/sensitivity_table.tsv"
    params:
        cfg=job_config(beyond={"sensitivity": CFG["beyond"]["sensitivity"]}),
    script:
        "scripts/sensitivity_table.py"


rule beyond_figures:
    input:
        lib(_BEYOND_DIR / "scripts" / "figures.py"),
        multistart="results/beyond/multistart.csv",
        trajectories="results/beyond/multistart/default_trajectories.csv",
        long_apertures="results/beyond/long_apertures.csv",
        sensitivity="results/beyond/sensitivity.csv",
        points=expand("results/beyond/sensitivity/{parameter}.csv", parameter=SENSITIVITY_PARAMS),
        default=LB["claims"],
    output:
        **{k: report(update(f), category="Beyond the paper") for k, f in BEYOND_FIGURES.items()},
    log:
        "logs/beyond_figures.log",
    benchmark:
        "results/benchmarks/beyond_figures.tsv"
    params:
        cfg=job_config("scenario"),
    script:
        "scripts/figures.py"


rule beyond_report:
    input:
        lib(_BEYOND_DIR / "scripts" / "page.py"),
        template=template("beyond.md.j2"),
        bounds=f"{LB['tables']}/fig5_sum_rate_vs_T.csv",
        multistart="results/beyond/multistart.csv",
        crosscheck="results/beyond/crosscheck.csv",
        long="results/beyond/long_apertures.csv",
        sensitivity="results/beyond/sensitivity.csv",
        figures=list(BEYOND_FIGURES.values()),
    output:
        update("BEYOND.md"),
    log:
        "logs/beyond_report.log",
    benchmark:
        "results/benchmarks/beyond_report.tsv"
    script:
        "scripts/page.py"


rule beyond:
    input:
        "BEYOND.md",
