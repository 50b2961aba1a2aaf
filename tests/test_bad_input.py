"""Every class of bad input is rejected before any solve: exit code 2 and one line naming the parameter
(or file, option, run id), through the CLI, the API and the workflow config check."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from reproisar.__main__ import main
from reproisar.core.scenario import Scenario, ScenarioError
from reproisar.output import io
from reproisar.solve.ao import AOOptions, ProblemTooLarge, check_problem_size
from reproisar.study import config as pipeline

#: (CLI arguments, the name the message must contain)
CLI_CASES = [
    (["--set", "rho0_db=1e4"], "rho0_db"),
    (["--set", "snr_min_db=1e4"], "snr_min_db"),
    (["--set", "snr_min_db=-1e4"], "snr_min_db"),
    (["--set", "g_t_dbi=1e4"], "g_t_dbi"),
    (["--set", "noise_power_dbm=-1e4"], "noise_power_dbm"),
    (["--set", "user_rx_gain_dbi=-1e4"], "user_rx_gain_dbi"),
    (["--set", "wavelength_m=1e300"], "wavelength_m"),
    (["--set", "haps_radius_m=1e300"], "haps_radius_m"),
    (["--set", "uav_x0_m=1e300"], "uav_x0_m"),
    (["--set", "comm_bandwidth_hz=1e308"], "comm_bandwidth_hz"),
    (["--set", "processing_gain=1e300"], "processing_gain"),
    (["--set", "receiver_temperature_k=1e-300"], "receiver_temperature_k"),
    (["--set", "duration_s=1e12"], "duration_s"),
    (["--set", "slot_s=1e-5"], "slot_s"),
    (["--set", "duration_s=3600", "--set", "slot_s=0.01"], "memory limit"),
    (["--set", "p_max=3"], "p_max"),
    (["--set", "p_max_w=abc"], "p_max_w"),
    (["--tol", "inf"], "tol"),
    (["--tol", "0"], "tol"),
    (["--tol", "abc"], "--tol"),
    (["--max-iter", "0"], "max_iter"),
    (["--run-id", "../../x"], "--run-id"),
    (["--run-id", "a/b"], "--run-id"),
    (["--run-id", ".."], "--run-id"),
    (["--set", "snr_min_db=5", "--set", "snr_min_db=6"], "snr_min_db given twice"),
]


@pytest.mark.parametrize("args,name", CLI_CASES)
def test_cli_rejects_bad_input_with_exit_2_and_one_line(args, name, tmp_path, capsys):
    code = main(args + ["--out", str(tmp_path / "out"), "--recordings", str(tmp_path / "rec")]) \
        if "--tol" not in args or args[-1] != "abc" else _argparse_exit(args, tmp_path)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and name in err and "Traceback" not in err, err
    assert not (tmp_path / "out").exists() and not (tmp_path / "rec").exists()  # no run started


def _argparse_exit(args, tmp_path):
    with pytest.raises(SystemExit) as e:
        main(args + ["--out", str(tmp_path / "out")])
    return e.value.code


@pytest.mark.parametrize("content,needle", [
    (b"p_max_w: 3\np_max_w: 4\n", "duplicate key 'p_max_w'"),
    (b"\xff\xfe\x00", "not UTF-8"),
    (b"p_max_w: [1\n", "not valid YAML"),
    (b"processing_gain: 1.5e7\n", "processing_gain"),
    (b"- 1\n- 2\n", "mapping"),
    (b"? [a, b]\n: 1\n", "a key must be a name or a number"),
    (b"p_max_w: " + b"9" * 400 + b"\n", "400 digits"),
    (b"a: &a [x,x,x,x,x,x,x,x,x]\nb: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]\nc: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]\n"
     b"d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]\ne: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]\nf: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]\n",
     "alias bomb"),
    (b"a: &a [*a]\n", "alias bomb"),
    (b"a: " + b"[" * 5000 + b"]" * 5000 + b"\n", "nested too deeply"),
    (b"# " + b"x" * (1 << 20) + b"\n", "more than the 1048576"),
])
def test_cli_rejects_bad_files_naming_the_file(tmp_path, capsys, content, needle):
    f = tmp_path / "s.yaml"
    f.write_bytes(content)
    assert main([str(f), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and needle in err, err


def test_cli_refuses_special_files_without_reading_them(tmp_path, capsys):
    import os

    fifo = tmp_path / "fifo.yaml"
    os.mkfifo(fifo)  # reading it would block forever
    for f in (fifo, Path("/dev/zero")):  # and /dev/zero never ends
        assert main([str(f), "--out", str(tmp_path / "out")]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and "not a regular file" in err, err


def _tree(root):
    return sorted(str(p.relative_to(root)) for p in Path(root).rglob("*"))


@pytest.mark.parametrize("fault", ["out_is_a_file", "name_too_long", "recordings_is_a_file"])
def test_cli_output_faults_exit_3_with_one_line_before_solving(tmp_path, capsys, fault, monkeypatch):
    import reproisar.jobs.runs as p

    monkeypatch.setattr(p, "run_scenario", lambda *a, **k: pytest.fail("solved although the outputs are unwritable"))
    (tmp_path / "file").write_text("x")
    args = {"out_is_a_file": ["--out", str(tmp_path / "file")],
            "name_too_long": ["--out", str(tmp_path / ("d" * 300))],
            "recordings_is_a_file": ["--out", str(tmp_path / "out"), "--recordings", str(tmp_path / "file")]}[fault]
    before = _tree(tmp_path)
    assert main(args + ["--run-id", "x"]) == 3
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith("error: cannot write") and "Traceback" not in err, err
    assert [f for f in _tree(tmp_path) if f not in before and not f.startswith("out")] == []


def test_a_full_disk_while_writing_is_exit_3_and_leaves_no_temporary_file(tmp_path, capsys, monkeypatch):
    import errno
    import os

    real = os.fsync
    calls = {"n": 0}

    def full(fd):  # the probe passes; the first file of the run finds the disk full
        calls["n"] += 1
        if calls["n"] > 2:
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(fd)

    monkeypatch.setattr(os, "fsync", full)
    code = main(["--set", "duration_s=5", "--out", str(tmp_path / "out"), "--run-id", "x", "--no-recording"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 3 and len(err) == 1 and "No space left on device" in err[0] and "Traceback" not in err[0], err
    assert not [f for f in (tmp_path / "out").rglob("*") if ".tmp" in f.name]


def test_cli_missing_file_and_folder(tmp_path, capsys):
    assert main([str(tmp_path / "none.yaml")]) == 2
    assert "none.yaml: no such file" in capsys.readouterr().err
    assert main([str(tmp_path)]) == 2
    assert "is a folder" in capsys.readouterr().err


def test_cli_infeasible_exits_1_with_the_certificate(tmp_path, capsys):
    code = main(["--set", "isarac_energy_j=1", "--out", str(tmp_path), "--no-recording", "--run-id", "e1"])
    assert code == 1
    s = io.verify_run(tmp_path / "e1")
    assert s["status"] == "infeasible" and s["infeasible_constraint"] == "C4 with C9"
    assert "C9" in s["stop_reason"] and s["evidence"]["kind"] == "certificate"


def test_cli_as_a_process_prints_no_traceback(tmp_path):
    out = subprocess.run([sys.executable, "-m", "reproisar", "--set", "rho0_db=1e4"], capture_output=True,
                         text=True, timeout=120, cwd=tmp_path)
    assert out.returncode == 2 and "Traceback" not in out.stderr and "rho0_db" in out.stderr


def test_unexpected_error_exits_3_with_traceback_in_the_log(tmp_path, capsys, monkeypatch):
    import reproisar.jobs.runs as p

    def boom(*a, **k):
        raise ZeroDivisionError("injected")

    monkeypatch.setattr(p, "run_scenario", boom)
    assert main(["--out", str(tmp_path), "--run-id", "x", "--no-recording"]) == 3
    err = capsys.readouterr().err
    assert "ZeroDivisionError" in err and len(err.strip().splitlines()) == 1
    assert "Traceback" in (tmp_path / "x" / "error.log").read_text()


@pytest.mark.parametrize("kw", [dict(dpp="sometimes"), dict(tol=float("inf")), dict(tol=-1.0), dict(max_iter=0),
                                dict(max_iter=2.5), dict(heading_model="curved"), dict(trust_region_m=float("nan")),
                                dict(feasibility_tol=1.0), dict(memory_limit_gib=0.0), dict(keep_iterates="yes"),
                                dict(heading_rad=float("inf"))])
def test_ao_options_reject_every_bad_value(kw):
    with pytest.raises(ValueError) as e:
        AOOptions(**kw)
    assert next(iter(kw)) in str(e.value)


def test_numpy_scalars_are_accepted_by_the_options():
    o = AOOptions(tol=np.float32(1e-5), max_iter=np.int64(7))
    assert o.max_iter == 7 and isinstance(o.max_iter, int) and o.tol == pytest.approx(1e-5)


def test_problem_size_is_refused_up_front_with_the_limit():
    with pytest.raises(ProblemTooLarge, match=r"360000 slots.*memory limit of 4 GiB.*N <= "):
        check_problem_size(Scenario(duration_s=3600.0, slot_s=0.01), AOOptions())
    with pytest.raises(ProblemTooLarge, match="dpp=on"):
        check_problem_size(Scenario(slot_s=0.025), AOOptions(dpp="always"))
    assert check_problem_size(Scenario(), AOOptions()) < 4 * 2 ** 30


def test_one_slot_is_supported():
    from reproisar.solve.ao import run_ao

    r = run_ao(Scenario(duration_s=0.5, slot_s=0.5, cpi_s=0.5))
    assert r.status == "converged" and r.uav_m.shape == (1, 3) and r.feasibility.feasible


# ----------------------------------------------------------------------------- workflow config
TINY = yaml.safe_load((Path(__file__).parent / "data" / "tiny_config.yaml").read_text())


def _with(path, value):
    cfg = yaml.safe_load(yaml.safe_dump(TINY))
    node = cfg
    for k in path[:-1]:
        node = node.setdefault(k, {})
    node[path[-1]] = value
    return cfg


@pytest.mark.parametrize("path,value,name", [
    (("figures", "fig9_snr_min_db"), [10000.0], "snr_min_db"),
    (("figures", "fig5_durations_s"), [0.3], "duration_s"),
    (("figures", "fig5_durations_s"), [], "fig5_durations_s"),
    (("figures", "fig6_p_max_w"), [-5], "p_max_w"),
    (("ao", "dpp"), "sometimes", "dpp"),
    (("ao", "tol"), float("inf"), "tol"),
    (("ao", "max_iters"), 3, "max_iters"),
    (("ao", "errata"), {"c4_form": "printed"}, "c4_form"),
    (("scenario", "rho0_db"), 1e4, "rho0_db"),
    (("scenario", "processing_gain"), "1.5e7", "processing_gain"),
    (("scenario", "slot_s"), 0.001, "memory limit"),
    (("beyond", "long_aperture_slots_s"), [0.0], "beyond.long_aperture_slots_s"),
    (("beyond", "crosscheck_duration_s"), 1e9, "beyond.crosscheck_duration_s"),
    (("beyond", "multistart_grid"), "fig10", "beyond.multistart_grid"),
    (("box",), {"uav_z0_m": {"range": [480.0, 20.0], "reason": "r"}}, "reversed"),
    (("box",), {"uav_z0_m": {"range": [0.0, 5e4], "reason": "r"}}, "documented range"),
    (("box",), {"snr_min_db": {"range": [-10.0, 10.0], "scale": "log", "reason": "r"}},
     "log scale"),
    (("imaging", "pixels"), 4, "imaging.pixels"),
    (("figures", "fig5_durations_s"), [10.0, 10.0000000000001], "are the same run"),
    (("figures", "fig6_p_max_w"), [40.0, 45.0, 40.0], "give each point once"),
    (("ao", "max_solves"), 0, "max_solves"),
])
def test_config_check_rejects_each_bad_value_naming_it(path, value, name):
    cfg = _with(path, value)
    if path == ("scenario", "slot_s"):
        cfg["scenario"]["duration_s"] = 3600.0
        cfg["figures"] = {k: [3600.0] if "durations" in k else v for k, v in cfg["figures"].items()}
    with pytest.raises((pipeline.ConfigError, ScenarioError)) as e:
        pipeline.validate_config(cfg)
    assert name in str(e.value) and "\n" not in str(e.value)


def test_the_workflow_needs_an_errata_variant():
    cfg = pipeline.validate_config({**TINY, "errata_variants": []})  # a valid config for the library
    with pytest.raises(pipeline.ConfigError, match="errata_variants is empty"):
        pipeline.check_workflow_config(cfg)


def test_config_file_errors_name_the_file(tmp_path):
    f = tmp_path / "c.yaml"
    f.write_text("ao: {tol: 1.0e-6}\nao: {tol: 1.0e-5}\n")
    with pytest.raises(pipeline.ConfigError, match="c.yaml.*duplicate key 'ao'"):
        pipeline.load_config(f)
    with pytest.raises(pipeline.ConfigError, match="none.yaml: no such file"):
        pipeline.load_config(tmp_path / "none.yaml")


def test_config_accepts_numpy_numbers():
    cfg = _with(("figures", "fig6_p_max_w"), [np.int64(40), np.float32(50.0)])
    assert pipeline.validate_config(cfg)


def test_closed_form_certificates_cover_c5_and_the_exact_minimum_power():
    """κ > 1 is a certificate on its own (no phase-I search), and the C3 certificate uses the exact minimum of
    eq (4): a scenario whose level flight at the true minimum-power speed just fits the budget is not refused."""
    import math

    from reproisar.core import model
    from reproisar.core.scenario import Scenario
    from reproisar.solve.infeasibility import certificate

    c5 = Scenario(signal_bandwidth_hz=1000.0)
    assert c5.range_cos_beta_min > 1
    ev = certificate(c5)
    assert ev is not None and ev.constraint == "C5" and "κ" in ev.message
    base = Scenario()
    e_exact = base.n_slots * base.slot_s * float(model.propulsion_power(base, model.min_power_speed(base)))
    fits = base.replace(uav_energy_j=e_exact * (1 + 2e-6))
    assert certificate(fits) is None or certificate(fits).constraint != "C3 with C6"
    short = base.replace(uav_energy_j=e_exact * (1 - 1e-3))
    ev = certificate(short)
    assert ev is not None and ev.constraint == "C3 with C6" and math.isfinite(ev.worst_violation)


def test_rates_do_not_underflow_on_a_very_weak_link():
    import numpy as np

    from reproisar.core.physics import achievable_rate

    r = achievable_rate(np.array([1e-20, 1e-17, 1.0]), 1e6)
    assert r[0] > 0 and r[1] > 0
    np.testing.assert_allclose(r[:2], 1e6 * np.array([1e-20, 1e-17]) / np.log(2), rtol=1e-12)
    assert r[2] == 1e6


def test_scenario_set_names_that_would_escape_or_clash_are_refused():
    import pytest

    from reproisar.study.config import ConfigError
    from reproisar.study.scenario_sets import set_names

    for bad in ("../../x", "", "a b", "{x}", "x" * 65, "1abc"):
        with pytest.raises(ConfigError, match="scenario_sets: name"):
            set_names({"scenario_sets": {"link_budget": None, bad: "config/calibrated.yaml"}})
    assert set_names({"scenario_sets": {"link_budget": None, "physical-1": "p.yaml"}}) == ["link_budget", "physical-1"]


def test_a_scenario_set_file_that_is_not_a_mapping_is_named(tmp_path):
    """A set file holding a list or a bare string (any text file, such as /etc/passwd, reads as one) is one line
    naming the set and the file; the old code listed the string's characters as unknown keys."""
    from reproisar.study.config import ConfigError
    from reproisar.study.scenario_sets import set_config

    for name, text in (("list", "- 1\n- 2\n"), ("text", "root:x:0:0:root:/root:/bin/bash\n")):
        (tmp_path / f"{name}.yaml").write_text(text)
        cfg = {"scenario_sets": {"link_budget": None, name: str(tmp_path / f"{name}.yaml")}}
        with pytest.raises(ConfigError, match=rf"scenario_sets.{name}: .*{name}.yaml holds a .*, not a mapping"):
            set_config(cfg, name, tmp_path)


