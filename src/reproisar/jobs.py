"""File-level entry points shared by the Snakemake scripts and the command line.

Each function reads its inputs from files, calls the solver library and
writes tables; the workflow scripts are one call each. Nothing here does
math beyond assembling tables from what the library computed.

Run ids name one AO run by the single scenario parameter it changes:
``default`` or ``<parameter>=<value>`` (e.g. ``duration_s=20``,
``snr_min_db=-10``); a value equal to the configured default maps to
``default``, so a point shared by several figures is solved once.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from .output import io

from .core import model
from .core import physics as ph
from .solve.ao import AOOptions, AOResult, IterationRecord, ProblemTooLarge, check_problem_size, run_ao
from .solve.baselines import communication_only, single_haps_isarac
from .solve.bounds import sum_rate_upper_bound
from .core.scenario import SPECS, Provenance, Scenario, ScenarioError, load_yaml, parse_assignment
from .core.status import NO_SOLUTION, SOLVED
from .solve.trajectory import Errata

CONFIG_KEYS = {"scenario", "ao", "figures"}
AO_KEYS = {"tol", "max_iter", "trust_region_m", "trust_region_min_m", "trust_region_max_m", "trust_region_grow",
           "trust_region_shrink", "feasibility_tol", "memory_limit_gib", "heading_rad", "heading_model", "dpp",
           "errata"}
FIGURE_KEYS = {"fig4_durations_s", "fig5_durations_s", "fig6_p_max_w", "fig7_p_max_w", "fig9_snr_min_db"}
FIGURE_PARAM = {"fig4_durations_s": "duration_s", "fig5_durations_s": "duration_s", "fig6_p_max_w": "p_max_w",
                "fig7_p_max_w": "p_max_w", "fig9_snr_min_db": "snr_min_db"}


class ConfigError(ValueError):
    """A workflow configuration value is invalid."""


# ----------------------------------------------------------------------------- config
def validate_config(cfg: Mapping[str, Any], origin: str = "config") -> dict[str, Any]:
    """Check every key and value of the workflow config; returns it with defaults filled in."""
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"{origin}: the config must be a mapping; got {type(cfg).__name__}")
    unknown = sorted(set(cfg) - CONFIG_KEYS)
    if unknown:
        raise ConfigError(f"{origin}: unknown key(s) {unknown}; expected {sorted(CONFIG_KEYS)}")
    out = {"scenario": dict(cfg.get("scenario") or {}), "ao": dict(cfg.get("ao") or {}),
           "figures": dict(cfg.get("figures") or {})}
    base_scenario(out)  # validates the scenario overrides
    bad = sorted(set(out["ao"]) - AO_KEYS)
    if bad:
        raise ConfigError(f"{origin}: unknown ao key(s) {bad}; expected {sorted(AO_KEYS)}")
    ao_options(out)  # validates the values
    bad = sorted(set(out["figures"]) - FIGURE_KEYS)
    if bad:
        raise ConfigError(f"{origin}: unknown figures key(s) {bad}; expected {sorted(FIGURE_KEYS)}")
    missing = sorted(FIGURE_KEYS - set(out["figures"]))
    if missing:
        raise ConfigError(f"{origin}: figures needs every grid; missing {missing}")
    opts = ao_options(out)
    for key, values in out["figures"].items():
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{origin}: figures.{key} must be a non-empty list; got {values!r}")
        for v in values:
            rid = run_id(out, FIGURE_PARAM[key], v)  # validates each point as a scenario
            try:
                check_problem_size(scenario_for(out, rid), opts)
            except ProblemTooLarge as exc:
                raise ConfigError(f"{origin}: figures.{key} point {v!r}: {exc}") from None
    return out


def load_config(path: str | Path) -> dict[str, Any]:
    path = Path(path)
    try:
        data = load_yaml(path)
    except ScenarioError as exc:
        raise ConfigError(str(exc)) from None
    return validate_config(data or {}, str(path))


def base_scenario(cfg: Mapping[str, Any]) -> Scenario:
    """The library defaults with the config's ``scenario`` overrides."""
    try:
        return Scenario.from_dict(cfg.get("scenario") or {}, origin="the workflow config")
    except ScenarioError as exc:
        raise ConfigError(f"scenario: {exc}") from exc


def ao_options(cfg: Mapping[str, Any]) -> AOOptions:
    o = dict(cfg.get("ao") or {})
    errata = o.pop("errata", None) or {}
    try:
        return AOOptions(errata=Errata(**errata), **o)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"ao: {exc}") from exc


def _fmt(v: float) -> str:
    return f"{float(v):g}"


def run_id(cfg: Mapping[str, Any], param: str, value: float) -> str:
    """Canonical id of the run that sets ``param`` to ``value`` on the config's base scenario."""
    if param not in SPECS:
        raise ConfigError(f"unknown scenario parameter {param!r} in a run id")
    base = base_scenario(cfg)
    try:
        base.replace(**{param: value})
    except ScenarioError as exc:
        raise ConfigError(f"run {param}={value!r}: {exc}") from None
    if float(value) == getattr(base, param):
        return "default"
    return f"{param}={_fmt(value)}"


