"""The claims of Fig. 3 (convergence) and Fig. 4 (trajectories), judged on their tables."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.status import NO_SOLUTION
from ..criteria import ABOUT_FIVE, ALTITUDE_MATTERS, DISTINCT_FRACTION, MONOTONE_RTOL, SEMICIRCLE_TOL
from .base import Claim, _c, _nt


def _variant(t: pd.DataFrame, name: str) -> pd.DataFrame:
    """The rows of one AO variant of the Fig. 3 table (tables without a variant column are the safeguarded run)."""
    if "variant" not in t.columns:
        return t if name == "safeguarded" else t.iloc[:0]
    return t[t.variant == name]


def _monotone(t):
    """(the worst step relative to the largest rate, its evidence) of a history of at least two iterates."""
    y = t.sum_rate_bps.to_numpy(dtype=float)
    d = np.diff(y)
    worst = float(d.min() / np.abs(y).max())
    return worst, f"min step {d.min():.6g} bit/s ({worst:.2e} relative) over {len(d)} steps"


def fig3_monotone(t: pd.DataFrame) -> Claim:
    text, crit = "the sum rate increases monotonically over the AO iterations", "every R(k) − R(k−1) ≥ 0"
    s = _variant(t, "safeguarded")
    if len(s) < 2:
        return _nt("fig3_monotone", "Fig. 3", text, crit, "fewer than two iterates")
    worst, ev = _monotone(s)
    if "rejected_worse" in s.columns:
        ev += f"; the safeguard rejected {int(s.rejected_worse.iloc[0])} worse step(s)"
    return _c("fig3_monotone", "Fig. 3", text, ev, crit, worst >= 0, worst if worst < 0 else 1.0)


def fig3_monotone_unguarded(t: pd.DataFrame) -> Claim:
    text = "the sum rate increases monotonically over the iterations of Algorithm 1 as printed (no safeguard)"
    crit = f"every R(k) − R(k−1) ≥ −{MONOTONE_RTOL:g} × max R for the AO that accepts every feasible optimal step"
    u = _variant(t, "unguarded")
    if len(u) < 2:
        return _nt("fig3_monotone_unguarded", "Fig. 3", text, crit, "no unguarded AO run with two iterates")
    worst, ev = _monotone(u)
    ev += f"; {int(u.accepted_worse.iloc[0])} worse step(s) accepted; {u.status.iloc[0]}"
    return _c("fig3_monotone_unguarded", "Fig. 3", text, ev, crit, worst >= -MONOTONE_RTOL,
              (worst + MONOTONE_RTOL) / MONOTONE_RTOL if worst < -MONOTONE_RTOL else 1.0)


def fig3_five_iterations(t: pd.DataFrame) -> Claim:
    text = "the AO converges after about five iterations"
    crit = f"status converged and {ABOUT_FIVE[0]} ≤ iterations ≤ {ABOUT_FIVE[1]} (at the config's tolerance ξ)"
    s = _variant(t, "safeguarded")
    its = len(s) - 1
    status = s.status.iloc[0] if len(s) else "none"
    off = max(ABOUT_FIVE[0] - its, its - ABOUT_FIVE[1], 0)
    ev = f"{status} after {its} iterations"
    if "tol" in s.columns and len(s):
        ev += f" at ξ = {s.tol.iloc[0]:g}"
    p = _variant(t, "tol_paper")
    if len(p):
        ev += f"; at the paper's ξ = 1e-10: {p.status.iloc[0]} after {int(p.iterations.iloc[0])} iterations"
    return _c("fig3_five_iterations", "Fig. 3", text, ev, crit, status == "converged" and off == 0,
              (1.0 if off == 0 else -off / 5) if status == "converged" else -1.0)


def _ok(t):
    return t[~t.status.isin(NO_SOLUTION)]


def _extent(xy: np.ndarray) -> float:
    return float(np.hypot(*(xy.max(axis=0) - xy.min(axis=0))))


def _grows(cid, text, crit, t, cols):
    ok_t = _ok(t)
    Ts = sorted(ok_t.duration_s.unique())
    if len(Ts) < 2:
        return _nt(cid, "Fig. 4", text, crit, "fewer than two feasible durations")
    ext = [_extent(ok_t[ok_t.duration_s == T][list(cols)].dropna().to_numpy()) for T in Ts]
    ev = ", ".join(f"T={T:g} s: {e:.0f} m" for T, e in zip(Ts, ext))
    return _c(cid, "Fig. 4", text, ev, crit, bool(np.all(np.diff(ext) > 0)), float(np.min(np.diff(ext)) / np.mean(ext)))


def fig4_range(t: pd.DataFrame) -> Claim:
    return _grows("fig4_range", "a longer sensing time T spans a larger horizontal range",
                  "the diagonal of the UAV's horizontal bounding box (start included) increases strictly with T", t,
                  ("x_m", "y_m"))


def fig4_projection_expands(t: pd.DataFrame) -> Claim:
    return _grows("fig4_projection_expands", "the ground projections of the beam centre expand with T",
                  "the diagonal of the beam centres' bounding box increases strictly with T", t,
                  ("beam_x_m", "beam_y_m"))


def fig4_distinct_shapes(t: pd.DataFrame) -> Claim:
    text = "each duration's trajectory is re-optimized as a whole, not a previous path extended"
    crit = (f"for consecutive durations T1 < T2, the RMS horizontal distance between the T1 path and the first "
            f"T1 seconds of the T2 path ≥ {DISTINCT_FRACTION:.0%} of the T1 path's extent")
    ok_t = _ok(t)
    Ts = sorted(ok_t.duration_s.unique())
    if len(Ts) < 2:
        return _nt("fig4_distinct_shapes", "Fig. 4", text, crit, "fewer than two feasible durations")
    ev, worst = [], np.inf
    for a, b in zip(Ts, Ts[1:]):
        pa = ok_t[(ok_t.duration_s == a) & (ok_t.slot > 0)].sort_values("slot")
        pb = ok_t[(ok_t.duration_s == b) & (ok_t.slot > 0)].sort_values("slot").iloc[: len(pa)]
        d = pa[["x_m", "y_m"]].to_numpy() - pb[["x_m", "y_m"]].to_numpy()
        rel = float(np.sqrt(np.mean(np.sum(d ** 2, axis=1))) / max(_extent(pa[["x_m", "y_m"]].to_numpy()), 1e-9))
        ev.append(f"T={a:g} s vs first {a:g} s of T={b:g} s: RMS {rel:.1%} of the extent")
        worst = min(worst, rel)
    return _c("fig4_distinct_shapes", "Fig. 4", text, "; ".join(ev), crit, worst >= DISTINCT_FRACTION,
              (worst - DISTINCT_FRACTION) / DISTINCT_FRACTION)


def fig4_altitude_matters(t: pd.DataFrame) -> Claim:
    text = "the altitude varies along the trajectory, and the third dimension matters"
    crit = (f"holding the altitude at z_0 (the AO with C7 narrowed to z_0 ± 0.5 m) lowers the sum rate by ≥ "
            f"{ALTITUDE_MATTERS:.0%}")
    free, fixed = _variant(t, "safeguarded"), _variant(t, "fixed_altitude")
    if free.empty or fixed.empty or fixed.status.iloc[0] in NO_SOLUTION or free.status.iloc[0] in NO_SOLUTION:
        return _nt("fig4_altitude_matters", "Fig. 4", text, crit, "no feasible free and fixed-altitude AO pair")
    r_free, r_fixed = float(free.final_sum_rate_bps.iloc[0]), float(fixed.final_sum_rate_bps.iloc[0])
    loss = 1 - r_fixed / r_free
    ev = (f"altitude span {free.z_span_m.iloc[0]:.0f} m; fixed altitude: {r_fixed / 1e6:.4f} against "
          f"{r_free / 1e6:.4f} Mbit/s ({loss:.2e} lower)")
    return _c("fig4_altitude_matters", "Fig. 4", text, ev, crit, loss >= ALTITUDE_MATTERS,
              (loss - ALTITUDE_MATTERS) / ALTITUDE_MATTERS)


def fig4_scene_in_beam(t: pd.DataFrame) -> Claim:
    text = "the imaged scene lies inside the HAPs beam coverage"
    crit = ("at every slot of every duration, the beam centre's angle off the HAPs boresight ≤ half the half-power "
            "beamwidth (Kraus, from G_t)")
    ok_t = _ok(t).dropna(subset=["scene_off_boresight_rad"]) if "scene_off_boresight_rad" in t else t.iloc[:0]
    if ok_t.empty:
        return _nt("fig4_scene_in_beam", "Fig. 4", text, crit, "no feasible trajectory with beam geometry")
    ratio = ok_t.scene_off_boresight_rad / ok_t.half_beamwidth_rad
    inside = float(np.mean(ratio <= 1))
    ev = f"{inside:.0%} of slots inside; largest angle {ratio.max():.2f} × the half beamwidth"
    return _c("fig4_scene_in_beam", "Fig. 4", text, ev, crit, bool((ratio <= 1).all()), float(1 - ratio.max()))


def fig3_stable_and_fast(t: pd.DataFrame) -> Claim:
    text = "Algorithm 1 as printed converges stably and fast"
    crit = (f"the AO without the safeguard converges (status converged) with no step below −{MONOTONE_RTOL:g} × max "
            f"R ('stable': never falling back) within {ABOUT_FIVE[1]} iterations ('fast': the upper end of "
            "'approximately five')")
    u = _variant(t, "unguarded")
    if len(u) < 2:
        return _nt("fig3_stable_and_fast", "Fig. 3", text, crit, "no unguarded AO run with two iterates")
    worst, ev = _monotone(u)
    its, status = len(u) - 1, str(u.status.iloc[0])
    ev += f"; {status} after {its} iterations"
    ok = status == "converged" and worst >= -MONOTONE_RTOL and its <= ABOUT_FIVE[1]
    m = min((worst + MONOTONE_RTOL) / MONOTONE_RTOL if worst < -MONOTONE_RTOL else 1.0,
            (ABOUT_FIVE[1] - its + 0.5) / ABOUT_FIVE[1])
    return _c("fig3_stable_and_fast", "Fig. 3", text, ev, crit, ok, m if status == "converged" else -1.0)


def _circle_fit(xy: np.ndarray) -> tuple[np.ndarray, float, float, float]:
    """Least-squares circle through the points ``xy`` (Kåsa's algebraic fit): centre, radius [m], RMS radial
    residual [m] and the angle the points sweep about the centre [rad]."""
    A = np.c_[2 * xy, np.ones(len(xy))]
    sol, *_ = np.linalg.lstsq(A, (xy ** 2).sum(axis=1), rcond=None)
    centre = sol[:2]
    radius = float(np.sqrt(max(sol[2] + centre @ centre, 0.0)))
    resid = float(np.sqrt(np.mean((np.hypot(*(xy - centre).T) - radius) ** 2)))
    ang = np.unwrap(np.arctan2(*(xy - centre).T[::-1]))
    return centre, radius, resid, float(np.ptp(ang))


def fig4_semicircular(t: pd.DataFrame, duration_s: float = 20.0) -> Claim:
    text = f"at T = {duration_s:g} s the beam centre's ground projection is approximately semicircular"
    crit = (f"a least-squares circle through the T = {duration_s:g} s beam centres leaves an RMS radial residual ≤ "
            f"{SEMICIRCLE_TOL:.0%} of its radius, and the projection sweeps half a turn about its centre to within "
            f"{SEMICIRCLE_TOL:.0%} ('approximately', read as 'small')")
    ok_t = _ok(t)
    d = ok_t[(ok_t.duration_s == duration_s) & (ok_t.slot > 0)].dropna(subset=["beam_x_m", "beam_y_m"])
    if len(d) < 3:
        return _nt("fig4_semicircular", "Fig. 4", text, crit, f"no feasible trajectory at T = {duration_s:g} s")
    _, radius, resid, sweep = _circle_fit(d[["beam_x_m", "beam_y_m"]].to_numpy(float))
    rel, turn = resid / radius if radius > 0 else np.inf, sweep / np.pi - 1.0
    ev = (f"circle of radius {radius:.0f} m, RMS residual {rel:.1%} of it; sweeps {np.degrees(sweep):.0f}° "
          f"({turn:+.0%} of half a turn)")
    return _c("fig4_semicircular", "Fig. 4", text, ev, crit, rel <= SEMICIRCLE_TOL and abs(turn) <= SEMICIRCLE_TOL,
              min(SEMICIRCLE_TOL - rel, SEMICIRCLE_TOL - abs(turn)) / SEMICIRCLE_TOL)


def fig4_longer_paths(t: pd.DataFrame) -> Claim:
    text = "longer sensing durations result in extended flight paths"
    crit = "the UAV's 3D path length from the start marker to the end marker increases strictly with T"
    ok_t = _ok(t)
    Ts = sorted(ok_t.duration_s.unique())
    if len(Ts) < 2:
        return _nt("fig4_longer_paths", "Fig. 4", text, crit, "fewer than two feasible durations")
    length = []
    for T in Ts:
        q = ok_t[ok_t.duration_s == T].sort_values("slot")[["x_m", "y_m", "z_m"]].to_numpy(float)
        length.append(float(np.sum(np.linalg.norm(np.diff(q, axis=0), axis=1))))
    ev = ", ".join(f"T={T:g} s: {L:.0f} m" for T, L in zip(Ts, length))
    return _c("fig4_longer_paths", "Fig. 4", text, ev, crit, bool(np.all(np.diff(length) > 0)),
              float(np.min(np.diff(length)) / np.mean(length)))
