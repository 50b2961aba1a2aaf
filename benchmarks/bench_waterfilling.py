"""Closed-form capped water-filling vs cvxpy + Clarabel on the same (P̃2) instances.

Usage: python benchmarks/bench_waterfilling.py [--repeats 7]
Prints a markdown table (medians over repeats, measured in one run) for the README.
"""

import argparse
import time

import numpy as np
from _machine import machine, today

from reproisar.solve.power import capped_water_filling, capped_water_filling_cvxpy


def instance(n, rng):
    # P2-like: gains and floors from the default scenario's magnitudes (a ~ 100 /W, floors ~ 1-20 W)
    a = rng.uniform(90.0, 100.0, n)
    floor = rng.uniform(1.0, 20.0, n)
    return a, floor, 60.0, 50.0 * 0.5 * n, 0.5  # P_max 60 W, E^s = 50 W average: energy active


def median_time(fn, repeats):
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=7)
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    print(f"machine: {machine()}; date: {today()}; medians of {args.repeats} runs\n")
    print("| N | closed form [s] | cvxpy + Clarabel [s] | speed-up | max |ΔP| / P_max |")
    print("|---:|---:|---:|---:|---:|")
    for n in (60, 600, 6000):
        inst = instance(n, rng)
        t_cf = median_time(lambda: capped_water_filling(*inst), args.repeats)
        t_cv = median_time(lambda: capped_water_filling_cvxpy(*inst), max(3, args.repeats // 2))
        diff = np.max(np.abs(capped_water_filling(*inst).power_w - capped_water_filling_cvxpy(*inst).power_w))
        print(f"| {n} | {t_cf:.2e} | {t_cv:.2e} | {t_cv / t_cf:,.0f}× | {diff / inst[2]:.1e} |")
    inst = instance(10 ** 6, rng)
    t_big = median_time(lambda: capped_water_filling(*inst), 3)
    print(f"\nN = 10^6 slots, closed form: {t_big:.3f} s (median of 3)")


if __name__ == "__main__":
    main()
