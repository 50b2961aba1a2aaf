"""The reliability classes: what is refused up front, in one line naming the file, key or value (no silent
reading, no traceback, no hang), and what a failure leaves behind (no temporary file)."""

import io as io_
import json
import os
from pathlib import Path

import pytest

from reproisar.core.scenario import Scenario, ScenarioError
from reproisar.core.yamlfile import load_yaml
from reproisar.jobs import verify
from reproisar.jobs import workflow_config as W
from reproisar.output import io
from reproisar.solve.options import AOOptions

REPO = Path(__file__).resolve().parents[1]


# --------------------------------------------------------------------------- no silent readings
@pytest.mark.parametrize("numeral, kind", [("1:30", "sexagesimal"), ("-2:05", "sexagesimal"), ("0x2d", "hexadecimal"),
                                           ("0b101", "binary"), ("017", "octal"),
                                           ("-055", "octal"), ("4_5", "underscores"), ("1_0.5", "underscores"),
                                           ("190:20:30.15", "sexagesimal")])
def test_yaml_1_1_numerals_are_refused_naming_the_file_and_line(tmp_path, numeral, kind):
    path = tmp_path / "s.yaml"
    path.write_text(f"duration_s: 5\np_max_w: {numeral}\n")
    with pytest.raises(ScenarioError) as err:
        load_yaml(path)
    msg = str(err.value)
    assert str(path) in msg and "line 2" in msg and kind in msg and repr(numeral) in msg and "\n" not in msg


@pytest.mark.parametrize("word", ["yes", "No", "on", "OFF", "y", "n"])
def test_yaml_1_1_booleans_are_refused(tmp_path, word):
    path = tmp_path / "s.yaml"
    path.write_text(f"ao:\n  keep_iterates: {word}\n")
    if word in ("y", "n"):  # PyYAML reads these as strings already: the option's own check names them
        assert load_yaml(path)["ao"]["keep_iterates"] == word
        return
    with pytest.raises(ScenarioError, match=f"'{word}' .*line 2.* a boolean only in YAML 1.1"):
        load_yaml(path)
    path.write_text("a: true\nb: False\nc: 'yes'\n")
    assert load_yaml(path) == {"a": True, "b": False, "c": "yes"}


@pytest.mark.parametrize("text, value", [("45", 45), ("45.0", 45.0), ("0", 0), ("-0.5", -0.5), ("1.5e+7", 1.5e7),
                                         ("0.25", 0.25), ("-3", -3), (".5", 0.5), ("10", 10)])
def test_plain_decimal_numerals_still_read_as_numbers(tmp_path, text, value):
    path = tmp_path / "s.yaml"
    path.write_text(f"x: {text}\n")
    got = load_yaml(path)["x"]
    assert got == value and type(got) is type(value)


def test_a_numeral_beyond_a_float_gets_the_right_hint(tmp_path):
    """YAML 1.1 reads ``1e+400`` (no dot) as text: the hint names the float's range, not 'write inf'."""
    path = tmp_path / "s.yaml"
    path.write_text("p_max_w: 1e+400\n")
    with pytest.raises(ScenarioError) as err:
        Scenario.from_yaml(path)
    msg = str(err.value)
    assert "p_max_w" in msg and "beyond a float's range" in msg and "write inf" not in msg
    path.write_text("p_max_w: 1.5e7\n")  # a finite one keeps the 'write it with a dot' hint
    with pytest.raises(ScenarioError, match=r"write 15000000\.0"):
        Scenario.from_yaml(path)


@pytest.mark.parametrize("flag", ["false", "true", 0, 1, None, [], "no"])
def test_allow_unphysical_from_json_must_be_a_json_boolean(tmp_path, flag):
    path = tmp_path / "scenario.json"
    path.write_text(json.dumps({"parameters": {"duration_s": 5.0}, "allow_unphysical": flag}))
    with pytest.raises(ScenarioError, match="allow_unphysical must be a JSON boolean"):
        Scenario.from_json(path)


@pytest.mark.parametrize("flag", [True, False])
def test_json_booleans_are_read_as_written(tmp_path, flag):
    path = tmp_path / "scenario.json"
    path.write_text(json.dumps({"parameters": {"duration_s": 5.0}, "allow_unphysical": flag}))
    assert Scenario.from_json(path).allow_unphysical is flag


