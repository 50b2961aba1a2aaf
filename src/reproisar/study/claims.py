"""Each claim of Section IV, judged on the pipeline's tables by a written-down criterion.

Every check returns a :class:`Claim` with the numbers it was judged on and a
verdict: ``reproduced``, ``not reproduced`` or ``not testable`` (with the
reason). A claim that does not reproduce is a finding, not an error; nothing
here raises because of a verdict. The thresholds are module constants so that
the criteria are visible in one place, and each check is tested on synthetic
tables for both verdicts (tests/test_claims.py).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Callable, Mapping

import numpy as np
import pandas as pd

from ..core.status import NO_SOLUTION
from .criteria import (  # noqa: F401
    ABOUT_FIVE,
    ADVANTAGE_FRACTION,
    ALTITUDE_VARIATION_M,
    BINDS_TOL,
    CAP_TOL,
    DECLINE_FRACTION,
    DEGRADE_FRACTION,
    FAR_BELOW,
    FLAT_FRACTION,
    HUG_SHARE,
    KNEE_FRACTION,
    KNEE_P_MAX_W,
    MARGINAL_FRACTION,
    MONOTONE_RTOL,
    SATURATION_FRACTION,
    STABLE_CV,
    VARIES_FRACTION,
    quote_text,
)

REPRODUCED, NOT_REPRODUCED, NOT_TESTABLE = "reproduced", "not reproduced", "not testable"

@dataclass(frozen=True)
class Claim:
    claim_id: str
    figure: str
    claim: str
    evidence: str
    criterion: str
    verdict: str
    margin: float = float("nan")  # signed distance past the threshold (see _c); NaN when not testable
    quote: str = ""  # the sentence(s) of Sec. IV it encodes, with their lines in the LaTeX source


def _c(cid, fig, text, evidence, criterion, ok, margin):
    """A judged claim; ``margin`` is how far past its threshold it is (> 0 reproduced, < 0 not), in units of the
    threshold's own scale, so that a search over assumptions has a slope (it never decides the verdict)."""
    return Claim(cid, fig, text, evidence, criterion, REPRODUCED if ok else NOT_REPRODUCED, float(margin))


def _nt(cid, fig, text, criterion, reason):
    return Claim(cid, fig, text, f"not testable: {reason}", criterion, NOT_TESTABLE)


def _feasible(df, col="isarac_status"):
    return df[~df[col].isin(NO_SOLUTION)]


# --------------------------------------------------------------------------- Fig. 3
def fig3_monotone(t: pd.DataFrame) -> Claim:
    text, crit = "the sum rate increases monotonically over the AO iterations", "every R(k) − R(k−1) ≥ 0"
    if len(t) < 2:
        return _nt("fig3_monotone", "Fig. 3", text, crit, "fewer than two iterates")
    d = np.diff(t.sum_rate_bps.to_numpy())
    return _c("fig3_monotone", "Fig. 3", text, f"min step {d.min():.6g} bit/s over {len(d)} steps", crit,
              bool(np.all(d >= 0)), min(d.min(), 0.0) / np.abs(t.sum_rate_bps).max() if d.min() < 0 else 1.0)


def fig3_five_iterations(t: pd.DataFrame) -> Claim:
    text = "the AO converges after about five iterations"
    crit = f"status converged and {ABOUT_FIVE[0]} ≤ iterations ≤ {ABOUT_FIVE[1]}"
    its = len(t) - 1
    status = t.status.iloc[0] if len(t) else "none"
    off = max(ABOUT_FIVE[0] - its, its - ABOUT_FIVE[1], 0)
    return _c("fig3_five_iterations", "Fig. 3", text, f"{status} after {its} iterations", crit,
              status == "converged" and off == 0, (1.0 if off == 0 else -off / 5) if status == "converged" else -1.0)


# --------------------------------------------------------------------------- Fig. 4
def _extent(d):
    xy = d[["x_m", "y_m"]].to_numpy()
    return float(np.hypot(*(xy.max(axis=0) - xy.min(axis=0))))


