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
from ..kinds import KNEE_W, PAPER, PROP1_C9, PROP1_CAP
from .base import DISCRIMINATING, STRUCTURAL, Outcome, claim, judged, untestable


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


def _phases(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first 20 % and the last 50 % of a speed trace (the decline and the plateau)."""
    return v[: max(1, len(v) // 5)], v[len(v) // 2:]


@claim(
    "Fig. 7", "fig7_8_traces",
    claim="at P_max = 45 and 50 W the power stays at the cap",
    criterion=f"≥ {HUG_SHARE:.0%} of slots within {CAP_TOL:.0%} of P_max, for each of these P_max",
    quotes=((1121, ("when $P_{\\max}$ is set to 45 W and 50 W, the transmit-power curve almost always adheres "
                    "closely to the maximum power ceiling")),),
    kind=STRUCTURAL,
    reason=PROP1_CAP + f"; T = {PAPER.duration_s:g} s and E^s = {PAPER.isarac_energy_j:g} J are "
           "not dimensions of the box and the traced P_max are the fixed grid, so κ = P_max T / E^s "
           "≤ 1 at 45 and 50 W on the whole box",
)
def fig7_hugs_cap(t: pd.DataFrame, p_values=(45.0, 50.0)) -> Outcome:
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return untestable(f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        share = float(np.mean(d.power_w >= p * (1 - CAP_TOL)))
        ev.append(f"{p:g} W: {share:.0%} of slots at the cap")
        ok &= share >= HUG_SHARE
        m = min(m, share - HUG_SHARE)
    return judged("; ".join(ev), ok, m)


@claim(
    "Fig. 7", "fig7_8_traces",
    claim="at P_max = 45 and 50 W the power is governed by C4 (the SNR constraint) and C8",
    criterion=f"for each of these P_max, C4 binds (P_n ≤ (1 + {CAP_TOL:.0%}) L̃_n) in at least one slot",
    quotes=((1121, ("at lower maximum power levels, the transmit power is mainly governed by $C4$ (the SNR "
                    "constraint) and $C8$")),),
    kind=DISCRIMINATING,
    reason="whether a sensing floor reaches P_max at 45 or 50 W (near the C4 feasibility edge)",
    demonstrations=("far_start_small_orbit_weak_link_high_floor", "documented_defaults"),
    decided_by=("floor_scale_db", +1),
    depends_on=fig7_hugs_cap,
    reading=(("'mainly governed by C4 (the SNR constraint) and C8' read as: C4 binds in some slot at 45 and 50 W, "
              "besides C8 (the cap, which fig7_hugs_cap shows)"),
             "only the cap shapes the power at 45 and 50 W: the SNR constraint never binds"),
    changes=((3, "judged on its own",
             "judged only where fig7_hugs_cap holds (the observation it explains)",
             ("This indicates that at lower maximum power levels, the transmit power is mainly governed by C4 (l. "
              "1121)")),),
)
def fig7_c4_governs(t: pd.DataFrame, p_values=(45.0, 50.0)) -> Outcome:
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return untestable(f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        closest = float((d.power_w / d.sensing_floor_w).min())  # 1 where C4 is tight
        binds = int(np.sum(d.power_w <= (1 + CAP_TOL) * d.sensing_floor_w))
        ev.append(f"{p:g} W: C4 binds in {binds} slot(s); P_n ≥ {closest:.3g} × L̃_n")
        ok &= binds > 0
        m = min(m, ((1 + CAP_TOL) - closest) / CAP_TOL)
    return judged("; ".join(ev), ok, m)


@claim(
    "Fig. 7", "fig7_8_traces",
    claim="at P_max = 55 and 60 W the energy budget C9 binds",
    criterion=f"|Σ P δ − E^s| / E^s ≤ {BINDS_TOL:g} for each of these P_max",
    quotes=((1122, ("the total-energy budget constraint $C9$ prevents the HAPs from maintaining transmission at "
                    "the peak power level throughout the mission duration")),),
    kind=STRUCTURAL,
    reason=PROP1_C9 + f"; T = {PAPER.duration_s:g} s and E^s are fixed on the box, so κ > 1 "
           f"at 55 and 60 W (P_max > {KNEE_W:g} W) on every scenario",
)
def fig7_c9_binds(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Outcome:
    traces, missing = _traces_at(t, p_values, min_rows=2)
    if traces is None:
        return untestable(f"no feasible trace at {missing:g} W")
    ev, ok, worst = [], True, 0.0
    for p, d in traces.items():
        es = float(d.isarac_energy_budget_j.iloc[0])
        e = float(d.power_w.sum() * d.slot_s.iloc[0])
        ev.append(f"{p:g} W: Σ P δ = {e:.3f} J of {es:g} J")
        ok &= abs(e - es) / es <= BINDS_TOL
        worst = max(worst, abs(e - es) / es)
    return judged("; ".join(ev), ok, (BINDS_TOL - worst) / BINDS_TOL
              if worst <= BINDS_TOL else -worst)


@claim(
    "Fig. 7", "fig7_8_traces",
    claim="at P_max = 55 and 60 W the power is not held at the cap throughout: it varies over time",
    criterion=f"< {HUG_SHARE:.0%} of slots within {CAP_TOL:.0%} of P_max and (max − min)/mean of P ≥ "
              f"{VARIES_FRACTION:.0%}, for each of these P_max",
    quotes=((1122, ("prevents the HAPs from maintaining transmission at the peak power level throughout the "
                    "mission duration")),
            (1122, "the system must dynamically regulate its transmit power over time"),),
    kind=DISCRIMINATING,
    reason="the spread of 1/a_n: the water-filled power varies only on a weak link",
    demonstrations=("kappa_1.2_far_weak", "documented_defaults"),
    decided_by=("user_snr_at_pmax_db", -1),
    changes=((1, "max P < P_max (never touching the cap) and (max − min)/mean ≥ 5 %",
             ("fewer than 90 % of slots within 1 % of P_max (not 'throughout', the complement of 'almost always') "
              "and (max − min)/mean ≥ 1 % ('dynamically regulate')"),
             ("prevents the HAPs from maintaining transmission at the peak power level throughout the mission "
              "duration (l. 1122)")),),
)
def fig7_varies_below_cap(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Outcome:
    traces, missing = _traces_at(t, p_values)
    if traces is None:
        return untestable(f"no feasible trace at {missing:g} W")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        spread = float((d.power_w.max() - d.power_w.min()) / d.power_w.mean())
        share = float(np.mean(d.power_w >= p * (1 - CAP_TOL)))
        m = min(m, HUG_SHARE - share, spread - VARIES_FRACTION)
        ev.append(f"{p:g} W: {d.power_w.min():.4f}..{d.power_w.max():.4f} W (spread {spread:.2e}, {share:.0%} at "
                  "the cap)")
        ok &= share < HUG_SHARE and spread >= VARIES_FRACTION
    return judged("; ".join(ev), ok, m)


@claim(
    "Fig. 7", "fig7_8_traces",
    claim="at P_max = 55 and 60 W the power is constrained by C4, C8 and C9 at once",
    criterion=f"for each of these P_max: C9 binds (|Σ P δ − E^s| ≤ {BINDS_TOL:g} E^s), C8 binds in at least one slot "
              f"(P_n ≥ (1 − {CAP_TOL:.0%}) P_max) and C4 in at least one slot (P_n ≤ (1 + {CAP_TOL:.0%}) L̃_n)",
    quotes=((1122, "transmit power is simultaneously constrained by $C4$, $C8$, and $C9$"),),
    kind=DISCRIMINATING,
    reason=("whether a sensing floor reaches the water-filled power in some slot at 55 and 60 W while another "
            "slot sits at the cap: a weak link with a far start and a high floor"),
    demonstrations=("kappa_1.2_far_weak_high_floor", "documented_defaults"),
    decided_by=("floor_scale_db", +1),
)
def fig7_c4_c8_c9_together(t: pd.DataFrame, p_values=(55.0, 60.0)) -> Outcome:
    traces, missing = _traces_at(t, p_values, min_rows=2)
    if traces is None:
        return untestable(f"no feasible trace at {missing:g} W")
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
    return judged("; ".join(ev), ok, m)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="the UAV speed declines and then stabilizes",
    criterion=f"for every trace: mean speed of the first 20 % of slots ≥ (1 + {DECLINE_FRACTION:g}) × the mean of the "
              f"last 50 %, the drop larger than the last 50 %'s own peak-to-peak variation, and that plateau's "
              f"coefficient of variation ≤ {STABLE_CV:g}",
    quotes=((1136, "the UAV velocity exhibits a consistent decline–stabilization trend"),),
    kind=DISCRIMINATING,
    reason="the start: a far start gives a dash, a near one a flat profile",
    demonstrations=("documented_defaults", "kappa_1.2_far_weak"),
    changes=((2, "first-20 % mean ≥ 1.01 × last-50 % mean, plateau cv ≤ 0.1 (a 1 % drop passed)",
             "the same, and the drop larger than the plateau's own peak-to-peak variation",
             "a consistent decline–stabilization trend (l. 1136)"),),
)
def fig8_declines_then_stabilizes(t: pd.DataFrame) -> Outcome:
    traces = _all_traces(t)
    if not traces:
        return untestable("no feasible trace")
    ev, ok, m = [], True, np.inf
    for p, d in traces.items():
        first, last = _phases(d.speed_mps.to_numpy())
        cv, drop, ptp = float(last.std() / last.mean()), first.mean() - last.mean(), float(np.ptp(last))
        ev.append(f"{p:g} W: {first.mean():.1f} → {last.mean():.1f} m/s (plateau cv {cv:.3f}, peak-to-peak "
                  f"{ptp:.1f} m/s)")
        ok &= first.mean() >= (1 + DECLINE_FRACTION) * last.mean() and cv <= STABLE_CV and drop > ptp
        m = min(m, first.mean() / last.mean() - 1 - DECLINE_FRACTION, STABLE_CV - cv, (drop - ptp) / last.mean())
    return judged("; ".join(ev), ok, m)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="the speed converges to a steady value that balances propulsion energy (near the minimum-power speed)",
    criterion=f"for every trace, the mean speed of the last 50 % of slots within {PLATEAU_NEAR:.0%} of argmin_V P(V) "
              "(eq 4)",
    quotes=((1136, "convergence toward a steady value as the flight enters a stable regime"),
            (1136, "regulates velocity to balance propulsion energy with mission endurance"),),
    kind=DISCRIMINATING,
    reason="whether the plateau is set by the propulsion optimum or by the geometry",
    demonstrations=("documented_defaults", "far_start_small_orbit_weak_link_high_floor"),
    depends_on=fig8_declines_then_stabilizes,
    reading=(("'balance propulsion energy with mission endurance' read as: the plateau sits at the speed of least "
              "propulsion power (eq 4)"),
             "the plateau is set by something else (the geometry, the sensing), not by propulsion"),
    changes=((3, "judged on its own",
             "judged only where fig8_declines_then_stabilizes holds (the convergence it explains)",
             ("This convergence indicates that the optimization framework effectively regulates velocity to "
              "balance propulsion energy with mission endurance (l. 1136)")),),
)
def fig8_plateau_min_power(t: pd.DataFrame) -> Outcome:
    traces = _all_traces(t)
    if not traces or "min_power_speed_mps" not in t:
        return untestable("no feasible trace")
    ev, worst = [], 0.0
    for p, d in traces.items():
        vstar = float(d.min_power_speed_mps.iloc[0])
        plateau = float(_phases(d.speed_mps.to_numpy())[1].mean())
        worst = max(worst, abs(plateau - vstar) / vstar)
        ev.append(f"{p:g} W: {plateau:.2f} m/s")
    ev.append(f"minimum-power speed {vstar:.2f} m/s; largest departure {worst:.1%}")
    return judged("; ".join(ev), worst <= PLATEAU_NEAR, (PLATEAU_NEAR - worst) / PLATEAU_NEAR)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="the flight balances propulsion energy with mission endurance: the propulsion budget C3 is used",
    criterion=f"for every trace, Σ P(V_n) δ ≥ (1 − {C3_USED:.0%}) × E (C3 binds to a line width)",
    quotes=((1136, "balance propulsion energy with mission endurance"),),
    kind=DISCRIMINATING,
    reason="whether the trajectory has a use for more speed than the budget allows",
    demonstrations=("documented_defaults", "far_start_small_orbit_weak_link_high_floor"),
    depends_on=fig8_declines_then_stabilizes,
    reading=("'balance propulsion energy with mission endurance' read as: the propulsion budget C3 is spent",
             "the flight leaves propulsion energy unused: endurance does not limit it here"),
    changes=((3, "judged on its own",
             "judged only where fig8_declines_then_stabilizes holds",
             "the same sentence (l. 1136)"),),
)
def fig8_c3_binds(t: pd.DataFrame) -> Outcome:
    traces = _all_traces(t)
    if not traces or "propulsion_w" not in t:
        return untestable("no feasible trace")
    ev, worst = [], np.inf
    for p, d in traces.items():
        used = float(d.propulsion_w.sum() * d.slot_s.iloc[0] / d.uav_energy_budget_j.iloc[0])
        worst = min(worst, used)
        ev.append(f"{p:g} W: {used:.4f} E")
    return judged("; ".join(ev), worst >= 1 - C3_USED, (worst - (1 - C3_USED)) / C3_USED)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="P_max changes the speed profile only marginally",
    criterion=f"RMS difference between any two traces ≤ {MARGINAL_FRACTION:.0%} of the mean speed",
    quotes=((1135, "variations in $P_{\\max}$ exert only a marginal influence on the overall velocity profile"),),
    kind=DISCRIMINATING,
    reason="whether P_max changes which slots the water-filling favours",
    demonstrations=("documented_defaults", "far_start_small_orbit_weak_link_high_floor"),
)
def fig8_pmax_marginal(t: pd.DataFrame) -> Outcome:
    traces = {p: d.speed_mps.to_numpy() for p, d in _all_traces(t).items()}
    if len(traces) < 2:
        return untestable("fewer than two feasible traces")
    keys = sorted(traces)
    worst = max(float(np.sqrt(np.mean((traces[a] - traces[b]) ** 2)) / np.mean(traces[a]))
                for i, a in enumerate(keys) for b in keys[i + 1:])
    return judged(f"largest relative RMS difference {worst:.2e}", worst <= MARGINAL_FRACTION, MARGINAL_FRACTION - worst)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="higher P_max values yield small shifts in the steady-state speed",
    criterion=f"against the plateau (last 50 %) mean speed at the lowest traced P_max, the plateau at every higher "
              f"traced P_max is shifted by at least {NONZERO_SHIFT:.1%} (a shift the AO computed, not its noise) and "
              f"at most {SMALL_SHIFT:.0%} ('small') of the lowest's plateau; no order among the shifts (l. 1137 states "
              "none)",
    quotes=((1137, "higher values yield small shifts in steady-state velocity"),),
    kind=DISCRIMINATING,
    reason=("whether P_max moves the plateau at all: at 45 and 50 W P ≡ P_max (Prop. 1) and the trajectory step's "
            "maximizer of Σ log(1 + a_n P_max) hardly depends on P_max; where C9 binds (55, 60 W) on a weak link "
            "the water-filling moves power between slots and the plateau shifts"),
    demonstrations=("defaults_toward_far_start_small_orbit_at_0.6", "documented_defaults"),
    decided_by=("user_snr_at_pmax_db", -1),
    changes=((3, ("plateau strictly monotone in P_max, each step ≥ 0.1 % (an order the sentence does not state, no "
              "bound for 'small')"),
             ("every higher traced P_max shifts the plateau from the lowest's by ≥ 0.1 % and ≤ 10 % ('small'), in "
              "any order"),
             "higher values yield small shifts in steady-state velocity (l. 1137)"),),
)
def fig8_ordered_shifts(t: pd.DataFrame) -> Outcome:
    traces = _all_traces(t)
    if len(traces) < 2:
        return untestable("fewer than two feasible traces")
    ps = sorted(traces)
    plateau = np.array([_phases(traces[p].speed_mps.to_numpy())[1].mean() for p in ps])
    rel = np.abs(plateau[1:] - plateau[0]) / plateau[0]
    ev = ("plateau " + ", ".join(f"{p:g} W: {v:.4f} m/s" for p, v in zip(ps, plateau))
          + f"; shifts from {ps[0]:g} W: " + ", ".join(f"{x:.1e}" for x in rel) + " of its plateau")
    m = min(float((rel.min() - NONZERO_SHIFT) / NONZERO_SHIFT), float((SMALL_SHIFT - rel.max()) / SMALL_SHIFT))
    return judged(ev, bool(rel.min() >= NONZERO_SHIFT and rel.max() <= SMALL_SHIFT), m)


@claim(
    "Fig. 8", "fig7_8_traces",
    claim="lower P_max values slightly reduce the UAV's adjustment margin (read: its range of speeds)",
    criterion=(f"the speed range (max − min) of the trace at the lowest traced P_max is below the highest's by at "
               f"least {NONZERO_SHIFT:.1%} (a difference the AO computed) and at most {SLIGHT_REDUCTION:.0%} "
               "('slightly') of it"),
    quotes=((1137, "values slightly reduce the UAV’s adjustment margin"),),
    kind=DISCRIMINATING,
    reason="whether P_max moves the speed profile at all (as fig8_ordered_shifts), and by how much",
    demonstrations=("defaults_toward_far_start_small_orbit_at_0.6", "documented_defaults"),
    decided_by=("user_snr_at_pmax_db", -1),
    reading=("'adjustment margin' read as: the range of speeds the trace uses (max − min)",
             "the lowest P_max does not narrow the speed range, or narrows it by more than 'slightly'"),
)
def fig8_lower_pmax_less_margin(t: pd.DataFrame) -> Outcome:
    traces = _all_traces(t)
    if len(traces) < 2:
        return untestable("fewer than two feasible traces")
    lo, hi = min(traces), max(traces)
    r_lo, r_hi = (float(np.ptp(traces[p].speed_mps.to_numpy())) for p in (lo, hi))
    cut = (r_hi - r_lo) / r_hi if r_hi > 0 else 0.0
    ev = f"speed range {r_lo:.2f} m/s at {lo:g} W, {r_hi:.2f} m/s at {hi:g} W ({cut:+.2%} smaller at the lower P_max)"
    return judged(ev, NONZERO_SHIFT <= cut <= SLIGHT_REDUCTION,
                  min(cut - NONZERO_SHIFT, SLIGHT_REDUCTION - cut) / NONZERO_SHIFT)
