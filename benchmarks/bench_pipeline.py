"""Per-rule times of the last `snakemake -c2` run, from the rules' `benchmark:` files.

Usage: rm -rf results recordings logs .snakemake && time snakemake -c2 && python benchmarks/bench_pipeline.py
"""

from pathlib import Path

import pandas as pd
from _machine import machine, today

rows = []
ROOT = Path(__file__).resolve().parents[1]
for tsv in (ROOT / "results" / "benchmarks").rglob("*.tsv"):
    rule = tsv.parent.name if tsv.parent.name != "benchmarks" else tsv.stem  # check_runs.tsv sits at the top
    b = pd.read_csv(tsv, sep="\t")
    rows.append({"rule": rule, "s": float(b["s"].iloc[0]), "max_rss_mb": float(b["max_rss"].iloc[0])})
df = pd.DataFrame(rows)
print(f"machine: {machine()}; date: {today()}\n")
print("| rule | jobs | median per job [s] | max per job [s] | sum [s] | max RSS [MB] |")
print("|---|---:|---:|---:|---:|---:|")
for rule, g in df.groupby("rule"):
    print(f"| {rule} | {len(g)} | {g.s.median():.2f} | {g.s.max():.2f} | {g.s.sum():.1f} | {g.max_rss_mb.max():.0f} |")
