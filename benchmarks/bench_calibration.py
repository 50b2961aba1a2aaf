"""What the calibration search costs, read off `snakemake -c2 calibrate`'s files, finished or not (nothing is
rerun here):
the core-seconds per candidate (each candidate's own judging time, one process), per stage, and the jobs'
wall and CPU time from Snakemake's benchmark files, beside the whole search's wall time if given.

Usage: python benchmarks/bench_calibration.py [--wall-s SECONDS] (run from the repository root after
`snakemake -c2 calibrate`; --wall-s: the search's elapsed time as Snakemake printed it)
"""

import argparse
import statistics
from pathlib import Path

import pandas as pd
from _machine import machine, today

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wall-s", type=float, default=None)
    args = ap.parse_args()
    done = ROOT / "results" / "calibration" / "candidates.csv"
    if done.is_file():
        df = pd.read_csv(done, keep_default_na=False, na_values=[""])
    else:  # a search still running or stopped: the batches saved so far
        batches = sorted((ROOT / "results" / "calibration" / "search").glob("stage_*/batch_*.csv"))
        df = pd.concat([pd.read_csv(p, keep_default_na=False, na_values=[""]) for p in batches], ignore_index=True)
        print(f"(search not finished: {len(batches)} batch files so far)")
    jobs = [pd.read_csv(p, sep="\t") for p in sorted((ROOT / "results" / "benchmarks" / "calibration").rglob("*.tsv"))]
    job_s = sum(float(j.s.iloc[0]) for j in jobs)
    cpu_s = sum(float(j.cpu_time.iloc[0]) for j in jobs)
    w = df.wall_s.astype(float)
    print(f"calibration search, {today()}, {machine()}")
    print(f"{len(df)} candidates: judging time per candidate median {w.median():.1f} s, mean {w.mean():.1f} s, "
          f"quartiles {w.quantile(0.25):.1f}..{w.quantile(0.75):.1f} s, max {w.max():.1f} s; sum {w.sum():.0f} s")
    print(f"{len(jobs)} batch jobs: {job_s:.0f} job-seconds, {cpu_s:.0f} CPU-seconds "
          f"({cpu_s / len(df):.1f} CPU-s per candidate, the interpreter and imports included)")
    per_stage = df.groupby("stage", sort=False).wall_s.agg(["count", "median", "sum"])
    print(per_stage.to_string(float_format=lambda x: f"{x:.1f}"))
    if args.wall_s:
        print(f"whole search: {args.wall_s:.0f} s wall on 2 cores = {args.wall_s / 60:.1f} min "
              f"({args.wall_s / len(df) * 2:.1f} core-s per candidate; target: 400 candidates in 15 min on 2 cores "
              f"= 4.5 core-s per candidate)")
    print("median of stage medians:", f"{statistics.median(per_stage['median']):.1f} s")


if __name__ == "__main__":
    main()
