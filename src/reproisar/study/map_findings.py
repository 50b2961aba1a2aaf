"""What the claim map says, from its judged points (never judging one): each claim's region and boundaries, the
largest sets holding at once and their robustness, every pair of claims, the scenario sets chosen from it, and how
a batch judged again differs from the record. Its own module, so that editing a summary never makes the map's
judged points out of date."""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from .claims import REPRODUCED
from .map_refine import ROUND_OFF, START, cube_distance, discriminating, pairs_after, u_of
from .maps import NAMES, holds, judged, no_error


def claim_regions(df: pd.DataFrame, claims) -> pd.DataFrame:
    """Per claim: the points that judged it, the share where it holds, and the range of each coordinate over the
    points where it holds (min..max: the region the map saw; a boundary is between a holding and a failing
    point, the map's resolution there being their distance)."""
    rows = []
    for c in claims:
        j, h = judged(df, c), holds(df, c)
        row = {"claim_id": c, "judged": int(j.sum()), "holds": int(h.sum()),
               "share": float(h.sum() / j.sum()) if j.sum() else float("nan")}
        for n in NAMES:
            row[f"{n}_min"] = float(df.loc[h, n].min()) if h.any() else float("nan")
            row[f"{n}_max"] = float(df.loc[h, n].max()) if h.any() else float("nan")
        rows.append(row)
    return pd.DataFrame(rows)


def largest_sets(df: pd.DataFrame, claims, top: int = 5) -> pd.DataFrame:
    """The ``top`` points where the most of ``claims`` hold at once: their index, count, coordinates and the
    claims that fail there."""
    count = sum(holds(df, c).astype(int) for c in claims)
    out = df.assign(holding=count).sort_values(["holding", "point"], ascending=[False, True]).head(top)
    failing = [", ".join(c for c in claims if r[f"verdict_{c}"] != REPRODUCED) if ok else r.error
               for ok, (_, r) in zip(no_error(out), out.iterrows())]
    return out[["point", "holding", *NAMES]].assign(failing=failing).reset_index(drop=True)


#: a point is near a claim's boundary when one of its NEAR_K nearest judged points (unit cube, bearing periodic)
#: has the other verdict on that claim
NEAR_K = 6


def near_boundary(df: pd.DataFrame, claim_id: str, k: int = NEAR_K) -> pd.Series:
    """Whether each point judged ``claim_id`` has, among its ``k`` nearest points that judged it, one with the
    other verdict (False where it was not judged)."""
    j = judged(df, claim_id).to_numpy()
    out = np.zeros(len(df), bool)
    idx = np.flatnonzero(j)
    if len(idx) < 2:
        return pd.Series(out, index=df.index)
    u, h = u_of(df)[idx], holds(df, claim_id).to_numpy()[idx]
    d = cube_distance(u[:, None, :], u[None, :, :])
    np.fill_diagonal(d, np.inf)
    near = np.argsort(d, axis=1)[:, :min(k, len(idx) - 1)]
    out[idx] = (h[near] != h[:, None]).any(axis=1)
    return pd.Series(out, index=df.index)


def pairs(df: pd.DataFrame, claims) -> pd.DataFrame:
    """Every pair of ``claims``: the points where both were judged, where each holds, where both hold, how many
    points lie near both boundaries (:func:`near_boundary`: where a coexistence would first show), and, where
    both never hold together in the map, the closest miss (the point where one holds and the other's margin is
    largest, with that margin)."""
    rows = []
    claims = list(claims)
    near = {c: near_boundary(df, c) for c in claims}
    for i, a in enumerate(claims):
        for b in claims[i + 1:]:
            both_j = judged(df, a) & judged(df, b)
            ha, hb = holds(df, a) & both_j, holds(df, b) & both_j
            row = {"claim_a": a, "claim_b": b, "judged_both": int(both_j.sum()), "a_holds": int(ha.sum()),
                   "b_holds": int(hb.sum()), "both_hold": int((ha & hb).sum()),
                   "near_both": int((near[a] & near[b]).sum()), "closest_miss_point": -1,
                   "closest_miss_margin": float("nan")}
            if row["both_hold"] == 0:
                miss = pd.concat([pd.DataFrame({"point": df.point[ha], "m": df[f"margin_{b}"][ha]}),
                                  pd.DataFrame({"point": df.point[hb], "m": df[f"margin_{a}"][hb]})],
                                 ignore_index=True).dropna()
                if len(miss):
                    k = miss.m.astype(float).idxmax()
                    row["closest_miss_point"], row["closest_miss_margin"] = int(miss.point[k]), float(miss.m[k])
            rows.append(row)
    return pd.DataFrame(rows)


