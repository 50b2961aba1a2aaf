"""Core-seconds to judge one calibration candidate (every claim's runs, tables and verdicts in one process), with
the compiled (P8) shared across the candidate's runs (the library's way) and compiled per run (the old way),
side by side, alternating, on committed candidates (config/physical_candidates.csv).

Usage: python benchmarks/bench_candidate.py [--candidates 0 1 2 3 4 5]

Both ways must give the same verdicts and margins bit for bit (each run starts a new Clarabel solver); the
script says so or exits 1. Candidates outside today's box (a value `Scenario` now refuses) are named and
skipped. Core-seconds are this process's CPU time (time.process_time) around the judge: the interpreter and
imports are not in them.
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
from reproisar.study import calibration as K
from reproisar.study import config as C
from reproisar.study.judge import judge

ROOT = Path(__file__).resolve().parents[1]


def judged(cfg, size: int):
    """(core-s, claims) of one candidate with at most ``size`` compiled problems kept."""
    compiled._CACHE.clear()
    compiled.COMPILED_CACHE_SIZE = size
    t = time.process_time()
    claims, _ = judge(cfg)
    return time.process_time() - t, claims


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--candidates", type=int, nargs="+", default=[0, 1, 2, 3, 4, 5])
    args = ap.parse_args()
    shared_size = compiled.COMPILED_CACHE_SIZE
    cfg = C.load_config(ROOT / "config" / "config.yaml")
    dims = K.dimensions(cfg)
    saved = pd.read_csv(ROOT / "config" / "physical_candidates.csv", keep_default_na=False, na_values=[""])
    print(f"machine: {machine()}; date: {today()}; one process, each candidate judged both ways in turn\n")
    print("| candidate | core-s, compiled per run | core-s, shared | ratio | verdicts and margins |")
    print("|---:|---:|---:|---:|---|")
    old, new, same = [], [], True
    for i in args.candidates:
        row = saved.loc[saved.candidate == i].iloc[0]
        scenario = {**cfg["scenario"], **{d.name: float(row[d.name]) for d in dims}}  # its saved values
        try:
            c = C.validate_config({**C.without_sensitivity(cfg), "scenario": scenario}, f"candidate {i}")
        except C.ConfigError as exc:
            print(f"| {i} | outside today's box: {' '.join(str(exc).split())[:90]} | | | |")
            continue
        t_old, a = judged(c, 0)
        t_new, b = judged(c, shared_size)
        equal = a.verdict.tolist() == b.verdict.tolist() and np.array_equal(
            a.margin.to_numpy(float), b.margin.to_numpy(float), equal_nan=True)
        same &= equal
        old.append(t_old)
        new.append(t_new)
        print(f"| {i} | {t_old:.2f} | {t_new:.2f} | {t_new / t_old:.2f} | {'identical' if equal else 'DIFFER'} |",
              flush=True)
    if old:
        ratios = [n / o for n, o in zip(new, old)]
        print(f"\nmedian core-s per candidate: {statistics.median(old):.2f} compiled per run, "
              f"{statistics.median(new):.2f} shared; median ratio {statistics.median(ratios):.2f} "
              f"({min(ratios):.2f}-{max(ratios):.2f}) over {len(old)} candidates")
    sys.exit(0 if same else 1)


if __name__ == "__main__":
    main()
