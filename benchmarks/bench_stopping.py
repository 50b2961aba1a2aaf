"""How much of the calibration search's cost stopping a candidate early could save, without changing its result.

Differential evolution (deferred updating) keeps trial i of a generation only if its energy is at most that of
population member i (its target). A candidate whose score can no longer reach its target's could stop being
judged: DE would reject it either way, so the search would ask for the same points and keep the same best.
This script measures what that would save on the committed search (config/physical_candidates.csv), nothing
is changed there:

1. it replays the search from its seed over the saved candidates and reads each generation's population
   energies off DE's callback (the targets), checking that the acceptance rule gives exactly the next
   population;
2. it times each run of a few sampled candidates (one process, one BLAS thread if the caller sets it), so that
   judging a table costs the runs it needs that no earlier table solved;
3. for every order of the claim tables it judges the trials of generations 1.. in that order, stopping a
   trial once its best reachable score (claims judged and reproduced, plus every claim not yet judged, with
   their margins at +1) falls below its target's score, and prints the share of judging time saved; and the
   share saved if each trial were judged in the order best for it (known only in hindsight: a bound on every
   fixed order).

Usage: python benchmarks/bench_stopping.py [--sample 4] (from the repository root)
"""

import argparse
import itertools
import time
from pathlib import Path

import numpy as np
import pandas as pd
from _machine import machine, today

from reproisar.solve.ao import run_ao
from reproisar.study import calibration as K
from reproisar.study.claims import CHECKS, CLAIM_TABLES, REPRODUCED
from reproisar.study.config import ao_options, load_config, scenario_for
from reproisar.study.record import record_of
from reproisar.study.tables import TABLES

ROOT = Path(__file__).resolve().parents[1]


def targets(cfg, df):
    """Per generation g ≥ 1: the score of each trial's target (population member i before generation g)."""
    dims = K.dimensions(cfg)
    cols = [f"u_{d.name}" for d in dims]
    c = cfg["calibration"]
    gens = int(c["generations"])
    energy = {g: np.array([-K.score(r) for r in df[df.stage == f"generation {g}"].to_dict("records")])
              for g in range(gens + 1)}
    asked, after = [0], []

    def answer(_f, points):
        k = asked[0]
        asked[0] += 1
        saved = df[df.stage == f"generation {k}"][cols].to_numpy(float)
        if not np.allclose(saved, np.asarray(points), rtol=0, atol=1e-12):
            raise SystemExit(f"generation {k}: the saved candidates are not the points the seeded search asks for")
        return energy[k]

    K.run_de(cfg, answer, callback=lambda intermediate_result: after.append(
        np.array(intermediate_result.population_energies)))
    pop = energy[0].copy()
    best = int(np.argmin(pop))
    pop[[0, best]] = pop[[best, 0]]  # DE puts the best first before generation 1
    out = {}
    for g in range(1, gens + 1):
        out[g] = -pop
        nxt = np.where(energy[g] <= pop, energy[g], pop)
        best = int(np.argmin(nxt))
        nxt[[0, best]] = nxt[[best, 0]]
        if not np.array_equal(nxt, after[g - 1]):
            raise SystemExit(f"generation {g}: the acceptance rule does not give DE's population")
        pop = nxt
    return out


def run_times(cfg, dims, u):
    """Seconds to solve each run of the claim tables for the candidate at ``u`` (as solve_runs does)."""
    c = K.candidate_config(cfg, dims, u)
    opts, out = ao_options(c), {}
    rids = sorted({r for t in CLAIM_TABLES for r in TABLES[t].run_ids(c)})
    for rid in rids:
        t = time.perf_counter()
        record_of(run_ao(scenario_for(c, rid), opts), rid)
        out[rid] = time.perf_counter() - t
    return out, {t: TABLES[t].run_ids(c) for t in CLAIM_TABLES}