def replay_differences(saved: pd.DataFrame, again: pd.DataFrame, rtol: float = 1e-6) -> list[str]:
    """How a batch judged again differs from the same batch saved (empty if it does not): the points, the
    columns, then each value (verdicts and errors exactly, numbers to ``rtol``; the CPU time is not compared).
    A difference in a ``u_`` column means the design changed (the seed or the batch size)."""
    out = []
    if saved.point.tolist() != again.point.tolist():
        extra, missing = sorted(set(again.point) - set(saved.point)), sorted(set(saved.point) - set(again.point))
        parts = [f"{what} {pts[:5]}{' ...' if len(pts) > 5 else ''}"
                 for what, pts in (("new", extra), ("gone", missing)) if pts]
        return [f"points differ: {len(again)} again against {len(saved)} saved ({'; '.join(parts) or 'reordered'})"]
    cols = [c for c in saved.columns if c != "cpu_s"]
    missing = sorted(set(cols) ^ (set(again.columns) - {"cpu_s"}))
    if missing:
        out.append(f"columns differ: {missing}")
    for c in (c for c in cols if c in again.columns):
        a, b = saved[c], again[c]
        numeric = pd.api.types.is_numeric_dtype(a) and pd.api.types.is_numeric_dtype(b)
        if numeric:
            same = np.isclose(a.to_numpy(float), b.to_numpy(float), rtol=rtol, atol=0.0, equal_nan=True)
        else:
            same = (a.fillna("").astype(str) == b.fillna("").astype(str)).to_numpy()
        if not same.all():
            k = int(np.flatnonzero(~same)[0])
            hint = " (the design changed: seed or batch size)" if c.startswith("u_") else ""
            va, vb = (f"{float(x):.10g}" if numeric else repr(x) for x in (a.iloc[k], b.iloc[k]))
            out.append(f"point {int(saved.point.iloc[k])}, {c}: saved {va}, again {vb}{hint}")
    return out


def boundaries(map_cfg: Mapping[str, Any], design: pd.DataFrame, rounds: Sequence[pd.DataFrame],
               every: pd.DataFrame) -> pd.DataFrame:
    """One row per pair after every round: the claim, its last holding and failing points, their coordinates, the
    distance between them (the boundary's resolution there, in the unit cube and per coordinate), the rounds it
    took and why it ended early."""
    at = every.set_index("point")
    rows = []
    for p in pairs_after(map_cfg, design, rounds):
        a, b = at.loc[p["hold"]], at.loc[p["fail"]]
        row = {"claim_id": p["claim_id"], "hold_point": p["hold"], "fail_point": p["fail"],
               "first_distance": p["first_distance"],
               "distance": float(cube_distance(p["u_hold"], p["u_fail"])), "steps": p["steps"], "ended": p["ended"]}
        for n in NAMES:
            row[f"{n}_hold"], row[f"{n}_fail"] = float(a[n]), float(b[n])
        rows.append(row)
    cols = ["claim_id", "hold_point", "fail_point", "first_distance", "distance", "steps", "ended",
            *[f"{n}_{s}" for n in NAMES for s in ("hold", "fail")]]
    return pd.DataFrame(rows, columns=cols)


def robustness(map_cfg: Mapping[str, Any], cands: pd.DataFrame, neighbours: pd.DataFrame) -> pd.DataFrame:
    """Per candidate: its claims holding, its pool, the neighbours judged, and the shares that keep every
    discriminating verdict and that keep the count holding (the neighbourhood: ``radius`` in the unit cube)."""
    disc = discriminating()
    radius = float(map_cfg["robustness"]["radius"])
    rows = []
    for _, c in cands.iterrows():
        near = neighbours[neighbours.centre == c.point]
        ok = near[no_error(near)]
        same = np.ones(len(ok), bool)
        for cl in disc:
            same &= (ok.get(f"verdict_{cl}", pd.Series("", index=ok.index)).fillna("").astype(str)
                     == ("" if pd.isna(c.get(f"verdict_{cl}")) else str(c[f"verdict_{cl}"]))).to_numpy()
        count = sum(holds(ok, cl).astype(int) for cl in disc) if len(ok) else pd.Series(dtype=int)
        n = len(near)
        rows.append({"point": int(c.point), "round": int(c.get("round", 0)), "pool": c.pool, "holding": int(c.holding),
                     "extra_loss_db": float(c.extra_loss_db) if "extra_loss_db" in c and pd.notna(c.extra_loss_db)
                     else 0.0, "radius": radius, "neighbours": n, "not_judged": int(n - len(ok)),
                     "keep_every_verdict": float(same.sum() / n) if n else float("nan"),
                     "keep_count": float((np.asarray(count) == c.holding).sum() / n) if n else float("nan"),
                     "most_nearby": int(np.max(count)) if len(ok) else -1,
                     **{name: float(c[name]) for name in NAMES}})
    return pd.DataFrame(rows)


