"""`snakemake -c2` from clean against the in-process floor, measured side by side in one run.

The floor: every AO run the pipeline makes (all figure runs of every scenario set and the errata runs) and the
certify jobs' solves (the linearized-heading AO and the relaxed bound at each point of Figs. 5-6), solved one after
another in one Python process that has already imported the library -- the least any workflow could
take. The ratio (pipeline wall / floor) is what the DAG costs beyond its solves (interpreter start-up,
imports, files, figures, recordings, DAG building). Prints medians over ``--repeats`` alternating
repeats, the per-rule times of the last pipeline run, the machine and the date.

Usage: python benchmarks/bench_pipeline.py [--repeats 3] [--cores 2]
"""

import argparse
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
from reproisar.study import config as C
from reproisar.study import scenario_sets as S
from reproisar.study.certify import certificate, certified_points

ROOT = Path(__file__).resolve().parents[1]


def floor_s(cfg) -> float:
    t = time.perf_counter()
    opts = C.ao_options(cfg)
    for s in S.set_names(cfg):  # every run of every scenario set
        scfg = S.set_config(cfg, s, ROOT)
        solved = {rid: run_ao(C.scenario_for(scfg, rid), opts) for rid in C.all_run_ids(scfg)}
        for _, rid in certified_points(scfg):  # the certify job's solves: linearized AO and the relaxed bound
            certificate(C.scenario_for(scfg, rid), solved[rid].status, solved[rid].sum_rate_bps, opts)
    for v in cfg["errata_variants"]:
        scn, o = C.errata_options(cfg, v)
        run_ao(scn, o)
    return time.perf_counter() - t


def pipeline_s(cores: int, work: Path) -> float:
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    exe = Path(sys.executable).with_name("snakemake")
    t = time.perf_counter()
    subprocess.run([str(exe), "-s", str(ROOT / "Snakefile"), "--directory", str(work), f"-c{cores}", "--quiet",
                    "rules"], check=True, capture_output=True)
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    cfg = C.load_config(ROOT / "config" / "config.yaml")
    floor_s(cfg)  # warm: imports and caches, as a long-lived process would have them
    work = Path(tempfile.mkdtemp()) / "wf"
    floors, walls = [], []
    for _ in range(args.repeats):
        walls.append(pipeline_s(args.cores, work))
        floors.append(floor_s(cfg))
    f, w = statistics.median(floors), statistics.median(walls)
    print(f"machine: {machine()}; date: {today()}; medians of {args.repeats}, alternating")
    n = sum(len(C.all_run_ids(S.set_config(cfg, s, ROOT))) for s in S.set_names(cfg))
    print(f"in-process floor ({n} figure runs of {len(S.set_names(cfg))} scenario sets + "
          f"{len(cfg['errata_variants'])} errata runs + the certificates): "
          f"{f:.1f} s [{', '.join(f'{x:.1f}' for x in floors)}]")
    print(f"snakemake -c{args.cores} from clean: {w:.1f} s [{', '.join(f'{x:.1f}' for x in walls)}]")
    print(f"ratio: {w / f:.2f}\n")
    rows = []
    for tsv in (work / "results" / "benchmarks").rglob("*.tsv"):
        rule = tsv.parent.name if tsv.parent.name != "benchmarks" else tsv.stem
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
