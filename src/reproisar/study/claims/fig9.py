"""The claims of Fig. 9 (bistatic against single-HAPs over SNR_min) and the Conclusion's monotone decrease."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.status import NO_SOLUTION
from ..criteria import CLEAR, DEGRADE_FRACTION, FAR_BELOW, FLAT_FRACTION, MONOTONE_RTOL
from .base import Claim, _c, _feasible, _nt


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


def _single_feasible(s: pd.DataFrame) -> np.ndarray:
    return (~s.single_haps_status.isin(NO_SOLUTION)).to_numpy()


def fig9_single_degrades_then_infeasible(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs rate degrades as SNR_min grows and then becomes infeasible"
    crit = (f"the rate falls by ≥ {DEGRADE_FRACTION:.0%} from the first to the last feasible point, and the sweep "
            "ends infeasible with no feasible point after the first infeasible one")
    s = t.sort_values("snr_min_db")
    feas = _single_feasible(s)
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


def fig9_less_sensitive(t: pd.DataFrame) -> Claim:
    text = "the bistatic sum rate is much less sensitive to the sensing threshold than the single-HAPs rate"
    crit = (f"over the SNR_min points where both are feasible, the single-HAPs rate falls by ≥ {CLEAR:.0%} and by ≥ "
            f"{1 / FAR_BELOW:g} × what the bistatic rate falls")
    s = t.sort_values("snr_min_db")
    both = _single_feasible(s) & (~s.bistatic_status.isin(NO_SOLUTION)).to_numpy()
    if both.sum() < 2:
        return _nt("fig9_less_sensitive", "Fig. 9(a)", text, crit, "fewer than two points where both are feasible")
    ys, yb = s.single_haps_sum_rate_bps.to_numpy()[both], s.bistatic_sum_rate_bps.to_numpy()[both]
    d_single, d_bi = float((ys[0] - ys[-1]) / ys[0]), float((yb[0] - yb[-1]) / yb[0])
    ev = f"over {int(both.sum())} common points: single-HAPs falls by {d_single:.2e}, bistatic by {d_bi:.2e}"
    ok = d_single >= CLEAR and d_single >= abs(d_bi) / FAR_BELOW
    return _c("fig9_less_sensitive", "Fig. 9(a)", text, ev, crit, ok,
              min((d_single - CLEAR) / CLEAR, (d_single - abs(d_bi) / FAR_BELOW) / CLEAR))


def conclusion_monotone_decrease(t: pd.DataFrame) -> Claim:
    text = "tightening SNR_min makes the (bistatic) sum rate decrease monotonically towards a lower floor"
    crit = (f"over the feasible bistatic points, every step nonincreasing (to {MONOTONE_RTOL:g} of the rate) and the "
            f"rate at the highest SNR_min ≥ {CLEAR:.0%} below the lowest's")
    f = _feasible(t, "bistatic_status").sort_values("snr_min_db")
    if len(f) < 2:
        return _nt("conclusion_monotone_decrease", "Fig. 9(a)", text, crit, "fewer than two feasible points")
    y = f.bistatic_sum_rate_bps.to_numpy()
    rise = float(np.max(np.diff(y)) / y.max())
    fall = float((y[0] - y[-1]) / y[0])
    ev = f"largest rise between steps {rise:.2e} of the rate; total fall {fall:.2e}"
    ok = rise <= MONOTONE_RTOL and fall >= CLEAR
    return _c("conclusion_monotone_decrease", "Fig. 9(a)", text, ev, crit, ok,
              min((fall - CLEAR) / CLEAR, (MONOTONE_RTOL - rise) / MONOTONE_RTOL))


def fig9_single_floor_rises(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs energy floor increases with SNR_min"
    crit = "single-HAPs floor ratio strictly increasing over the SNR_min sweep"
    s = t.sort_values("snr_min_db")
    r = s.single_haps_floor_ratio.to_numpy()
    if len(r) < 2:
        return _nt("fig9_single_floor_rises", "Fig. 9(b)", text, crit, "fewer than two points")
    return _c("fig9_single_floor_rises", "Fig. 9(b)", text, f"{r[0]:.3g} → {r[-1]:.3g}", crit,
              bool(np.all(np.diff(r) > 0)), float(np.min(np.diff(r)) / np.max(np.abs(r))))


def _crossing_db(s: pd.DataFrame, col: str) -> np.ndarray:
    """Where each point's floor ratio would reach 1 if it scaled linearly with SNR_min (eq 9) [dB]."""
    return s.snr_min_db.to_numpy() - 10 * np.log10(s[col].to_numpy(dtype=float))


