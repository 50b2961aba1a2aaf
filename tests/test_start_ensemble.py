"""Verdicts over the AO's start ensemble (reproisar.study.start_ensemble): its settings, each class built from
synthetic tables (a feature inside its ensemble spread judged within resolution), the run table's best and
co-optimal solutions from real runs (a solution violating C1–C9 never counts), the recording read back, the page,
and the in-process judge classifying as the workflow's jobs do."""

import copy
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from reproisar.core.scenario import Scenario
from reproisar.jobs import start_ensemble as ensemble_job
from reproisar.jobs.files import script_files
from reproisar.jobs.start_runs import solve_starts
from reproisar.output import io
from reproisar.output.pages import page_text
from reproisar.output.recording import read_series, write_ensemble_recording
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.solve.start import initial_trajectory
from reproisar.study import start_ensemble as ensemble
from reproisar.study.claims import CLAIM_TABLES, REGISTRY, evaluate
from reproisar.study.config import ConfigError, validate_config
from reproisar.study.run_extras import record_of
from reproisar.study.solving import solve_runs
from reproisar.study.start_settings import EnsembleSettings, ensemble_settings

ROOT = Path(__file__).resolve().parents[1]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
OPTIMUM = next(c for c, r in REGISTRY.items() if r.about == "optimum" and not r.depends_on)
PATH_SHARE = next(c for c, r in REGISTRY.items() if r.about == "path" and r.path_share < 1)
PATH_ALL = next(c for c, r in REGISTRY.items() if r.about == "path" and r.path_share == 1)


# ------------------------------------------------------------------------------------------------- settings
def test_the_config_s_ensemble_has_eight_starts_of_two_families_the_documented_one_first():
    ens = ensemble_settings(validate_config(copy.deepcopy(CONFIG)))
    assert len(ens.starts) >= 8 and ens.documented == ens.starts[0].name
    doc = ens.start(ens.documented)
    assert (doc.heading_offset_deg, doc.profile, doc.speed_factor) == (0.0, "auto", 1.0)
    headings = {s.heading_offset_deg for s in ens.starts if s.profile == "auto" and s.speed_factor == 1.0}
    assert len(headings) >= 6 and sum(s.profile != "auto" or s.speed_factor != 1.0 for s in ens.starts) >= 2
    assert [s.name for s in ens.others] == ens.names[1:]


@pytest.mark.parametrize("mutate, needle", [
    (lambda e: e["starts"].update(Bad={}), "the name 'Bad'"),
    (lambda e: e["starts"]["heading_60"].update(heading_offset_deg=360), "heading_offset_deg = 360"),
    (lambda e: e["starts"]["heading_60"].update(heading_offset_deg=True), "heading_offset_deg = True"),
    (lambda e: e["starts"]["descend"].update(profile="spiral"), "profile = 'spiral'"),
    (lambda e: e["starts"]["level_fast"].update(speed_factor=0.1), "speed_factor = 0.1"),
    (lambda e: e["starts"]["level_fast"].update(wind=1), "unknown key(s) ['wind']"),
    (lambda e: e["starts"].update(again={"heading_offset_deg": 60}), "are the same start"),
    (lambda e: e.update(documented="heading_60"), "is not the start the ao section solves"),
    (lambda e: e.update(documented="nowhere"), "documented = 'nowhere'"),
    (lambda e: e.update(starts={"heading_0": {}}), "must map 2 to 32"),
    (lambda e: e.update(seed=1), "unknown key(s) ['seed']"),
])
def test_a_bad_ensemble_is_refused_in_one_line_naming_the_key(mutate, needle):
    cfg = copy.deepcopy(CONFIG)
    mutate(cfg["start_ensemble"])
    with pytest.raises(ConfigError, match="start_ensemble") as err:
        validate_config(cfg)
    assert needle in str(err.value) and "\n" not in str(err.value)


def test_the_start_options_are_checked_and_reach_the_start_heuristic():
    with pytest.raises(ValueError, match="start_profile"):
        AOOptions(start_profile="spiral")
    with pytest.raises(ValueError, match="start_speed_factor"):
        AOOptions(start_speed_factor=0.0)
    scn = Scenario(duration_s=10.0)
    level, v_level = initial_trajectory(scn, profile="level", speed_factor=1.6)
    base, v_base = initial_trajectory(scn)
    assert np.ptp(level[:, 2]) == 0 and v_level[0] > v_base[0]
    down, _ = initial_trajectory(scn, profile="descend")
    assert down[-1, 2] < down[0, 2]
    fast = run_ao(scn, AOOptions(max_iter=1, start_profile="level", start_speed_factor=1.6))
    slow = run_ao(scn, AOOptions(max_iter=1))
    assert fast.sum_rate_bps != slow.sum_rate_bps  # another start, another first iterate