def parse_run_id(rid: str) -> dict[str, float]:
    """``default`` → {}; ``<parameter>=<value>`` → {parameter: value}."""
    if rid == "default":
        return {}
    try:
        name, value = parse_assignment(rid)
    except ScenarioError as exc:
        raise ConfigError(f"run id {rid!r} is neither 'default' nor '<parameter>=<value>': {exc}") from exc
    return {name: value}


def figure_run_ids(cfg: Mapping[str, Any], key: str) -> list[str]:
    return [run_id(cfg, FIGURE_PARAM[key], v) for v in cfg["figures"][key]]


def all_run_ids(cfg: Mapping[str, Any]) -> list[str]:
    ids = ["default"]
    for key in sorted(FIGURE_KEYS):
        ids += figure_run_ids(cfg, key)
    return sorted(set(ids), key=ids.index)


def scenario_for(cfg: Mapping[str, Any], rid: str) -> Scenario:
    base = base_scenario(cfg)
    over = parse_run_id(rid)
    if not over:
        return base
    (name, value), = over.items()
    prov = dict(base.provenance)

    prov[name] = Provenance("assumed", f"sweep point of run {rid}")
    return Scenario(provenance=prov, **{**base.values(), name: value})


# ----------------------------------------------------------------------------- one run
def progress_printer(stream=None, prefix: str = "") -> Callable[[IterationRecord], None]:
    """A progress callback printing one line per (P8) solve."""

    def _p(r: IterationRecord) -> None:
        s = stream if stream is not None else sys.stdout
        tag = "accepted" if r.accepted else "rejected"
        cand = "-" if r.candidate_bps is None else f"{r.candidate_bps / 1e6:.6f}"
        print(f"{prefix}iter {r.iteration:3d}.{r.attempt}  sum rate {r.objective_bps / 1e6:.6f} Mbit/s  "
              f"candidate {cand}  {r.solver_status:8s} {tag}  trust region {r.trust_region_m:8.3g} m  "
              f"solve {r.solve_s * 1e3:6.1f} ms  {r.note}", file=s, flush=True)

    return _p


def run_scenario(scn: Scenario, options: AOOptions, outdir: str | Path, recording_path: str | Path | None,
                 rid: str, log=None) -> AOResult:
    """Run the AO on ``scn`` and write the run contract (+ recording). Infeasible runs are written too."""
    from .output.recording import write_recording

    out = log if log is not None else sys.stdout
    print(f"[{rid}] scenario (N = {scn.n_slots} slots):\n{scn.table()}\n", file=out, flush=True)
    res = run_ao(scn, options, progress=progress_printer(out, f"[{rid}] "))
    rate = "-" if res.sum_rate_bps is None else f"{res.sum_rate_bps / 1e6:.6f} Mbit/s"
    print(f"[{rid}] {res.status}: {res.stop_reason}; sum rate {rate}; {res.iterations} iterations, "
          f"{len(res.history)} P8 solves, {res.wall_s:.3f} s", file=out, flush=True)
    if res.feasibility is not None:
        print(f"[{rid}] feasibility check: {res.feasibility.summary()}", file=out, flush=True)
    io.write_run(res, outdir, rid)
    if recording_path is not None:
        write_recording(res, recording_path, rid)
    return res


def run_point(cfg: Mapping[str, Any], rid: str, outdir, recording_path, log_path=None) -> AOResult:
    """One sweep point of the workflow."""
    cfg = validate_config(cfg)
    if log_path is None:
        return run_scenario(scenario_for(cfg, rid), ao_options(cfg), outdir, recording_path, rid)
    with open(log_path, "w") as log:
        return run_scenario(scenario_for(cfg, rid), ao_options(cfg), outdir, recording_path, rid, log)


# ----------------------------------------------------------------------------- tables
def _summary(run_dir) -> dict:
    """The run's summary after :func:`reproisar.io.verify_run` (a partial run is never aggregated)."""
    return io.verify_run(run_dir)


