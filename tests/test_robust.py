"""The robust trajectory (reproisar.studies.robust: model, compute): the worst cases over a ball against
sampled positions, the tightened scenario's implication, the checks and the certificate of a robust design, the
bad input, the page and what the jobs rerun with."""

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.core import feasibility
from reproisar.core.constants import SPEED_OF_LIGHT_MPS
from reproisar.core.errors import ScenarioError
from reproisar.core.scenario import Scenario
from reproisar.jobs.files import script_files
from reproisar.output import io
from reproisar.output.pages import page_text
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.studies.robust import compute as study
from reproisar.studies.robust import model as rb
from reproisar.studies.robust.settings import RobustSettings
from reproisar.study.config import ConfigError, load_config, validate_config
from reproisar.study.run_extras import record_of

ROOT = Path(__file__).resolve().parents[1]


def _unit(v):
    return np.asarray(v, float) / np.linalg.norm(v)


# ------------------------------------------------------------------------------------------- the closed forms
@given(st.floats(0.05, 1.5), st.floats(1.0, 500.0), st.floats(0.0, 0.99), st.integers(0, 2**32 - 1))
def test_the_worst_cases_bound_every_sampled_position_and_the_worst_direction_reaches_them(alpha, r, frac, seed):
    eps = frac * r
    v = r * np.array([np.sin(alpha), 0.0, np.cos(alpha)])  # the UAV seen from the scene, off-nadir α
    rng = np.random.default_rng(seed)
    e = rng.standard_normal((4000, 3))
    e *= (eps * rng.random((4000, 1)) ** (1 / 3)) / np.linalg.norm(e, axis=1, keepdims=True)
    w = v + e
    off = np.arctan2(np.hypot(w[:, 0], w[:, 1]), w[:, 2])
    assert np.linalg.norm(w, axis=1).max() <= rb.worst_slant_range_m(r, eps) * (1 + 1e-12)
    assert off.min() >= rb.worst_off_nadir_rad(alpha, r, eps) - 1e-12
    # the extreme positions: along the line of sight, and the cone's tangent point towards the zenith
    assert np.linalg.norm(v + eps * _unit(v)) == pytest.approx(r + eps, rel=1e-12)
    u, s = _unit(v), eps / r
    zen = _unit(np.array([0.0, 0.0, 1.0]) - u[2] * u)
    t = v + eps * (-s * u + math.sqrt(1 - s * s) * zen)
    if r * math.sin(alpha) <= eps:  # the ball reaches the vertical: straight above the scene
        t = np.array([0.0, 0.0, v[2]])
    assert np.linalg.norm(t - v) == pytest.approx(eps, abs=1e-9 * r) or np.linalg.norm(t - v) <= eps
    assert math.atan2(math.hypot(t[0], t[1]), t[2]) == pytest.approx(float(rb.worst_off_nadir_rad(alpha, r, eps)),
                                                                     abs=1e-9)


@given(st.floats(0.05, 1.5), st.floats(1.0, 100.0), st.floats(1.0, 20.0), st.floats(0.0, 1.0))
def test_the_tightened_scenario_s_margins_bound_the_worst_case_at_every_allowed_altitude(alpha, z_min, z_over, frac):
    eps, z = frac * z_min, z_min * z_over
    r = z / math.cos(alpha)
    # C4: (R + ε)² ≤ R² × the margin, with equality at z_min
    assert (r + eps) ** 2 <= r ** 2 * 10 ** (float(rb.c4_margin_db(eps, z_min, alpha)) / 10) * (1 + 1e-12)
    r0 = z_min / math.cos(alpha)
    assert (r0 + eps) ** 2 == pytest.approx(r0 ** 2 * 10 ** (float(rb.c4_margin_db(eps, z_min, alpha)) / 10))
    # C6: z + ε ≤ z d_a / d_a'
    assert z + eps <= z * 20.0 / float(rb.c6_azimuth_resolution_m(20.0, eps, z_min)) * (1 + 1e-12)
    # C5: the worst sin α' at this altitude is at least sin α − Δ of the z_min bound
    d_r, band = 20.0, 150e6
    worst_z_min = rb.worst_off_nadir_rad(alpha, z_min / math.cos(alpha), eps)
    c = SPEED_OF_LIGHT_MPS
    delta = c / (band * float(rb.c5_range_resolution_m(d_r, band, alpha, worst_z_min))) - c / (band * d_r)
    assert math.sin(float(rb.worst_off_nadir_rad(alpha, r, eps))) >= math.sin(alpha) - delta - 1e-9


@pytest.fixture(scope="module")
def short_nominal():
    return record_of(run_ao(Scenario(duration_s=10.0), AOOptions()), "default", extras=False)


