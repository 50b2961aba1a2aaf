"""The figure tables: one :class:`TableSpec` each, built by a pure function of the runs it aggregates.

Every builder takes :class:`~reproisar.study.record.RunRecord` s (and, for Fig. 2, the scenario)
and returns a DataFrame; nothing here solves or writes. The baselines (P9, P_H) and the upper
bounds a table shows were computed in each run's own job and saved in its summary
(:func:`reproisar.study.run_extras.run_extras`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from ..core import coverage, model
from ..core.scenario import Scenario
from .config import all_run_ids, grid_run_ids
from .record import RunRecord


def fig2_haps_orbit(scn: Scenario, runs: Sequence[RunRecord] = ()) -> pd.DataFrame:
    """HAPs orbit, sensing arc and the beam's ground footprint at the arc's start, middle and end."""
    theta = np.linspace(0, 2 * np.pi, 361)
    rows = [pd.DataFrame({"kind": "orbit", "index": np.arange(theta.size),
                          "x_m": scn.haps_radius_m * np.cos(theta), "y_m": scn.haps_radius_m * np.sin(theta),
                          "z_m": scn.haps_altitude_m})]
    p = scn.haps_m
    rows.append(pd.DataFrame({"kind": "sensing_arc", "index": np.arange(len(p)), "x_m": p[:, 0], "y_m": p[:, 1],
                              "z_m": p[:, 2]}))
    half = coverage.half_power_beamwidth_rad(scn.g_t) / 2
    for label, n in (("footprint_start", 0), ("footprint_mid", len(p) // 2), ("footprint_end", len(p) - 1)):
        try:
            fp = coverage.cone_ground_footprint(p[n], scn.comm_user_m, half)
        except ValueError:  # a beam wider than the horizon: no closed footprint to draw (a NaN row says so)
            fp = np.full((1, 2), np.nan)
        rows.append(pd.DataFrame({"kind": label, "index": np.arange(len(fp)), "x_m": fp[:, 0], "y_m": fp[:, 1],
                                  "z_m": 0.0}))
    return pd.concat(rows, ignore_index=True)


def fig3_convergence(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    """True sum rate at each accepted AO iterate of the one run given (variant ``safeguarded``) and of the
    AO variants its job solved (:data:`reproisar.study.run_extras.VARIANTS`), one row per iterate."""
    (r,) = runs
    s = r.summary
    outcomes = [h["outcome"] for h in s["history"]]
    cases = {"safeguarded": {"status": s["status"], "iterations": s["iterations"],
                             "objective_history_bps": s["objective_history_bps"],
                             "rejected_worse": outcomes.count("rejected_worse"),
                             "accepted_worse": outcomes.count("accepted_worse"),
                             "z_span_m": float(np.ptp(r.slots.z_m)) if len(r.slots) else None,
                             "sum_rate_bps": s["sum_rate_bps"], "tol": s["options"]["tol"]}}
    cases.update(s.get("variants") or {})
    frames = []
    for name, v in cases.items():
        h = v["objective_history_bps"] or [None]
        frames.append(pd.DataFrame({
            "variant": name, "iteration": np.arange(len(h)), "sum_rate_bps": h, "status": v["status"],
            "iterations": v["iterations"], "final_sum_rate_bps": v["sum_rate_bps"],
            "rejected_worse": v["rejected_worse"], "accepted_worse": v["accepted_worse"], "z_span_m": v["z_span_m"],
            "tol": v["tol"]}))
    return pd.concat(frames, ignore_index=True)


def _scene_columns(s: Scenario, slots: pd.DataFrame) -> pd.DataFrame:
    """Beam-centre geometry of each slot: distances to the HAPs nadir and the angle off the HAPs boresight
    (the HAPs beam is aimed at the communication-only user, as in Fig. 2)."""
    haps = slots[["haps_x_m", "haps_y_m", "haps_z_m"]].to_numpy()
    beam = slots[["beam_x_m", "beam_y_m"]].to_numpy()
    user = s.comm_user_m
    return pd.DataFrame({
        "beam_to_nadir_m": np.hypot(*(beam - haps[:, :2]).T),
        "comm_user_to_nadir_m": np.hypot(*(user[None, :2] - haps[:, :2]).T),
        "scene_off_boresight_rad": coverage.off_boresight_rad(haps, user, beam),
        "half_beamwidth_rad": coverage.half_power_beamwidth_rad(s.g_t) / 2}, index=slots.index)


def fig4_trajectories(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    """Every slot of every run, with the start q_0 as slot 0 (no beam or HAPs columns on that row), and the
    beam centre's place in the HAPs beam (:func:`_scene_columns`)."""
    frames = []
    for r in runs:
        s = r.scenario
        start = pd.DataFrame({"slot": [0], "t_s": [0.0], "x_m": [s.uav_x0_m], "y_m": [s.uav_y0_m], "z_m": [s.uav_z0_m]})
        sl = r.slots[["slot", "t_s", "x_m", "y_m", "z_m", "beam_x_m", "beam_y_m", "haps_x_m", "haps_y_m",
                      "haps_z_m"]]
        sl = pd.concat([sl, _scene_columns(s, r.slots)], axis=1) if len(sl) else sl
        df = pd.concat([start, sl], ignore_index=True)
        df.insert(0, "duration_s", s.duration_s)
        df.insert(1, "status", r.summary["status"])
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def _sweep(runs: Sequence[RunRecord], param: str) -> pd.DataFrame:
    """Figs. 5 and 6: AO vs communication-only vs the upper bounds, one row per sweep point of ``param``."""
    rows = []
    for r in runs:
        s, scn = r.summary, r.scenario
        rate, ub = s["sum_rate_bps"], s["bounds"]["reachable_bps"]
        geo = _scene_columns(scn, r.slots) if len(r.slots) else None
        other = "p_max_w" if param == "duration_s" else "duration_s"  # both kept: Prop. 1 compares P_max T with E^s
        rows.append({param: getattr(scn, param), "isarac_status": s["status"], other: getattr(scn, other),
                     "isarac_energy_budget_j": scn.isarac_energy_j,
                     "isarac_energy_j": float(r.slots.power_w.sum() * scn.slot_s) if len(r.slots) else None,
                     "isarac_beam_to_nadir_m": None if geo is None else float(geo.beam_to_nadir_m.mean()),
                     "comm_user_to_nadir_m": None if geo is None else float(geo.comm_user_to_nadir_m.mean()),
                     "isarac_sum_rate_bps": rate, "isarac_iterations": s["iterations"],
                     "isarac_reason": s["stop_reason"], "comm_only_status": s["comm_only"]["status"],
                     "comm_only_sum_rate_bps": s["comm_only"]["sum_rate_bps"], "upper_bound_bps": ub,
                     "nadir_bound_bps": s["bounds"]["nadir_bps"],
                     "gap_to_bound_rel": None if rate is None else (ub - rate) / ub, "run_id": r.run_id})
    return pd.DataFrame(rows).sort_values(param, ignore_index=True)


