import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from reproisar.core.scenario import Scenario
from reproisar.output import io
from reproisar.output.recording import SERIES, read_series, write_recording
from reproisar.solve.ao import run_ao
from reproisar.study.run_extras import record_of


def rerun_cli():
    exe = Path(sys.executable).with_name("rerun")
    return str(exe) if exe.exists() else shutil.which("rerun")


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    d = tmp_path_factory.mktemp("rec")
    res = run_ao(Scenario(duration_s=5.0))
    io.write_run(record_of(res, "tiny"), d / "run")
    write_recording(res, d / "tiny.rrd", "tiny")
    return res, d


def test_recording_matches_the_run_table(recorded):
    res, d = recorded
    slots = pd.read_csv(d / "run" / "slots.csv")
    data = read_series(d / "tiny.rrd")
    for name in SERIES:
        assert f"/series/{name}" in data, name
    assert np.allclose(data["/series/power_w"], slots.power_w, rtol=1e-6)
    assert np.allclose(data["/series/speed_mps"], slots.speed_mps, rtol=1e-6)
    assert np.allclose(data["/series/altitude_m"], slots.z_m, rtol=1e-6)
    assert np.allclose(data["/series/sar_snr_db"], slots.sar_snr_db, rtol=1e-6)
    assert np.allclose(data["/series/sar_snr_min_db"], res.scenario.snr_min_db)
    assert np.allclose(data["/series/rate_mbps"], slots.rate_bps / 1e6, rtol=1e-6)
    # positions are stored as float32
    assert np.allclose(data["/world/uav/position"], slots[["x_m", "y_m", "z_m"]], rtol=1e-6, atol=1e-3)
    assert np.allclose(data["/world/beam/center"][:, :2], slots[["beam_x_m", "beam_y_m"]], rtol=1e-6, atol=1e-3)
    assert np.allclose(data["/world/haps/position"], slots[["haps_x_m", "haps_y_m", "haps_z_m"]], rtol=1e-6)
    # one trajectory and one objective value per accepted AO iterate
    assert len(data["/world/ao/trajectory"]) == len(res.iterates_m)
    assert np.allclose(data["/series/ao/sum_rate_mbps"], np.array(res.objective_history_bps) / 1e6, rtol=1e-9)


def test_recording_has_a_default_blueprint(recorded):
    from rerun.chunk import RrdReader

    _, d = recorded
    reader = RrdReader(str(d / "tiny.rrd"))
    assert len(reader.recordings()) == 1 and len(reader.blueprints()) == 1


