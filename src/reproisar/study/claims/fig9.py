"""The claims of Fig. 9 (bistatic against single-HAPs over SNR_min) and the Conclusion's monotone decrease."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.status import NO_SOLUTION
from ..criteria import CLEAR, DEGRADE_FRACTION, FAR_BELOW, FLAT_FRACTION, MONOTONE_RTOL
from ..kinds import CLIFF
from .base import DISCRIMINATING, STRUCTURAL, Outcome, _feasible, claim, judged, untestable


def _single_feasible(s: pd.DataFrame) -> np.ndarray:
    return (~s.single_haps_status.isin(NO_SOLUTION)).to_numpy()


def _crossing_db(s: pd.DataFrame, col: str) -> np.ndarray:
    """Where each point's floor ratio would reach 1 if it scaled linearly with SNR_min (eq 9) [dB]."""
    return s.snr_min_db.to_numpy() - 10 * np.log10(s[col].to_numpy(dtype=float))


@claim(
    "Fig. 9(a)", "fig9_single_haps",
    claim="the bistatic sum rate stays almost flat over SNR_min",
    criterion=f"feasible at every point and (max − min)/max ≤ {FLAT_FRACTION:.0%}",
    quotes=((1220, ("maintains an almost stable sensing-constrained sum rate over a wide range of "
                    "$\\mathrm{SNR}_{\\min}$ thresholds")),),
    kind=DISCRIMINATING,
    reason="whether the bistatic floor reaches P_max inside the grid (then infeasible points)",
    demonstrations=("documented_defaults", "far_start_small_orbit_weak_link_high_floor"),
    changes=((1, "(max − min)/max ≤ 1 %",
             "(max − min)/max ≤ 10 % ('almost', as every small word)",
             "maintains an almost stable sensing-constrained sum rate (l. 1220)"),),
)
def fig9_bistatic_flat(t: pd.DataFrame) -> Outcome:
    f = _feasible(t, "bistatic_status")
    if f.empty:
        return untestable("no feasible bistatic point")
    y = f.bistatic_sum_rate_bps
    spread = float((y.max() - y.min()) / y.max())
    return judged(f"spread {spread:.2e} over {len(f)} of {len(t)} points feasible",
                  len(f) == len(t) and spread <= FLAT_FRACTION,
                  FLAT_FRACTION - spread if len(f) == len(t) else -float(len(t) - len(f)))