def choose(rob: pd.DataFrame) -> dict[str, int]:
    """The chosen points: ``physical`` the most robust candidate (share keeping every verdict) among those with the
    most claims holding whose neighbourhood was judged, then the lower index; ``free_space`` likewise among the
    free-space candidates, when ``physical`` carries loss beyond free space."""
    rob = rob[rob.neighbours > 0]  # a candidate whose neighbourhood was judged

    def best(df):
        df = df[df.holding == df.holding.max()]
        return int(df.sort_values(["keep_every_verdict", "point"], ascending=[False, True]).point.iloc[0])

    out = {"physical": best(rob)}
    if float(rob.set_index("point").loc[out["physical"], "extra_loss_db"]) > 0.0:
        free = rob[rob.extra_loss_db == 0.0]
        if len(free):
            out["free_space"] = best(free)
    return out


def set_file(map_cfg: Mapping[str, Any], name: str, row: pd.Series, rob_row: pd.Series,
             box: Mapping[str, Any]) -> dict[str, Any]:
    """The overrides file of scenario set ``name`` at the map point ``row`` (its raw overrides at full precision,
    so that the set is the judged point to the last digit, each with its range's reason), with the map's seed, the
    point's coordinates and its robustness."""
    over = {k: float(row[k]) for k in _raw(row)}
    scenario = {k: {"value": float(v), "provenance": "assumed",
                    "source": f"claim map point {int(row.point)} (seed {int(map_cfg['seed'])}); range "
                              f"{box[k]['range'][0]:g}..{box[k]['range'][1]:g}: {box[k]['reason']}"}
                for k, v in over.items()}
    coords = {n: float(f"{float(row[n]):.10g}") for n in NAMES}
    return {"description": f"{name} scenario set: the claim map's point {int(row.point)} (seed {map_cfg['seed']}), "
                           f"{int(rob_row.holding)} discriminating claims holding, "
                           f"{rob_row.keep_every_verdict:.0%} of its neighbourhood keeping every verdict; generated "
                           "by snakemake -c2 map_adopt, do not edit by hand",
            "scenario": scenario,
            "map_point": {"seed": int(map_cfg["seed"]), "point": int(row.point), "coordinates": coords,
                          "holding": int(rob_row.holding), "radius": float(rob_row.radius),
                          "neighbours": int(rob_row.neighbours),
                          "keep_every_verdict": float(f"{rob_row.keep_every_verdict:.6g}")}}


#: how close a set file's override must be to the record's value: the record holds each value at full (repr)
#: precision, and the set file is written from it (:func:`set_file`), so anything beyond round-off is an edit
SET_FILE_REL_TOL = 1e-12


def set_file_problem(path, body: Any, record: pd.DataFrame, record_path, seed: int) -> str | None:
    """Why the overrides file ``path`` (its parsed ``body``) of a scenario set chosen from the map is not exactly
    the record's point it names (None if it is): the map's ``seed``, a point of the record, every raw parameter
    the point carries (:func:`set_file`) with its value to :data:`SET_FILE_REL_TOL`, and no other override."""
    fix = f"restore it (git checkout -- {path}), or snakemake -c2 map_adopt to write it from the record"
    if not isinstance(body, Mapping) or not isinstance(body.get("map_point"), Mapping):
        return f"{path}: has no map_point (a set chosen from the claim map names its point): {fix}"
    mp = body["map_point"]
    if mp.get("seed") != seed:
        return f"{path}: map_point.seed = {mp.get('seed')!r}, but the claim map's seed is {seed}: {fix}"
    rows = record[record.point == mp.get("point")] if "point" in record else record.iloc[:0]
    if len(rows) != 1:
        return f"{path}: map_point.point = {mp.get('point')!r} is not a point of {record_path}: {fix}"
    row = rows.iloc[0]
    want = {k: float(row[k]) for k in _raw(row)}
    given = body.get("scenario") or {}
    if not isinstance(given, Mapping):
        return f"{path}: scenario is not a mapping of overrides: {fix}"
    if body.get("figures"):
        return f"{path}: figures {sorted(body['figures'])}: a set chosen from the map has the config's grids: {fix}"
    for key in sorted(set(want) | set(given)):
        entry = given.get(key)
        have = entry.get("value") if isinstance(entry, Mapping) else entry
        if key not in given:
            return f"{path}: no override of {key} (map point {int(row.point)} has {key} = {want[key]!r}): {fix}"
        if key not in want:
            return f"{path}: {key} = {have!r} is not a parameter map point {int(row.point)} sets: {fix}"
        ok = isinstance(have, (int, float)) and not isinstance(have, bool) and abs(have - want[key]) <= (
            SET_FILE_REL_TOL * abs(want[key]))
        if not ok:
            return (f"{path}: {key} = {have!r}, but map point {int(row.point)} of {record_path} has {want[key]!r}: "
                    f"a set chosen from the map is exactly its point; {fix}")
    return None


