import numpy as np
import pandas as pd

from reproisar.core.scenario import Scenario
from reproisar.solve.ao import initial_trajectory, run_ao
from reproisar.studies.beyond import compute as beyond
from reproisar.study import config as pipeline

TINY = Scenario(duration_s=3.0)


def test_start_family_is_documented_and_feasible_starts_converge():
    fam = beyond.start_family()
    assert len(fam) == len(beyond.HEADING_OFFSETS_DEG) * len(beyond.PROFILES) * len(beyond.SPEED_FACTORS)
    out = beyond.multistart(TINY, family=fam[:6])
    for st, res, note in out:
        if res is None:
            assert note.startswith("infeasible start")
        else:
            assert res.status == "converged" and res.feasibility.feasible
            assert np.all(np.diff(res.objective_history_bps) >= 0)


def test_infeasible_start_is_reported_not_dropped():
    scn = Scenario(duration_s=3.0, snr_min_db=28.0)  # climbing to z_max breaks C4
    out = beyond.multistart(scn, family=[beyond.Start("climb", 0, "climb", 1.0), beyond.Start("lvl", 0, "level", 1.0)])
    assert len(out) == 2
    assert out[0][1] is None and "C4" in out[0][2]


def test_crosscheck_never_reports_a_worse_point_as_better():
    r = run_ao(TINY)
    q0, v0 = initial_trajectory(TINY)
    cc = beyond.crosscheck_p3(TINY, r.power_w, q0, v0, "start", maxiter=100)
    assert cc.start_objective_bps <= cc.objective_bps * (1 + 1e-9) or not cc.feasibility.feasible
    assert cc.uav_m.shape == (TINY.n_slots, 3)
    assert set(cc.feasibility.violation) == {f"C{i}" for i in range(1, 10)}


def test_aperture_timing_rows():
    rows = beyond.aperture_timing(TINY, [0.5, 0.25])
    assert [r["n_slots"] for r in rows] == [6, 12]
    assert all(r["wall_s"] > 0 and r["status"] == "converged" for r in rows)


def test_sensitivity_table_marks_flips():
    base = pd.DataFrame({"claim_id": ["a", "b"], "verdict": ["reproduced", "not reproduced"]})
    pts = pd.concat([pd.DataFrame({"parameter": "wavelength_m", "value": v, "claim_id": ["a", "b"],
                                   "verdict": [va, vb]})
                     for v, (va, vb) in {0.01: ("reproduced", "not reproduced"),
                                         0.1: ("not reproduced", "not reproduced")}.items()], ignore_index=True)
    df = beyond.sensitivity_summary(pts, base, {"wavelength_m": "bands"})
    row = df.iloc[0]
    assert row["a"] == "flips at 0.1 (not reproduced)" and row["b"] == "same" and row["verdict_flips"] == 1


def test_sensitivity_points_are_valid_scenarios():
    from pathlib import Path

    cfg = pipeline.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
    for name, entry in cfg["beyond"]["sensitivity"].items():
        assert entry["reason"].strip()
        for value in entry["values"]:
            Scenario().replace(**{name: value})
            assert pipeline.run_id(cfg, name, value) != "default"  # every point changes the scenario


def test_linearized_headings_end_at_a_stationary_point_of_p3():
    # With the heading's first-order effect on the beam centre, the AO's fixed point is stationary for
    # (P3): SLSQP started there cannot improve it (the frozen-heading AO leaves ~1e-4 on the table).
    from reproisar.solve.ao import AOOptions

    scn = Scenario(duration_s=5.0)
    r = run_ao(scn, AOOptions(heading_model="linearized", tol=1e-9))
    assert r.feasibility.feasible and np.all(np.diff(r.objective_history_bps) >= 0)
    cc = beyond.crosscheck_p3(scn, r.power_w, r.uav_m, r.speed_mps, "ao")
    assert cc.objective_bps <= r.sum_rate_bps * (1 + 1e-6)


def test_heading_model_is_validated():
    import pytest

    from reproisar.solve.ao import AOOptions
    from reproisar.solve.trajectory import TrajectoryProblem

    with pytest.raises(ValueError, match="heading_model"):
        AOOptions(heading_model="exact")
    with pytest.raises(ValueError, match="heading_model"):
        TrajectoryProblem(TINY, heading_model="exact")


def test_a_wording_edit_reruns_beyond_md_and_a_figure_edit_its_figures_never_a_point():
    """Each script's library closure (its rule's inputs, reproisar.jobs.files): the page's code and template run in
    the page job only, the figures' code in the figure job only, and the report pages of the default target
    never run with a beyond job."""
    from pathlib import Path

    from reproisar.jobs.files import script_files

    pkg = Path(__file__).resolve().parents[1] / "src" / "reproisar"
    scripts = pkg / "studies" / "beyond" / "scripts"
    names = {p.name for p in scripts.glob("*.py")}
    assert names == {"multistart_point.py", "multistart_table.py", "crosscheck.py", "long_apertures.py",
                     "sensitivity_point.py", "sensitivity_table.py", "figures.py", "page.py"}
    closure = {n: {str(Path(p).relative_to(pkg)) for p in script_files(scripts / n)} for n in names}
    for m in ("studies/beyond/page.py", "studies/beyond/page_job.py", "output/markdown.py"):
        assert {n for n in names if m in closure[n]} == {"page.py"}, m
    for m in ("studies/beyond/figure.py", "studies/beyond/figure_job.py", "output/plotting.py"):
        assert {n for n in names if m in closure[n]} == {"figures.py"}, m
    assert "solve/ao.py" in closure["multistart_point.py"] and "studies/beyond/compute.py" in closure["crosscheck.py"]
    for m in ("output/pages/reproduction.py", "output/pages/single_haps.py", "studies/certificates/page.py",
              "jobs/report.py"):
        assert not {n for n in names if m in closure[n]}, m