def fig9_single_floor_crosses(t: pd.DataFrame) -> Claim:
    text = "the single-HAPs energy floor crosses the budget (1) inside the SNR_min sweep"
    crit = "floor ratio < 1 at the lowest SNR_min and > 1 at the highest"
    s = t.sort_values("snr_min_db")
    lo, hi = float(s.single_haps_floor_ratio.iloc[0]), float(s.single_haps_floor_ratio.iloc[-1])
    cross = _crossing_db(s, "single_haps_floor_ratio")
    return _c("fig9_single_floor_crosses", "Fig. 9(b)", text,
              f"{lo:.3g} at {s.snr_min_db.iloc[0]:g} dB, {hi:.3g} at {s.snr_min_db.iloc[-1]:g} dB; the floor reaches "
              f"the budget at {np.median(cross):.2f} dB (eq 9, linear in SNR_min)", crit,
              lo < 1 < hi, min(-np.log10(lo), np.log10(hi)) if lo > 0 and hi > 0 else -1.0)


def fig9_bistatic_floor_far_below(t: pd.DataFrame) -> Claim:
    text = "the bistatic energy floor remains far below the available energy budget"
    crit = (f"at every point of the SNR_min sweep, the bistatic floor normalized by the budget (Σ L̃_n δ / E^s, Fig. "
            f"9(b)) ≤ {FAR_BELOW:g} ('far below': at most a tenth of the reference)")
    s = t.sort_values("snr_min_db")
    r = s.bistatic_floor_ratio.astype(float)
    if not np.isfinite(r).any():
        return _nt("fig9_bistatic_floor_far_below", "Fig. 9(b)", text, crit, "no point with a bistatic floor")
    worst = float(r.max())
    at = float(s.snr_min_db.iloc[int(np.nanargmax(r.to_numpy()))])
    ev = (f"normalized bistatic floor {float(r.min()):.3g}..{worst:.3g} over {len(r)} points, largest at {at:g} dB "
          f"({worst / FAR_BELOW:.3g} × the 'far below' threshold)")
    return _c("fig9_bistatic_floor_far_below", "Fig. 9(b)", text, ev, crit, bool(np.isfinite(r).all() and
              worst <= FAR_BELOW), float(np.log10(FAR_BELOW / worst)) if np.isfinite(r).all() else -1.0)


def fig9_wider_feasible_region(t: pd.DataFrame) -> Claim:
    text = "the bistatic design has a wider feasible operating region than the single-HAPs benchmark"
    crit = ("over the SNR_min sweep, the bistatic system is feasible at every point where the single-HAPs system is, "
            "and at strictly more points")
    s = t.sort_values("snr_min_db")
    bi = (~s.bistatic_status.isin(NO_SOLUTION)).to_numpy()
    single = _single_feasible(s)
    missing = int(np.sum(single & ~bi))
    ev = (f"bistatic feasible at {int(bi.sum())} of {len(s)} points, single-HAPs at {int(single.sum())}"
          + (f"; {missing} point(s) where only the single-HAPs system is" if missing else ""))
    return _c("fig9_wider_feasible_region", "Fig. 9(a)", text, ev, crit, missing == 0 and bi.sum() > single.sum(),
              float(bi.sum() - single.sum()) if missing == 0 else -float(missing))