def fig4_range(t: pd.DataFrame) -> Claim:
    text = "a longer sensing time T spans a larger horizontal range"
    crit = "the diagonal of the horizontal bounding box (start included) increases strictly with T"
    ok_t = t[~t.status.isin(NO_SOLUTION)]
    Ts = sorted(ok_t.duration_s.unique())
    if len(Ts) < 2:
        return _nt("fig4_range", "Fig. 4", text, crit, "fewer than two feasible durations")
    ext = [_extent(ok_t[ok_t.duration_s == T]) for T in Ts]
    ev = ", ".join(f"T={T:g} s: {e:.0f} m" for T, e in zip(Ts, ext))
    return _c("fig4_range", "Fig. 4", text, ev, crit, bool(np.all(np.diff(ext) > 0)),
              float(np.min(np.diff(ext)) / np.mean(ext)))


def fig4_altitude_varies(t: pd.DataFrame) -> Claim:
    text = "the altitude varies along the trajectory (3D, not planar)"
    crit = f"max z − min z ≥ {ALTITUDE_VARIATION_M:g} m for every T"
    ok_t = t[~t.status.isin(NO_SOLUTION)]
    if ok_t.empty:
        return _nt("fig4_altitude_varies", "Fig. 4", text, crit, "no feasible trajectory")
    spans = ok_t.groupby("duration_s").z_m.agg(lambda z: z.max() - z.min())
    ev = ", ".join(f"T={T:g} s: {s:.0f} m" for T, s in spans.items())
    return _c("fig4_altitude_varies", "Fig. 4", text, ev, crit, bool((spans >= ALTITUDE_VARIATION_M).all()),
              (spans.min() - ALTITUDE_VARIATION_M) / ALTITUDE_VARIATION_M)


# --------------------------------------------------------------------------- Figs. 5, 6
def _beats(cid, fig, t, label, margin):
    text = f"ISARAC beats communication-only at every {label}"
    crit = (f"ISARAC sum rate ≥ (1 + {margin:.0%}) × communication-only at every sweep point (infeasible ISARAC "
            "= fail)" if margin else "ISARAC sum rate > communication-only at every sweep point (infeasible = fail)")
    if t.empty:
        return _nt(cid, fig, text, crit, "empty table")
    gain = t.isarac_sum_rate_bps - t.comm_only_sum_rate_bps
    infeasible = t.isarac_status.isin(NO_SOLUTION).sum()
    rel = gain / t.comm_only_sum_rate_bps
    ev = (f"gain {rel.min() * 100:.3f} %..{rel.max() * 100:.3f} % over {len(t)} points "
          f"({gain.min() / 1e6:.3f}..{gain.max() / 1e6:.3f} Mbit/s); {infeasible} infeasible")
    ok = (rel >= margin).all() if margin else (gain > 0).all()
    return _c(cid, fig, text, ev, crit, bool(infeasible == 0 and ok),
              -float(infeasible) if infeasible else float(rel.min() - margin))


def fig5_beats_comm_only(t):
    return _beats("fig5_beats_comm_only", "Fig. 5", t, "T", 0.0)  # 'surpasses': any gain


def fig6_beats_comm_only(t):
    return _beats("fig6_beats_comm_only", "Fig. 6", t, "P_max", ADVANTAGE_FRACTION)  # 'a clear advantage'


def fig6_both_improve(t: pd.DataFrame) -> Claim:
    text = "the sum rate of both systems improves with P_max"
    crit = f"communication-only and ISARAC rates nondecreasing in P_max (to {MONOTONE_RTOL:g}) and rising overall"
    f = _feasible(t).sort_values("p_max_w")
    if len(f) < 2:
        return _nt("fig6_both_improve", "Fig. 6", text, crit, "fewer than two feasible points")
    ok, ev, m = True, [], np.inf
    for col, name in (("comm_only_sum_rate_bps", "comm-only"), ("isarac_sum_rate_bps", "ISARAC")):
        y = f[col].to_numpy()
        ok &= bool(np.all(np.diff(y) >= -MONOTONE_RTOL * y.max()) and y[-1] > y[0])
        m = min(m, (y[-1] - y[0]) / y[0], np.min(np.diff(y)) / y.max() + MONOTONE_RTOL)
        ev.append(f"{name} {y[0] / 1e6:.3f} → {y[-1] / 1e6:.3f} Mbit/s")
    return _c("fig6_both_improve", "Fig. 6", text, "; ".join(ev), crit, ok, m)