def test_a_failed_recording_leaves_no_temporary_file(tmp_path, monkeypatch):
    from reproisar.output import recording
    from reproisar.solve.ao import run_ao

    res = run_ao(Scenario(duration_s=2.0), AOOptions(max_iter=1))

    def cut_short(path, *a, **k):
        raise recording.RecordingError(f"{path}: cut short (a full disk)")

    monkeypatch.setattr(recording, "verify_recording", cut_short)
    with pytest.raises(recording.RecordingError):
        recording.write_recording(res, tmp_path / "r.rrd", "r")
    assert sorted(p.name for p in tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- guard errors name the file
def _run_folder(tmp_path) -> Path:
    d = tmp_path / "runs" / "r"
    d.mkdir(parents=True)
    for f in ("scenario.json", "history.csv", "slots.csv"):
        (d / f).write_text("x\n")
    return d


@pytest.mark.parametrize("body", ["[" * 100_000 + "]" * 100_000, '{"a":' * 50_000 + "1" + "}" * 50_000])
def test_a_summary_nested_too_deep_is_one_line_naming_it(tmp_path, body):
    d = _run_folder(tmp_path)
    (d / "summary.json").write_text(body)
    lines = verify.invalidate_corrupt_runs([d], dry_run=True, out=io_.StringIO())
    assert len(lines) == 1 and str(d / "summary.json") in lines[0] and "cannot be parsed" in lines[0]
    assert (d / "summary.json").exists()  # a dry run deletes nothing
    assert verify.invalidate_corrupt_runs([d], out=io_.StringIO()) and not (d / "summary.json").exists()


def test_a_scenario_json_nested_too_deep_is_a_scenario_error_naming_it(tmp_path):
    path = tmp_path / "scenario.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(ScenarioError, match="scenario.json: cannot be parsed"):
        Scenario.from_json(path)


@pytest.mark.parametrize("side", ["fifo", "huge", "folder", "binary"])
def test_a_checksum_file_that_is_not_one_is_named_without_blocking(tmp_path, side):
    table = tmp_path / "t.csv"
    io.write_table(__import__("pandas").DataFrame({"a": [1]}), table)
    cs = io.checksum_path(table)
    cs.unlink()
    if side == "fifo":
        os.mkfifo(cs)  # a read would block forever
    elif side == "huge":
        cs.write_text("0" * 10_000_000)
    elif side == "folder":
        cs.mkdir()
    else:
        cs.write_bytes(b"\xff\xfe" * 10)
    bad = io.table_problem(table)
    assert bad and str(table) in bad and "missing or malformed" in bad


def test_a_huge_summary_is_named_not_read(tmp_path):
    d = _run_folder(tmp_path)
    with open(d / "summary.json", "wb") as fh:
        fh.truncate(io.MAX_SUMMARY_BYTES + 1)  # sparse: no disk used
    lines = verify.invalidate_corrupt_runs([d], dry_run=True, out=io_.StringIO())
    assert len(lines) == 1 and "more than the" in lines[0] and str(d / "summary.json") in lines[0]


@pytest.mark.parametrize("which", ["npz", "rrd"])
def test_an_image_file_or_imaging_recording_that_is_a_fifo_is_named_without_blocking(tmp_path, which):
    import pandas as pd

    from reproisar.studies.imaging.job import corrupt_images

    table, npz, rrd = tmp_path / "r.csv", tmp_path / "r.npz", tmp_path / "r.rrd"
    io.write_table(pd.DataFrame({"a": [1]}), table)
    for p in (npz, rrd):
        p.write_bytes(b"x")
    target = npz if which == "npz" else rrd
    target.unlink()
    os.mkfifo(target)
    plans = corrupt_images([(table, npz, rrd)])
    assert len(plans) == 1 and str(npz if which == "npz" else npz) in plans[0].problem


def test_a_corrupt_errata_run_is_rebuilt_with_its_table(tmp_path, monkeypatch):
    """The errata runs are guarded like the sets' runs: a damaged one deletes its summary and the errata table (the
    same job's target), so that the job reruns."""
    from reproisar.jobs.guard import guard

    monkeypatch.chdir(tmp_path)
    results = tmp_path / "results"
    d = _run_folder(results / "errata")
    (d / "summary.json").write_text("{}")
    table = results / "errata" / "errata_effects.csv"
    io.write_table(__import__("pandas").DataFrame({"a": [1]}), table)
    lines = guard({}, dry_run=False, results=str(results), errata=["r"])
    assert any(line.startswith(f"rebuilding {results}/errata/runs/r") for line in lines)
    assert not (d / "summary.json").exists() and not table.exists()


# --------------------------------------------------------------------------- checked up front
@pytest.fixture
def in_checkout(monkeypatch):
    monkeypatch.chdir(REPO)


@pytest.mark.parametrize("body, needle", [
    ("maps: {seed: -5}", "maps.seed = -5"),
    ("maps: {seed: 18446744073709551616}", "maps.seed"),
    ("box: {extra_loss_db: {range: [0, 100]}}", "box.extra_loss_db.range reaches 100 dB"),
    ("box: {extra_loss_db: {range: [0, 17.9]}}", "above the attenuation budget"),
    ("maps: {points: 100000, batch_size: 100, jobs: 2, refine: {pairs_per_claim: 2, steps: 20}}", "CPU-h"),
    ("maps: {points: 60000, batch_size: 10000, robustness: {neighbours: 10000, candidates: 100}}", "CPU-h"),
    ("maps: {points: 100000, batch_size: 1}", "jobs"),
    ("maps: {points: 16, batch_size: 16, jobs: 1000, refine: {steps: 20}}", "jobs"),
    ("maps: {robustness: {radius: 0.9}}", "maps.robustness.radius"),
    ("scenario_sets: {report: config/physical.yaml}", "'report'"),
])
def test_what_would_fail_or_hang_in_a_job_is_refused_before_any(in_checkout, tmp_path, capsys, body, needle):
    path = tmp_path / "c.yaml"
    path.write_text(body + "\n")
    assert W.main([str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: bad config:") and needle in err[0], err


def test_the_box_as_configured_is_inside_the_budget(in_checkout, capsys):
    """The committed box's extra-loss cap passes the budget check (the check is not vacuous: above)."""
    assert W.main([str(REPO / "config" / "config.yaml")]) == 0


@pytest.mark.parametrize("options, needle", [
    ({"max_iter": "x"}, "max_iter = 'x'"), ({"max_iter": True}, "max_iter = True"), ({"max_iter": -1}, "max_iter"),
    ({"solver": "SCS"}, "'solver' is not a Clarabel setting"), ({"verbose": True}, "'verbose'"),
    ({"tol_gap_abs": -1.0}, "tol_gap_abs"), ({"tol_feas": float("nan")}, "tol_feas"),
    ({"equilibrate_enable": 1}, "true or false"), ({"direct_solve_method": "bogus"}, "refused by Clarabel"),
    ({1: 2}, "1 is not a Clarabel setting"),
])
def test_solver_options_are_checked_against_clarabel_s_settings(options, needle):
    with pytest.raises(ValueError) as err:
        AOOptions(solver_options=options)
    assert str(err.value).startswith("AOOptions.solver_options:") and needle in str(err.value)


@pytest.mark.parametrize("options", [{"max_iter": 5}, {"tol_gap_abs": 1e-9, "tol_gap_rel": 1e-9},
                                     {"time_limit": float("inf")}, {"iterative_refinement_enable": False},
                                     {"direct_solve_method": "qdldl"}])
def test_clarabel_s_own_settings_are_accepted(options):
    assert AOOptions(solver_options=options).solver_options == options


# --------------------------------------------------------------------------- a set is its map point
def _committed_sets():
    from reproisar.study import config as C
    from reproisar.study import scenario_sets as S

    cfg = C.load_config(REPO / "config" / "config.yaml")
    return cfg["maps"]["seed"], {s: S.overrides_path(cfg, s, REPO) for s in ("physical", "free_space")}


@pytest.mark.parametrize("edit, needle", [
    (lambda b: b["scenario"]["p_max_w"].update(value=54.5), "p_max_w = 54.5, but map point"),
    (lambda b: b["scenario"]["haps_radius_m"].update(value=b["scenario"]["haps_radius_m"]["value"] * (1 + 1e-9)),
     "haps_radius_m"),
    (lambda b: b["scenario"].pop("uav_y0_m"), "no override of uav_y0_m"),
    (lambda b: b["scenario"].update(haps_speed_mps={"value": 30.0}), "haps_speed_mps = 30.0 is not a parameter"),
    (lambda b: b["map_point"].update(seed=1), "map_point.seed = 1"),
    (lambda b: b["map_point"].update(point=10**6), "is not a point of"),
    (lambda b: b.update(figures={"fig6_p_max_w": [40, 50]}), "figures ['fig6_p_max_w']"),
    (lambda b: b.pop("map_point"), "has no map_point"),
])
def test_a_set_chosen_from_the_map_that_is_not_its_point_is_refused(tmp_path, edit, needle):
    import copy

    from reproisar.core.yamlfile import dump_yaml
    from reproisar.jobs.guard import check_map_sets

    seed, paths = _committed_sets()
    record = str(REPO / "config" / "map_points.csv")
    check_map_sets(record, paths, seed)  # the committed sets are their points
    for name, path in paths.items():
        body = copy.deepcopy(load_yaml(path))
        edit(body)
        dump_yaml(body, tmp_path / f"{name}.yaml")
        with pytest.raises(verify.GuardError) as err:
            check_map_sets(record, {name: tmp_path / f"{name}.yaml"}, seed)
        msg = str(err.value)
        assert needle in msg and str(tmp_path / f"{name}.yaml") in msg and "map_adopt" in msg and "\n" not in msg



# --------------------------------------------------------------------------- a failure loses nothing
def test_a_folder_the_rebuild_cannot_write_is_refused_before_anything_is_deleted(tmp_path, monkeypatch):
    """One damaged table in a folder that is not writable, beside one in a writable folder: the guard deletes
    neither (it checks every folder first), and says which folder in one line."""
    import pandas as pd

    ok, ro = tmp_path / "ok", tmp_path / "ro"
    for d in (ok, ro):
        d.mkdir()
        io.write_table(pd.DataFrame({"a": [1]}), d / "t.csv")
        (d / "t.csv").write_text("a\n2\n")  # edited
    real = os.access
    monkeypatch.setattr(os, "access", lambda p, mode: False if Path(p) == ro else real(p, mode))
    with pytest.raises(verify.GuardError) as err:
        verify.apply_rebuilds(verify.edited_tables([ok, ro]), dry_run=False, out=io_.StringIO())
    assert f"{ro} is not writable" in str(err.value) and "nothing was deleted" in str(err.value)
    assert (ok / "t.csv").exists() and (ro / "t.csv").exists()
    lines = verify.apply_rebuilds(verify.edited_tables([ok, ro]), dry_run=True, out=io_.StringIO())  # -n names both
    assert len(lines) == 2 and all(line.startswith("would rebuild") for line in lines)


def test_a_run_whose_sweep_writes_a_read_only_recordings_folder_is_refused(tmp_path, monkeypatch):
    """The guard checks every folder the run's sweep job writes (its run folders and the recordings), since
    Snakemake deletes all of that job's outputs before it runs."""
    d = _run_folder(tmp_path)
    (d / "summary.json").write_text("{}")
    recs = tmp_path / "recordings"
    recs.mkdir()
    real = os.access
    monkeypatch.setattr(os, "access", lambda p, mode: False if Path(p) == recs else real(p, mode))
    plans = verify.corrupt_runs([d], {str(d): str(recs / "r.rrd")}, writes={str(d): [d, d.parent, recs]})
    with pytest.raises(verify.GuardError, match=f"{recs} is not writable"):
        verify.apply_rebuilds(plans, dry_run=False, out=io_.StringIO())
    assert (d / "summary.json").exists()


@pytest.mark.parametrize("damage", ["truncate", "edit", "no_checksum", "checksum_edited"])
def test_a_damaged_committed_output_is_deleted_for_its_job_to_rebuild(tmp_path, damage):
    from reproisar.output import checked

    page = tmp_path / "report" / "p.md"
    checked.write_text_with_checksum(page, "# a page\n\nwith a line\n")
    assert verify.damaged_committed([page, tmp_path / "report" / "missing.md"]) == []  # a missing one: Snakemake's
    side = checked.checksum_path(page)
    {"truncate": lambda: page.write_bytes(page.read_bytes()[:5]),
     "edit": lambda: page.write_text(page.read_text().replace("line", "lime")),
     "no_checksum": side.unlink,
     "checksum_edited": lambda: side.write_text("0" * 64 + "  24\n")}[damage]()
    plans = verify.damaged_committed([page])
    assert [p.target for p in plans] == [str(page)]
    lines = verify.apply_rebuilds(plans, dry_run=False, out=io_.StringIO())
    assert lines[0].startswith(f"rebuilding {page}") and not page.exists() and not side.exists()


def test_figures_and_pages_are_written_with_their_checksum(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from reproisar.output import checked

    fig = plt.figure()
    for ext in ("png", "pdf"):
        checked.save_figure(fig, tmp_path / f"f.{ext}", metadata={"CreationDate": None} if ext == "pdf" else {})
        assert checked.file_problem(tmp_path / f"f.{ext}") is None
    plt.close(fig)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.pdf", "f.pdf.sha256", "f.png", "f.png.sha256"]
