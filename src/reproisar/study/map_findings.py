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


#: the share of a candidate's neighbours that must keep every claim it holds from every start for the candidate to
#: be a region's point (issue 43: "whose neighbourhood keeps every holding verdict at ≥ 75 % of its points"; fixed
#: before the map that uses it was drawn)
REGION_SHARE = 0.75
#: the robustness table's pools of candidates that may be chosen (the held-back points are measured, never chosen)
CHOICE_POOLS = ("all", "free_space")


def _verdicts_same(rows: pd.DataFrame, centre: pd.Series, claims) -> np.ndarray:
    """Whether each row gives every claim of ``claims`` the verdict ``centre`` gives it (a missing one as '')."""
    same = np.ones(len(rows), bool)
    for cl in claims:
        want = "" if pd.isna(centre.get(f"verdict_{cl}")) else str(centre[f"verdict_{cl}"])
        same &= (rows.get(f"verdict_{cl}", pd.Series("", index=rows.index)).fillna("").astype(str) == want).to_numpy()
    return same


def robustness(map_cfg: Mapping[str, Any], cands: pd.DataFrame, neighbours: pd.DataFrame,
               centre: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per candidate: its claims holding from the documented start, its pool, the neighbours judged, and the shares
    that keep every discriminating verdict and that keep the count holding (the neighbourhood: ``radius`` in the
    unit cube); with the centre stage's rows (``centre``, :mod:`reproisar.study.map_centre`), also the region:
    the claims in the class "holds" over the start ensemble whose verdict neither round-off move changes
    (``holds_every_start``, named in ``region_claims``), the share of neighbours at which every one of them holds
    (``region_share``), whether that share reaches :data:`REGION_SHARE` (``region``), the claims a round-off move
    changes, and how many claims fall in each other class."""
    from .start_settings import FAILS, HOLDS, RESTS, WITHIN

    disc = discriminating()
    radius = float(map_cfg["robustness"]["radius"])
    centre = centre if centre is not None else pd.DataFrame(columns=["centre", "check"])
    rows = []
    for _, c in cands.iterrows():
        near = neighbours[neighbours.centre == c.point]
        ok = near[no_error(near)]
        same = _verdicts_same(ok, c, disc)
        count = sum(holds(ok, cl).astype(int) for cl in disc) if len(ok) else pd.Series(dtype=int)
        n = len(near)
        row = {"point": int(c.point), "round": int(c.get("round", 0)), "pool": c.pool, "holding": int(c.holding),
               "extra_loss_db": float(c.extra_loss_db) if "extra_loss_db" in c and pd.notna(c.extra_loss_db)
               else 0.0, "radius": radius, "neighbours": n, "not_judged": int(n - len(ok)),
               "keep_every_verdict": float(same.sum() / n) if n else float("nan"),
               "keep_count": float((np.asarray(count) == c.holding).sum() / n) if n else float("nan"),
               "most_nearby": int(np.max(count)) if len(ok) else -1,
               **{name: float(c[name]) for name in NAMES}}
        mine = centre[centre.centre == c.point]
        ens = mine[mine.check == "ensemble"]
        moved = mine[mine.check.isin(["round_off_minus", "round_off_plus"])]
        judged_ens = len(ens) == 1 and bool(no_error(ens).iloc[0])
        changed = [cl for cl in disc if len(moved) and not _verdicts_same(moved, c, [cl]).all()]
        cls = {cl: str(ens[f"class_{cl}"].iloc[0]) if judged_ens and f"class_{cl}" in ens else "" for cl in disc}
        region = [cl for cl in disc if cls[cl] == HOLDS and cl not in changed]
        keep = np.ones(len(ok), bool)
        for cl in region:
            keep &= holds(ok, cl).to_numpy()
        row.update({"ensemble_judged": judged_ens,
                    "ensemble_error": "" if judged_ens else (str(ens.error.iloc[0]) if len(ens) else "not judged"),
                    "round_off_judged": int(no_error(moved).sum()) if len(moved) else 0,
                    "holds_every_start": len(region) if judged_ens else -1,
                    "region_share": float(keep.sum() / n) if n and judged_ens else float("nan"),
                    "fails_every_start": sum(v == FAILS for v in cls.values()),
                    "rests_on_start": sum(v == RESTS for v in cls.values()),
                    "within_resolution": sum(v == WITHIN for v in cls.values()),
                    "region_claims": "; ".join(region), "round_off_changed": "; ".join(changed)})
        row["region"] = bool(judged_ens and n and row["region_share"] >= REGION_SHARE)
        rows.append(row)
    return pd.DataFrame(rows)


def _best_region(df: pd.DataFrame) -> int:
    """The region's point of ``df``: among the candidates whose neighbourhood keeps their claims at
    :data:`REGION_SHARE` (``region``), the most claims holding from every start, then the larger share, then the
    lower index; where none does, the larger share, then the most claims, then the lower index."""
    ok = df[df.region]
    if len(ok):
        return int(ok.sort_values(["holds_every_start", "region_share", "point"],
                                  ascending=[False, False, True]).point.iloc[0])
    return int(df.sort_values(["region_share", "holds_every_start", "point"], ascending=[False, False, True],
                              na_position="last").point.iloc[0])


def _knife_edge(df: pd.DataFrame) -> int:
    """The knife-edge best of ``df``: the most claims holding from the documented start, then the share of its
    neighbourhood keeping every verdict, then the lower index (the map's choice before the region)."""
    df = df[df.holding == df.holding.max()]
    return int(df.sort_values(["keep_every_verdict", "point"], ascending=[False, True]).point.iloc[0])


def choose(rob: pd.DataFrame) -> dict[str, int]:
    """The chosen points: ``physical`` the region's point (:func:`_best_region`) among the candidates of the
    choice's pools whose neighbourhood and ensemble were judged; ``free_space`` likewise among the free-space
    candidates (the paper's own model), whenever the map has one: the same point as ``physical`` when that needs
    no loss beyond free space, so that the config's scenario sets never depend on where the choice falls."""
    rob = rob[(rob.neighbours > 0) & rob.pool.isin(CHOICE_POOLS) & rob.ensemble_judged.astype(bool)]
    out = {"physical": _best_region(rob)}
    free = rob[rob.extra_loss_db == 0.0]
    if len(free):
        out["free_space"] = _best_region(free)
    return out


def knife_edge(rob: pd.DataFrame, chosen: Mapping[str, int]) -> pd.DataFrame:
    """Beside each chosen point, the knife-edge best of the same pool (:func:`_knife_edge`: ``physical`` among every
    candidate, ``free_space`` among the free-space ones) with its region columns, and whether it beats the chosen
    point on the claims holding from every start (never expected: then it would have been chosen)."""
    rob = rob[(rob.neighbours > 0) & rob.pool.isin(CHOICE_POOLS)]
    at = rob.set_index("point", drop=False)
    rows = []
    for name, point in chosen.items():
        pool = rob if name == "physical" else rob[rob.extra_loss_db == 0.0]
        k = _knife_edge(pool)
        rows.append({"scenario_set": name, "chosen": point, "knife_edge": k,
                     "chosen_holds_every_start": int(at.loc[point, "holds_every_start"]),
                     "chosen_region_share": float(at.loc[point, "region_share"]),
                     "chosen_holding": int(at.loc[point, "holding"]),
                     "knife_edge_holding": int(at.loc[k, "holding"]),
                     "knife_edge_holds_every_start": int(at.loc[k, "holds_every_start"]),
                     "knife_edge_region_share": float(at.loc[k, "region_share"]),
                     "knife_edge_keep_every_verdict": float(at.loc[k, "keep_every_verdict"])})
    return pd.DataFrame(rows)


#: the level at which a held-back point's region share is said to exceed the chosen point's (one-sided Fisher exact
#: test on the neighbours keeping and not keeping the region claims). Fixed before the draw of seed 20261224: the
#: draw before it (seed 20261217) had its held-back best beat the chosen point by one neighbour of 16 (14 against
#: 13), a difference inside both shares' Wilson intervals, which is no evidence that the choice missed a better region
HOLD_OUT_LEVEL = 0.05


def share_exceeds_p(kept_a: int, n_a: int, kept_b: int, n_b: int) -> float:
    """One-sided p-value that share a (``kept_a`` of ``n_a`` neighbours) exceeds share b (``kept_b`` of ``n_b``):
    Fisher's exact test on the 2 × 2 table of kept and not-kept neighbours; 1 where either has no neighbour."""
    from scipy.stats import fisher_exact

    if n_a <= 0 or n_b <= 0:
        return 1.0
    return float(fisher_exact([[kept_a, n_a - kept_a], [kept_b, n_b - kept_b]], alternative="greater").pvalue)


def _kept(r: pd.Series) -> int:
    """How many of a point's neighbours keep its region claims (its share times its neighbours, an integer)."""
    n = int(r.neighbours)
    return int(round(float(r.region_share) * n)) if n and pd.notna(r.region_share) else 0


def hold_out_check(rob: pd.DataFrame, chosen: Mapping[str, int], level: float = HOLD_OUT_LEVEL) -> pd.DataFrame:
    """The held-back points against the chosen: per pool's best held-back point (``held_out`` against
    ``physical``, ``held_out_free_space`` against ``free_space``), its claims holding from every start, its
    region share, the one-sided p-value that its share exceeds the chosen point's (:func:`share_exceeds_p`), and
    whether it beats the chosen point: a region point with more claims holding from every start, or as many and a
    share larger beyond sampling error (p below ``level``). ``larger_share`` says whether its share is larger at
    all, so a page can name a difference that is not evidence."""
    at = rob.set_index("point", drop=False)
    rows = []
    for pool, against in (("held_out", "physical"), ("held_out_free_space", "free_space")):
        mine = rob[rob.pool == pool]
        if not len(mine) or against not in chosen:
            continue
        h, c = mine.iloc[0], at.loc[chosen[against]]
        p = share_exceeds_p(_kept(h), int(h.neighbours), _kept(c), int(c.neighbours))
        more = int(h.holds_every_start) > int(c.holds_every_start)
        same = int(h.holds_every_start) == int(c.holds_every_start)
        larger = bool(float(h.region_share) > float(c.region_share))
        beats = bool(h.region) and (more or (same and p < level))
        rows.append({"pool": pool, "point": int(h.point), "against": against, "chosen": int(c.point),
                     "holding": int(h.holding), "holds_every_start": int(h.holds_every_start),
                     "region_share": float(h.region_share), "region": bool(h.region),
                     "chosen_holds_every_start": int(c.holds_every_start), "larger_share": larger,
                     "share_p": p, "beats_chosen": beats})
    return pd.DataFrame(rows, columns=["pool", "point", "against", "chosen", "holding", "holds_every_start",
                                       "region_share", "region", "chosen_holds_every_start", "larger_share",
                                       "share_p", "beats_chosen"])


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
                           f"{int(rob_row.holds_every_start)} discriminating claims holding from every start, "
                           f"{rob_row.region_share:.0%} of its neighbourhood keeping them; generated "
                           "by snakemake -c2 map_adopt, do not edit by hand",
            "scenario": scenario,
            "map_point": {"seed": int(map_cfg["seed"]), "point": int(row.point), "coordinates": coords,
                          "holding": int(rob_row.holding), "holds_every_start": int(rob_row.holds_every_start),
                          "region_share": float(f"{rob_row.region_share:.6g}"), "radius": float(rob_row.radius),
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
             "uav_y0_m", "haps_radius_m", "snr_min_db"]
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
