"""What a cheaper screen of the calibration's candidates would cost and how often it gives the full verdicts.

The ≤ 15 min target of the search cannot be met by a change that keeps its result (docs/benchmarks.md,
benchmarks/bench_stopping.py). A screen that judges every candidate more cheaply, with the best few judged
in full, would change what the search finds; this measures, for a planning decision, how much each screen
saves and how far its verdicts stray. Saved candidates of config/physical_candidates.csv, evenly spaced over
the search, are judged in one process, in turn: in full (the search's own judging, timed again here, side by
side) and under each screen. Nothing is written.

Usage: OPENBLAS_NUM_THREADS=1 python benchmarks/bench_screen.py [--sample 12] (from the repository root)
"""

import argparse
import time
from pathlib import Path

import numpy as np
import pandas as pd
from _machine import machine, today

from reproisar.study import calibration as K
from reproisar.study.claims import CHECKS, REPRODUCED, verdict_columns
from reproisar.study.config import load_config
from reproisar.study.judge import judge

ROOT = Path(__file__).resolve().parents[1]

#: the screens: name -> (AO option changes, scenario changes)
SCREENS = {
    "AO tol 1e-3 (config: 1e-6)": ({"tol": 1e-3}, {}),
    "AO at most 3 iterations (config: 50)": ({"max_iter": 3}, {}),
    "slots of 1 s (the search: 0.5 s)": ({}, {"slot_s": 1.0}),
}


def judged(cfg):
    """(seconds, verdicts, claims reproduced) of one configuration; an error judges every claim 'error'."""
    t = time.perf_counter()
    try:
        claims, _ = judge(cfg)
    except Exception:  # noqa: BLE001 - a candidate the screen cannot judge counts as such
        claims = None
    cols = verdict_columns(claims)
    verdicts = np.array([cols[f"verdict_{c}"] for c in CHECKS])
    return time.perf_counter() - t, verdicts, int((verdicts == REPRODUCED).sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=12)
    args = ap.parse_args()
    cfg = load_config(ROOT / "config" / "config.yaml")
    dims = K.dimensions(cfg)
    df = pd.read_csv(ROOT / "config" / "physical_candidates.csv", keep_default_na=False, na_values=[""])
    df = K.searched(df)
    pick = df.iloc[np.linspace(0, len(df) - 1, args.sample).round().astype(int)]
    rows = []
    for _, r in pick.iterrows():
        base = K.candidate_config(cfg, dims, r[[f"u_{d.name}" for d in dims]].to_numpy(float))
        full_s, full_v, full_n = judged(base)
        saved = np.array([r[f"verdict_{c}"] for c in CHECKS])
        for name, (ao, scn) in SCREENS.items():
            c = {**base, "ao": {**base["ao"], **ao}, "scenario": {**base["scenario"], **scn}}
            s, v, n = judged(c)
            rows.append({"candidate": int(r.candidate), "screen": name, "full_s": full_s, "screen_s": s,
                         "same_verdicts": float((v == full_v).mean()), "reproduced_full": full_n,
                         "reproduced_screen": n, "full_is_saved": bool((full_v == saved).all())})
        print(f"candidate {int(r.candidate)}: full {full_s:.1f} s, {full_n} claims", flush=True)
    t = pd.DataFrame(rows)
    print(f"\nscreens of the calibration search, {today()}, {machine()}; {len(pick)} saved candidates "
          f"({', '.join(str(int(c)) for c in pick.candidate)}), judged in full and screened in turn")
    print(f"full judging here gives the saved verdicts for {int(t.groupby('candidate').full_is_saved.first().sum())} "
          f"of {len(pick)} candidates")
    for name, g in t.groupby("screen", sort=False):
        ratio = g.screen_s / g.full_s
        rank = pd.Series(g.reproduced_screen.to_numpy()).corr(pd.Series(g.reproduced_full.to_numpy()),
                                                             method="spearman")
        print(f"  {name}: time / full median {ratio.median():.2f} ({ratio.min():.2f}-{ratio.max():.2f}); "
              f"verdicts as in full {g.same_verdicts.mean():.1%}; claims reproduced differ by "
              f"{(g.reproduced_screen - g.reproduced_full).abs().mean():.2f} on average; Spearman ρ of the "
              f"counts {rank:.2f}")


if __name__ == "__main__":
    main()