# -------------------------------------------------------------------------------------------------- classes
def claims(verdict="reproduced", margin=1.0, **changes):
    """A claims table: every claim at ``verdict`` with ``margin``; ``changes``: claim -> (verdict, margin[, res])."""
    t = evaluate({}).assign(verdict=verdict, margin=margin, resolution=float("nan"))
    for cid, v in changes.items():
        cols = ["verdict", "margin", "resolution"][:len(v)]
        t.loc[t.claim_id == cid, cols] = list(v)
    return t


def co(starts, off=()):
    """Every start co-optimal on every table, except (start, table) pairs of ``off``."""
    return {s: {t: (s, t) not in off for t in CLAIM_TABLES} for s in starts}


def classes(best, by_start, co_opt):
    return ensemble.classify(best, by_start, co_opt).set_index("claim_id")


def test_every_class_is_built_from_synthetic_tables():
    table = REGISTRY[OPTIMUM].table
    starts = ["a", "b", "c", "d"]
    held = {s: claims() for s in starts}
    t = classes(claims(), held, co(starts))
    assert set(t["class"]) == {"holds"} and (t.held_from == 4).all() and (t.starts == 4).all()
    t = classes(claims("not reproduced", -1.0), {s: claims("not reproduced", -1.0) for s in starts}, co(starts))
    assert set(t["class"]) == {"fails"} and (t.held_from == 0).all()
    # an optimum claim that fails only from a start in a worse optimum rests on the start, named
    worse = {**held, "d": claims(**{OPTIMUM: ("not reproduced", -0.2)})}
    t = classes(claims(), worse, co(starts, off={("d", table)}))
    assert t.loc[OPTIMUM, "class"] == "rests on the start" and t.loc[OPTIMUM, "failed_from_starts"] == "d"
    assert t.loc[OPTIMUM, "held_from"] == 3 and t.loc[OPTIMUM, "verdict_d"] == "not reproduced"
    # no claim is explained away: a claim not testable at the best solution is not testable
    t = classes(claims(**{OPTIMUM: ("not testable", float("nan"))}), held, co(starts))
    assert t.loc[OPTIMUM, "class"] == "not testable"


def test_a_feature_inside_its_ensemble_spread_is_judged_within_resolution():
    """The same disagreement as a start that rests on the start, but from a start whose solutions lie within the
    certified gap of the best: the optimum does not pin the feature down."""
    starts = ["a", "b", "c"]
    spread = {"a": claims(), "b": claims(**{OPTIMUM: ("not reproduced", -0.01)}), "c": claims()}
    t = classes(claims(), spread, co(starts))
    assert t.loc[OPTIMUM, "class"] == "within resolution" and t.loc[OPTIMUM, "held_from"] == 2
    assert "co-optimal there: a, b, c" in t.loc[OPTIMUM, "rule"]


def test_a_margin_within_the_claim_s_own_resolution_is_within_resolution_even_where_every_start_agrees():
    starts = ["a", "b"]
    tight = claims(**{OPTIMUM: ("reproduced", 2e-4, 5e-4)})
    t = classes(tight, {s: tight for s in starts}, co(starts))
    assert t.loc[OPTIMUM, "class"] == "within resolution" and t.loc[OPTIMUM, "resolution"] == 5e-4
    wide = claims(**{OPTIMUM: ("reproduced", 2e-3, 5e-4)})
    assert classes(wide, {s: wide for s in starts}, co(starts)).loc[OPTIMUM, "class"] == "holds"


def test_a_margin_inside_its_spread_over_the_co_optimal_solutions_is_within_resolution():
    """Every solution holds, but the margin the criterion reads spreads over co-optimal solutions by more than the
    best one's distance to the threshold: the optimum does not pin the feature down. The same spread from a start
    in a worse optimum (not co-optimal) does not count."""
    starts = ["a", "b"]
    by = {"a": claims(**{OPTIMUM: ("reproduced", 0.1)}), "b": claims(**{OPTIMUM: ("reproduced", 5.0)})}
    t = classes(claims(**{OPTIMUM: ("reproduced", 0.1)}), by, co(starts))
    assert t.loc[OPTIMUM, "class"] == "within resolution" and t.loc[OPTIMUM, "spread"] == pytest.approx(4.9)
    t = classes(claims(**{OPTIMUM: ("reproduced", 0.1)}), by, co(starts, off={("b", REGISTRY[OPTIMUM].table)}))
    assert t.loc[OPTIMUM, "class"] == "holds" and t.loc[OPTIMUM, "spread"] == 0.0
    narrow = {"a": claims(**{OPTIMUM: ("reproduced", 1.0)}), "b": claims(**{OPTIMUM: ("reproduced", 1.2)})}
    assert classes(claims(), narrow, co(starts)).loc[OPTIMUM, "class"] == "holds"