def _raw(row: pd.Series) -> list[str]:
    """The raw parameters a map point carries (the design's overrides), in the order of the coordinates."""
    names = ["user_noise_figure_db", "user_rx_gain_dbi", "extra_loss_db", "p_max_w", "processing_gain", "uav_x0_m",
             "uav_y0_m", "haps_radius_m"]
    return [n for n in names if n in row and pd.notna(row[n])]


def dependence(points: pd.DataFrame, tol: float = 1e-6) -> pd.DataFrame:
    """Per raw parameter the map's coordinates leave held (:mod:`reproisar.study.map_dependence`): the moves judged,
    those whose coordinates could not be held, the moves whose coordinates drifted by more than ``tol`` (relative;
    none expected), the share of judged moves that change at least one discriminating verdict from their design
    point's, and the claims that changed, with how often."""
    moved = points[points.get("stage", pd.Series("", index=points.index)) == "dependence"]
    at = points[points.stage == "design"].set_index("point")
    disc = discriminating()
    rows = []
    for name, grp in moved.groupby("moved", sort=False):
        ok = grp[no_error(grp)]
        changed, counts, drift = 0, {}, 0
        for _, r in ok.iterrows():
            base = at.loc[int(r.of_point)]
            drift += int(any(abs(float(r[n]) - float(base[n])) > tol * max(1.0, abs(float(base[n])))
                             for n in NAMES if n != "start_bearing_rad"))
            diff = [c for c in disc if str(r.get(f"verdict_{c}", "")) != str(base.get(f"verdict_{c}", ""))]
            changed += bool(diff)
            for c in diff:
                counts[c] = counts.get(c, 0) + 1
        rows.append({"parameter": name, "moves": len(grp), "not_held": int(len(grp) - len(ok)),
                     "coordinates_drifted": drift, "changed": changed,
                     "share_changed": float(changed / len(ok)) if len(ok) else float("nan"),
                     "claims_changed": "; ".join(f"{c} ({k})" for c, k in sorted(counts.items(), key=lambda x: -x[1]))})
    cols = ["parameter", "moves", "not_held", "coordinates_drifted", "changed", "share_changed", "claims_changed"]
    return beyond_controls(pd.DataFrame(rows, columns=cols))


#: the level at which a raw parameter's share of changed moves is said to exceed a control's
EXCEEDS_LEVEL = 0.05
#: the dependence stage's controls: moves no verdict of the scenario should follow (the round-off), or that keep the
#: scenario and change only the AO's start (:mod:`reproisar.study.map_dependence`)
CONTROLS = (ROUND_OFF, START)


def beyond_controls(dep: pd.DataFrame, level: float = EXCEEDS_LEVEL) -> pd.DataFrame:
    """``dep`` (:func:`dependence`) with, per raw parameter, the largest one-sided p-value of its share of changed
    moves against each control's (Fisher's exact test on the two rows' changed and unchanged judged moves) and
    whether it is below ``level``: only then is the share evidence of a dependence beyond the coordinates rather
    than of rounding or of the AO's start. Empty for the controls themselves, and where no control was judged."""
    from scipy.stats import fisher_exact

    ctrl = dep[dep.parameter.isin(CONTROLS)]
    p_vals, beyond = [], []
    for r in dep.itertuples():
        judged_r = r.moves - r.not_held
        ps = [fisher_exact([[r.changed, judged_r - r.changed], [c.changed, (c.moves - c.not_held) - c.changed]],
                           alternative="greater").pvalue
              for c in ctrl.itertuples() if c.moves - c.not_held > 0]
        if r.parameter in CONTROLS or not ps or judged_r <= 0:
            p_vals.append(float("nan"))
            beyond.append("")
        else:
            p_vals.append(float(max(ps)))
            beyond.append("yes" if max(ps) < level else "no")
    return dep.assign(p_vs_controls=p_vals, beyond_controls=beyond)
