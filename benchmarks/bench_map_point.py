"""Core-seconds to judge one claim-map point (every claim's runs, tables and verdicts in one process), with the
compiled (P8) shared across the point's runs (the library's way) and compiled per run, side by side,
alternating, on points of the committed map (config/map_points.csv, its design's first points by default).

Usage: python benchmarks/bench_map_point.py [--points 0 1 2 3 4 5]

Both ways must give the same verdicts and margins bit for bit (each run starts a new Clarabel solver), and the
same as the record; the script says so or exits 1. Core-seconds are this process's CPU time
(time.process_time) around the judge: the interpreter and imports are not in them. Run it with
OMP_NUM_THREADS=1, as Snakemake's jobs run (BLAS threads would otherwise add CPU time).
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
from _machine import machine, today

from reproisar.solve import compiled
from reproisar.study import config as C
from reproisar.study import maps as M
from reproisar.study.judge import judge_scenario

ROOT = Path(__file__).resolve().parents[1]


def judged(cfg, size: int):
    """(core-s, claims) of one map point with at most ``size`` compiled problems kept."""
    compiled.clear()
    compiled.COMPILED_CACHE_SIZE = size
    t = time.process_time()
    claims, _ = judge_scenario(cfg)
    return time.process_time() - t, claims


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, nargs="+", default=[0, 1, 2, 3, 4, 5])
    args = ap.parse_args()
    shared_size = compiled.COMPILED_CACHE_SIZE
    cfg = C.validate_config(C.load_config(ROOT / "config" / "config.yaml"))
    record = pd.read_csv(ROOT / "config" / "map_points.csv").set_index("point")
    print(f"machine: {machine()}; date: {today()}; one process, each point judged both ways in turn\n")
    print("| map point | core-s, compiled per run | core-s, shared | ratio | verdicts and margins |")
    print("|---:|---:|---:|---:|---|")
    old, new, same = [], [], True
    for i in args.points:
        u = record.loc[i, [f"u_{n}" for n in M.NAMES]].to_numpy(float)
        c = C.validate_config({**C.without_sensitivity(cfg), "scenario": {**cfg["scenario"],
                                                                         **M.point_overrides(cfg, u)}})
        t_old, a = judged(c, 0)
        t_new, b = judged(c, shared_size)
        saved = [record.loc[i].get(f"verdict_{cid}") for cid in b.claim_id]
        equal = a.verdict.tolist() == b.verdict.tolist() == saved and np.array_equal(
            a.margin.to_numpy(float), b.margin.to_numpy(float), equal_nan=True)
        same &= equal
        old.append(t_old)
        new.append(t_new)
        print(f"| {i} | {t_old:.2f} | {t_new:.2f} | {t_new / t_old:.2f} | {'identical' if equal else 'DIFFER'} |",
              flush=True)
    ratios = [n / o for n, o in zip(new, old)]
    print(f"\nmedian core-s per map point: {statistics.median(old):.2f} compiled per run, "
          f"{statistics.median(new):.2f} shared; median ratio {statistics.median(ratios):.2f} "
          f"({min(ratios):.2f}-{max(ratios):.2f}) over {len(old)} points")
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