def test_a_start_where_a_claim_is_not_testable_is_no_evidence():
    starts = ["a", "b", "c"]
    by = {"a": claims(), "b": claims(), "c": claims(**{OPTIMUM: ("not testable", float("nan"))})}
    t = classes(claims(), by, co(starts))
    assert t.loc[OPTIMUM, "class"] == "holds" and t.loc[OPTIMUM, "judged_from"] == 2


def test_a_path_claim_is_judged_from_every_start_against_its_share():
    share = REGISTRY[PATH_SHARE].path_share
    starts = [f"s{i}" for i in range(8)]
    for failing, expected in ((0, "holds"), (math.floor(8 * (1 - share)), "holds"),
                              (math.floor(8 * (1 - share)) + 1, "rests on the start"), (8, "fails")):
        by = {s: claims(**({PATH_SHARE: ("not reproduced", -1.0)} if i < failing else {})) for i, s in
              enumerate(starts)}
        best = claims(**({PATH_SHARE: ("not reproduced", -1.0)} if failing == 8 else {}))
        got = classes(best, by, co(starts)).loc[PATH_SHARE]
        assert got["class"] == expected, (failing, got["class"])
        assert f"{share:.0%}" in got["rule"]
    by = {s: claims(**({PATH_ALL: ("not reproduced", -1.0)} if i == 0 else {})) for i, s in enumerate(starts)}
    assert classes(claims(), by, co(starts)).loc[PATH_ALL, "class"] == "rests on the start"


# --------------------------------------------------------------------------- real runs: best and co-optimal
@pytest.fixture(scope="module")
def short_records():
    """Two runs of a short scenario (T = 10 and 15 s) from two starts, as records."""
    out = {}
    for name, opts in (("heading_0", AOOptions()), ("heading_180", AOOptions(start_heading_offset_deg=180.0))):
        out[name] = {}
        for t in (10.0, 15.0):
            rid = f"duration_s={t:g}"
            out[name][rid] = record_of(run_ao(Scenario(duration_s=t), opts), rid, extras=True)
    return out


def test_the_best_solution_is_the_verified_one_of_highest_rate_and_the_gap_bounds_every_start(short_records):
    runs = ensemble.run_table(short_records, 1e-6)
    assert list(runs.columns) == list(ensemble.RUN_COLUMNS) and runs.verified.all()
    for rid, g in runs.groupby("run_id"):
        assert g.best.sum() == 1 and g.sum_rate_bps[g.best].item() == g.sum_rate_bps.max()
        assert (g.upper_bound_bps >= g.sum_rate_bps).all() and (g.gap_rel >= 0).all()
        assert (g.co_optimal == (g.below_best_rel <= g.resolution_rel)).all()
    best = ensemble.best_records(short_records, runs)
    for r in runs[runs.best].itertuples():
        assert best[r.run_id] is short_records[r.start][r.run_id]


def test_a_solution_that_violates_the_constraints_never_counts(short_records):
    bad = {s: dict(v) for s, v in short_records.items()}
    rec = bad["heading_180"]["duration_s=10"]
    slots = rec.slots.copy()
    slots["power_w"] = slots.power_w * 3  # beyond P_max (C8) and E^s (C9)
    bad["heading_180"]["duration_s=10"] = type(rec)(rec.run_id, rec.scenario, rec.summary, slots, rec.history)
    runs = ensemble.run_table(bad, 1e-6).set_index(["start", "run_id"])
    row = runs.loc[("heading_180", "duration_s=10")]
    assert not row.verified and row.worst_violation > 1e-6 and not row.best and math.isnan(row.sum_rate_bps)
    assert runs.loc[("heading_0", "duration_s=10")].best


