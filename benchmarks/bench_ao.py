"""Algorithm 1's wall time against Clarabel's own solve time, N = 60 ... 2400, compile amortized or not.

Usage: python benchmarks/bench_ao.py [--repeats 3] [--runs 5]

For each N (T = 30 s with δ = 0.5, 0.125, 0.025, 0.0125 s) one process solves a sweep of ``--runs``
scenarios of that N (P_max = 40, 45, ... W, everything else the default scenario), twice side by side:

* ``shared``: as the library does, one compiled (P8) per process and structure (reproisar.solve.compiled),
  so the compile is paid by the sweep's first run and amortized over the others;
* ``fresh``: a new (P8) built and compiled for every run (the cache emptied before each).

Ratio = Σ AO wall / Σ Clarabel's reported solve time over the sweep (medians over the repeats). The rest
of the AO wall is cvxpy (compile, parameter refill, data assembly and unpacking per solve), the power step
(closed form) and the constraint checks. Prints a markdown table.
"""

import argparse
import time

import numpy as np
from _machine import machine, today

from reproisar.core.scenario import Scenario
from reproisar.solve import compiled
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.solve.options import DPP_MAX_SLOTS


def sweep(slot_s: float, runs: int, fresh: bool) -> dict:
    """One sweep of ``runs`` AO runs of one N in this process: its wall, Clarabel time, solves, statuses."""
    compiled.clear()
    wall = clar = 0.0
    solves, statuses = 0, set()
    for k in range(runs):
        if fresh:
            compiled.clear()
        scn = Scenario(slot_s=slot_s, p_max_w=40.0 + 5.0 * k)
        t = time.perf_counter()
        r = run_ao(scn, AOOptions())
        wall += time.perf_counter() - t
        clar += r.solve_s
        solves += len(r.history)
        statuses.add(r.status)
    return {"wall": wall, "clarabel": clar, "solves": solves, "status": "/".join(sorted(statuses))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--runs", type=int, default=5, help="AO runs per sweep (one N, P_max = 40, 45, ... W)")
    args = ap.parse_args()
    print(f"machine: {machine()}; date: {today()}; medians of {args.repeats} repeats; {args.runs} runs per "
          f"sweep; DPP (compile once, refill per solve) up to N = {DPP_MAX_SLOTS}, above it every solve is "
          "re-canonicalized\n")
    print("| N | P8 solves | Σ Clarabel [s] | Σ AO wall, shared compile [s] | ratio, shared | "
          "Σ AO wall, compile per run [s] | ratio, per run | cvxpy etc. per solve, shared [ms] | status |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for slot in (0.5, 0.125, 0.025, 0.0125):
        n = Scenario(slot_s=slot).n_slots
        rows = {m: [sweep(slot, args.runs, m == "fresh") for _ in range(args.repeats)] for m in ("shared", "fresh")}
        med = {m: {k: float(np.median([r[k] for r in rs])) for k in ("wall", "clarabel", "solves")}
               for m, rs in rows.items()}
        s, f = med["shared"], med["fresh"]
        over_ms = 1e3 * (s["wall"] - s["clarabel"]) / s["solves"]
        print(f"| {n} | {s['solves']:.0f} | {s['clarabel']:.3f} | {s['wall']:.3f} | {s['wall'] / s['clarabel']:.2f} | "
              f"{f['wall']:.3f} | {f['wall'] / f['clarabel']:.2f} | {over_ms:.1f} | {rows['shared'][0]['status']} |",
              flush=True)


if __name__ == "__main__":
    main()