def test_rerun_rrd_verify_passes(recorded):
    _, d = recorded
    cli = rerun_cli()
    assert cli is not None, "the rerun CLI ships with rerun-sdk; it must be on the venv's PATH"
    out = subprocess.run([cli, "rrd", "verify", str(d / "tiny.rrd")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr


def test_an_edited_or_malformed_summary_is_caught(tmp_path):
    """summary.json carries its own checksum: a hand-edited sum rate (or a broken record) is refused by name."""
    import json

    import pytest

    from reproisar.core.scenario import Scenario
    from reproisar.output import io
    from reproisar.solve.ao import run_ao
    from reproisar.study.run_extras import record_of

    d = tmp_path / "run"
    io.write_run(record_of(run_ao(Scenario(duration_s=3.0)), "probe", extras=False), d)
    s = io.verify_run(d)
    p = d / "summary.json"
    edited = {**s, "sum_rate_bps": s["sum_rate_bps"] * 19}
    p.write_text(json.dumps(edited))
    with pytest.raises(io.RunOutputError, match="own checksum"):
        io.verify_run(d)
    broken = {**s, "files": {**s["files"], "slots.csv": {"bytes": "x"}}}
    broken[io.SELF_KEY] = io.summary_checksum(broken)
    p.write_text(json.dumps(broken))
    with pytest.raises(io.RunOutputError, match="slots.csv"):
        io.verify_run(d)


def test_a_recording_carries_its_run_checksum_and_a_swapped_one_is_caught(recorded, tmp_path):
    from reproisar.output.recording import RecordingError, verify_recording

    res, _ = recorded
    rec = write_recording(res, tmp_path / "a.rrd", "a", run_checksum="a" * 64)
    verify_recording(rec, res.scenario.n_slots, "a" * 64)
    with pytest.raises(RecordingError, match="another run's recording"):
        verify_recording(rec, res.scenario.n_slots, "b" * 64)  # same slots, another run's checksum
    old = write_recording(res, tmp_path / "old.rrd", "old")  # written without one (an older version)
    with pytest.raises(RecordingError, match="carries run checksum none"):
        verify_recording(old, res.scenario.n_slots, "a" * 64)


def test_an_edited_table_is_refused_and_rebuilt(tmp_path):
    from reproisar.jobs.verify import invalidate_edited_tables

    t = tmp_path / "t.csv"
    io.write_table(pd.DataFrame({"x": [1.0, 2.0]}), t)
    assert io.read_table(t).x.tolist() == [1.0, 2.0] and invalidate_edited_tables([tmp_path]) == []
    t.write_text("x\n1.0\n20.0\n")  # a hand edit
    with pytest.raises(io.RunOutputError, match="edited"):
        io.read_table(t)
    assert invalidate_edited_tables([tmp_path], dry_run=True)[0].startswith("would rebuild") and t.exists()
    assert invalidate_edited_tables([tmp_path])[0].startswith("rebuilding") and not t.exists()
    io.write_table(pd.DataFrame({"x": [1.0]}), t)
    io.checksum_path(t).unlink()  # a table without its checksum is not trusted either
    with pytest.raises(io.RunOutputError, match="checksum file"):
        io.read_table(t)


def test_a_checksum_whose_size_is_not_an_integer_is_a_malformed_checksum_not_a_crash(tmp_path):
    """The guard reads every table's checksum at DAG build: a size field that is not an integer names the
    file as malformed (and the guard rebuilds it) instead of raising ValueError in every invocation."""
    from reproisar.jobs.verify import invalidate_edited_tables

    t = tmp_path / "t.csv"
    io.write_table(pd.DataFrame({"x": [1.0]}), t)
    digest = io.checksum_path(t).read_text().split()[0]
    io.checksum_path(t).write_text(f"{digest}  twelve\n")
    assert "malformed" in io.table_problem(t)
    with pytest.raises(io.RunOutputError, match="malformed"):
        io.read_table(t)
    assert invalidate_edited_tables([tmp_path])[0].startswith("rebuilding") and not t.exists()


def _copy_run(recorded, tmp_path):
    _, d = recorded
    run = tmp_path / "run"
    shutil.copytree(d / "run", run)
    return run


def test_a_summary_without_a_status_is_a_malformed_run_rebuilt_not_a_key_error(recorded, tmp_path):
    """A summary.json whose 'status' was removed and whose self-checksum was recomputed passes the checksum: the
    guard and the CI check still name it as malformed (one line), and the guard rebuilds it."""
    import json

    from reproisar.jobs.verify import check_outputs, invalidate_corrupt_runs

    run = _copy_run(recorded, tmp_path)
    s = json.loads((run / "summary.json").read_text())
    del s["status"]
    s[io.SELF_KEY] = io.summary_checksum(s)
    (run / "summary.json").write_text(json.dumps(s))
    problems = check_outputs([run])
    assert len(problems) == 1 and "'status' is missing" in problems[0] and "summary.json" in problems[0]
    lines = invalidate_corrupt_runs([run], dry_run=True)
    assert lines[0].startswith("would rebuild") and (run / "summary.json").exists()
    assert invalidate_corrupt_runs([run])[0].startswith("rebuilding") and not (run / "summary.json").exists()


def test_a_corrupt_output_the_guard_may_not_delete_is_one_line_naming_it(recorded, tmp_path, monkeypatch):
    """A corrupt run or an edited table in a folder the user may not write: GuardError names the file (the guard's
    rule turns it into one line and exit code 1), never a PermissionError's traceback."""
    import pathlib

    from reproisar.jobs.verify import GuardError, invalidate_corrupt_runs, invalidate_edited_tables

    run = _copy_run(recorded, tmp_path)
    (run / "slots.csv").write_text("edited\n")
    t = tmp_path / "tables" / "t.csv"
    t.parent.mkdir()
    io.write_table(pd.DataFrame({"x": [1.0]}), t)
    t.write_text("x\n2.0\n")
    real = pathlib.Path.unlink

    def read_only(self, missing_ok=False):  # what a folder without write permission does (tests may run as root)
        if tmp_path in self.parents:
            raise PermissionError(13, "Permission denied", str(self))
        return real(self, missing_ok=missing_ok)

    monkeypatch.setattr(pathlib.Path, "unlink", read_only)
    with pytest.raises(GuardError, match=r"run/summary\.json needs rebuilding but cannot be deleted"):
        invalidate_corrupt_runs([run])
    with pytest.raises(GuardError, match=r"t\.csv needs rebuilding but cannot be deleted \(Permission denied\)"):
        invalidate_edited_tables([t.parent])
    assert len(str(GuardError("x")).splitlines()) == 1


def test_an_edited_committed_record_is_refused_before_any_job(tmp_path):
    """The claim map's record is committed and no rule rebuilds it: edited, a job reading it would fail and Snakemake
    would delete that job's committed outputs (report/maps.md, figures/maps/). The guard refuses it first, in one line
    naming it and the way back, even on a dry run; so is a missing one (no job asks for it while what was built from
    it is up to date, so Snakemake alone would say nothing). An intact record passes."""
    from reproisar.jobs.guard import guard
    from reproisar.jobs.verify import GuardError

    rec = tmp_path / "map_points.csv"
    for dry in (True, False):
        with pytest.raises(GuardError, match=r"map_points\.csv: missing; a committed record no rule rebuilds"):
            guard({}, dry_run=dry, results=str(tmp_path / "results"), records=[str(rec)])
    io.write_table(pd.DataFrame({"point": [0, 1]}), rec)
    assert guard({}, dry_run=False, results=str(tmp_path / "results"), records=[str(rec)]) == []
    rec.write_text(rec.read_text() + "2\n")
    for dry in (True, False):
        with pytest.raises(GuardError, match=r"map_points\.csv: .* edited; a committed record no rule rebuilds: "
                                              r"restore it \(git checkout -- .*map_points\.csv"):
            guard({}, dry_run=dry, results=str(tmp_path / "results"), records=[str(rec)])
    assert rec.exists() and io.checksum_path(rec).exists()  # nothing deleted


# --------------------------------------------------------------------------- a sweep's manifest
@pytest.fixture
def swept(recorded, tmp_path):
    """Two runs of one sweep (the same solved run written twice, each recording with its run's checksum) and
    their manifest, as an AO job writes them."""
    from reproisar.jobs import verify

    res, _ = recorded
    runs = {}
    for rid in ("a", "b"):
        io.write_run(record_of(res, rid), tmp_path / "runs" / rid)
        own = io.read_summary(tmp_path / "runs" / rid / "summary.json")[io.SELF_KEY]
        runs[rid] = (tmp_path / "runs" / rid, write_recording(res, tmp_path / "rec" / f"{rid}.rrd", rid, own))
    manifest = tmp_path / "sweeps" / "s.json"
    verify.write_manifest(runs, manifest)
    return runs, manifest


def test_a_manifest_lists_every_run_and_recording_it_was_written_with(swept):
    from reproisar.jobs import verify

    runs, manifest = swept
    listed = io.read_manifest(manifest)
    assert sorted(listed) == ["a", "b"] and listed["a"]["folder"] == str(runs["a"][0])
    assert listed["b"]["recording"] == str(runs["b"][1]) and listed["b"]["recording_bytes"] > 0
    assert verify.manifest_problem(manifest, [d for d, _ in runs.values()]) is None
    assert not verify.stale_manifests({str(manifest): [str(d) for d, _ in runs.values()]})


@pytest.mark.parametrize("damage, needle", [
    ("swap_recordings", "recording"),  # each still reads back as a recording; not the one the manifest records
    ("delete_run", "summary.json is missing"),
    ("rewrite_summary", "summary.json is missing or not the one"),
    ("edit_manifest", "edited"),
    ("other_sweep", "lists other runs"),
])
def test_a_stale_manifest_is_deleted_with_what_was_built_from_it(swept, tmp_path, damage, needle):
    """The manifest is a sweep job's one declared output: when it no longer says what its runs hold, the guard
    deletes it (so that Snakemake reruns the job) and the first consumer's output (Snakemake would not rebuild a
    missing intermediate file under an up-to-date one)."""
    from reproisar.jobs import verify

    runs, manifest = swept
    folders = [str(d) for d, _ in runs.values()]
    if damage == "swap_recordings":
        a, b = runs["a"][1], runs["b"][1]
        data = a.read_bytes()
        a.write_bytes(b.read_bytes())
        b.write_bytes(data)
    elif damage == "delete_run":
        shutil.rmtree(runs["b"][0])
    elif damage == "rewrite_summary":  # a valid summary, but not the one listed (another run's, moved in)
        s = io.read_summary(runs["a"][0] / "summary.json")
        s["run_id"] = "moved"
        s[io.SELF_KEY] = io.summary_checksum(s)
        (runs["a"][0] / "summary.json").write_text(__import__("json").dumps(s))
    elif damage == "edit_manifest":
        manifest.write_text(manifest.read_text().replace('"a"', '"c"'))
    else:
        folders = folders[:1]
    downstream = tmp_path / "check.txt"
    downstream.write_text("built\n")
    plans = verify.stale_manifests({str(manifest): folders}, downstream=downstream)
    assert [p.target for p in plans] == [str(manifest), str(downstream)] and needle in plans[0].problem
    lines = verify.apply_rebuilds(plans, dry_run=True, out=__import__("io").StringIO())
    assert manifest.exists() and downstream.exists() and len(lines) == 2  # -n deletes nothing
    verify.apply_rebuilds(plans, dry_run=False, out=__import__("io").StringIO())
    assert not manifest.exists() and not io.checksum_path(manifest).exists() and not downstream.exists()


def test_a_manifest_of_a_rebuilt_run_or_a_missing_one_invalidates_downstream(swept, tmp_path):
    from reproisar.jobs import verify

    runs, manifest = swept
    folders = [str(d) for d, _ in runs.values()]
    downstream = tmp_path / "check.txt"
    downstream.write_text("built\n")
    plans = verify.stale_manifests({str(manifest): folders}, rebuilt=[folders[1]], downstream=downstream)
    assert [p.target for p in plans] == [str(manifest), str(downstream)] and "is rebuilt" in plans[0].problem
    manifest.unlink()
    plans = verify.stale_manifests({str(manifest): folders}, downstream=downstream)
    assert [p.target for p in plans] == [str(downstream)]
    assert verify.stale_manifests({str(manifest): folders}, downstream=tmp_path / "never_built") == []


def test_a_manifest_is_not_written_over_a_run_that_does_not_read_back(swept, tmp_path):
    from reproisar.jobs import verify

    runs, _ = swept
    runs["b"][1].write_bytes(b"")  # 0 bytes: `rerun rrd verify` would accept it
    with pytest.raises(io.RunOutputError):
        verify.write_manifest(runs, tmp_path / "new.json")
    assert not (tmp_path / "new.json").exists()