@claim(
    "Fig. 9(a)", "fig9_single_haps",
    claim="the single-HAPs rate degrades as SNR_min grows and then becomes infeasible",
    criterion=f"the rate falls by ≥ {DEGRADE_FRACTION:.0%} from the first to the last feasible point, and the sweep "
              "ends infeasible with no feasible point after the first infeasible one",
    quotes=((1221, ("experiences a clear rate degradation as the SAR SNR requirement becomes more stringent and "
                    "eventually becomes infeasible")),),
    kind=DISCRIMINATING,
    reason=CLIFF,
    demonstrations=("kappa_1.2_far_weak", "documented_defaults"),
    decided_by=("kappa", +1),
    changes=((1, "some step between feasible points drops by > 0.1 %",
             ("the single-HAPs rate falls by ≥ 1 % from its first to its last feasible point ('clear'), then "
              "infeasible"),
             "experiences a clear rate degradation (l. 1221)"),),
)
def fig9_single_degrades_then_infeasible(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    feas = _single_feasible(s)
    if not feas.any():
        return untestable("never feasible")
    y = s.single_haps_sum_rate_bps.to_numpy()[feas]
    drop = float((y[0] - y[-1]) / y[0])
    first_bad = int(np.argmin(feas)) if not feas.all() else len(feas)
    clean = feas.all() or not feas[first_bad:].any()
    ev = (f"falls by {drop:.2e} over the feasible points; infeasible from "
          + (f"{s.snr_min_db.iloc[first_bad]:g} dB" if not feas.all() else "nowhere"))
    return judged(ev, bool(drop >= DEGRADE_FRACTION and not feas.all() and clean),
                  drop - DEGRADE_FRACTION if not feas.all() and clean else -1.0)


@claim(
    "Fig. 9(a)", "fig9_single_haps",
    claim="the bistatic sum rate is much less sensitive to the sensing threshold than the single-HAPs rate",
    criterion=f"over the SNR_min points where both are feasible, the single-HAPs rate falls by ≥ {CLEAR:.0%} and by ≥ "
              f"{1 / FAR_BELOW:g} × what the bistatic rate falls",
    quotes=((1225, ("the communication sum rate of the proposed architecture is much less sensitive to the "
                    "sensing threshold")),),
    kind=DISCRIMINATING,
    reason=CLIFF + ("; where both are feasible and κ ≤ 1 the two rates are equal, so the single-HAPs "
                    "rate cannot fall by the 'clear' threshold there"),
    demonstrations=("kappa_1.2_far_weak", "documented_defaults"),
    decided_by=("kappa", +1),
)
def fig9_less_sensitive(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    both = _single_feasible(s) & (~s.bistatic_status.isin(NO_SOLUTION)).to_numpy()
    if both.sum() < 2:
        return untestable("fewer than two points where both are feasible")
    ys, yb = s.single_haps_sum_rate_bps.to_numpy()[both], s.bistatic_sum_rate_bps.to_numpy()[both]
    d_single, d_bi = float((ys[0] - ys[-1]) / ys[0]), float((yb[0] - yb[-1]) / yb[0])
    ev = f"over {int(both.sum())} common points: single-HAPs falls by {d_single:.2e}, bistatic by {d_bi:.2e}"
    ok = d_single >= CLEAR and d_single >= abs(d_bi) / FAR_BELOW
    return judged(ev, ok, min((d_single - CLEAR) / CLEAR, (d_single - abs(d_bi) / FAR_BELOW) / CLEAR))


@claim(
    "Fig. 9(b)", "fig9_single_haps",
    claim="the single-HAPs energy floor crosses the budget (1) inside the SNR_min sweep",
    criterion="floor ratio < 1 at the lowest SNR_min and > 1 at the highest",
    quotes=((1208, "values above one indicate infeasibility under the available ISARAC energy budget"),
            (1221, ("eventually becomes infeasible when the required sensing energy exceeds the available ISARAC "
                    "energy budget")),),
    kind=DISCRIMINATING,
    reason="where the grid ends against the crossing SNR_min (linear in SNR_min, eq 9)",
    demonstrations=("documented_defaults", "far_start_narrow_band_high_floor"),
)
def fig9_single_floor_crosses(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    lo, hi = float(s.single_haps_floor_ratio.iloc[0]), float(s.single_haps_floor_ratio.iloc[-1])
    cross = _crossing_db(s, "single_haps_floor_ratio")
    ev = (f"{lo:.3g} at {s.snr_min_db.iloc[0]:g} dB, {hi:.3g} at {s.snr_min_db.iloc[-1]:g} dB; the floor reaches "
          f"the budget at {np.median(cross):.2f} dB (eq 9, linear in SNR_min)")
    return judged(ev, lo < 1 < hi, min(-np.log10(lo), np.log10(hi)) if lo > 0 and hi > 0 else -1.0)


@claim(
    "Fig. 9(b)", "fig9_single_haps",
    claim="the single-HAPs energy floor increases with SNR_min",
    criterion="single-HAPs floor ratio strictly increasing over the SNR_min sweep",
    quotes=((1223, ("leading to a rapidly increasing sensing-induced transmit-energy floor as the "
                    "$\\mathrm{SNR}_{\\min}$ increases")),),
    kind=STRUCTURAL,
    reason=("L^H_n = SNR_min d_H,n⁴ / ζ_H (eq 9, monostatic), so the floor ratio of grid point k + 1 over that of "
            "k is 10^(5/10) Σ d_k+1,n⁴ / Σ d_k,n⁴; the HAPs positions are the same in every run. The single-HAPs "
            "scene of a run is its bistatic beam centres, each within the beam reach of slot n from the UAV's "
            "start (solve.bounds.beam_reach_m with the propulsion budget's mean-speed bound), or, where the "
            "bistatic run has no solution, the communication-only user at the orbit centre, at horizontal "
            "distance r from every HAPs position. For each pair of scenes Σ d_k,n⁴ / Σ d_k+1,n⁴ is bounded by the "
            "box's extremes (the orbit radius, the start's distance, z_0): per slot where both are beam centres, "
            "summed over the slots where run k's beam centres meet run k + 1's orbit centre (per slot that bound "
            "exceeds the grid's factor, the last slots reaching farthest); "
            "single_haps.single_floor_step_cases() computes each, all below the grid's factor 10^(5/10) on the "
            "whole box, so the ratio rises at every step"),
    changes=((1, "(no claim)",
             "single-HAPs floor ratio strictly increasing in SNR_min",
             "a rapidly increasing sensing-induced transmit-energy floor (l. 1223)"),),
)
def fig9_single_floor_rises(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    r = s.single_haps_floor_ratio.to_numpy()
    if len(r) < 2:
        return untestable("fewer than two points")
    return judged(f"{r[0]:.3g} → {r[-1]:.3g}", bool(np.all(np.diff(r) > 0)),
                  float(np.min(np.diff(r)) / np.max(np.abs(r))))


@claim(
    "Fig. 9(b)", "fig9_single_haps",
    claim="the bistatic energy floor remains far below the available energy budget",
    criterion=f"at every point of the SNR_min sweep, the bistatic floor normalized by the budget (Σ L̃_n δ / E^s, Fig. "
              f"9(b)) ≤ {FAR_BELOW:g} ('far below': at most a tenth of the reference)",
    quotes=((1225, "remains far below the available energy budget"),),
    kind=DISCRIMINATING,
    reason=("the floor scale: SNR_min at the grid's top over the bistatic ζ (processing gain, wavelength) and "
            "d_H,n² d_U,n², against E^s/T"),
    demonstrations=("far_low_start_slow_haps_low_floor", "documented_defaults"),
    decided_by=("processing_gain_db", +1),
    changes=((2, "bistatic floor ratio ≤ 0.1 at every point of the grid (decided by where the grid ends)",
             ("grid-free: single-HAPs floor ≥ 10 × the bistatic floor at every point (both scale with SNR_min, eq "
              "9), so the bistatic floor is ≤ a tenth of the budget where the single-HAPs floor reaches it"),
             "remains far below the available energy budget (l. 1225)"),
             (3, ("grid-free: single-HAPs floor ≥ 10 × the bistatic floor (a geometric ratio, ≥ 200 on the whole box "
              "by construction)"),
             "the normalized bistatic floor ≤ 0.1 of the budget at every point of the fixed SNR_min grid",
             "remains far below the available energy budget (l. 1225)"),),
)
def fig9_bistatic_floor_far_below(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    r = s.bistatic_floor_ratio.astype(float)
    if not np.isfinite(r).any():
        return untestable("no point with a bistatic floor")
    worst = float(r.max())
    at = float(s.snr_min_db.iloc[int(np.nanargmax(r.to_numpy()))])
    ev = (f"normalized bistatic floor {float(r.min()):.3g}..{worst:.3g} over {len(r)} points, largest at {at:g} dB "
          f"({worst / FAR_BELOW:.3g} × the 'far below' threshold)")
    return judged(ev, bool(np.isfinite(r).all() and
              worst <= FAR_BELOW), float(np.log10(FAR_BELOW / worst)) if np.isfinite(r).all() else -1.0)


@claim(
    "Fig. 9(a)", "fig9_single_haps",
    claim="the bistatic design has a wider feasible operating region than the single-HAPs benchmark",
    criterion="over the SNR_min sweep, the bistatic system is feasible at every point where the single-HAPs system is, "
              "and at strictly more points",
    quotes=((1226, "the proposed dual-platform design provides a wider feasible operating region"),
            (1231, "a wider feasible operating region under stringent SAR SNR requirements"),),
    kind=STRUCTURAL,
    reason=("the single-HAPs system is judged on the bistatic run's beam centres where that run has a solution, else "
            "on the orbit centre; a bistatic run without a solution carries a certificate (phase I finding a start "
            "wherever none applies: the solver's premise). On the whole box no certificate independent of SNR_min "
            "applies (C6, C3, C5 at the corners of z_0 and B), and the single-HAPs floor at the orbit centre is "
            "more than the bistatic floor's certified lower bound in every slot, so a C4 certificate makes the "
            "single-HAPs system infeasible too: the bistatic run has a solution wherever the single-HAPs system is "
            "feasible. No C4 certificate applies at the grid's lowest SNR_min, and on the same scene the "
            "single-HAPs floor is at least H² cos²α / z_max² times the bistatic one, more than the grid's step, "
            "while at the grid's top the single-HAPs floor exceeds the budget: the bistatic run has a solution at "
            "the lowest point or at the first point where the single-HAPs system turns infeasible, strictly more "
            "points. study.wider_region.wider_region_premises() computes each premise's margin on the box"),
)
def fig9_wider_feasible_region(t: pd.DataFrame) -> Outcome:
    s = t.sort_values("snr_min_db")
    bi = (~s.bistatic_status.isin(NO_SOLUTION)).to_numpy()
    single = _single_feasible(s)
    missing = int(np.sum(single & ~bi))
    ev = (f"bistatic feasible at {int(bi.sum())} of {len(s)} points, single-HAPs at {int(single.sum())}"
          + (f"; {missing} point(s) where only the single-HAPs system is" if missing else ""))
    return judged(ev, missing == 0 and bi.sum() > single.sum(),
                  float(bi.sum() - single.sum()) if missing == 0 else -float(missing))


@claim(
    "Fig. 9(a)", "fig9_single_haps",
    claim="tightening SNR_min makes the (bistatic) sum rate decrease monotonically towards a lower floor",
    criterion=f"over the feasible bistatic points, every step nonincreasing (to {MONOTONE_RTOL:g} of the rate) and the "
              f"rate at the highest SNR_min ≥ {CLEAR:.0%} below the lowest's",
    quotes=((1232, ("tightening the imaging SNR threshold reduces the degrees of freedom for "
                    "communication-oriented power allocation, thereby causing the sum rate to monotonically "
                    "decrease and approach a lower performance floor")),),
    kind=DISCRIMINATING,
    reason="whether C4 binds in (P8) near the bistatic feasibility edge inside the grid",
    demonstrations=("wide_orbit_weak_link_low_floor", "documented_defaults"),
    decided_by=("processing_gain_db", -1),
)
def conclusion_monotone_decrease(t: pd.DataFrame) -> Outcome:
    f = _feasible(t, "bistatic_status").sort_values("snr_min_db")
    if len(f) < 2:
        return untestable("fewer than two feasible points")
    y = f.bistatic_sum_rate_bps.to_numpy()
    rise = float(np.max(np.diff(y)) / y.max())
    fall = float((y[0] - y[-1]) / y[0])
    ev = f"largest rise between steps {rise:.2e} of the rate; total fall {fall:.2e}"
    ok = rise <= MONOTONE_RTOL and fall >= CLEAR
    return judged(ev, ok, min((fall - CLEAR) / CLEAR, (MONOTONE_RTOL - rise) / MONOTONE_RTOL))