def test_the_sensing_constraints_at_the_plan_are_the_check_s_and_the_samples_never_beat_the_exact_worst(short_nominal):
    scn = short_nominal.scenario
    plan = study.plan_arrays(short_nominal.slots)
    q, V, P, g = plan
    at = rb.sensing_at(scn, q, V, P, g, q)
    res = feasibility.residuals(scn, q, V, P, g)
    for k in study.SENSING:
        assert at[k] == pytest.approx(res[k], rel=1e-9, abs=1e-12), k
    exact0 = rb.exact_worst_residuals(scn, q, V, P, g, 0.0)
    for k in study.SENSING:
        assert exact0[k] == pytest.approx(res[k], rel=1e-9, abs=1e-12), k
    for eps in (0.5, 5.0, 10.0, 300.0):  # the last reaches below the ground: no position checked is there
        exact = rb.exact_worst_residuals(scn, q, V, P, g, eps)
        off = rb.ball_offsets_m(scn, q, g, eps, np.random.default_rng(3), 200)
        assert np.linalg.norm(off, axis=-1).max() <= eps * (1 + 1e-12)
        assert (q[:, None, 2] + off[..., 2] >= 0).all()
        sampled = rb.sensing_at(scn, q, V, P, g, q[:, None, :] + off)
        for k in study.SENSING:
            assert sampled[k].max(axis=1) == pytest.approx(exact[k], rel=1e-7, abs=1e-9), (k, eps)  # reached
            assert (sampled[k].max(axis=1) <= exact[k] + 1e-9 * (1 + abs(exact[k]))).all(), (k, eps)


# ------------------------------------------------------------------------------------------- the scenario and its range
def test_the_tightened_scenario_changes_three_parameters_and_names_the_ball():
    scn = Scenario()
    assert rb.robust_scenario(scn, 0.0) is scn
    t = rb.robust_scenario(scn, 2.0)
    changed = {k for k, v in scn.values().items() if v != getattr(t, k)}
    assert changed == {"snr_min_db", "range_resolution_min_m", "azimuth_resolution_min_m"}
    assert t.snr_min_db > scn.snr_min_db and t.range_resolution_min_m < scn.range_resolution_min_m
    assert "2 m" in t.provenance["snr_min_db"].source and t.sar_link_constant == scn.sar_link_constant


@pytest.mark.parametrize("bad", [-0.1, math.nan, math.inf, True, "1", 1.0001])
def test_a_ball_past_its_range_is_one_line_naming_it(bad):
    scn = Scenario()
    lim, reason = rb.ball_limit_m(scn)
    assert reason.startswith("C4") and scn.z_min_m < lim < scn.haps_altitude_m
    bad = bad * lim if bad == 1.0001 else bad
    with pytest.raises(ScenarioError) as exc:
        rb.robust_scenario(scn, bad)
    msg = str(exc.value)
    assert "\n" not in msg and "ball_m" in msg and f"{lim:.6g}" in msg


def test_the_ball_s_limit_is_set_by_the_constraint_that_binds_first():
    # a weak radar link: C4 at P_max binds before the ground does
    weak = Scenario(processing_gain=1.5e3)
    lim, reason = rb.ball_limit_m(weak)
    assert reason.startswith("C4") and 0 <= lim < weak.z_min_m
    scn = Scenario()
    assert rb.ball_limit_m(scn.replace(z_min_m=5000.0, uav_z0_m=5000.0, z_max_m=6000.0))[1].startswith("C")
    # C5 where c / (B d_min^r) > 1: a 1 MHz waveform cannot give 20 m at any ball
    coarse = Scenario(signal_bandwidth_hz=1e6)
    assert rb.ball_limit_m(coarse) == (0.0, rb.ball_limit_m(coarse)[1]) and "C5" in rb.ball_limit_m(coarse)[1]


@pytest.mark.parametrize("values, key", [
    ({"balls_m": [0.5, 1.0]}, "balls_m"), ({"balls_m": [0.0, 2.0, 1.0]}, "balls_m"),
    ({"balls_m": []}, "balls_m"), ({"balls_m": [0.0, -1.0]}, "balls_m"), ({"samples": 0}, "samples"),
    ({"samples": 1.5}, "samples"), ({"seed": -1}, "seed"), ({"eps": 1}, "unknown"),
    ({"limit_fractions": [0.5, 0.2]}, "limit_fractions"), ({"limit_fractions": [0.0]}, "limit_fractions"),
    ({"limit_fractions": [1.5]}, "limit_fractions")])
def test_bad_robust_settings_are_one_line_naming_the_key(values, key):
    with pytest.raises(ValueError) as exc:
        RobustSettings.from_mapping(values)
    assert key in str(exc.value) and "\n" not in str(exc.value)


