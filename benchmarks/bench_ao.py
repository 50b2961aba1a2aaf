"""Algorithm 1 wall time, iterations and the cvxpy-compile / Clarabel-solve split versus N.

Usage: python benchmarks/bench_ao.py [--repeats 3]
N = 60, 240, 1200, 2400 slots: T = 30 s with δ = 0.5, 0.125, 0.025, 0.0125 s
(everything else is the default scenario). Prints a markdown table and the
fitted exponent of AO time ~ N^k between N = 60 and 2400.
"""

import argparse
import time

import numpy as np
from _machine import machine, today

from reproisar.core.scenario import Scenario
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.solve.trajectory import TrajectoryProblem


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    print(f"machine: {machine()}; date: {today()}; medians of {args.repeats} runs "
          f"(DPP fast path up to N = {TrajectoryProblem.DPP_MAX_SLOTS})\n")
    print("| N | AO wall [s] | iterations | P8 solves | compile total [s] | compile share | "
          "Clarabel per solve [s] | status | sum rate [Mbit/s] |")
    print("|---:|---:|---:|---:|---:|---:|---:|---|---:|")
    ns, walls = [], []
    for slot in (0.5, 0.125, 0.025, 0.0125):
        scn = Scenario(slot_s=slot)
        runs = []
        for _ in range(args.repeats):
            t = time.perf_counter()
            r = run_ao(scn, AOOptions())
            runs.append((time.perf_counter() - t, r))
        wall = float(np.median([w for w, _ in runs]))
        r = runs[len(runs) // 2][1]
        comp = float(np.median([x.compile_s for _, x in runs]))
        per_solve = float(np.median([h.solve_s for h in r.history]))
        print(f"| {scn.n_slots} | {wall:.3f} | {r.iterations} | {len(r.history)} | {comp:.3f} | "
              f"{comp / wall:.0%} | {per_solve:.4f} | {r.status} | {r.sum_rate_bps / 1e6:.4f} |")
        ns.append(scn.n_slots)
        walls.append(wall)
    k = np.polyfit(np.log(ns), np.log(walls), 1)[0]
    print(f"\nfitted exponent of AO wall time ~ N^k over N = {ns[0]}..{ns[-1]}: k = {k:.2f}")


if __name__ == "__main__":
    main()