def test_run_ids_keep_close_grid_points_apart_and_refuse_empty_or_huge_names():
    from reproisar.study import config as C

    cfg = C.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
    a, b = C.run_id(cfg, "p_max_w", 45.1234567), C.run_id(cfg, "p_max_w", 45.1234987)
    assert a != b and C.scenario_for(cfg, a).p_max_w == 45.1234567
    for rid in ("", "x" * 201):
        r = subprocess.run([sys.executable, "-m", "reproisar", "--run-id", rid, "--out", "/nonexistent-out"],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 2, r.stderr
        assert "--run-id" in r.stderr and "Traceback" not in r.stderr


def test_phase_one_stops_at_its_work_bound_and_says_so(monkeypatch):
    import reproisar.solve.infeasibility as inf

    real = inf._floor_check

    def never_feasible(scn, q, v, tol):  # every start and every SCA point reported infeasible, and improving
        rep, worst, merit = real(scn, q, v, tol)
        rep.violation[worst] = max(rep.violation[worst], 1.0)
        never_feasible.calls += 1
        return rep, worst, 1.0 - 1e-6 * never_feasible.calls

    never_feasible.calls = 0
    monkeypatch.setattr(inf, "_floor_check", never_feasible)
    lines = []
    ev = inf.phase_one(Scenario(duration_s=10.0), maxiter=1, progress=lines.append)
    assert ev.start_point is None and "3 of them stopped at the work bound of 1 solves" in ev.message
    assert lines and lines[0].startswith("phase I: 24 starts infeasible")


@pytest.mark.parametrize("kw", [dict(max_solves=0), dict(max_solves=2.5), dict(max_solves=True),
                                dict(phase_one_max_iter=0), dict(phase_one_max_iter=2.5),
                                dict(phase_one_max_iter=True)])
def test_work_bounds_are_validated(kw):
    with pytest.raises(ValueError, match=next(iter(kw))):
        AOOptions(**kw)


def test_a_trust_region_that_barely_shrinks_stops_at_the_solve_bound():
    from reproisar.solve.ao import run_ao

    res = run_ao(Scenario(duration_s=5.0), AOOptions(trust_region_shrink=1.0001, tol=1e-15, max_solves=6))
    assert len(res.history) <= 6
    assert res.status in ("iteration_cap", "converged")
    if res.status == "iteration_cap":
        assert "max_solves = 6" in res.stop_reason


def test_a_derived_value_written_by_hand_is_refused_not_dropped():
    """A derived parameter given with provenance "derived" is derived again; a value that disagrees with the
    derivation (written by hand, labelled derived) is a one-line error naming it and both values, while a record
    read back (the same value) loads."""
    from reproisar.core.scenario import Scenario, ScenarioError

    with pytest.raises(ScenarioError, match=r"'rho0_db' = -30 dB is labelled derived, but physics derives -52.44"):
        Scenario.from_dict({"rho0_db": {"value": -30, "provenance": "derived", "source": "by hand"}})
    # without a source it is still judged as derived (the old code refused it for the missing source, unnamed)
    with pytest.raises(ScenarioError, match=r"'noise_power_dbm' = -100 dBm is labelled derived.*allow_unphysical"):
        Scenario.from_dict({"noise_power_dbm": {"value": -100, "provenance": "derived"}})
    with pytest.raises(ScenarioError, match=r"the entry of 'rho0_db' in .*provenance kind 'guessed' is unknown"):
        Scenario.from_dict({"rho0_db": {"value": -30, "provenance": "guessed", "source": "x"}})
    s = Scenario(p_max_w=45.0)
    back = Scenario.from_dict(json.loads(json.dumps(s.to_dict())))
    assert back.values() == s.values()


def test_a_cpi_longer_than_an_imaged_run_is_refused_before_any_job():
    """cpi_s = 25 s against Fig. 4's 20 s run: no CPI can outlast the flight that forms it (the scenario refuses
    it, naming the run), so the imaging jobs could not form its first, middle and last CPI either."""
    main_cfg = pipeline.load_config(Path(__file__).resolve().parents[1] / "config" / "config.yaml")
    with pytest.raises(pipeline.ConfigError, match=r"run duration_s=\d+: cpi_s = 25.0 s exceeds duration_s = \d+.0 s"):
        pipeline.validate_config({**main_cfg, "scenario": {"cpi_s": 25.0}})
    pipeline.check_workflow_config(pipeline.validate_config({**main_cfg, "scenario": {"cpi_s": 4.0}}), "config")


def test_a_cpi_longer_than_the_flight_is_unphysical():
    """A scenario whose CPI outlasts its flight is refused in one line naming both (C6's T_w cannot exceed T),
    unless allow_unphysical; a CPI of the whole flight is accepted."""
    with pytest.raises(ScenarioError, match=r"cpi_s = 40.0 s exceeds duration_s = 30.0 s.*allow_unphysical"):
        Scenario(cpi_s=40.0, duration_s=30.0)
    assert Scenario(cpi_s=30.0, duration_s=30.0).cpi_s == 30.0
    assert Scenario(cpi_s=40.0, duration_s=30.0, allow_unphysical=True).cpi_s == 40.0


def test_the_schema_lists_the_grid_keys_once_and_as_the_library_does():
    """The figure grids are named once in the schema ($defs/grid_key, for figures and beyond.multistart_grid) and
    once in the library (GRIDS): the two lists are the same."""
    from pathlib import Path

    import yaml

    from reproisar.study.config import GRIDS

    text = (Path(__file__).resolve().parents[1] / "workflow" / "schemas" / "config.schema.yaml").read_text()
    schema = yaml.safe_load(text)
    assert set(schema["$defs"]["grid_key"]["enum"]) == set(GRIDS)
    assert sum(text.count(k) for k in GRIDS) == len(GRIDS)  # each key written once


@pytest.mark.parametrize("make", [lambda: Scenario(snr_min_db=10 ** 400), lambda: Scenario(p_max_w=-10 ** 400),
                                  lambda: AOOptions(tol=10 ** 400), lambda: AOOptions(max_iter=10 ** 400)])
def test_an_integer_beyond_any_float_is_a_value_error_naming_the_parameter(make):
    """Through the Python API an integer too large for a float is out of range (one line, the value cut short),
    not an OverflowError."""
    with pytest.raises(ValueError, match=r"(snr_min_db|p_max_w|tol|max_iter).*characters\)") as exc:
        make()
    assert len(str(exc.value).splitlines()) == 1 and len(str(exc.value)) < 300