def fig5_rises_then_saturates(t: pd.DataFrame) -> Claim:
    text = "the sum rate rises with T and then saturates (C9)"
    crit = (f"nondecreasing (to {MONOTONE_RTOL:g} relative), and the last step's gain per second "
            f"< {SATURATION_FRACTION:.0%} of the first step's gain per second")
    f = _feasible(t).sort_values("duration_s")
    if len(f) < 3:
        return _nt("fig5_rises_then_saturates", "Fig. 5", text, crit, "fewer than three feasible points")
    x, y = f.duration_s.to_numpy(), f.isarac_sum_rate_bps.to_numpy()
    slope = np.diff(y) / np.diff(x)
    ratio = slope[-1] / slope[0] if slope[0] > 0 else np.inf
    ev = (f"first step {slope[0] / 1e6:.3f} Mbit/s per s, last step {slope[-1] / 1e6:.3f} Mbit/s per s "
          f"(ratio {ratio:.2f})")
    mono = float(np.min(np.diff(y)) / y.max() + MONOTONE_RTOL)
    return _c("fig5_rises_then_saturates", "Fig. 5", text, ev, crit,
              bool(mono >= 0 and ratio < SATURATION_FRACTION), min(SATURATION_FRACTION - ratio, mono * 1e3))


def fig6_rises_then_saturates(t: pd.DataFrame) -> Claim:
    text = f"the sum rate rises with P_max and saturates beyond about {KNEE_P_MAX_W:g} W"
    crit = (f"nondecreasing (to {MONOTONE_RTOL:g} relative), and R(max P) − R({KNEE_P_MAX_W:g} W) "
            f"< {KNEE_FRACTION:.0%} of R({KNEE_P_MAX_W:g} W) − R(min P)")
    f = _feasible(t).sort_values("p_max_w")
    if len(f) < 3 or not (f.p_max_w == KNEE_P_MAX_W).any() or f.p_max_w.max() <= KNEE_P_MAX_W \
            or f.p_max_w.min() >= KNEE_P_MAX_W:
        return _nt("fig6_rises_then_saturates", "Fig. 6", text, crit,
                   f"the sweep needs points below, at and above {KNEE_P_MAX_W:g} W")
    y = f.set_index("p_max_w").isarac_sum_rate_bps
    below, above = y[KNEE_P_MAX_W] - y.iloc[0], y.iloc[-1] - y[KNEE_P_MAX_W]
    ev = (f"gain {y.index[0]:g}→{KNEE_P_MAX_W:g} W: {below / 1e6:.3f} Mbit/s; "
          f"{KNEE_P_MAX_W:g}→{y.index[-1]:g} W: {above:.3g} bit/s")
    mono = float(np.min(np.diff(y.to_numpy())) / y.max() + MONOTONE_RTOL)
    knee = KNEE_FRACTION - above / below if below > 0 else -1.0
    return _c("fig6_rises_then_saturates", "Fig. 6", text, ev, crit,
              bool(mono >= 0 and below > 0 and above < KNEE_FRACTION * below), min(knee, mono * 1e3))


# --------------------------------------------------------------------------- Fig. 7
def _traces_at(t: pd.DataFrame, p_values, min_rows: int = 1):
    """({P_max: feasible trace}, None) or (None, the first P_max without a feasible trace)."""
    out = {}
    for p in p_values:
        d = t[(t.p_max_w == p) & (~t.status.isin(NO_SOLUTION))]
        if len(d) < min_rows:
            return None, p
        out[p] = d
    return out, None