def fig5_sum_rate_vs_T(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    return _sweep(runs, "duration_s")


def fig6_sum_rate_vs_pmax(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    return _sweep(runs, "p_max_w")


def fig7_8_traces(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    """Power, speed and propulsion power per slot for each traced P_max, with the budgets and the
    minimum-power speed (eq 4) the claims compare them with."""
    frames = []
    for r in runs:
        s = r.scenario
        df = r.slots[["slot", "t_s", "power_w", "sensing_floor_w", "speed_mps", "ground_speed_mps",
                      "propulsion_w"]].copy()
        df.insert(0, "p_max_w", s.p_max_w)
        df.insert(1, "status", r.summary["status"])
        df["isarac_energy_budget_j"], df["uav_energy_budget_j"] = s.isarac_energy_j, s.uav_energy_j
        df["slot_s"], df["min_power_speed_mps"] = s.slot_s, model.min_power_speed(s)
        frames.append(df)
    return pd.concat(frames, ignore_index=True)


def fig9_single_haps(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    """Bistatic AO vs single-HAPs (P_H, solved in each run's job on its beam centres) per SNR_min."""
    rows = []
    for r in runs:
        s, single, scn_r = r.summary, r.summary["single_haps"], r.scenario
        if len(r.slots):
            d_h = np.sqrt((r.slots.haps_x_m - r.slots.beam_x_m) ** 2 + (r.slots.haps_y_m - r.slots.beam_y_m) ** 2
                          + r.slots.haps_z_m ** 2)
            spread = float((d_h.max() - d_h.min()) / d_h.mean())
        else:
            spread = None
        rows.append({"snr_min_db": r.scenario.snr_min_db,
                     "kappa": scn_r.p_max_w * scn_r.duration_s / scn_r.isarac_energy_j, "haps_scene_spread": spread,
                     "ao_tol": s["options"]["tol"],
                     "bistatic_status": s["status"], "bistatic_sum_rate_bps": s["sum_rate_bps"],
                     "bistatic_floor_ratio": s["floor_energy_ratio"],
                     "single_haps_status": single["status"], "single_haps_sum_rate_bps": single["sum_rate_bps"],
                     "single_haps_floor_ratio": single["floor_ratio"], "single_haps_reason": single["reason"],
                     "scene": single["scene"], "run_id": r.run_id})
    return pd.DataFrame(rows).sort_values("snr_min_db", ignore_index=True)


def consistency(scn: Scenario, runs: Sequence[RunRecord]) -> pd.DataFrame:
    """One row per run of the set: its status and its physical-consistency report
    (:mod:`reproisar.study.consistency`: the scenario's noise, loss and user; the scene against the HAPs
    footprint and the constraints' regimes, for runs with a solution)."""
    return pd.DataFrame([{"run_id": r.summary["run_id"], "status": r.summary["status"],
                          **r.summary.get("consistency", {})} for r in runs])


@dataclass(frozen=True)
class TableSpec:
    """One figure table: its name (file stem), the config grid its runs come from, its builder, and whether it
    reads the AO variants of :func:`reproisar.study.run_extras.ao_variants` (solved only for a table that reads
    them)."""

    name: str
    grid: str | None  # a key of config 'figures', 'default' (the default run), 'all' (every run) or None (no runs)
    builder: Callable[[Scenario, Sequence[RunRecord]], pd.DataFrame]
    reads_variants: bool = False

    def run_ids(self, cfg: Mapping) -> list[str]:
        if self.grid is None:
            return []
        if self.grid == "all":
            return all_run_ids(cfg)
        return ["default"] if self.grid == "default" else grid_run_ids(cfg, self.grid)


TABLES: dict[str, TableSpec] = {t.name: t for t in (
    TableSpec("fig2_haps_orbit", None, fig2_haps_orbit),
    TableSpec("fig3_convergence", "default", fig3_convergence, reads_variants=True),
    TableSpec("fig4_trajectories", "fig4_durations_s", fig4_trajectories),
    TableSpec("fig5_sum_rate_vs_T", "fig5_durations_s", fig5_sum_rate_vs_T),
    TableSpec("fig6_sum_rate_vs_pmax", "fig6_p_max_w", fig6_sum_rate_vs_pmax),
    TableSpec("fig7_8_traces", "fig7_p_max_w", fig7_8_traces),
    TableSpec("fig9_single_haps", "fig9_snr_min_db", fig9_single_haps),
    TableSpec("consistency", "all", consistency),
)}


def build_tables(scn: Scenario, cfg: Mapping, runs: Mapping[str, RunRecord],
                 names: Sequence[str] | None = None) -> dict[str, pd.DataFrame]:
    """Every table of ``names`` (default: all) from the records ``runs`` (run id -> record)."""
    return {n: TABLES[n].builder(scn, [runs[r] for r in TABLES[n].run_ids(cfg)]) for n in (names or TABLES)}