def test_a_ball_past_a_set_s_range_stops_the_workflow_s_config_but_not_a_study_s_moved_scenario():
    cfg = load_config(ROOT / "config" / "config.yaml")
    moved = validate_config({**cfg, "robust": {"balls_m": [0.0, 5000.0]}})  # a threshold or map point: not a set
    assert moved["robust"]["balls_m"] == [0.0, 5000.0]
    with pytest.raises(ConfigError) as exc:
        validate_config({**cfg, "robust": {"balls_m": [0.0, -1.0]}})
    assert "robust.balls_m" in str(exc.value) and "\n" not in str(exc.value)


# ------------------------------------------------------------------------------------------- the study
@pytest.fixture(scope="module")
def short_table(short_nominal):
    settings = RobustSettings(balls_m=(0.0, 1.5, 9.5, 10.0), limit_fractions=(1.0,), samples=16)
    from reproisar.solve.bounds import sum_rate_upper_bound

    bound = sum_rate_upper_bound(short_nominal.scenario, "reachable").sum_rate_bps
    return study.robust_table(short_nominal, AOOptions(), settings, upper_bound_bps=bound)


def test_every_design_counted_as_robust_is_verified_on_the_exact_worst_case_and_the_samples(short_table,
                                                                                          short_nominal):
    table, designs = short_table
    limit = rb.ball_limit_m(short_nominal.scenario)[0]
    assert list(table.columns) == list(study.COLUMNS) and list(table.ball_m) == [0.0, 1.5, 9.5, 10.0,
                                                                                  float(f"{limit:.6g}")]
    assert list(table.ball_source) == ["balls_m"] * 4 + ["limit_fractions"]
    assert table.iloc[0].best_from == "nominal design" and table.iloc[0].price_share == 0.0
    for r in table.itertuples():
        if r.best_from == "robust design":
            assert r.verified and r.exact_worst <= 1e-6 and r.sampled_worst <= 1e-6
            assert r.sampled_worst <= r.exact_worst + 1e-9 * (1 + abs(r.exact_worst))
        if r.best_from == "nominal design":
            assert r.nominal_robust and max(r.nominal_exact_worst, r.nominal_sampled_worst) <= 1e-6
        if r.best_from != "none":  # the ceiling on the true price, and the measured price never beyond the resolution
            assert r.price_share <= r.resolution_rel + 1e-12 and r.price_at_most >= r.price_share - 1e-12
    for eps, res in designs.items():  # a design is robust on its tightened scenario's own check too
        rep = feasibility.check_solution(rb.robust_scenario(short_nominal.scenario, eps), res.uav_m, res.speed_mps,
                                         res.power_w, res.heading_rad)
        assert rep.feasible
    # the robust problem is a restriction of (P1): no verified robust design beats the nominal beyond ξ
    nominal = float(short_nominal.summary["sum_rate_bps"])
    assert (table.best_bps.dropna() <= nominal * (1 + 1e-4)).all()


def test_the_bounds_on_p1_bound_every_robust_problem(short_nominal):
    from reproisar.solve.bounds import sum_rate_upper_bound
    from reproisar.solve.relaxation import relaxed_upper_bound

    scn = short_nominal.scenario
    tight = rb.robust_scenario(scn, 9.0)
    assert relaxed_upper_bound(tight).sum_rate_bps == relaxed_upper_bound(scn).sum_rate_bps
    # the study's default bound: the relaxation's, the run carrying no closed-form bound (extras not computed)
    assert study.certified_bound_bps(short_nominal) == relaxed_upper_bound(scn).sum_rate_bps
    assert sum_rate_upper_bound(tight, "reachable").sum_rate_bps == sum_rate_upper_bound(scn, "reachable").sum_rate_bps


def test_the_page_gives_the_sweep_and_the_robust_design_s_image_tolerances(short_table, tmp_path):
    import pandas as pd

    table, _ = short_table
    io.write_table(table, tmp_path / "r.csv")
    tol = pd.DataFrame([{"run_id": "x", "kind": "white", "platform": "uav", "autofocus": "none",
                         "criterion": "loses_pslr", "sigma_star_m": 0.008, "beyond_grid": False, "ball_m": 9.5}])
    io.write_table(tol, tmp_path / "i.csv")
    io.write_table(tol.assign(sigma_star_m=0.004).drop(columns="ball_m"), tmp_path / "n.csv")
    text = page_text("robust", {"table": [tmp_path / "r.csv"], "image": [tmp_path / "i.csv"],
                                "nominal_image": [tmp_path / "n.csv"]}, {"sets": ["one"]})
    assert "## one" in text and "| 9.5 |" in text and "8 mm" in text and "4 mm" in text
    assert "`standalone_gnss` 3.3 m" in text and "l. 1239" in text
    assert "does. From" in text or "grid. From" in text or "grid. A robust" in text
    assert "\n\n| ε [m] |" in text


