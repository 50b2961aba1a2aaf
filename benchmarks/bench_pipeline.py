"""`snakemake -c2` from clean against the in-process floor, measured side by side in one run.

The floor: every solve the pipeline makes, one after another in one Python process that has already imported the
library -- the least any workflow could take: every AO run of every scenario set (with the per-run extras the run
jobs add) and the errata runs, the certify jobs' solves (the linearized-heading AO and the relaxed bound at each
point of Figs. 5-6), the images of every imaged run and of the default run under positioning errors, the claims
judged on the tables built from those runs, and each set's thresholds (their bisections) and start ensemble (every
claim's runs from every other start, classified). The
ratio (pipeline wall / floor) is what the DAG costs beyond its work (interpreter start-up, imports, files, figures,
recordings, report pages, DAG building). Prints medians over ``--repeats`` alternating repeats, the per-rule times
of the last pipeline run, the machine and the date.

Usage: python benchmarks/bench_pipeline.py [--repeats 3] [--cores 2]
"""

import argparse
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
from _machine import machine, today

from reproisar.solve.ao import run_ao
from reproisar.studies.certificates.compute import certificate, certified_points
from reproisar.studies.imaging.compute import image_run
from reproisar.studies.imaging.settings import ImagingSettings
from reproisar.studies.motion_errors.compute import degradation
from reproisar.studies.motion_errors.settings import MotionSettings
from reproisar.studies.thresholds import compute as T
from reproisar.studies.thresholds.job import cached_judge
from reproisar.study import config as C
from reproisar.study import scenario_sets as S
from reproisar.study import start_ensemble as ensemble
from reproisar.study.claims import CLAIM_TABLES, evaluate
from reproisar.study.solving import solve_runs
from reproisar.study.start_settings import at_start, ensemble_settings
from reproisar.study.tables import build_tables

ROOT = Path(__file__).resolve().parents[1]


def floor_s(cfg) -> tuple[float, float]:
    """(wall [s], CPU [s]) of every solve the pipeline makes, one after another in this process."""
    t, c = time.perf_counter(), time.process_time()
    opts, settings = C.ao_options(cfg), ImagingSettings.from_mapping(cfg["imaging"])
    for s in S.set_names(cfg):  # every scenario set
        scfg = S.set_config(cfg, s, ROOT)
        records = solve_runs(scfg, C.all_run_ids(scfg))  # the run jobs' solves, with their extras
        for _, rid in certified_points(scfg):  # the certify job's solves: linearized AO and the relaxed bound
            summary = records[rid].summary
            certificate(C.scenario_for(scfg, rid), summary["status"], summary["sum_rate_bps"], opts)
        for rid in C.imaged_run_ids(scfg):  # the imaging jobs
            image_run(C.scenario_for(scfg, rid), records[rid].slots, settings)
        degradation(C.scenario_for(scfg, "default"), records["default"].slots, "default",  # the motion_errors job
                    MotionSettings.from_mapping(cfg["motion_errors"]), settings)
        claims = evaluate(build_tables(C.base_scenario(scfg), scfg, records, CLAIM_TABLES))  # the verdicts
        T.thresholds(scfg, dict(zip(claims.claim_id, claims.verdict)), cached_judge())  # the thresholds job
        ens = ensemble_settings(scfg)  # the start ensemble: its runs jobs and its classification
        ids = ensemble.claim_run_ids(scfg)
        ensemble.ensemble_classes(scfg, {ens.documented: {r: records[r] for r in ids},
                                  **{st.name: solve_runs(at_start(scfg, st), ids) for st in ens.others}})
    for v in cfg["errata_variants"]:
        scn, o = C.errata_options(cfg, v)
        run_ao(scn, o)
    return time.perf_counter() - t, time.process_time() - c


def warm(cfg) -> None:
    """Imports and compiled problems, as a long-lived process would have them: one default run."""
    run_ao(C.scenario_for(cfg, "default"), C.ao_options(cfg))


def pipeline_s(cores: int, work: Path) -> tuple[float, float]:
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    exe = Path(sys.executable).with_name("snakemake")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    (work / "config").mkdir()
    for f in ("map_points.csv", "map_points.csv.sha256"):  # the committed record the default target reads
        shutil.copy(ROOT / "config" / f, work / "config" / f)
    out = subprocess.run([str(exe), "-s", str(ROOT / "Snakefile"), "--directory", str(work), f"-c{cores}", "--quiet",
                          "rules"], capture_output=True, text=True)
    if out.returncode:
        sys.exit(f"snakemake failed ({out.returncode}):\n{(out.stdout + out.stderr)[-3000:]}")
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    cfg = C.load_config(ROOT / "config" / "config.yaml")
    warm(cfg)
    work = Path(tempfile.mkdtemp()) / "wf"
    floors, pipes = [], []
    for _ in range(args.repeats):
        pipes.append(pipeline_s(args.cores, work))
        floors.append(floor_s(cfg))
    f, fc = (statistics.median(x) for x in zip(*floors))
    w, wc = (statistics.median(x) for x in zip(*pipes))
    print(f"machine: {machine()}; date: {today()}; medians of {args.repeats}, alternating")
    n = sum(len(C.all_run_ids(S.set_config(cfg, s, ROOT))) for s in S.set_names(cfg))
    print(f"in-process floor ({n} figure runs of {len(S.set_names(cfg))} scenario sets + "
          f"{len(cfg['errata_variants'])} errata runs + the certificates, images, thresholds and start ensemble), one "
          f"process in series: {f:.1f} s wall, {fc:.1f} CPU-s [{', '.join(f'{x:.1f}' for x, _ in floors)}]")
    print(f"snakemake -c{args.cores} from clean: {w:.1f} s wall, {wc:.1f} CPU-s with every job "
          f"[{', '.join(f'{x:.1f}' for x, _ in pipes)}]")
    print(f"ratio, wall (the DAG on {args.cores} cores against one process): {w / f:.2f}; ratio, CPU (what the DAG "
          f"costs beyond its work): {wc / fc:.2f}\n")
    rows = []
    for tsv in (work / "results" / "benchmarks").rglob("*.tsv"):
        rel = tsv.relative_to(work / "results" / "benchmarks")
        rule = rel.parts[0] if len(rel.parts) > 1 else rel.stem  # ao_runs/<set>/<sweep>.tsv: rule ao_runs
        b = pd.read_csv(tsv, sep="\t")
        rows.append({"rule": rule, "s": float(b["s"].iloc[0]), "max_rss_mb": float(b["max_rss"].iloc[0])})
    df = pd.DataFrame(rows)
    print("| rule | jobs | median per job [s] | max per job [s] | sum [s] | max RSS [MB] |")
    print("|---|---:|---:|---:|---:|---:|")
    for rule, g in df.groupby("rule"):
        print(f"| {rule} | {len(g)} | {g.s.median():.2f} | {g.s.max():.2f} | {g.s.sum():.1f} | "
              f"{g.max_rss_mb.max():.0f} |")


if __name__ == "__main__":
    main()