def fig7_hugs_cap(t: pd.DataFrame, p_values=(45.0, 50.0)) -> Claim:
    text = "at P_max = 45 and 50 W the power stays at the cap"
    crit = f"≥ {HUG_SHARE:.0%} of slots within {CAP_TOL:.0%} of P_max, for each of these P_max"
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return _nt("fig7_hugs_cap", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        share = float(np.mean(d.power_w >= p * (1 - CAP_TOL)))
        ev.append(f"{p:g} W: {share:.0%} of slots at the cap")
        ok &= share >= HUG_SHARE
        m = min(m, share - HUG_SHARE)
    return _c("fig7_hugs_cap", "Fig. 7", text, "; ".join(ev), crit, ok, m)


def fig7_c9_binds(t: pd.DataFrame, isarac_energy_j: float, p_values=(55.0, 60.0)) -> Claim:
    text = "at P_max = 55 and 60 W the energy budget C9 binds"
    crit = f"|Σ P δ − E^s| / E^s ≤ {BINDS_TOL:g} for each of these P_max"
    traces, missing = _traces_at(t, p_values, min_rows=2)
    if traces is None:
        return _nt("fig7_c9_binds", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, worst = [], True, 0.0
    for p, d in traces.items():
        delta = float(np.median(np.diff(d.t_s)))
        e = float(d.power_w.sum() * delta)
        ev.append(f"{p:g} W: Σ P δ = {e:.3f} J of {isarac_energy_j:g} J")
        ok &= abs(e - isarac_energy_j) / isarac_energy_j <= BINDS_TOL
        worst = max(worst, abs(e - isarac_energy_j) / isarac_energy_j)
    return _c("fig7_c9_binds", "Fig. 7", text, "; ".join(ev), crit, ok, (BINDS_TOL - worst) / BINDS_TOL
              if worst <= BINDS_TOL else -worst)


def fig7_varies_below_cap(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Claim:
    text = "at P_max = 55 and 60 W the power is not held at the cap throughout: it varies over time"
    crit = (f"< {HUG_SHARE:.0%} of slots within {CAP_TOL:.0%} of P_max and (max − min)/mean of P ≥ "
            f"{VARIES_FRACTION:.0%}, for each of these P_max")
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return _nt("fig7_varies_below_cap", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        spread = float((d.power_w.max() - d.power_w.min()) / d.power_w.mean())
        share = float(np.mean(d.power_w >= p * (1 - CAP_TOL)))
        m = min(m, HUG_SHARE - share, spread - VARIES_FRACTION)
        ev.append(f"{p:g} W: {d.power_w.min():.4f}..{d.power_w.max():.4f} W (spread {spread:.2e}, {share:.0%} at "
                  "the cap)")
        ok &= share < HUG_SHARE and spread >= VARIES_FRACTION
    return _c("fig7_varies_below_cap", "Fig. 7", text, "; ".join(ev), crit, ok, m)


# --------------------------------------------------------------------------- Fig. 8
def fig8_declines_then_stabilizes(t: pd.DataFrame) -> Claim:
    text = "the UAV speed declines and then stabilizes"
    crit = (f"for every trace: mean speed of the first 20 % of slots ≥ (1 + {DECLINE_FRACTION:g}) × mean of the "
            f"last 50 %, whose coefficient of variation ≤ {STABLE_CV:g}")
    ev, ok, m = [], True, np.inf
    ok_t = t[~t.status.isin(NO_SOLUTION)]
    if ok_t.empty:
        return _nt("fig8_declines_then_stabilizes", "Fig. 8", text, crit, "no feasible trace")
    for p, d in ok_t.groupby("p_max_w"):
        v = d.sort_values("t_s").speed_mps.to_numpy()
        first, last = v[: max(1, len(v) // 5)], v[len(v) // 2:]
        cv = float(last.std() / last.mean())
        ev.append(f"{p:g} W: {first.mean():.1f} → {last.mean():.1f} m/s (cv {cv:.3f})")
        ok &= first.mean() >= (1 + DECLINE_FRACTION) * last.mean() and cv <= STABLE_CV
        m = min(m, first.mean() / last.mean() - 1 - DECLINE_FRACTION, STABLE_CV - cv)
    return _c("fig8_declines_then_stabilizes", "Fig. 8", text, "; ".join(ev), crit, ok, m)


def fig8_pmax_marginal(t: pd.DataFrame) -> Claim:
    text = "P_max changes the speed profile only marginally"
    crit = f"RMS difference between any two traces ≤ {MARGINAL_FRACTION:.0%} of the mean speed"
    ok_t = t[~t.status.isin(NO_SOLUTION)]
    traces = {p: d.sort_values("t_s").speed_mps.to_numpy() for p, d in ok_t.groupby("p_max_w")}
    if len(traces) < 2:
        return _nt("fig8_pmax_marginal", "Fig. 8", text, crit, "fewer than two feasible traces")
    keys = sorted(traces)
    worst = max(float(np.sqrt(np.mean((traces[a] - traces[b]) ** 2)) / np.mean(traces[a]))
                for i, a in enumerate(keys) for b in keys[i + 1:])
    return _c("fig8_pmax_marginal", "Fig. 8", text, f"largest relative RMS difference {worst:.2e}", crit,
              worst <= MARGINAL_FRACTION, MARGINAL_FRACTION - worst)


# --------------------------------------------------------------------------- Fig. 9
def fig9_bistatic_flat(t: pd.DataFrame) -> Claim:
    text = "the bistatic sum rate stays almost flat over SNR_min"
    crit = f"feasible at every point and (max − min)/max ≤ {FLAT_FRACTION:.0%}"
    f = _feasible(t, "bistatic_status")
    if f.empty:
        return _nt("fig9_bistatic_flat", "Fig. 9(a)", text, crit, "no feasible bistatic point")
    y = f.bistatic_sum_rate_bps
    spread = float((y.max() - y.min()) / y.max())
    return _c("fig9_bistatic_flat", "Fig. 9(a)", text,
              f"spread {spread:.2e} over {len(f)} of {len(t)} points feasible", crit,
              len(f) == len(t) and spread <= FLAT_FRACTION,
              FLAT_FRACTION - spread if len(f) == len(t) else -float(len(t) - len(f)))


def fig9_single_degrades_then_infeasible(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs rate degrades as SNR_min grows and then becomes infeasible"
    crit = (f"the rate falls by ≥ {DEGRADE_FRACTION:.0%} from the first to the last feasible point, and the sweep "
            "ends infeasible with no feasible point after the first infeasible one")
    s = t.sort_values("snr_min_db")
    feas = (~s.single_haps_status.isin(NO_SOLUTION)).to_numpy()
    if not feas.any():
        return _nt("fig9_single_degrades_then_infeasible", "Fig. 9(a)", text, crit, "never feasible")
    y = s.single_haps_sum_rate_bps.to_numpy()[feas]
    drop = float((y[0] - y[-1]) / y[0])
    first_bad = int(np.argmin(feas)) if not feas.all() else len(feas)
    clean = feas.all() or not feas[first_bad:].any()
    ev = (f"falls by {drop:.2e} over the feasible points; infeasible from "
          + (f"{s.snr_min_db.iloc[first_bad]:g} dB" if not feas.all() else "nowhere"))
    return _c("fig9_single_degrades_then_infeasible", "Fig. 9(a)", text, ev, crit,
              bool(drop >= DEGRADE_FRACTION and not feas.all() and clean),
              drop - DEGRADE_FRACTION if not feas.all() and clean else -1.0)


def fig9_single_floor_rises(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs energy floor increases with SNR_min"
    crit = "single-HAPs floor ratio strictly increasing over the SNR_min sweep"
    s = t.sort_values("snr_min_db")
    r = s.single_haps_floor_ratio.to_numpy()
    if len(r) < 2:
        return _nt("fig9_single_floor_rises", "Fig. 9(b)", text, crit, "fewer than two points")
    return _c("fig9_single_floor_rises", "Fig. 9(b)", text, f"{r[0]:.3g} → {r[-1]:.3g}", crit,
              bool(np.all(np.diff(r) > 0)), float(np.min(np.diff(r)) / np.max(np.abs(r))))


def fig9_single_floor_crosses(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs energy floor crosses the budget (1) inside the SNR_min sweep"
    crit = "floor ratio < 1 at the lowest SNR_min and > 1 at the highest"
    s = t.sort_values("snr_min_db")
    lo, hi = float(s.single_haps_floor_ratio.iloc[0]), float(s.single_haps_floor_ratio.iloc[-1])
    return _c("fig9_single_floor_crosses", "Fig. 9(b)", text,
              f"{lo:.3g} at {s.snr_min_db.iloc[0]:g} dB, {hi:.3g} at {s.snr_min_db.iloc[-1]:g} dB", crit,
              lo < 1 < hi, min(-np.log10(lo), np.log10(hi)) if lo > 0 and hi > 0 else -1.0)


def fig9_bistatic_floor_far_below(t: pd.DataFrame) -> Claim:
    text = "the bistatic energy floor stays far below the budget"
    crit = f"feasible and floor ratio ≤ {FAR_BELOW:g} (an order of magnitude) at every SNR_min"
    f = _feasible(t, "bistatic_status")
    if f.empty:
        return _nt("fig9_bistatic_floor_far_below", "Fig. 9(b)", text, crit, "no feasible bistatic point")
    worst = f.loc[f.bistatic_floor_ratio.idxmax()]
    ev = (f"max {worst.bistatic_floor_ratio:.3g} at {worst.snr_min_db:g} dB; ≤ {FAR_BELOW:g} up to "
          f"{f[f.bistatic_floor_ratio <= FAR_BELOW].snr_min_db.max():g} dB")
    top = float(f.bistatic_floor_ratio.max())
    return _c("fig9_bistatic_floor_far_below", "Fig. 9(b)", text, ev, crit, len(f) == len(t) and top <= FAR_BELOW,
              np.log10(FAR_BELOW / top) if len(f) == len(t) and top > 0 else -float(len(t) - len(f) or 1))


#: claim id -> (table it is judged on, figure label, check)
CHECKS: dict[str, tuple[str, str, Callable]] = {
    "fig3_monotone": ("fig3_convergence", "Fig. 3", fig3_monotone),
    "fig3_five_iterations": ("fig3_convergence", "Fig. 3", fig3_five_iterations),
    "fig4_range": ("fig4_trajectories", "Fig. 4", fig4_range),
    "fig4_altitude_varies": ("fig4_trajectories", "Fig. 4", fig4_altitude_varies),
    "fig5_beats_comm_only": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_beats_comm_only),
    "fig5_rises_then_saturates": ("fig5_sum_rate_vs_T", "Fig. 5", fig5_rises_then_saturates),
    "fig6_beats_comm_only": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_beats_comm_only),
    "fig6_both_improve": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_both_improve),
    "fig6_rises_then_saturates": ("fig6_sum_rate_vs_pmax", "Fig. 6", fig6_rises_then_saturates),
    "fig7_hugs_cap": ("fig7_8_traces", "Fig. 7", fig7_hugs_cap),
    "fig7_c9_binds": ("fig7_8_traces", "Fig. 7", fig7_c9_binds),
    "fig7_varies_below_cap": ("fig7_8_traces", "Fig. 7", fig7_varies_below_cap),
    "fig8_declines_then_stabilizes": ("fig7_8_traces", "Fig. 8", fig8_declines_then_stabilizes),
    "fig8_pmax_marginal": ("fig7_8_traces", "Fig. 8", fig8_pmax_marginal),
    "fig9_bistatic_flat": ("fig9_single_haps", "Fig. 9(a)", fig9_bistatic_flat),
    "fig9_single_degrades_then_infeasible": ("fig9_single_haps", "Fig. 9(a)", fig9_single_degrades_then_infeasible),
    "fig9_single_floor_crosses": ("fig9_single_haps", "Fig. 9(b)", fig9_single_floor_crosses),
    "fig9_single_floor_rises": ("fig9_single_haps", "Fig. 9(b)", fig9_single_floor_rises),
    "fig9_bistatic_floor_far_below": ("fig9_single_haps", "Fig. 9(b)", fig9_bistatic_floor_far_below),
}


def evaluate(tables: Mapping[str, pd.DataFrame], isarac_energy_j: float) -> pd.DataFrame:
    """Every claim on the given tables (name → DataFrame); a missing table makes its claims not testable."""
    rows = []
    for cid, (table, label, fn) in CHECKS.items():
        if table not in tables:
            rows.append(Claim(cid, label, cid, f"not testable: table {table} missing", "", NOT_TESTABLE,
                              quote=quote_text(cid)))
            continue
        args = (tables[table], isarac_energy_j) if fn is fig7_c9_binds else (tables[table],)
        claim = fn(*args)
        if claim.figure != label or claim.claim_id != cid:
            raise AssertionError(f"claim {cid}: check returned id {claim.claim_id!r} / figure {claim.figure!r}")
        rows.append(replace(claim, quote=quote_text(cid)))
    return pd.DataFrame([asdict(r) for r in rows])
