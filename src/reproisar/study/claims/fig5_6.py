"""The claims of Fig. 5 (sum rate against T) and Fig. 6 (against P_max), judged on their sweep tables."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ...core.status import NO_SOLUTION
from ..criteria import (
    ADVANTAGE_FRACTION,
    BINDS_TOL,
    KNEE_FRACTION,
    KNEE_P_MAX_W,
    MONOTONE_RTOL,
    NEARER_FRACTION,
    RAPID_GAIN,
    SATURATION_FRACTION,
)
from .base import Claim, _c, _feasible, _nt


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


def fig5_user_nearer_nadir(t: pd.DataFrame) -> Claim:
    text = "(P1) drives the served ground point closer to the HAPs' ground projection than the communication-only user"
    crit = (f"at every feasible sweep point, the mean beam-centre-to-HAPs-nadir distance ≤ (1 − {NEARER_FRACTION:.0%}) "
            "× the communication-only user's")
    f = _feasible(t)
    if f.empty or "isarac_beam_to_nadir_m" not in f:
        return _nt("fig5_user_nearer_nadir", "Fig. 5", text, crit, "no feasible sweep point with beam geometry")
    ratio = f.isarac_beam_to_nadir_m / f.comm_user_to_nadir_m
    ev = (f"beam centre {f.isarac_beam_to_nadir_m.min():.0f}..{f.isarac_beam_to_nadir_m.max():.0f} m from the nadir, "
          f"user {f.comm_user_to_nadir_m.min():.0f}..{f.comm_user_to_nadir_m.max():.0f} m (ratio ≤ {ratio.max():.2f})")
    return _c("fig5_user_nearer_nadir", "Fig. 5", text, ev, crit, bool((ratio <= 1 - NEARER_FRACTION).all()),
              float(1 - NEARER_FRACTION - ratio.max()))


def fig5_saturation_from_c9(t: pd.DataFrame) -> Claim:
    text = "the saturation is due to C9: the energy budget binds exactly where P_max T exceeds E^s"
    crit = (f"at every feasible point: Σ P δ = E^s (to {BINDS_TOL:g}) where P_max T > E^s, Σ P δ = P_max T (every slot "
            "at the cap) where P_max T < E^s, and at least one point on the binding side")
    f = _feasible(t)
    if f.empty or "isarac_energy_j" not in f:
        return _nt("fig5_saturation_from_c9", "Fig. 5", text, crit, "no feasible point with its energy")
    cap = f.p_max_w * f.duration_s
    es = f.isarac_energy_budget_j
    binding = cap > es * (1 + BINDS_TOL)
    target = np.where(binding, es, cap)
    err = np.abs(f.isarac_energy_j - target) / target
    worst = float(err.max())
    knee = float(es.iloc[0] / f.p_max_w.iloc[0])
    ev = (f"C9 binds at {int(binding.sum())} of {len(f)} points (T > E^s/P_max = {knee:g} s); largest relative "
          f"departure from the Prop. 1 energy {worst:.1e}")
    ok = worst <= BINDS_TOL and bool(binding.any())
    return _c("fig5_saturation_from_c9", "Fig. 5", text, ev, crit, ok,
              (BINDS_TOL - worst) / BINDS_TOL if binding.any() else -1.0)


def _resolvable_drops(f: pd.DataFrame, col: str, gap_col: str | None) -> tuple[np.ndarray, np.ndarray]:
    """Each step's drop of ``col`` along the sorted sweep ``f`` and what the optimizer can resolve there [bit/s]:
    MONOTONE_RTOL of the largest value (the AO's stopping tolerance ξ), or the certified gap of the later point
    (its upper bound minus its rate) if larger. For the global optimum the rate cannot drop (the feasible set of
    (P1) grows with P_max), so U(p2) ≥ R*(p2) ≥ R*(p1) ≥ R(p1): a drop smaller than that gap is no evidence."""
    y = f[col].to_numpy(dtype=float)
    tol = np.full(len(y) - 1, MONOTONE_RTOL * y.max())
    if gap_col is not None and gap_col in f:
        gap = (f[gap_col].to_numpy(dtype=float) - y)[1:]
        tol = np.maximum(tol, np.where(np.isfinite(gap), gap, 0.0))
    return -np.diff(y), tol


def fig6_both_improve(t: pd.DataFrame) -> Claim:
    text = "the sum rate of both systems improves with P_max"
    crit = (f"communication-only and ISARAC rates rising from the lowest to the highest P_max, and no step dropping "
            f"by more than the optimizer resolves: {MONOTONE_RTOL:g} of the rate (ξ), or for ISARAC the later "
            "point's certified gap to its upper bound if larger (tests the optimizer's consistency: for the global "
            "optimum a drop is impossible)")
    f = _feasible(t).sort_values("p_max_w")
    if len(f) < 2:
        return _nt("fig6_both_improve", "Fig. 6", text, crit, "fewer than two feasible points")
    ok, ev, m = True, [], np.inf
    for col, name, gap_col in (("comm_only_sum_rate_bps", "comm-only", None),
                               ("isarac_sum_rate_bps", "ISARAC", "upper_bound_bps")):
        y = f[col].to_numpy()
        drop, tol = _resolvable_drops(f, col, gap_col)
        ok &= bool(np.all(drop <= tol) and y[-1] > y[0])
        m = min(m, (y[-1] - y[0]) / y[0], float(np.min((tol - drop) / y.max())))
        ev.append(f"{name} {y[0] / 1e6:.3f} → {y[-1] / 1e6:.3f} Mbit/s (largest drop {max(drop.max(), 0) / y.max():.1e}"
                  f" of the rate, resolvable {tol.min() / y.max():.1e}..{tol.max() / y.max():.1e})")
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
    crit = (f"no step dropping by more than the optimizer resolves (as fig6_both_improve), and R(max P) − "
            f"R({KNEE_P_MAX_W:g} W) < {KNEE_FRACTION:.0%} of R({KNEE_P_MAX_W:g} W) − R(min P)")
    f = _feasible(t).sort_values("p_max_w")
    if len(f) < 3 or not (f.p_max_w == KNEE_P_MAX_W).any() or f.p_max_w.max() <= KNEE_P_MAX_W \
            or f.p_max_w.min() >= KNEE_P_MAX_W:
        return _nt("fig6_rises_then_saturates", "Fig. 6", text, crit,
                   f"the sweep needs points below, at and above {KNEE_P_MAX_W:g} W")
    y = f.set_index("p_max_w").isarac_sum_rate_bps
    below, above = y[KNEE_P_MAX_W] - y.iloc[0], y.iloc[-1] - y[KNEE_P_MAX_W]
    drop, tol = _resolvable_drops(f, "isarac_sum_rate_bps", "upper_bound_bps")
    ev = (f"gain {y.index[0]:g}→{KNEE_P_MAX_W:g} W: {below / 1e6:.3f} Mbit/s; "
          f"{KNEE_P_MAX_W:g}→{y.index[-1]:g} W: {above:.3g} bit/s; largest drop {max(drop.max(), 0) / y.max():.1e} "
          "of the rate")
    mono = float(np.min((tol - drop) / y.max()))
    knee = KNEE_FRACTION - above / below if below > 0 else -1.0
    return _c("fig6_rises_then_saturates", "Fig. 6", text, ev, crit,
              bool(mono >= 0 and below > 0 and above < KNEE_FRACTION * below), min(knee, mono * 1e3))


def fig6_rapid_low_power(t: pd.DataFrame) -> Claim:
    text = "the sum rate grows rapidly with P_max in the low-power region"
    crit = (f"every sweep point up to {KNEE_P_MAX_W:g} W feasible, and R({KNEE_P_MAX_W:g} W) ≥ (1 + "
            f"{RAPID_GAIN:.0%}) × R(lowest P_max) ('rapidly', read as a clear gain)")
    low = t[t.p_max_w <= KNEE_P_MAX_W].sort_values("p_max_w")
    if len(low) < 2 or not (low.p_max_w == KNEE_P_MAX_W).any():
        return _nt("fig6_rapid_low_power", "Fig. 6", text, crit, f"the sweep needs two points up to {KNEE_P_MAX_W:g} W")
    infeasible = int(low.isarac_status.isin(NO_SOLUTION).sum())
    if infeasible:
        return _c("fig6_rapid_low_power", "Fig. 6", text, f"{infeasible} of {len(low)} low-power points infeasible",
                  crit, False, -float(infeasible))
    y = low.isarac_sum_rate_bps.to_numpy(float)
    gain = float(y[-1] / y[0] - 1)
    ev = f"{low.p_max_w.iloc[0]:g} → {KNEE_P_MAX_W:g} W: {y[0] / 1e6:.3f} → {y[-1] / 1e6:.3f} Mbit/s ({gain:.2%})"
    return _c("fig6_rapid_low_power", "Fig. 6", text, ev, crit, gain >= RAPID_GAIN, (gain - RAPID_GAIN) / RAPID_GAIN)