def cost_of(order, runs_of, secs):
    """Each table's cost in ``order``: its runs not solved for an earlier table."""
    done, out = set(), []
    for t in order:
        new = [r for r in runs_of[t] if r not in done]
        done.update(new)
        out.append(sum(secs[r] for r in new))
    return out


def spent(row, target, order, costs):
    """Judging time of one trial in ``order`` when it stops once it cannot reach ``target``."""
    total, rep, margin, judged = 0.0, 0, 0.0, 0
    for t, cost in zip(order, costs):
        total += cost
        for cid, (table, _, _) in CHECKS.items():
            if table == t:
                judged += 1
                rep += row[f"verdict_{cid}"] == REPRODUCED
                m = row[f"margin_{cid}"]
                margin += float(np.clip(-1.0 if m != m else m, -1, 1))
        left = len(CHECKS) - judged
        if K.score({"reproduced": rep + left, "margin_score": margin + left}) < target:
            break
    return total


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sample", type=int, default=4, help="candidates whose runs are timed")
    args = ap.parse_args()
    cfg = load_config(ROOT / "config" / "config.yaml")
    df = pd.read_csv(ROOT / "config" / "physical_candidates.csv", keep_default_na=False, na_values=[""])
    tg = targets(cfg, df)
    dims = K.dimensions(cfg)
    trials = df[df.stage.str.startswith("generation") & (df.stage != "generation 0")]
    pick = trials.iloc[np.linspace(0, len(trials) - 1, args.sample).round().astype(int)]
    timed = [run_times(cfg, dims, r[[f"u_{d.name}" for d in dims]].to_numpy(float)) for _, r in pick.iterrows()]
    secs = {rid: float(np.median([t[0][rid] for t in timed])) for rid in timed[0][0]}
    runs_of = timed[0][1]
    full = sum(secs.values())
    print(f"early stopping against DE's targets, {today()}, {machine()}")
    print(f"acceptance rule checked on all {len(tg)} generations; runs timed on candidates "
          f"{', '.join(str(int(c)) for c in pick.candidate)} (median per run): {full:.1f} s for the 27 runs")
    rows = []
    for g, tgt in tg.items():
        for i, r in enumerate(df[df.stage == f"generation {g}"].to_dict("records")):
            rows.append((r, float(tgt[i])))
    orders = [o for o in itertools.permutations(CLAIM_TABLES) if o[0] == "fig3_convergence"]  # the default run
    result, best_each = [], np.full(len(rows), np.inf)
    for order in orders:
        costs = cost_of(order, runs_of, secs)
        per = np.array([spent(r, t, order, costs) for r, t in rows])
        best_each = np.minimum(best_each, per)
        result.append((1 - per.sum() / (full * len(rows)), int((per < full - 1e-12).sum()), order))
    result.sort(reverse=True)
    print(f"{len(rows)} trials of generations 1-{max(tg)}; {len(orders)} table orders (the default run first)")
    for saved, stopped, order in result[:3] + result[-1:]:
        print(f"  saves {saved:6.1%}, {stopped} trials stopped early: {' → '.join(order)}")
    print(f"  the best order for each trial in hindsight (a bound on any fixed order): saves "
          f"{1 - best_each.sum() / (full * len(rows)):.1%}")
    # each candidate's own saved judging time, scaled by the share of its runs the best order would solve
    order = result[0][2]
    costs = cost_of(order, runs_of, secs)
    share = np.array([spent(r, t, order, costs) / full for r, t in rows])
    walls = np.array([float(r["wall_s"]) for r, _ in rows])
    rest = df[~df.index.isin(trials.index)].wall_s.astype(float)
    now = (walls.sum() + rest.sum()) / len(df)
    then = ((walls * share).sum() + rest.sum()) / len(df)
    print(f"on the saved judging times of all {len(df)} candidates (generation 0 and the neighbours in full): "
          f"{now:.1f} s per candidate now, {then:.1f} s with the best order ({1 - then / now:.1%} less); the 15 min "
          "target for 400 candidates on 2 cores needs 4.5 core-s")


if __name__ == "__main__":
    main()