def table_fig2(cfg: Mapping[str, Any], out_csv) -> pd.DataFrame:
    """HAPs orbit, sensing arc and the beam's ground footprint at the arc's start, middle and end."""
    scn = base_scenario(validate_config(cfg))
    theta = np.linspace(0, 2 * np.pi, 361)
    rows = [pd.DataFrame({"kind": "orbit", "index": np.arange(theta.size),
                          "x_m": scn.haps_radius_m * np.cos(theta), "y_m": scn.haps_radius_m * np.sin(theta),
                          "z_m": scn.haps_altitude_m})]
    p = model.haps_orbit(scn)
    rows.append(pd.DataFrame({"kind": "sensing_arc", "index": np.arange(len(p)), "x_m": p[:, 0], "y_m": p[:, 1],
                              "z_m": p[:, 2]}))
    half = ph.half_power_beamwidth_rad(scn.g_t) / 2
    for label, n in (("footprint_start", 0), ("footprint_mid", len(p) // 2), ("footprint_end", len(p) - 1)):
        fp = ph.cone_ground_footprint(p[n], model.comm_user(scn), half)
        rows.append(pd.DataFrame({"kind": label, "index": np.arange(len(fp)), "x_m": fp[:, 0], "y_m": fp[:, 1],
                                  "z_m": 0.0}))
    df = pd.concat(rows, ignore_index=True)
    io.write_table(df, out_csv)
    return df


def table_fig3(run_dir, out_csv) -> pd.DataFrame:
    s = _summary(run_dir)
    h = s["objective_history_bps"]
    df = pd.DataFrame({"iteration": np.arange(len(h)), "sum_rate_bps": h, "status": s["status"]})
    io.write_table(df, out_csv)
    return df


def _read_run(run_dir) -> tuple[Scenario, dict, pd.DataFrame]:
    """The scenario, summary and slot table of one run folder."""
    d = Path(run_dir)
    s = _summary(d)
    slots = pd.read_csv(d / "slots.csv")
    if len(slots) != s["files"]["slots.csv"]["rows"]:
        raise io.RunOutputError(f"{d / 'slots.csv'}: {len(slots)} rows, summary.json records "
                                f"{s['files']['slots.csv']['rows']}")
    return io.read_scenario(d / "scenario.json"), s, slots


def table_fig4(run_dirs: Iterable, out_csv) -> pd.DataFrame:
    frames = []
    for d in run_dirs:
        scn, s, df = _read_run(d)
        start = pd.DataFrame({"slot": [0], "t_s": [0.0], "x_m": [scn.uav_x0_m], "y_m": [scn.uav_y0_m],
                              "z_m": [scn.uav_z0_m]})
        df = pd.concat([start, df], ignore_index=True)
        df.insert(0, "duration_s", scn.duration_s)
        df.insert(1, "status", s["status"])
        frames.append(df)
    out = pd.concat(frames, ignore_index=True)
    io.write_table(out, out_csv)
    return out


def _sweep(run_dirs: Iterable, out_csv, param: str) -> pd.DataFrame:
    """Figs. 5 and 6: AO vs communication-only vs the upper bound, one row per sweep point of ``param``."""
    rows = []
    for d in run_dirs:
        scn, s, _ = _read_run(d)
        comm = communication_only(scn)
        ub = sum_rate_upper_bound(scn, "reachable").sum_rate_bps
        rate = s["sum_rate_bps"]
        rows.append({param: getattr(scn, param), "isarac_status": s["status"],
                     "isarac_sum_rate_bps": rate, "isarac_iterations": s["iterations"],
                     "isarac_reason": s["stop_reason"], "comm_only_status": comm.status,
                     "comm_only_sum_rate_bps": comm.sum_rate_bps, "upper_bound_bps": ub,
                     "nadir_bound_bps": sum_rate_upper_bound(scn, "nadir").sum_rate_bps,
                     "gap_to_bound_rel": None if rate is None else (ub - rate) / ub, "run_id": s["run_id"]})
    df = pd.DataFrame(rows).sort_values(param, ignore_index=True)
    io.write_table(df, out_csv)
    return df


def table_fig7_8(run_dirs, out_csv) -> pd.DataFrame:
    frames = []
    for d in run_dirs:
        scn, s, slots = _read_run(d)
        df = slots[["slot", "t_s", "power_w", "sensing_floor_w", "speed_mps", "ground_speed_mps"]].copy()
        df.insert(0, "p_max_w", scn.p_max_w)
        df.insert(1, "status", s["status"])
        frames.append(df)
    out = pd.concat(frames, ignore_index=True)
    io.write_table(out, out_csv)
    return out


def table_fig9(run_dirs, out_csv) -> pd.DataFrame:
    """Bistatic AO vs single-HAPs (P_H) per SNR_min; P_H is solved on the bistatic run's beam centres."""
    rows = []
    for d in run_dirs:
        scn, s, slots = _read_run(d)
        scene = slots[["beam_x_m", "beam_y_m"]].to_numpy() if len(slots) else None
        single = single_haps_isarac(scn, scene)
        rows.append({"snr_min_db": scn.snr_min_db,
                     "bistatic_status": s["status"], "bistatic_sum_rate_bps": s["sum_rate_bps"],
                     "bistatic_floor_ratio": s["floor_energy_ratio"],
                     "single_haps_status": single.status, "single_haps_sum_rate_bps": single.sum_rate_bps,
                     "single_haps_floor_ratio": single.floor_energy_ratio,
                     "single_haps_reason": single.reason, "scene": "bistatic beam centres" if scene is not None
                     else "communication-only user", "run_id": s["run_id"]})
    df = pd.DataFrame(rows).sort_values("snr_min_db", ignore_index=True)
    io.write_table(df, out_csv)
    return df


def check_outputs(run_dirs: Iterable, recordings: Mapping[str, Any] | None = None) -> list[str]:
    """Problems a CI run should fail on: a missing, partial or edited file, a recording that does not
    read back with the run's slots, or an unexplained status. ``recordings``: run folder -> .rrd path."""
    problems = []
    for d in run_dirs:
        d = Path(d)
        try:
            s = io.verify_run(d)
        except io.RunOutputError as exc:
            problems.append(str(exc))
            continue
        rec = (recordings or {}).get(str(d))
        if rec is not None:
            from .output.recording import RecordingError, verify_recording

            try:
                verify_recording(rec, s["files"]["slots.csv"]["rows"] if s["status"] in SOLVED else 0)
            except RecordingError as exc:
                problems.append(str(exc))
        allowed = SOLVED + NO_SOLUTION
        if d.parent.name == "errata":  # diagnostic runs may end with violations, by design
            allowed += ("violates_constraints",)
        if s["status"] not in allowed:
            problems.append(f"{d}: status {s['status']!r}: {s['stop_reason']}")
        if s["status"] in NO_SOLUTION and not (s.get("infeasible_constraint") and s.get("evidence")):
            problems.append(f"{d}: {s['status']} without a named constraint and its evidence")
    return problems


def invalidate_corrupt_runs(run_dirs: Iterable, recordings: Mapping[str, Any] | None = None,
                           out=None) -> list[str]:
    """Delete the summary.json of every existing run folder that fails :func:`reproisar.io.verify_run`
    (and of every run whose recording fails :func:`reproisar.recording.verify_recording`), so that the
    next ``snakemake`` reruns it; returns one line per run invalidated. Missing runs are left alone
    (Snakemake builds them anyway)."""
    lines = []
    for d in map(Path, run_dirs):
        if not (d / "summary.json").exists():
            continue
        try:
            s = io.verify_run(d)
            rec = (recordings or {}).get(str(d))
            if rec is not None and Path(rec).exists():
                from .output.recording import RecordingError, verify_recording

                try:
                    verify_recording(rec, s["files"]["slots.csv"]["rows"] if s["status"] in SOLVED else 0)
                except RecordingError as exc:
                    raise io.RunOutputError(str(exc)) from None
        except io.RunOutputError as exc:
            (d / "summary.json").unlink()
            lines.append(f"rebuilding {d}: {exc}")
    for line in lines:
        print(line, file=out if out is not None else sys.stderr)
    return lines


TABLES = ("fig2_haps_orbit", "fig3_convergence", "fig4_trajectories", "fig5_sum_rate_vs_T", "fig6_sum_rate_vs_pmax",
          "fig7_8_traces", "fig9_single_haps")


def make_table(name: str, cfg: Mapping[str, Any], run_dirs: Iterable, out_csv) -> pd.DataFrame:
    """Build the named figure table from the given run directories."""
    run_dirs = list(run_dirs)
    if name == "fig2_haps_orbit":
        return table_fig2(cfg, out_csv)
    if name == "fig3_convergence":
        (d,) = run_dirs
        return table_fig3(d, out_csv)
    builders = {"fig4_trajectories": table_fig4,
                "fig5_sum_rate_vs_T": lambda dirs, out: _sweep(dirs, out, "duration_s"),
                "fig6_sum_rate_vs_pmax": lambda dirs, out: _sweep(dirs, out, "p_max_w"),
                "fig7_8_traces": table_fig7_8,
                "fig9_single_haps": table_fig9}
    if name not in builders:
        raise ValueError(f"unknown table {name!r}; expected one of {sorted(TABLES)}")
    return builders[name](run_dirs, out_csv)


#: figure name -> the table it is drawn from
FIGURES = {
    "fig2_haps_orbit": "fig2_haps_orbit",
    "fig3_convergence": "fig3_convergence",
    "fig4_trajectories": "fig4_trajectories",
    "fig5_sum_rate_vs_T": "fig5_sum_rate_vs_T",
    "fig6_sum_rate_vs_pmax": "fig6_sum_rate_vs_pmax",
    "fig7_power_traces": "fig7_8_traces",
    "fig8_speed_traces": "fig7_8_traces",
    "fig9a_sum_rate_vs_snrmin": "fig9_single_haps",
    "fig9b_energy_floor": "fig9_single_haps",
}


def make_figure(name: str, table_csv, outputs: Sequence) -> None:
    """Draw the named figure from its table (and nothing else)."""
    from .output import plotting

    t = pd.read_csv(table_csv)
    draw = {"fig2_haps_orbit": plotting.fig2, "fig3_convergence": plotting.fig3, "fig4_trajectories": plotting.fig4,
            "fig5_sum_rate_vs_T": plotting.fig5, "fig6_sum_rate_vs_pmax": plotting.fig6,
            "fig7_power_traces": plotting.fig7, "fig8_speed_traces": plotting.fig8,
            "fig9a_sum_rate_vs_snrmin": plotting.fig9a, "fig9b_energy_floor": plotting.fig9b}
    if name not in draw:
        raise ValueError(f"unknown figure {name!r}; expected one of {sorted(FIGURES)}")
    draw[name](t, list(outputs))


def run_status_report(run_dirs: Iterable) -> str:
    """One line per run: id, status, sum rate, iterations, stop reason."""
    lines = [f"{'run_id':28s} {'status':14s} {'sum_rate_Mbps':>14s} {'iters':>5s}  reason"]
    for d in run_dirs:
        s = _summary(d)
        rate = "-" if s["sum_rate_bps"] is None else f"{s['sum_rate_bps'] / 1e6:.6f}"
        lines.append(f"{s['run_id']:28s} {s['status']:14s} {rate:>14s} {s['iterations']:5d}  {s['stop_reason']}")
    return "\n".join(lines) + "\n"


def table_run_dirs(cfg: Mapping[str, Any], root: str = "results/runs") -> dict[str, list[str]]:
    """The run folders each figure table is built from."""
    def dirs(key):
        return [f"{root}/{rid}" for rid in figure_run_ids(cfg, key)]

    return {"fig2_haps_orbit": [], "fig3_convergence": [f"{root}/default"],
            "fig4_trajectories": dirs("fig4_durations_s"), "fig5_sum_rate_vs_T": dirs("fig5_durations_s"),
            "fig6_sum_rate_vs_pmax": dirs("fig6_p_max_w"), "fig7_8_traces": dirs("fig7_p_max_w"),
            "fig9_single_haps": dirs("fig9_snr_min_db")}


# ----------------------------------------------------------------------------- errata
#: variant -> (erratum, scenario overrides, AO option changes, what it shows, the test that demonstrates it)
ERRATA_VARIANTS: dict[str, dict[str, Any]] = {
    "reference": {"erratum": "-", "scenario": {}, "ao": {}, "reference": "reference",
                  "what": "default scenario, every erratum in its corrected form", "test": "-"},
    "eq25_paper": {"erratum": "eq (25): g5·g6 for (g5+g6)² − g5² − g6²", "scenario": {},
                   "ao": {"errata": {"c4_form": "paper"}}, "reference": "reference",
                   "what": "C4 surrogate with the paper's right side √(Pζ) (asks SNR ≥ 4·SNR_min)",
                   "test": "tests/test_trajectory.py::test_c4_surrogate_bounds_two_g5_g6"},
    "eq28_paper": {"erratum": "eq (28): gradient of g5² without the factor 2", "scenario": {},
                   "ao": {"errata": {"g5_gradient": "paper"}, "enforce_feasibility": False},
                   "reference": "reference",
                   "what": "g̃5² from eq (28) as printed; candidates accepted without the feasibility safeguard",
                   "test": "tests/test_trajectory.py::test_paper_eq28_gradient_breaks_the_lower_bound"},
    "c5_reference_b20mhz": {"erratum": "-", "scenario": {"signal_bandwidth_hz": 20e6}, "ao": {},
                            "reference": "c5_reference_b20mhz",
                            "what": "B = 20 MHz so that κ > 0 and C5 binds; corrected C5 restriction", "test": "-"},
    "c5_paper_b20mhz": {"erratum": "C5: slacks t ≥ ‖p−q_c‖², u t ≥ H² leave C5 vacuous",
                        "scenario": {"signal_bandwidth_hz": 20e6},
                        "ao": {"errata": {"c5_form": "paper"}, "enforce_feasibility": False},
                        "reference": "c5_reference_b20mhz",
                        "what": "B = 20 MHz; the paper's C̃5a-c; candidates accepted without the safeguard",
                        "test": "tests/test_trajectory.py::test_paper_c5_slacks_accept_a_point_that_violates_c5"},
    "tol_paper": {"erratum": "Algorithm 1: tolerance 1e-10", "scenario": {}, "ao": {"tol": 1e-10},
                  "reference": "reference", "what": "the paper's stopping tolerance ξ ≤ 1e-10",
                  "test": "tests/test_ao.py::test_default_scenario_converges_monotonically_and_feasibly"},
    "all_paper": {"erratum": "eqs (25), (28) and C5 together", "scenario": {},
                  "ao": {"errata": {"c4_form": "paper", "c5_form": "paper", "g5_gradient": "paper"},
                         "enforce_feasibility": False},
                  "reference": "reference", "what": "all three printed forms, no safeguard", "test": "-"},
}


def errata_options(cfg: Mapping[str, Any], variant: str) -> tuple[Scenario, AOOptions]:
    if variant not in ERRATA_VARIANTS:
        raise ConfigError(f"unknown errata variant {variant!r}; expected one of {sorted(ERRATA_VARIANTS)}")
    v = ERRATA_VARIANTS[variant]
    base = base_scenario(cfg)
    scn = base.replace(**v["scenario"]) if v["scenario"] else base
    ao = {**(cfg.get("ao") or {})}
    errata = {**(ao.pop("errata", None) or {}), **v["ao"].get("errata", {})}
    extra = {k: val for k, val in v["ao"].items() if k != "errata"}
    enforce = extra.pop("enforce_feasibility", True)
    ao.update(extra)
    try:
        opts = AOOptions(errata=Errata(**errata), enforce_feasibility=enforce, **ao)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"errata variant {variant}: {exc}") from exc
    return scn, opts


def run_errata_variant(cfg, variant: str, outdir, recording_path, log_path) -> AOResult:
    cfg = validate_config(cfg)
    scn, opts = errata_options(cfg, variant)
    with open(log_path, "w") as log:
        return run_scenario(scn, opts, outdir, recording_path, f"errata_{variant}", log)


def table_errata(run_dirs: Iterable, out_csv) -> pd.DataFrame:
    """What each paper-literal form changes, measured against the corrected run of the same scenario."""
    runs = {Path(d).name: _summary(d) for d in run_dirs}
    rows = []
    for variant, s in runs.items():
        v = ERRATA_VARIANTS[variant]
        ref = runs.get(v["reference"])
        hist = s["history"]
        outcomes = [h["outcome"] for h in hist]
        rej_c, rej_o = outcomes.count("rejected_infeasible"), outcomes.count("rejected_worse")
        acc_v = outcomes.count("accepted_infeasible")
        viol = s["feasibility"]["worst_normalized_violation"] if s["feasibility"] else {}
        bad = {k: float(x) for k, x in viol.items() if float(x) > s["feasibility"]["tol"]}
        delta = (None if s["sum_rate_bps"] is None or ref is None or ref["sum_rate_bps"] is None
                 else s["sum_rate_bps"] - ref["sum_rate_bps"])
        rows.append({"variant": variant, "erratum": v["erratum"], "what": v["what"], "status": s["status"],
                     "sum_rate_bps": s["sum_rate_bps"], "delta_vs_corrected_bps": delta,
                     "iterations": s["iterations"], "p8_solves": s["p8_solves"],
                     "rejected_infeasible_candidates": rej_c, "rejected_worse_candidates": rej_o,
                     "accepted_infeasible_steps": acc_v,
                     "final_violations": "; ".join(f"{k} {x:.3g}" for k, x in bad.items()) or "none",
                     "test": v["test"]})
    df = pd.DataFrame(rows)
    io.write_table(df, out_csv)
    return df


# ----------------------------------------------------------------------------- claims and report
#: figure file stem -> (label in the compiled paper, caption)
FIGURE_CAPTIONS = {
    "fig2_haps_orbit": ("Fig. 2", "HAPs orbit (red), the arc flown during the sensing duration (blue) and the "
                        "half-power ground coverage of its beam aimed at the orbit centre (shaded)."),
    "fig3_convergence": ("Fig. 3", "True sum rate of (P1) at each accepted AO iterate, default scenario."),
    "fig4_trajectories": ("Fig. 4", "UAV 3D trajectory (dashed) and beam-centre ground projection (red) for "
                          "T = 20, 30, 40 s; start (green) and end (purple) marked."),
    "fig5_sum_rate_vs_T": ("Fig. 5", "Sum rate vs synthetic aperture time, ISARAC (AO) vs communication-only; "
                           "lower panel: the difference."),
    "fig6_sum_rate_vs_pmax": ("Fig. 6", "Sum rate vs maximum transmit power, ISARAC (AO) vs communication-only; "
                              "lower panel: the difference."),
    "fig7_power_traces": ("Fig. 7", "HAPs transmit power over time for P_max = 45, 50, 55, 60 W (dotted: caps)."),
    "fig8_speed_traces": ("Fig. 8", "UAV speed V_n over time for P_max = 45, 50, 55, 60 W."),
    "fig9a_sum_rate_vs_snrmin": ("Fig. 9(a)", "Sum rate vs SAR SNR threshold: HAPs-UAV bistatic (AO) vs "
                                 "single-HAPs ISARAC on the same scene; crosses mark infeasible points."),
    "fig9b_energy_floor": ("Fig. 9(b)", "Normalized sensing energy floor Σ L_n δ / E^s vs SNR threshold; above "
                           "the red line the budget cannot meet the SNR constraint."),
}

CLAIM_TABLES = ("fig3_convergence", "fig4_trajectories", "fig5_sum_rate_vs_T", "fig6_sum_rate_vs_pmax",
                "fig7_8_traces", "fig9_single_haps")


def make_claims(cfg: Mapping[str, Any], table_dir, out_csv) -> pd.DataFrame:
    """Evaluate every claim of Sec. IV on the figure tables in ``table_dir``."""
    from .study.claims import evaluate

    tables = {}
    for name in CLAIM_TABLES:
        p = Path(table_dir) / f"{name}.csv"
        if p.is_file():
            tables[name] = pd.read_csv(p)
    df = evaluate(tables, base_scenario(validate_config(cfg)).isarac_energy_j)
    io.write_table(df, out_csv)
    return df


def write_verdicts_html(claims_csv, fig: str, out_html) -> str:
    """The claims about one figure as a small HTML table (a report item beside the figure)."""
    import html

    label = FIGURE_CAPTIONS[fig][0]
    df = pd.read_csv(claims_csv)
    sub = df[df.figure == label]
    colors = {"reproduced": "#1a7f37", "not reproduced": "#cf222e", "not testable": "#9a6700"}
    rows = "".join(
        f"<tr><td><b style='color:{colors.get(r.verdict, '#000')}'>{html.escape(r.verdict)}</b></td>"
        f"<td>{html.escape(r.claim)}</td><td>{html.escape(r.evidence)}</td><td>{html.escape(r.criterion)}</td></tr>"
        for r in sub.itertuples())
    body = (f"<html><body style='font-family:sans-serif'><h3>{html.escape(label)}: claims and verdicts</h3>"
            + ("<p>No quantitative claim.</p>" if sub.empty else
               "<table border='1' cellpadding='4' style='border-collapse:collapse'><tr><th>verdict</th>"
               f"<th>claim</th><th>evidence</th><th>criterion</th></tr>{rows}</table>") + "</body></html>")
    Path(out_html).write_text(body)
    return body


def write_reproduction(cfg: Mapping[str, Any], claims_csv, errata_csv, out_md) -> str:
    from .output.report import write_reproduction as _write

    return _write(claims_csv, errata_csv, base_scenario(validate_config(cfg)), out_md)


#: which library packages (and modules) each kind of rule depends on, so that restyling a plot does not
#: re-solve and editing the report reruns only the report
_PARTS = {
    "solver": ("__init__.py", "core/*.py", "solve/*.py", "output/io.py", "output/recording.py", "study/*.py",
               "jobs.py"),
    "plotting": ("core/status.py", "output/plotting.py", "output/figures.py"),
    "claims": ("core/status.py", "study/claims.py"),
    "report": ("core/*.py", "study/claims.py", "output/report.py"),
}


def library_files(part: str = "solver") -> list[str]:
    """Absolute paths of the library source files a rule of kind ``part`` depends on (globbed per package)."""
    if part not in _PARTS:
        raise ValueError(f"unknown part {part!r}; expected one of {sorted(_PARTS)}")
    root = Path(__file__).resolve().parent
    return sorted({str(f) for pattern in _PARTS[part] for f in root.glob(pattern)})


# ----------------------------------------------------------------------------- beyond the paper
def multistart_point(cfg: Mapping[str, Any], rid: str, out_csv, out_traj_csv) -> pd.DataFrame:
    """The AO from every start of :func:`reproisar.beyond.start_family` on the scenario of run ``rid``."""
    from .study.beyond import multistart

    cfg = validate_config(cfg)
    scn = scenario_for(cfg, rid)
    rows, trajs = [], []
    for st, res, note in multistart(scn, ao_options(cfg)):
        rows.append({"run_id": rid, "duration_s": scn.duration_s, "start": st.label,
                     "heading_offset_deg": st.heading_offset_deg, "profile": st.profile,
                     "speed_factor": st.speed_factor, "status": "infeasible start" if res is None else res.status,
                     "sum_rate_bps": None if res is None else res.sum_rate_bps,
                     "iterations": None if res is None else res.iterations, "note": note})
        if res is not None and res.uav_m is not None:
            trajs.append(pd.DataFrame({"start": st.label, "slot": np.arange(1, scn.n_slots + 1),
                                       "x_m": res.uav_m[:, 0], "y_m": res.uav_m[:, 1], "z_m": res.uav_m[:, 2],
                                       "beam_x_m": res.beam_m[:, 0], "beam_y_m": res.beam_m[:, 1]}))
    df = pd.DataFrame(rows)
    io.write_table(df, out_csv)
    io.write_table(pd.concat(trajs, ignore_index=True) if trajs else pd.DataFrame(), out_traj_csv)
    return df


def multistart_table(point_csvs: Iterable, run_dirs: Iterable, out_csv) -> pd.DataFrame:
    """Per scenario: spread and best of the multi-start sum rates against the default-start AO run."""
    rows = []
    for csv, d in zip(point_csvs, run_dirs):
        m = pd.read_csv(csv)
        ok = m[m.sum_rate_bps.notna()]
        s = _summary(d)
        best = ok.loc[ok.sum_rate_bps.idxmax()]
        rows.append({"duration_s": float(m.duration_s.iloc[0]), "starts": len(m), "feasible_starts": len(ok),
                     "min_bps": ok.sum_rate_bps.min(), "max_bps": ok.sum_rate_bps.max(),
                     "spread_rel": (ok.sum_rate_bps.max() - ok.sum_rate_bps.min()) / ok.sum_rate_bps.max(),
                     "best_start": best.start, "default_start_bps": s["sum_rate_bps"],
                     "best_gain_over_default_rel": (best.sum_rate_bps - s["sum_rate_bps"]) / s["sum_rate_bps"]})
    df = pd.DataFrame(rows).sort_values("duration_s", ignore_index=True)
    io.write_table(df, out_csv)
    return df


def crosscheck_table(cfg: Mapping[str, Any], duration_s: float, out_csv) -> pd.DataFrame:
    """(P3) by SLSQP at the AO's powers, from the AO's answer and from its start, on a short aperture.

    Two AO variants: the paper's frozen headings (the configured options) and the linearized heading
    model with a tight tolerance (an extension), to show which one ends at a stationary point of (P3).
    """
    from dataclasses import replace

    from .solve.ao import initial_trajectory, run_ao
    from .study.beyond import crosscheck_p3

    cfg = validate_config(cfg)
    scn = base_scenario(cfg).replace(duration_s=duration_s)
    base = ao_options(cfg)
    variants = {"frozen headings (paper)": base,
                "linearized headings, tol 1e-9": replace(base, heading_model="linearized", tol=1e-9)}
    q0, v0 = initial_trajectory(scn)
    rows = []
    for name, opts in variants.items():
        res = run_ao(scn, opts)
        starts = {"from the AO answer": (res.uav_m, res.speed_mps)}
        if name.startswith("frozen"):
            starts["from the AO start"] = (q0, v0)
        for label, (q, v) in starts.items():
            cc = crosscheck_p3(scn, res.power_w, q, v, label)
            rows.append({"n_slots": scn.n_slots, "ao_variant": name, "start": label,
                         "ao_sum_rate_bps": res.sum_rate_bps, "ao_iterations": res.iterations,
                         "slsqp_message": cc.message, "slsqp_sum_rate_bps": cc.objective_bps,
                         "slsqp_minus_ao_rel": (cc.objective_bps - res.sum_rate_bps) / res.sum_rate_bps,
                         "slsqp_feasible": cc.feasibility.feasible,
                         "slsqp_worst_violation": max(cc.feasibility.violation.values()),
                         "slsqp_violated": ",".join(cc.feasibility.violated()) or "none", "slsqp_wall_s": cc.wall_s})
    df = pd.DataFrame(rows)
    io.write_table(df, out_csv)
    return df


def long_aperture_table(cfg: Mapping[str, Any], slot_values_s, out_csv) -> pd.DataFrame:
    from .study.beyond import aperture_timing

    cfg = validate_config(cfg)
    df = pd.DataFrame(aperture_timing(base_scenario(cfg), slot_values_s, ao_options(cfg)))
    io.write_table(df, out_csv)
    return df


#: assumed parameter -> plausible values (besides the default) for the sensitivity sweep, and why
SENSITIVITY = {
    "wavelength_m": ([0.0125, 0.06, 0.1], "Ku (24 GHz) to S band (3 GHz)"),
    "processing_gain": ([1.5e4, 1.5e5, 1.5e7], "100× fewer to 10× more integrated samples"),
    "snr_min_db": ([0.0, 5.0, 15.0], "image-quality thresholds in use"),
    "rho0_db": ([-40.0, -50.0, -70.0], "free space at 2.4 GHz to heavy extra loss"),
    "noise_power_dbm": ([-120.0, -100.0, -90.0], "quieter to much noisier receivers"),
    "user_rx_gain_dbi": ([-3.0, 6.0, 12.0], "handset to directional terminal"),
    "comm_bandwidth_hz": ([2e5, 1e7, 1.5e8], "narrowband to the full SAR bandwidth"),
    "haps_radius_m": ([300.0, 3000.0, 6000.0], "tight to wide station-keeping circles"),
    "haps_speed_mps": ([15.0, 45.0], "slow to fast HAPS"),
    "haps_theta0_rad": ([1.5707963267948966, 3.141592653589793], "other orbit phases"),
    "uav_x0_m": ([-1000.0, 1000.0, 3000.0], "UAV starts farther from / nearer to / past the arc"),
    "comm_user_x_m": ([500.0, -1000.0], "comm-only user nearer to / farther from the arc"),
}


def sensitivity_point_ids() -> list[str]:
    return [f"{p}={_fmt(v)}" for p, (vals, _) in SENSITIVITY.items() for v in vals]


def sensitivity_point(cfg: Mapping[str, Any], point: str, workdir, out_csv) -> pd.DataFrame:
    """All claims under one changed assumption: the figure runs, their tables and the claims, in ``workdir``."""
    (name, value), = parse_run_id(point).items()
    cfg = dict(validate_config(cfg))
    cfg["scenario"] = {**cfg["scenario"], name: value}
    cfg = validate_config(cfg)
    work = Path(workdir)
    dirs = table_run_dirs(cfg, str(work / "runs"))
    needed = sorted({d for t in CLAIM_TABLES for d in dirs[t]})
    opts = ao_options(cfg)
    work.mkdir(parents=True, exist_ok=True)
    with open(work / "runs.log", "w") as log:
        for d in needed:
            rid = Path(d).name
            run_scenario(scenario_for(cfg, rid), opts, d, None, rid, log)
    (work / "tables").mkdir(parents=True, exist_ok=True)
    for t in CLAIM_TABLES:
        make_table(t, cfg, dirs[t], work / "tables" / f"{t}.csv")
    df = make_claims(cfg, work / "tables", out_csv)
    df.insert(0, "parameter", name)
    df.insert(1, "value", value)
    io.write_table(df, out_csv)
    return df


def sensitivity_table(point_csvs: Iterable, default_claims_csv, out_csv) -> pd.DataFrame:
    """Assumption × claim: how many values keep the default verdict, and where it flips."""
    base = pd.read_csv(default_claims_csv).set_index("claim_id").verdict
    pts = pd.concat([pd.read_csv(p) for p in point_csvs], ignore_index=True)
    rows = []
    for name, g in pts.groupby("parameter", sort=False):
        row = {"parameter": name, "values": ", ".join(f"{v:g}" for v in sorted(g.value.unique())),
               "range_reason": SENSITIVITY[name][1]}
        flips = 0
        for cid in base.index:
            sub = g[g.claim_id == cid]
            changed = sub[sub.verdict != base[cid]]
            flips += len(changed)
            row[cid] = ("same" if changed.empty else
                        "flips at " + ", ".join(f"{v:g} ({vd})" for v, vd in zip(changed.value, changed.verdict)))
        row["verdict_flips"] = flips
        rows.append(row)
    df = pd.DataFrame(rows).sort_values("verdict_flips", ascending=False, ignore_index=True)
    io.write_table(df, out_csv)
    return df


def write_beyond(bounds_csv, multistart_csv, crosscheck_csv, long_csv, sensitivity_csv, out_md) -> str:
    from .output.report import beyond_markdown

    text = beyond_markdown(pd.read_csv(bounds_csv), pd.read_csv(multistart_csv), pd.read_csv(crosscheck_csv),
                           pd.read_csv(long_csv), pd.read_csv(sensitivity_csv))
    Path(out_md).write_text(text)
    return text


def top_sensitive_parameters(sensitivity_csv, k: int = 2) -> list[str]:
    return pd.read_csv(sensitivity_csv).head(k).parameter.tolist()