def test_an_unknown_platform_is_refused_before_any_image():
    from reproisar.studies.motion_errors.compute import degradation

    with pytest.raises(ValueError, match="platforms"):
        degradation(Scenario(), None, "x", platforms=("drone",))


def test_the_robust_jobs_rerun_with_the_solver_and_the_figure_without_it():
    scripts = ROOT / "src" / "reproisar" / "studies" / "robust" / "scripts"
    closure = {str(Path(p).relative_to(ROOT / "src" / "reproisar")) for p in script_files(scripts / "robust.py")}
    assert {"solve/ao.py", "studies/robust/model.py", "studies/robust/compute.py",
            "studies/motion_errors/compute.py"} <= closure
    assert not {"studies/robust/page.py", "studies/robust/figure.py"} & closure  # a page or figure edit reruns no solve
    fig = {str(Path(p).relative_to(ROOT / "src" / "reproisar")) for p in script_files(scripts / "robust_figure.py")}
    assert "studies/robust/figure.py" in fig and not {"solve/ao.py", "studies/robust/compute.py"} & fig
    pages = {str(Path(p).relative_to(ROOT / "src" / "reproisar"))
             for p in script_files(ROOT / "workflow" / "scripts" / "report_page.py")}
    assert "studies/robust/page.py" in pages and not {"studies/robust/compute.py", "solve/ao.py"} & pages
    for other in ("ao_runs.py", "tables.py", "claims.py", "figures.py"):  # no other job reruns with the study's code
        got = {str(Path(p).relative_to(ROOT / "src" / "reproisar"))
               for p in script_files(ROOT / "workflow" / "scripts" / other)}
        assert not {f for f in got if f.startswith("studies/robust/") and not f.endswith("__init__.py")}, other


def test_the_workflow_s_config_check_refuses_a_ball_past_a_set_s_range_in_one_line(tmp_path, capsys, monkeypatch):
    from reproisar.jobs import workflow_config as W

    monkeypatch.chdir(ROOT)
    path = tmp_path / "c.yaml"
    path.write_text("robust:\n  balls_m: [0.0, 5000.0]\n")
    assert W.main([str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: bad config:") and "robust.balls_m" in err[0]
    assert "5000" in err[0] and "[0, 568.11] m" in err[0] and "C4" in err[0]


def test_the_job_writes_its_tables_and_a_recording_of_every_verified_design(short_nominal, tmp_path):
    from reproisar.output.recording import _entities
    from reproisar.studies.robust.job import make_robust

    io.write_run(short_nominal, tmp_path / "run")
    cfg = {"ao": {}, "robust": {"balls_m": [0.0, 2.0], "limit_fractions": [], "samples": 4},
           "motion_errors": {"sigmas_m": [0.001], "draws": 1}, "imaging": {}}
    out = tmp_path / "o"
    table = make_robust(cfg, tmp_path / "run", out / "r.csv", out / "i.csv", out / "t.csv", out / "r.rrd",
                        tmp_path / "log.txt")
    assert list(table.ball_m) == [0.0, 2.0] and io.read_table(out / "r.csv").equals(table)
    rows, tol = io.read_table(out / "i.csv"), io.read_table(out / "t.csv")
    assert set(rows.platform) == {"uav"} and set(rows.ball_m) == {2.0} and set(tol.criterion) == {"fails_d_min",
                                                                                                  "loses_pslr"}
    found = _entities(out / "r.rrd")
    assert {"/designs/robust/nominal", "/designs/robust/ball_2m", "/designs/robust/best"} <= found
    assert "ε = 2 m imaged" in (tmp_path / "log.txt").read_text()


@given(st.floats(1e-3, 1e4, allow_nan=False), st.sampled_from((0.05, 0.5, 0.9, 0.999999, 1.0)))
def test_a_fraction_of_the_limit_is_never_past_the_limit(limit_m, fraction):
    """The sweep's balls keep six significant digits, rounded down where rounding to nearest would pass the limit
    (a fraction 1 of a limit of 928.7496 m once gave 928.75 m, which the model refuses): every ball lies in
    [0, limit] and within one unit of the sixth digit below its exact value."""
    from reproisar.studies.robust.settings import RobustSettings

    balls = RobustSettings(balls_m=(0.0,), limit_fractions=(fraction,)).balls_for(limit_m)
    b = max(balls)
    assert 0.0 <= b <= limit_m
    assert fraction * limit_m - b <= 10.0 ** (math.floor(math.log10(fraction * limit_m)) - 5) * (1 + 1e-9)
