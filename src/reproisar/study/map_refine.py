"""The claim map beyond its design: bisection along each claim's boundary, the robustness of the largest sets
holding at once, and the scenario sets chosen from the map.

Every point here is a map point like the design's (:func:`reproisar.study.maps.judge_point`: every claim judged,
saved with its reason if it cannot be), so each refines every claim's picture, not only the one it was placed for.
Point indices follow from the settings alone (:func:`layout`), so a round's job gives the same rows on a rerun.

* **Boundary refinement.** For each discriminating claim that both holds and fails among the design's points,
  the ``pairs_per_claim`` closest (holding, failing) pairs of judged points, closest in the unit cube (the bearing
  periodic), distinct points, ties to the lower indices. Each round judges every active pair's midpoint and keeps
  the half where the verdict changes; a midpoint that does not judge the claim (not testable, an error) ends its
  pair. After ``steps`` rounds a pair's two ends are 2^-steps of their first distance apart: that is the
  boundary's resolution there, in the unit cube and in each coordinate.
* **Robustness.** The ``candidates`` points with the most discriminating claims holding, and as many among the
  points without extra loss (the paper's free-space model), each with ``neighbours`` seeded Sobol points in the cube
  of half-width ``radius`` (unit-cube units: a share of each coordinate's drawn range) around it. The share of
  neighbours that keep every discriminating claim's verdict is the point's robustness. A neighbour may hold more
  claims than its centre, so ``rounds`` rounds are run, each on the best points not yet measured.
* **Hold-out.** Every :data:`HOLD_OUT_EVERY`-th design point is held back: never a candidate, so that the best of
  them, measured as the candidates are (:mod:`reproisar.study.map_centre`), checks that the choice is not an
  artefact of the points it was chosen from.
* **Choice** (:func:`reproisar.study.map_findings.choose`, from the centre stage of
  :mod:`reproisar.study.map_centre`): each candidate judged over the start ensemble and under the round-off control;
  ``physical`` is the region's point: the candidate with the most discriminating claims in the class "holds" whose
  neighbourhood keeps all of them at :data:`reproisar.study.map_findings.REGION_SHARE` of its points;
  ``free_space`` the same among the free-space candidates (the same point when ``physical`` needs no loss beyond
  free space). The knife-edge best (the most claims holding from the documented start) is reported beside it.
"""

from __future__ import annotations

import warnings
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from . import maps as M
from .start_settings import Start
from .start_settings import at_start as start_at

U_COLS = tuple(f"u_{n}" for n in M.NAMES)
BEARING = M.NAMES.index("start_bearing_rad")
#: every this-many-th design point (indices k with k mod HOLD_OUT_EVERY = HOLD_OUT_EVERY − 1) is held back from the
#: robustness candidates, for the hold-out check of the choice
HOLD_OUT_EVERY = 8


# ------------------------------------------------------------------------------------------- unit-cube geometry
def cube_delta(a, b) -> np.ndarray:
    """b − a in the unit cube, the bearing taken the short way round (its coordinate is periodic)."""
    d = np.asarray(b, float) - np.asarray(a, float)
    d[..., BEARING] = (d[..., BEARING] + 0.5) % 1.0 - 0.5
    return d


def cube_distance(a, b) -> np.ndarray:
    """The distance between unit-cube points (the bearing periodic)."""
    return np.linalg.norm(cube_delta(a, b), axis=-1)


def midpoint(a, b) -> np.ndarray:
    """The midpoint of the short segment from a to b (the bearing wrapped into [0, 1))."""
    m = np.asarray(a, float) + 0.5 * cube_delta(a, b)
    m[BEARING] %= 1.0
    return np.clip(m, 0.0, 1.0)


def u_of(df: pd.DataFrame) -> np.ndarray:
    return df[list(U_COLS)].to_numpy(float)


# ------------------------------------------------------------------------------------------------ the layout
#: the box's raw parameters that no map coordinate carries (the dependence stage moves them,
#: :mod:`reproisar.study.map_dependence`)
HELD = ("signal_bandwidth_hz", "haps_speed_mps", "haps_theta0_rad", "uav_z0_m")
#: the round-off control: the processing gain moved by one part in 10^12 either way (the floor scale by about
#: 4e-12 dB), a move no verdict can physically depend on. A verdict it changes is decided by rounding at that
#: point: the solver does not resolve it there, and a held parameter's share of changes is evidence only above it
ROUND_OFF = "processing_gain_round_off"
ROUND_OFF_REL = 1e-12
#: the start control: the same scenario solved from two other feasible starts of the start ensemble
#: (:mod:`reproisar.study.start_settings`), the start heuristic's heading rotated by these angles
#: (``AOOptions.start_heading_offset_deg``). A verdict it changes is the AO's local optimum at that point, not a
#: property of the scenario. (The sets are judged over the whole ensemble, :mod:`reproisar.study.start_ensemble`;
#: the map keeps two starts per point, its cost being per point.)
START = "ao_start_heading_offset_deg"
START_OFFSETS_DEG = (120.0, 240.0)


