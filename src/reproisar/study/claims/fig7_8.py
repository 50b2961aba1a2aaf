"""The claims of Fig. 7 (transmit-power traces) and Fig. 8 (speed traces), judged on the traces table."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.status import NO_SOLUTION
from ..criteria import (
    BINDS_TOL,
    C3_USED,
    CAP_TOL,
    DECLINE_FRACTION,
    HUG_SHARE,
    MARGINAL_FRACTION,
    NONZERO_SHIFT,
    PLATEAU_NEAR,
    SLIGHT_REDUCTION,
    SMALL_SHIFT,
    STABLE_CV,
    VARIES_FRACTION,
)
from .base import Claim, _c, _nt


def _traces_at(t: pd.DataFrame, p_values, min_rows: int = 1):
    """({P_max: feasible trace}, None) or (None, the first P_max without a feasible trace)."""
    out = {}
    for p in p_values:
        d = t[(t.p_max_w == p) & (~t.status.isin(NO_SOLUTION))]
        if len(d) < min_rows:
            return None, p
        out[p] = d
    return out, None


def _all_traces(t: pd.DataFrame) -> dict[float, pd.DataFrame]:
    ok_t = t[~t.status.isin(NO_SOLUTION)]
    return {p: d.sort_values("t_s") for p, d in ok_t.groupby("p_max_w")}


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


def fig7_c4_governs(t: pd.DataFrame, p_values=(45.0, 50.0)) -> Claim:
    text = "at P_max = 45 and 50 W the power is governed by C4 (the SNR constraint) and C8"
    crit = f"for each of these P_max, C4 binds (P_n ≤ (1 + {CAP_TOL:.0%}) L̃_n) in at least one slot"
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return _nt("fig7_c4_governs", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        closest = float((d.power_w / d.sensing_floor_w).min())  # 1 where C4 is tight
        binds = int(np.sum(d.power_w <= (1 + CAP_TOL) * d.sensing_floor_w))
        ev.append(f"{p:g} W: C4 binds in {binds} slot(s); P_n ≥ {closest:.3g} × L̃_n")
        ok &= binds > 0
        m = min(m, ((1 + CAP_TOL) - closest) / CAP_TOL)
    return _c("fig7_c4_governs", "Fig. 7", text, "; ".join(ev), crit, ok, m)


def fig7_c9_binds(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Claim:
    text = "at P_max = 55 and 60 W the energy budget C9 binds"
    crit = f"|Σ P δ − E^s| / E^s ≤ {BINDS_TOL:g} for each of these P_max"
    traces, missing = _traces_at(t, p_values, min_rows=2)
    if traces is None:
        return _nt("fig7_c9_binds", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, worst = [], True, 0.0
    for p, d in traces.items():
        es = float(d.isarac_energy_budget_j.iloc[0])
        e = float(d.power_w.sum() * d.slot_s.iloc[0])
        ev.append(f"{p:g} W: Σ P δ = {e:.3f} J of {es:g} J")
        ok &= abs(e - es) / es <= BINDS_TOL
        worst = max(worst, abs(e - es) / es)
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


def _phases(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first 20 % and the last 50 % of a speed trace (the decline and the plateau)."""
    return v[: max(1, len(v) // 5)], v[len(v) // 2:]


def fig8_declines_then_stabilizes(t: pd.DataFrame) -> Claim:
    text = "the UAV speed declines and then stabilizes"
    crit = (f"for every trace: mean speed of the first 20 % of slots ≥ (1 + {DECLINE_FRACTION:g}) × the mean of the "
            f"last 50 %, the drop larger than the last 50 %'s own peak-to-peak variation, and that plateau's "
            f"coefficient of variation ≤ {STABLE_CV:g}")
    traces = _all_traces(t)
    if not traces:
        return _nt("fig8_declines_then_stabilizes", "Fig. 8", text, crit, "no feasible trace")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        first, last = _phases(d.speed_mps.to_numpy())
        cv, drop, ptp = float(last.std() / last.mean()), first.mean() - last.mean(), float(np.ptp(last))
        ev.append(f"{p:g} W: {first.mean():.1f} → {last.mean():.1f} m/s (plateau cv {cv:.3f}, peak-to-peak "
                  f"{ptp:.1f} m/s)")
        ok &= first.mean() >= (1 + DECLINE_FRACTION) * last.mean() and cv <= STABLE_CV and drop > ptp
        m = min(m, first.mean() / last.mean() - 1 - DECLINE_FRACTION, STABLE_CV - cv, (drop - ptp) / last.mean())
    return _c("fig8_declines_then_stabilizes", "Fig. 8", text, "; ".join(ev), crit, ok, m)


def fig8_plateau_min_power(t: pd.DataFrame) -> Claim:
    text = "the speed converges to a steady value that balances propulsion energy (near the minimum-power speed)"
    crit = (f"for every trace, the mean speed of the last 50 % of slots within {PLATEAU_NEAR:.0%} of argmin_V P(V) "
            "(eq 4)")
    traces = _all_traces(t)
    if not traces or "min_power_speed_mps" not in t:
        return _nt("fig8_plateau_min_power", "Fig. 8", text, crit, "no feasible trace")
    ev, worst = [], 0.0
    for p, d in traces.items():
        vstar = float(d.min_power_speed_mps.iloc[0])
        plateau = float(_phases(d.speed_mps.to_numpy())[1].mean())
        worst = max(worst, abs(plateau - vstar) / vstar)
        ev.append(f"{p:g} W: {plateau:.2f} m/s")
    ev.append(f"minimum-power speed {vstar:.2f} m/s; largest departure {worst:.1%}")
    return _c("fig8_plateau_min_power", "Fig. 8", text, "; ".join(ev), crit, worst <= PLATEAU_NEAR,
              (PLATEAU_NEAR - worst) / PLATEAU_NEAR)


def fig8_c3_binds(t: pd.DataFrame) -> Claim:
    text = "the flight balances propulsion energy with mission endurance: the propulsion budget C3 is used"
    crit = f"for every trace, Σ P(V_n) δ ≥ (1 − {C3_USED:.0%}) × E (C3 binds to a line width)"
    traces = _all_traces(t)
    if not traces or "propulsion_w" not in t:
        return _nt("fig8_c3_binds", "Fig. 8", text, crit, "no feasible trace")
    ev, worst = [], np.inf
    for p, d in traces.items():
        used = float(d.propulsion_w.sum() * d.slot_s.iloc[0] / d.uav_energy_budget_j.iloc[0])
        worst = min(worst, used)
        ev.append(f"{p:g} W: {used:.4f} E")
    return _c("fig8_c3_binds", "Fig. 8", text, "; ".join(ev), crit, worst >= 1 - C3_USED,
              (worst - (1 - C3_USED)) / C3_USED)


def fig8_pmax_marginal(t: pd.DataFrame) -> Claim:
    text = "P_max changes the speed profile only marginally"
    crit = f"RMS difference between any two traces ≤ {MARGINAL_FRACTION:.0%} of the mean speed"
    traces = {p: d.speed_mps.to_numpy() for p, d in _all_traces(t).items()}
    if len(traces) < 2:
        return _nt("fig8_pmax_marginal", "Fig. 8", text, crit, "fewer than two feasible traces")
    keys = sorted(traces)
    worst = max(float(np.sqrt(np.mean((traces[a] - traces[b]) ** 2)) / np.mean(traces[a]))
                for i, a in enumerate(keys) for b in keys[i + 1:])
    return _c("fig8_pmax_marginal", "Fig. 8", text, f"largest relative RMS difference {worst:.2e}", crit,
              worst <= MARGINAL_FRACTION, MARGINAL_FRACTION - worst)


def fig8_ordered_shifts(t: pd.DataFrame) -> Claim:
    text = "higher P_max values yield small shifts in the steady-state speed"
    crit = (f"against the plateau (last 50 %) mean speed at the lowest traced P_max, the plateau at every higher "
            f"traced P_max is shifted by at least {NONZERO_SHIFT:.1%} (a shift the AO computed, not its noise) and "
            f"at most {SMALL_SHIFT:.0%} ('small') of the lowest's plateau; no order among the shifts (l. 1137 states "
            "none)")
    traces = _all_traces(t)
    if len(traces) < 2:
        return _nt("fig8_ordered_shifts", "Fig. 8", text, crit, "fewer than two feasible traces")
    ps = sorted(traces)
    plateau = np.array([_phases(traces[p].speed_mps.to_numpy())[1].mean() for p in ps])
    rel = np.abs(plateau[1:] - plateau[0]) / plateau[0]
    ev = ("plateau " + ", ".join(f"{p:g} W: {v:.4f} m/s" for p, v in zip(ps, plateau))
          + f"; shifts from {ps[0]:g} W: " + ", ".join(f"{x:.1e}" for x in rel) + " of its plateau")
    m = min(float((rel.min() - NONZERO_SHIFT) / NONZERO_SHIFT), float((SMALL_SHIFT - rel.max()) / SMALL_SHIFT))
    return _c("fig8_ordered_shifts", "Fig. 8", text, ev, crit,
              bool(rel.min() >= NONZERO_SHIFT and rel.max() <= SMALL_SHIFT), m)


def fig7_c4_c8_c9_together(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Claim:
    text = "at P_max = 55 and 60 W the power is constrained by C4, C8 and C9 at once"
    crit = (f"for each of these P_max: C9 binds (|Σ P δ − E^s| ≤ {BINDS_TOL:g} E^s), C8 binds in at least one slot "
            f"(P_n ≥ (1 − {CAP_TOL:.0%}) P_max) and C4 in at least one slot (P_n ≤ (1 + {CAP_TOL:.0%}) L̃_n)")
    traces, missing = _traces_at(t, p_values, min_rows=2)
    if traces is None:
        return _nt("fig7_c4_c8_c9_together", "Fig. 7", text, crit, f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        es = float(d.isarac_energy_budget_j.iloc[0])
        c9 = abs(float(d.power_w.sum() * d.slot_s.iloc[0]) - es) / es
        c8 = int(np.sum(d.power_w >= p * (1 - CAP_TOL)))
        c4 = int(np.sum(d.power_w <= (1 + CAP_TOL) * d.sensing_floor_w))
        closest = float((d.power_w / d.sensing_floor_w).min())
        ev.append(f"{p:g} W: C9 to {c9:.1e}, C8 binds in {c8} slot(s), C4 in {c4} (P_n ≥ {closest:.3g} × L̃_n)")
        ok &= c9 <= BINDS_TOL and c8 > 0 and c4 > 0
        m = min(m, ((1 + CAP_TOL) - closest) / CAP_TOL, 1.0 if c8 else -1.0, 1.0 if c9 <= BINDS_TOL else -1.0)
    return _c("fig7_c4_c8_c9_together", "Fig. 7", text, "; ".join(ev), crit, ok, m)


def fig8_lower_pmax_less_margin(t: pd.DataFrame) -> Claim:
    text = "lower P_max values slightly reduce the UAV's adjustment margin (read: its range of speeds)"
    crit = (f"the speed range (max − min) of the trace at the lowest traced P_max is below the highest's by at least "
            f"{NONZERO_SHIFT:.1%} (a difference the AO computed) and at most {SLIGHT_REDUCTION:.0%} ('slightly') of it")
    traces = _all_traces(t)
    if len(traces) < 2:
        return _nt("fig8_lower_pmax_less_margin", "Fig. 8", text, crit, "fewer than two feasible traces")
    lo, hi = min(traces), max(traces)
    r_lo, r_hi = (float(np.ptp(traces[p].speed_mps.to_numpy())) for p in (lo, hi))
    cut = (r_hi - r_lo) / r_hi if r_hi > 0 else 0.0
    ev = f"speed range {r_lo:.2f} m/s at {lo:g} W, {r_hi:.2f} m/s at {hi:g} W ({cut:+.2%} smaller at the lower P_max)"
    return _c("fig8_lower_pmax_less_margin", "Fig. 8", text, ev, crit, NONZERO_SHIFT <= cut <= SLIGHT_REDUCTION,
              min(cut - NONZERO_SHIFT, SLIGHT_REDUCTION - cut) / NONZERO_SHIFT)