def test_the_ensemble_recording_reads_back_with_every_best_trajectory(short_records, tmp_path):
    runs = ensemble.run_table(short_records, 1e-6)
    best = {r.run_id: r.start for r in runs[runs.best].itertuples()}
    traj = {rid: {s: short_records[s][rid].slots[["x_m", "y_m", "z_m"]].to_numpy(float) for s in short_records}
            for rid in best}
    b10 = short_records[best["duration_s=10"]]["duration_s=10"]
    path = write_ensemble_recording(traj, best, b10.slots, b10.scenario, tmp_path / "e.rrd")
    series = read_series(path)
    assert len(series["/series/power_w"]) == len(b10.slots)
    np.testing.assert_allclose(series["/series/power_w"], b10.slots.power_w, rtol=1e-6)
    assert {"/ensemble/duration_s_10/best", "/ensemble/duration_s_15/heading_180"} <= set(series)


# --------------------------------------------------------------------------------------------------- page
def test_the_page_counts_the_classes_and_lists_the_claims_that_neither_hold_nor_fail(tmp_path, short_records):
    starts = ["heading_0", "heading_180"]
    moved = classes(claims(), {"heading_0": claims(), "heading_180": claims(**{OPTIMUM: ("not reproduced", -1.0)})},
                    co(starts, off={("heading_180", REGISTRY[OPTIMUM].table)})).reset_index()
    io.write_table(moved, tmp_path / "e.csv")
    io.write_table(ensemble.run_table(short_records, 1e-6), tmp_path / "r.csv")
    text = page_text("start_ensemble", {"ensemble": [tmp_path / "e.csv"], "runs": [tmp_path / "r.csv"]},
                     {"sets": ["one"]})
    assert f"**{len(REGISTRY) - 1} hold and 0 fail**" in text and f"1 rest on the start ({OPTIMUM})" in text
    assert f"| `{OPTIMUM}` | optimum | rests on the start | 1/2 |" in text and "heading_180" in text


def test_the_runs_job_never_reruns_with_a_claim_nor_the_classification_with_the_solver():
    for script, must, never in (("start_runs.py", {"solve/ao.py", "jobs/start_runs.py"}, "study/claims/"),
                                ("start_ensemble.py", {"study/claims/fig9.py", "output/recording.py"}, "solve/ao")):
        closure = {str(Path(p).relative_to(ROOT / "src" / "reproisar"))
                   for p in script_files(ROOT / "workflow" / "scripts" / script)}
        assert must <= closure and not {m for m in closure if m.startswith(("output/pages/", never))}, script


# ------------------------------------------------------------------------ the in-process judge = the jobs
@pytest.mark.slow
def test_the_in_process_judge_classifies_as_the_workflow_s_jobs(tmp_path):
    """A small config (two points per grid, three starts): the jobs' files (each start's runs written and read
    back verified) and the in-process judge give the same classes and run table."""
    from reproisar.study.judge import judge_ensemble

    cfg = copy.deepcopy(CONFIG)
    cfg["figures"] = {"fig4_durations_s": [20, 30], "fig5_durations_s": [20, 30], "fig6_p_max_w": [45, 50],
                      "fig7_p_max_w": [45, 50], "fig9_snr_min_db": [0, 10]}
    cfg["start_ensemble"] = {"documented": "heading_0", "starts": {"heading_0": {}, "heading_120":
                                                                   {"heading_offset_deg": 120}, "descend":
                                                                   {"profile": "descend"}}}
    cfg = validate_config(cfg)
    ens = EnsembleSettings.from_mapping(cfg["start_ensemble"], cfg["ao"])
    for rid, rec in solve_runs(cfg, ensemble.claim_run_ids(cfg)).items():  # the documented start: the ao section's
        io.write_run(rec, tmp_path / "runs" / rid)
    roots = {s.name: tmp_path / "starts" / s.name for s in ens.others}
    solve_starts(cfg, ensemble.claim_run_ids(cfg), roots, tmp_path / "starts.json", tmp_path / "solve.log")
    assert sorted(io.read_manifest(tmp_path / "starts.json")) == sorted(  # every run listed, under its start
        f"{s}/{r}" for s in roots for r in ensemble.claim_run_ids(cfg))
    files = ensemble_job.make_ensemble(cfg, tmp_path / "runs", roots, tmp_path / "e.csv", tmp_path / "r.csv",
                            tmp_path / "e.rrd", tmp_path / "e.log")
    classes_in_process, runs = judge_ensemble(cfg)
    pd.testing.assert_series_equal(files["class"], classes_in_process["class"])
    assert (io.read_table(tmp_path / "r.csv").sum_rate_bps.fillna(0).to_numpy()
            == pytest.approx(runs.sum_rate_bps.fillna(0).to_numpy(), rel=1e-12))
    assert "heading_120" in (tmp_path / "solve.log").read_text()