def at_start(cfg: Mapping[str, Any], offset_deg: float) -> dict[str, Any]:
    """``cfg`` with the AO started from the start heuristic's heading turned by ``offset_deg`` [deg] (the start
    ensemble's :func:`reproisar.study.start_settings.at_start`), without its start ensemble: a point judged from
    one other start is no set whose documented start the ensemble names."""
    moved = start_at(cfg, Start(f"heading_{offset_deg:g}", float(offset_deg)))
    return {k: v for k, v in moved.items() if k != "start_ensemble"}


def moves_per_point() -> int:
    """How many moves each design point of the dependence stage gets: two per held parameter and per control."""
    return 2 * (len(HELD) + 2)


def discriminating() -> list[str]:
    """The discriminating claims, sorted by id: the layout's pair indices follow this order, so it must not depend
    on where or in which order the claims are registered."""
    from .claims import REGISTRY
    from .kinds import DISCRIMINATING

    return sorted(c for c, r in REGISTRY.items() if r.kind == DISCRIMINATING)


def layout(map_cfg: Mapping[str, Any]) -> dict[str, int]:
    """Where each stage's point indices start: the design's ``points``, then ``steps`` refinement rounds of at most
    ``pairs_per_claim`` × (discriminating claims) pairs, then the first robustness round's neighbours, then the
    dependence moves (:mod:`reproisar.study.map_dependence`), then the later robustness rounds."""
    ref, rob = map_cfg["refine"], map_cfg["robustness"]
    max_pairs = int(ref["pairs_per_claim"]) * len(discriminating())
    first_robust = int(map_cfg["points"]) + int(ref["steps"]) * max_pairs
    slots = 2 * int(rob["candidates"]) * int(rob["neighbours"])
    dep = (map_cfg.get("dependence") or {}).get("points", 0)
    n_moves = min(int(dep), int(map_cfg["points"])) * moves_per_point()
    return {"design": int(map_cfg["points"]), "max_pairs": max_pairs, "steps": int(ref["steps"]),
            "first_robust": first_robust, "candidates": 2 * int(rob["candidates"]),
            "neighbours": int(rob["neighbours"]), "jobs": int(map_cfg["jobs"]), "robust_rounds": int(rob["rounds"]),
            "first_dependence": first_robust + slots, "first_later_robust": first_robust + slots + n_moves,
            "robust_slots": slots}


#: a map point's mean cost [CPU-s]: the committed map's 622 points, all stages (docs/benchmarks.md, 2026-12-18)
MAP_POINT_CPU_S = 6.3
#: the most a map may be estimated to take [CPU-s]: a day on 2 cores
MAX_MAP_CPU_S = 48 * 3600.0
#: the most jobs a map may have (its design batches and its stages' jobs): a DAG of 10 000 jobs takes minutes to
#: build
MAX_MAP_JOBS = 2000


def map_size(map_cfg: Mapping[str, Any]) -> tuple[int, int]:
    """(the most points the map judges, its jobs): the design, every refinement round's pairs, every robustness
    round's neighbours and the dependence moves (:func:`layout`); the design's batches and ``jobs`` per refinement
    round, robustness round and the dependence stage."""
    at = layout(map_cfg)
    points = at["first_later_robust"] + (at["robust_rounds"] - 1) * at["robust_slots"]
    batches = -(-int(map_cfg["points"]) // int(map_cfg["batch_size"]))
    return points, batches + at["jobs"] * (at["steps"] + at["robust_rounds"] + 1)


def robust_first(map_cfg: Mapping[str, Any], round_: int) -> int:
    """The index of robustness round ``round_``'s first neighbour (:func:`layout`)."""
    lay = layout(map_cfg)
    if not 0 <= round_ < lay["robust_rounds"]:
        raise ValueError(f"maps: robustness round {round_} is outside the {lay['robust_rounds']} rounds of "
                         "maps.robustness.rounds")
    return lay["first_robust"] if round_ == 0 else lay["first_later_robust"] + (round_ - 1) * lay["robust_slots"]


# -------------------------------------------------------------------------------------------- the refinement
def initial_pairs(points: pd.DataFrame, claims: Sequence[str], per_claim: int) -> list[dict[str, Any]]:
    """Per claim, the ``per_claim`` closest (holding, failing) pairs of the design's judged points, no point used
    twice for one claim, ties to the lower indices; the claims in ``claims``' order."""
    u = u_of(points)
    out = []
    for c in claims:
        j, h = M.judged(points, c).to_numpy(), M.holds(points, c).to_numpy()
        hold, fail = np.flatnonzero(j & h), np.flatnonzero(j & ~h)
        if not len(hold) or not len(fail):
            continue
        d = cube_distance(u[hold][:, None, :], u[fail][None, :, :])
        order = np.lexsort((np.repeat(fail[None, :], len(hold), 0).ravel(),
                            np.repeat(hold[:, None], len(fail), 1).ravel(), d.ravel()))
        used_h, used_f, picked = set(), set(), 0
        for k in order:
            a, b = hold[k // len(fail)], fail[k % len(fail)]
            if a in used_h or b in used_f:
                continue
            used_h.add(a)
            used_f.add(b)
            out.append({"claim_id": c, "hold": int(points.point.iloc[a]), "fail": int(points.point.iloc[b]),
                        "u_hold": u[a], "u_fail": u[b], "first_distance": float(d.ravel()[k]), "steps": 0,
                        "active": True, "ended": ""})
            picked += 1
            if picked == per_claim:
                break
    return out


def pairs_after(map_cfg: Mapping[str, Any], design: pd.DataFrame, rounds: Sequence[pd.DataFrame]) -> list[dict]:
    """The bisection's pairs after the judged ``rounds`` (each the rows of one round, any job split): replayed from
    the design's points, so every job that needs the state computes the same one."""
    lay = layout(map_cfg)
    pairs = initial_pairs(design, discriminating(), int(map_cfg["refine"]["pairs_per_claim"]))
    for r, rows in enumerate(rounds):
        by_point = {int(p): i for i, p in enumerate(rows.point)} if len(rows) else {}
        for j, pr in enumerate(pairs):
            if not pr["active"]:
                continue
            idx = lay["design"] + r * lay["max_pairs"] + j
            if idx not in by_point:
                raise ValueError(f"maps: refinement round {r} lacks point {idx} (pair {j}, {pr['claim_id']}): "
                                 "rerun that round")
            row = rows.iloc[[by_point[idx]]]
            if not np.allclose(u_of(row)[0], midpoint(pr["u_hold"], pr["u_fail"]), rtol=0.0, atol=1e-9):
                raise ValueError(f"maps: refinement point {idx} is not the midpoint of its pair {j} "
                                 f"({pr['claim_id']}): it was drawn with another layout; rerun that round")
            if not bool(M.judged(row, pr["claim_id"]).iloc[0]):
                pr["active"], pr["ended"] = False, f"midpoint {idx} did not judge the claim"
                continue
            side = "hold" if bool(M.holds(row, pr["claim_id"]).iloc[0]) else "fail"
            pr[side], pr[f"u_{side}"] = idx, u_of(row)[0]
            pr["steps"] += 1
    return pairs


def round_points(map_cfg: Mapping[str, Any], design: pd.DataFrame, rounds: Sequence[pd.DataFrame],
                 job: int) -> list[tuple[int, np.ndarray]]:
    """(index, unit-cube point) of the midpoints that job ``job`` of the next round judges: every active pair's
    midpoint, pair j in job j mod ``jobs``."""
    lay = layout(map_cfg)
    r = len(rounds)
    if r >= lay["steps"]:
        raise ValueError(f"maps: refinement round {r} is past the {lay['steps']} rounds of maps.refine.steps")
    pairs = pairs_after(map_cfg, design, rounds)
    return [(lay["design"] + r * lay["max_pairs"] + j, midpoint(p["u_hold"], p["u_fail"]))
            for j, p in enumerate(pairs) if p["active"] and j % lay["jobs"] == job]


# -------------------------------------------------------------------------------------------- the robustness
def free_space(df: pd.DataFrame) -> pd.Series:
    """Points without loss beyond free space (the paper's model): no extra loss carried, or 0 dB."""
    if "extra_loss_db" not in df:
        return pd.Series(True, index=df.index)
    return df.extra_loss_db.isna() | (df.extra_loss_db == 0.0)


def held_out(map_cfg: Mapping[str, Any], df: pd.DataFrame) -> pd.Series:
    """Whether each point of ``df`` is a held-back design point (:data:`HOLD_OUT_EVERY`)."""
    design = df.point < int(map_cfg["points"])
    return design & (df.point % HOLD_OUT_EVERY == HOLD_OUT_EVERY - 1)


def candidates(map_cfg: Mapping[str, Any], judged_so_far: pd.DataFrame, exclude=()) -> pd.DataFrame:
    """The robustness candidates: the ``robustness.candidates`` points with the most discriminating claims holding
    (then the lower index), then as many among the free-space points not already chosen, each once; never a point
    of ``exclude`` (an earlier round's candidates) nor a held-back design point (:func:`held_out`)."""
    k = int(map_cfg["robustness"]["candidates"])
    ok = M.no_error(judged_so_far) & ~judged_so_far.point.isin(list(exclude)) & ~held_out(map_cfg, judged_so_far)
    df = judged_so_far[ok].copy()
    df["holding"] = sum(M.holds(df, c).astype(int) for c in discriminating())
    df = df.sort_values(["holding", "point"], ascending=[False, True])
    top = df.head(k)
    free = df[free_space(df) & ~df.point.isin(top.point)].head(k)
    return pd.concat([top.assign(pool="all"), free.assign(pool="free_space")], ignore_index=True)


def candidate_rounds(map_cfg: Mapping[str, Any], placed: pd.DataFrame, robust: Sequence[pd.DataFrame]) -> pd.DataFrame:
    """Every robustness round's candidates (a ``round`` column), replayed: round r's from the design, the
    refinement and the neighbours of rounds before r (``robust[r]``), none a candidate of an earlier round."""
    rounds, chosen = [], set()
    for r in range(len(robust) + 1):
        so_far = pd.concat([placed, *robust[:r]], ignore_index=True)
        c = candidates(map_cfg, so_far, exclude=chosen).assign(round=r)
        chosen |= set(c.point)
        rounds.append(c)
    return pd.concat(rounds, ignore_index=True)


def check_neighbours(map_cfg: Mapping[str, Any], cands: pd.DataFrame, robust: Sequence[pd.DataFrame]) -> None:
    """Raise ``ValueError`` unless each robustness round's rows (``robust[r]``) are the neighbours the layout
    places around that round's candidates (``cands``, a ``round`` column): the same indices at the same
    unit-cube points, so a record drawn with another layout is never summarized as if it were this one's."""
    lay = layout(map_cfg)
    for r, rows in enumerate(robust):
        want = {i: u for job in range(lay["jobs"]) for i, _, u in neighbour_points(map_cfg, cands[cands["round"] == r],
                                                                                  job, r)}
        got = dict(zip(rows.point.astype(int), u_of(rows)))
        wrong = sorted(set(want) ^ set(got)) or [i for i in sorted(want) if not np.allclose(got[i], want[i], rtol=0.0,
                                                                                          atol=1e-9)]
        if wrong:
            raise ValueError(f"maps: robustness round {r}: point {wrong[0]} is not where the layout places it (it was "
                             "drawn with another layout); rerun that round")


def neighbour_points(map_cfg: Mapping[str, Any], cands: pd.DataFrame, job: int,
                     round_: int = 0) -> list[tuple[int, int, np.ndarray]]:
    """(index, centre point, unit-cube point) of the neighbours job ``job`` judges: each candidate's
    :func:`neighbourhood`; neighbour k of candidate c in job (c · neighbours + k) mod ``jobs``."""
    lay = layout(map_cfg)
    out = []
    for c, (centre, u0) in enumerate(zip(cands.point, u_of(cands))):
        if c >= lay["candidates"]:
            raise ValueError(f"maps: {len(cands)} robustness candidates, more than the {lay['candidates']} laid out")
        for k, u in enumerate(neighbourhood(map_cfg, int(centre), u0)):
            flat = c * lay["neighbours"] + k
            if flat % lay["jobs"] != job:
                continue
            out.append((robust_first(map_cfg, round_) + flat, int(centre), u))
    return out


def neighbourhood(map_cfg: Mapping[str, Any], centre: int, u0) -> list[np.ndarray]:
    """The ``neighbours`` unit-cube points around map point ``centre`` (at ``u0``): scrambled Sobol points seeded by
    the map's seed and the centre's index, in the cube of half-width ``radius``, clipped to the unit cube (the
    bearing wrapped)."""
    from scipy.stats import qmc

    radius = float(map_cfg["robustness"]["radius"])
    s = qmc.Sobol(d=len(M.NAMES), scramble=True, seed=int(map_cfg["seed"]) + 1 + int(centre))
    with warnings.catch_warnings():  # a neighbourhood's few points: their balance is not the claim
        warnings.filterwarnings("ignore", message="The balance properties of Sobol")
        offsets = 2.0 * s.random(int(map_cfg["robustness"]["neighbours"])) - 1.0
    out = []
    for off in offsets:
        u = np.asarray(u0, float) + radius * off
        u[BEARING] %= 1.0
        out.append(np.clip(u, 0.0, 1.0))
    return out
