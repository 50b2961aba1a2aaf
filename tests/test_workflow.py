"""The whole Snakemake DAG on a tiny config (6 slots, two AO iterations) in a temporary directory."""

import contextlib
import fcntl
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from reproisar.jobs import tables as J
from reproisar.jobs import verify
from reproisar.output import io
from reproisar.output.figures import FIGURES
from reproisar.output.pages import pages
from reproisar.study import config as C
from reproisar.study import map_refine as MR
from reproisar.study import maps as M
from reproisar.study import scenario_sets as S
from reproisar.study.claims import REGISTRY
from reproisar.study.errata import ERRATA_VARIANTS
from reproisar.study.tables import TABLES

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.workflow  # every test here runs Snakemake
TINY = REPO / "tests" / "data" / "tiny_config.yaml"
#: where the link-budget set's run folders and recordings go (the layout of reproisar.study.scenario_sets.roots)
RUNS, RECS = Path(S.roots("link_budget")["runs"]), Path(S.roots("link_budget")["recordings"])
#: the manifest of the link-budget set's default sweep (rule ao_runs's output for it)
SWEEP_DEFAULT = f"{S.roots('link_budget')['sweeps']}/default.json"


@pytest.fixture(scope="session")
def shared(tmp_path_factory, worker_id):
    """A folder shared by every xdist worker of this test run, a copy of the package there (every Snakemake
    call of this file imports it through PYTHONPATH, so that a test may edit a library file without touching
    the repository) and a lock: held shared by each Snakemake call, exclusively by a test that edits the copy."""
    root = tmp_path_factory.getbasetemp()
    root = root.parent if worker_id != "master" else root
    with open(root / "workflow-tests.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (root / "pkg" / "reproisar" / "__init__.py").is_file():
            shutil.copytree(REPO / "src" / "reproisar", root / "pkg" / "reproisar",
                            ignore=shutil.ignore_patterns("__pycache__"))
    _SHARED[:] = [root]
    return root


@contextlib.contextmanager
def _locked(shared, mode=fcntl.LOCK_SH):
    with open(shared / "workflow-tests.lock", "w") as lock:
        fcntl.flock(lock, mode)
        yield


_SHARED: list[Path] = []  # the shared folder of this worker (set by the fixture)


def snakemake(workdir, *args, config=TINY, lock=True):
    """Snakemake on ``workdir`` with the package copy; under the shared lock unless ``lock`` is False (the
    caller holds the lock already)."""
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "-s", str(REPO / "Snakefile"), "--directory", str(workdir),
           "--configfile", str(config), *args]
    env = {**os.environ, "PYTHONPATH": str(_SHARED[0] / "pkg"),
           "REPROISAR_PACKAGE": str(_SHARED[0] / "pkg" / "reproisar")}  # the copy, named: common.smk checks it
    with _locked(_SHARED[0]) if lock else contextlib.nullcontext():
        return subprocess.run(cmd, capture_output=True, text=True, timeout=900, env=env)


@pytest.fixture(autouse=True)
def _package_copy(shared):
    """Every test of this file runs Snakemake with the shared package copy."""


def job_counts(text):
    """The "Job stats" table of a Snakemake run as {rule: count} (without the total)."""
    lines = text[text.index("Job stats:"):].splitlines()[3:]
    rows = [ln.split() for ln in lines[: next(i for i, ln in enumerate(lines) if ln.startswith("total"))]]
    return {r[0]: int(r[1]) for r in rows}


@pytest.fixture(scope="session")
def built(shared):
    """The tiny DAG, built once per test run (the first worker to ask builds it, the others wait for it).
    Tests only read it; a test that damages a tree works on :func:`copy_of_built`."""
    work, done = shared / "tiny-dag", shared / "tiny-dag.rc"
    with _locked(shared, fcntl.LOCK_EX):
        if not done.is_file():
            shutil.rmtree(work, ignore_errors=True)
            work.mkdir()
            out = snakemake(work, "-c2", lock=False)
            (shared / "tiny-dag.log").write_text(out.stdout + out.stderr)
            done.write_text(str(out.returncode))
    assert done.read_text() == "0", (shared / "tiny-dag.log").read_text()[-4000:]
    return work


def test_every_target_exists_and_is_valid(built):
    cfg = C.load_config(TINY)
    for fig in FIGURES:
        png, pdf = built / "figures" / "link_budget" / f"{fig}.png", built / "figures" / "link_budget" / f"{fig}.pdf"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
        assert pdf.read_bytes()[:5] == b"%PDF-", pdf
    for table in TABLES:
        df = pd.read_csv(built / "results" / "link_budget" / "tables" / f"{table}.csv")
        assert len(df) > 0, table
    for rid in C.all_run_ids(cfg) + [f"errata_{v}" for v in ERRATA_VARIANTS]:
        if rid.startswith("errata_"):
            rec = built / "recordings" / "errata" / f"{rid.removeprefix('errata_')}.rrd"
            assert subprocess.run([str(Path(sys.executable).with_name("rerun")), "rrd", "verify", str(rec)],
                                  capture_output=True, timeout=120).returncode == 0
            continue
        run = built / RUNS / rid
        s = json.loads((run / "summary.json").read_text())
        assert s["status"] in ("converged", "iteration_cap"), (rid, s["stop_reason"])
        assert s["iterations"] <= 2
        slots = pd.read_csv(run / "slots.csv")
        for col in ("slot", "t_s", "x_m", "y_m", "z_m", "speed_mps", "heading_rad", "beam_x_m", "beam_y_m",
                    "haps_x_m", "haps_y_m", "haps_z_m", "power_w", "sar_snr_db", "range_res_m", "azimuth_res_m",
                    "propulsion_w", "rate_bps"):
            assert col in slots.columns and slots[col].notna().all(), (rid, col)
        scn = json.loads((run / "scenario.json").read_text())
        assert all({"value", "unit", "provenance"} <= set(v) for v in scn["parameters"].values())
        rec = built / RECS / f"{rid}.rrd"
        assert rec.stat().st_size > 0
        rrd = subprocess.run([str(Path(sys.executable).with_name("rerun")), "rrd", "verify", str(rec)],
                             capture_output=True, text=True, timeout=120)
        assert rrd.returncode == 0, rrd.stderr
    assert (built / "results" / "link_budget" / "check.txt").read_text().startswith("run_id")
    claims = pd.read_csv(built / "results" / "claims.csv")
    assert set(claims.verdict) <= {"reproduced", "not reproduced", "not testable"}
    assert set(claims.scenario_set) == {"link_budget", "physical"}
    assert (claims.groupby("scenario_set").claim_id.apply(list).apply(len) == len(set(claims.claim_id))).all()
    # the second scenario set: every figure, table, run and recording of its own, and the report beside
    cal = built / "results" / "physical"
    for fig in FIGURES:
        assert (built / "figures" / "physical" / f"{fig}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (cal / "verdicts" / f"{fig}.html").stat().st_size > 0
    for table in TABLES:
        assert len(pd.read_csv(cal / "tables" / f"{table}.csv")) > 0
    cal_cfg = S.set_config(C.load_config(TINY), "physical", REPO)
    runs = [cal / "runs" / r for r in C.all_run_ids(cal_cfg)]
    assert not verify.check_outputs(runs, {str(d): built / "recordings" / "physical" / f"{d.name}.rrd" for d in runs})
    assert json.loads((runs[0] / "scenario.json").read_text())["parameters"]["extra_loss_db"]["value"] == 15.0
    report = (built / "REPRODUCTION.md").read_text()
    assert "## Figure by figure" in report and "(report/sets.md)" in report and "(report/maps.md)" not in report
    assert (built / "report" / "sets.md").read_text().startswith("# The scenario sets side by side")
    assert (built / "report" / "errata.md").read_text().startswith("# The paper's errata")
    errata = pd.read_csv(built / "results" / "errata" / "errata_effects.csv")
    assert set(errata.variant) == set(ERRATA_VARIANTS)
    # the errata runs pass the check CI applies (a diagnostic run's options allow its violations)
    ed = [built / "results" / "errata" / "runs" / v for v in ERRATA_VARIANTS]
    assert not verify.check_outputs(ed, {str(d): built / "recordings" / "errata" / f"{d.name}.rrd" for d in ed})
    for fig in FIGURES:
        assert (built / "results" / "link_budget" / "verdicts" / f"{fig}.html").stat().st_size > 0
    bench, logs = built / "results" / "benchmarks", built / "logs"
    sweeps = C.run_batches(cfg)  # one AO job per sweep, every run of it in its log
    assert sorted(p.stem for p in (bench / "ao_runs" / "link_budget").glob("*.tsv")) == sorted(sweeps)
    for sweep, ids in sweeps.items():
        text = (logs / "ao_runs" / "link_budget" / f"{sweep}.log").read_text()
        assert all(f"[{r}] " in text for r in ids), sweep
    for job in ("tables/link_budget", "tables/physical", "figures/link_budget", "verdicts/physical", "errata",
                "reproduction"):
        assert (bench / f"{job}.tsv").is_file() and (logs / f"{job}.log").is_file(), job


def test_html_report_is_self_contained(built, tmp_path):
    out = snakemake(built, "--nolock", "--report", str(tmp_path / "report.html"))
    assert out.returncode == 0, (out.stdout + out.stderr)[-2000:]
    html = (tmp_path / "report.html").read_text(errors="replace")
    assert len(html) > 100_000 and "fig5_sum_rate_vs_T" in html


def test_second_run_does_nothing(built):
    out = snakemake(built, "-n", "--nolock")
    assert out.returncode == 0
    assert "Nothing to be done" in out.stdout + out.stderr


def test_changing_a_config_value_reruns_what_depends_on_it(built, tmp_path):
    changed = tmp_path / "changed.yaml"
    changed.write_text(TINY.read_text().replace("duration_s: 3.0", "duration_s: 3.0\n  snr_min_db: 9.0"))
    out = snakemake(built, "-n", "--nolock", config=changed)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-2000:]
    assert "rule ao_runs:" in text and SWEEP_DEFAULT in text and "Nothing to be done" not in text


@pytest.mark.parametrize("old,new,name", [
    ("max_iter: 2", "max_iters: 2", "max_iters"),
    ("max_iter: 2", "max_iter: 2\n  dpp: sometimes", "dpp"),
    ("fig9_snr_min_db: [-30, 20]", "fig9_snr_min_db: [10000.0]", "snr_min_db"),
    ("fig5_durations_s: [2, 3]", "fig5_durations_s: [0.3]", "duration_s"),
    ("ao:", "ao:\n  tol: 1.0e-5\nao:", "duplicate key 'ao'"),
])
def test_bad_config_is_rejected_before_any_job_with_exit_2(tmp_path, old, new, name):
    bad = tmp_path / "bad.yaml"
    assert old in TINY.read_text()
    bad.write_text(TINY.read_text().replace(old, new, 1))
    out = snakemake(tmp_path, "-c2", config=bad)
    err = [line for line in (out.stdout + out.stderr).splitlines() if line.startswith("error:")]
    assert out.returncode == 2, out.stdout + out.stderr
    assert len(err) == 1 and name in err[0], out.stdout + out.stderr
    assert "Traceback" not in out.stdout + out.stderr and not (tmp_path / "results").exists()


@pytest.fixture()
def copy_of_built(built, tmp_path):
    """A copy of the built work folder (with Snakemake's metadata), so that a test may damage it."""
    work = tmp_path / "wf"
    shutil.copytree(built, work, symlinks=True)
    return work


#: the target the rebuild tests ask for: every run of the link-budget set verified (not the whole DAG)
CHECK = "results/link_budget/check.txt"


def _rerun_log(work):
    return snakemake(work, "-c2", CHECK)


def test_a_truncated_run_output_is_detected_and_rebuilt(copy_of_built):
    work = copy_of_built
    slots = work / RUNS / "default" / "slots.csv"
    good = slots.read_bytes()
    slots.write_bytes(good[: len(good) // 2])  # cut short, newer than everything downstream
    with pytest.raises(io.RunOutputError, match="slots.csv.*truncated or edited"):
        io.verify_run(slots.parent)
    out = _rerun_log(work)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert "rebuilding results/link_budget/runs/default" in text and "rule ao_runs:" in text and SWEEP_DEFAULT in text
    assert io.verify_run(slots.parent)["files"]["slots.csv"]["rows"] == len(pd.read_csv(slots)) > 0
    assert "Nothing to be done" in (lambda o: o.stdout + o.stderr)(snakemake(work, "-n", CHECK))


def test_deleted_outputs_and_an_empty_recording_are_rebuilt(copy_of_built):
    work = copy_of_built
    cfg = C.load_config(TINY)
    sweeps = C.run_batches(cfg)
    rid = [r for r in C.all_run_ids(cfg) if r != "default"][0]
    other = next(b for b, ids in sweeps.items() if b != "default" and rid not in ids)  # a third sweep
    (work / RUNS / rid / "history.csv").unlink()
    (work / RECS / "default.rrd").write_bytes(b"")  # 0 bytes: `rerun rrd verify` would accept it
    (work / RECS / f"{sweeps[other][0]}.rrd").unlink()  # no declared output: its sweep's manifest names it
    out = _rerun_log(work)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert "rebuilding results/link_budget/runs/default" in text
    assert f"rebuilding {S.roots('link_budget')['sweeps']}/{other}.json" in text
    assert not verify.check_outputs(
        [work / RUNS / r for r in C.all_run_ids(cfg)],
        {str(work / RUNS / r): work / RECS / f"{r}.rrd" for r in C.all_run_ids(cfg)})


def test_table_builders_refuse_a_partial_run(copy_of_built, tmp_path):
    work = copy_of_built
    run = work / RUNS / "default"
    (run / "slots.csv").write_text((run / "slots.csv").read_text().splitlines()[0] + "\n")
    with pytest.raises(io.RunOutputError, match="slots.csv"):
        io.read_run(run)
    cfg = C.validate_config({**C.load_config(REPO / "config" / "config.yaml"), **C.load_config(TINY)})
    with pytest.raises(SystemExit, match="slots.csv"):
        J.make_tables(cfg, work / RUNS, tmp_path, tmp_path / "check.txt")
    assert not list(tmp_path.glob("*.csv"))
    assert any("slots.csv" in p for p in verify.check_outputs([run]))


def test_the_dag_runs_through_a_cluster_executor(tmp_path):
    """Every job in its own process via snakemake-executor-plugin-cluster-generic and a local submit script
    (workflow/profiles/local-cluster): the DAG needs no state shared in memory between jobs."""
    cfg = tmp_path / "cluster.yaml"
    cfg.write_text(TINY.read_text())
    submit = REPO / "workflow" / "profiles" / "local-cluster" / "submit.sh"
    # one scenario set's runs, tables, figures, verdicts and certified gaps
    targets = [S.roots("link_budget")[k] for k in ("claims", "certificates")] + [SWEEP_DEFAULT,
                                                                                "figures/link_budget/fig2_haps_orbit.png"]
    out = snakemake(tmp_path, "--executor", "cluster-generic", "--cluster-generic-submit-cmd", str(submit),
                    "--jobs", "4", "--latency-wait", "5", "--seconds-between-status-checks", "1", *targets,
                    config=cfg)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    submitted = sorted(p.name for p in (tmp_path / "logs" / "cluster").glob("snakejob.*.sh.out"))
    assert sum(n.startswith("snakejob.ao_runs.") for n in submitted) == len(C.run_batches(C.load_config(cfg)))
    assert sum(n.startswith("snakejob.figures.") for n in submitted) == 1
    runs = [tmp_path / RUNS / r for r in C.all_run_ids(C.load_config(cfg))]
    assert not verify.check_outputs(runs, {str(d): tmp_path / RECS / f"{d.name}.rrd" for d in runs})
    assert len(pd.read_csv(tmp_path / targets[0])) == len(REGISTRY)  # every claim judged


def test_a_foreign_package_is_refused_in_one_line_before_any_job(tmp_path):
    """The jobs would import a copy of the package that is not this checkout's (another checkout's editable
    install, a PYTHONPATH left set): one line naming both, exit 2, nothing built."""
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe) if exe.exists() else "snakemake", "-s", str(REPO / "Snakefile"), "--directory", str(tmp_path),
           "--configfile", str(TINY), "-n"]
    env = {k: v for k, v in os.environ.items() if k != "REPROISAR_PACKAGE"}
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                         env={**env, "PYTHONPATH": str(_SHARED[0] / "pkg")})
    assert out.returncode == 2, (out.stdout + out.stderr)[-2000:]
    line = [x for x in out.stderr.splitlines() if x.startswith("error:")]
    assert len(line) == 1 and "not this checkout's" in line[0] and str(_SHARED[0] / "pkg") in line[0]
    assert "Traceback" not in out.stderr and not any(tmp_path.iterdir())


def test_a_built_checkout_can_move(tmp_path):
    """A checkout (its Snakefile, workflow, config, src/ and the tiny config's data together) built, then copied
    elsewhere with its timestamps: the copy, importing its own src/, has nothing to do (rule inputs are relative
    to the checkout, not absolute paths of the first one)."""
    first = tmp_path / "first"
    for name in ("Snakefile", "workflow", "config", "src", "tests/data"):
        src, dst = REPO / name, first / name
        if src.is_dir():
            shutil.copytree(src, dst, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
    exe = Path(sys.executable).with_name("snakemake")
    env = {k: v for k, v in os.environ.items() if k != "REPROISAR_PACKAGE"}
    targets = ["report/parameters.md", "report/criteria.md"]

    def run(where, *args):
        cmd = [str(exe) if exe.exists() else "snakemake", "--configfile", str(TINY), *args, *targets]
        return subprocess.run(cmd, cwd=where, capture_output=True, text=True, timeout=300,
                              env={**env, "PYTHONPATH": str(where / "src")})

    out = run(first, "-c1")
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    moved = tmp_path / "elsewhere" / "moved"
    shutil.copytree(first, moved, symlinks=True)  # copy2: the timestamps travel with the files
    out = run(moved, "-n")
    assert out.returncode == 0 and "Nothing to be done" in out.stdout + out.stderr, (out.stdout + out.stderr)[-3000:]


def test_a_dry_run_changes_no_file(copy_of_built):
    """`snakemake -n` on a built tree, even one with an edited run, writes and deletes nothing: it names the run
    a real invocation would rebuild. Nor do --lint, --dag, --rulegraph, --unlock, --summary, -np or --report (its
    own HTML file aside), with an edited table as well."""
    import os

    work = copy_of_built
    slots = work / RUNS / "default" / "slots.csv"
    st = slots.stat()
    data = slots.read_bytes()
    slots.write_bytes(data[:-2] + (b"9" if data[-2:-1] != b"9" else b"8") + data[-1:])  # edited, mtime kept
    os.utime(slots, ns=(st.st_atime_ns, st.st_mtime_ns))

    def ours(p):  # every file but Snakemake's own bookkeeping (.snakemake/, except the captions we write there)
        rel = p.relative_to(work).parts
        return p.is_file() and (rel[0] != ".snakemake" or rel[1] == "report_captions")

    def state():
        return {str(p.relative_to(work)): (p.stat().st_mtime_ns, p.stat().st_size) for p in work.rglob("*")
                if ours(p)}

    before = state()
    out = snakemake(work, "-n")
    assert out.returncode == 0, (out.stdout + out.stderr)[-2000:]
    assert "would rebuild results/link_budget/runs/default" in out.stdout + out.stderr
    assert state() == before
    table = work / "results" / "link_budget" / "tables" / "fig5_sum_rate_vs_T.csv"
    table.write_text(table.read_text() + "\n")  # an edited table: the guard would delete it in a real run
    before = state()
    for args in (["--lint"], ["--dag"], ["--rulegraph"], ["--unlock"], ["--summary"], ["-np"],
                 ["--report", str(work.parent / "report.html")]):
        out = snakemake(work, *args)
        # --lint exits 1 whenever it lints (here: no conda environment per rule, which the project declines)
        assert out.returncode == (1 if args == ["--lint"] else 0), (args, (out.stdout + out.stderr)[-2000:])
        assert "Traceback" not in out.stdout + out.stderr, args
        assert state() == before, args  # the guard ran under none of them: nothing deleted, nothing written


def test_an_edited_table_in_any_folder_is_rebuilt_and_nothing_committed_is_deleted(copy_of_built):
    """A set's claims.csv (results/<set>/, a folder the guard once skipped) edited by hand: the next invocation
    deletes it and rebuilds it from its job (Snakemake rebuilds a deleted file asked for, or needed by a job that
    reruns), and REPRODUCTION.md, built from the table as it was, is there at the end."""
    work = copy_of_built
    claims = work / "results" / "link_budget" / "claims.csv"
    claims.write_text(claims.read_text().replace("reproduced", "REPRODUCED", 1))
    out = snakemake(work, "-c2", "REPRODUCTION.md", "results/link_budget/claims.csv")
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    assert "rebuilding results/link_budget/claims.csv" in out.stdout + out.stderr
    assert io.table_problem(claims) is None and "REPRODUCED" not in claims.read_text()
    assert (work / "REPRODUCTION.md").stat().st_size > 0


def _ours(work):
    """Every file the pipeline wrote into ``work`` (Snakemake's bookkeeping, logs and benchmarks aside)."""
    skip = (".snakemake", "logs")
    return {str(p.relative_to(work)) for p in work.rglob("*") if p.is_file()
            and p.relative_to(work).parts[0] not in skip and "benchmarks" not in p.relative_to(work).parts}


def test_a_damaged_file_of_every_kind_is_rebuilt_and_nothing_else_is_lost(copy_of_built):
    """One file of every kind the pipeline writes, each truncated, edited or deleted (its modification time kept
    where it stays): one `snakemake -c2` rebuilds each to the bytes it had (the solves are bit for bit), every other
    file is still there, and a second invocation has nothing to do. (The claim map's record and the sets chosen
    from it are refused instead: tests/test_reliability.py.)"""
    from reproisar.output import checked
    from reproisar.output.recording import verify_recording

    work = copy_of_built
    cfg = C.load_config(TINY)
    imaged = C.imaged_run_ids(cfg)[0]
    lb, ph = S.roots("link_budget"), S.roots("physical")
    page = next(f"report/{p}.md" for p, spec in pages().items() if spec.study and p != "maps")
    damage = {  # path -> how
        f"{lb['runs']}/default/slots.csv": "truncate", f"{lb['recordings']}/default.rrd": "truncate",
        f"{lb['tables']}/fig5_sum_rate_vs_T.csv": "edit", f"{ph['certificates']}": "edit",
        f"{ph['ensemble']}": "delete", f"{ph['starts']}/descend/default/slots.csv": "truncate",
        f"{lb['imaging']}/{imaged}.csv": "delete",
        f"{ph['imaging']}/{imaged}.npz": "truncate", f"{lb['thresholds']}.csv": "delete",
        f"{lb['figures']}/fig3_convergence.png": "truncate", f"{ph['figures']}/fig6_sum_rate_vs_pmax.pdf": "delete",
        f"{ph['figures']}/imaging.png": "edit", page: "edit", "REPRODUCTION.md": "truncate",
    }
    before = _ours(work)
    original = {p: (work / p).read_bytes() for p in damage}
    for p, how in damage.items():
        f, st = work / p, (work / p).stat()
        if how == "delete":
            f.unlink()
            continue
        data = f.read_bytes()
        f.write_bytes(data[: len(data) // 2] if how == "truncate" else data[:-3] + bytes([data[-3] ^ 1]) + data[-2:])
        os.utime(f, ns=(st.st_atime_ns, st.st_mtime_ns))  # an edit that kept the time: Snakemake alone is blind
    out = snakemake(work, "-c2")
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert _ours(work) >= before, sorted(before - _ours(work))  # nothing lost
    for p in damage:
        if p.endswith(".rrd"):
            verify_recording(work / p, io.verify_run(work / lb["runs"] / "default")["files"]["slots.csv"]["rows"])
        elif "/runs/" in p or "/starts/" in p:  # a run folder (the set's, or a start's of the ensemble)
            io.verify_run((work / p).parent)
        elif not p.endswith(".npz"):
            assert checked.file_problem(work / p) is None, p
        if not p.endswith((".rrd", ".csv")) or "/tables/" in p or "/imaging/" in p:  # deterministic bytes
            assert (work / p).read_bytes() == original[p], p
    assert "Nothing to be done" in (lambda o: o.stdout + o.stderr)(snakemake(work, "-n"))


def test_a_failing_job_keeps_the_committed_files(copy_of_built, shared):
    """A report page whose template fails to render, and REPRODUCTION.md whose part is empty: both jobs fail, and the
    committed page and REPRODUCTION.md are the files they were (Snakemake restores an update() output)."""
    work = copy_of_built
    errata = work / "report" / "errata.md"
    page_before, repro_before = errata.read_bytes(), (work / "REPRODUCTION.md").read_bytes()
    tpl = shared / "pkg" / "reproisar" / "output" / "templates" / "errata.md.j2"
    with _locked(shared, fcntl.LOCK_EX):  # read under the lock too: another worker may be editing it
        text, st = tpl.read_text(), tpl.stat()
        try:
            tpl.write_text(text + "\n{{ no_such_macro() }}\n")
            out = snakemake(work, "-c2", "report/errata.md", lock=False)
        finally:
            tpl.write_text(text)
            os.utime(tpl, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert out.returncode != 0 and "report_page" in out.stdout + out.stderr
    assert errata.read_bytes() == page_before
    from reproisar.output.checked import write_text_with_checksum

    # an empty part with its checksum (as a faulty page builder would write it; a damaged part the guard rebuilds),
    # newer than REPRODUCTION.md: its job reruns, and refuses an empty part
    write_text_with_checksum(work / "results" / "report" / "summary.md", "")
    out = snakemake(work, "-c2", "REPRODUCTION.md")
    assert out.returncode != 0 and "an empty report part" in out.stdout + out.stderr
    assert (work / "REPRODUCTION.md").read_bytes() == repro_before


def test_a_deleted_or_silently_edited_run_is_rebuilt(copy_of_built):
    """Snakemake alone does not rebuild a missing intermediate file while its consumers are up to date, nor an
    edited one whose modification time was kept: the guard makes both rerun."""
    import os

    work = copy_of_built
    cfg = C.load_config(TINY)
    gone, edited = [r for r in C.all_run_ids(cfg) if r != "default"][:1][0], "default"
    (work / RUNS / gone / "summary.json").unlink()
    slots = work / RUNS / edited / "slots.csv"
    st, data = slots.stat(), slots.read_bytes()
    slots.write_bytes(data[:-2] + (b"9" if data[-2:-1] != b"9" else b"8") + data[-1:])
    os.utime(slots, ns=(st.st_atime_ns, st.st_mtime_ns))
    out = snakemake(work, "-c2", CHECK)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert all(f"rebuilding results/link_budget/runs/{r}" in text for r in (gone, edited))
    for rid in (gone, edited):
        io.verify_run(work / RUNS / rid)
    assert "Nothing to be done" in (lambda o: o.stdout + o.stderr)(snakemake(work, "-n", CHECK))


#: the pages rule report_page renders on the tiny config (it has no map page)
RENDERED = sum(spec.context is not None for spec in pages().values())


@pytest.mark.parametrize("module,expected", [
    # report code reruns the report only: every page and their concatenation
    ("output/markdown.py", {"report_page": RENDERED, "reproduction": 1, "all": 1}),
    ("output/pages/reproduction.py", {"report_page": RENDERED, "reproduction": 1, "all": 1}),
    ("output/templates/errata.md.j2", {"report_page": 1, "reproduction": 1, "all": 1}),  # a template: its page
    ("output/plotting.py", {"figures": 2, "all": 1}),  # plot code the figures of each set only
    # no run or table job (nor the start ensemble's runs); the thresholds' bisections and the ensemble's
    # classification judge the claims, so they rerun, and the future-work judging (it imports the claims package)
    ("study/claims/fig9.py", {"verdicts": 2, "thresholds": 2, "start_ensemble": 2, "claims": 1, "future_work": 2,
                              "report_page": RENDERED, "reproduction": 1, "all": 1}),
])
def test_editing_a_library_module_reruns_exactly_what_can_run_it(copy_of_built, shared, module, expected):
    """A comment appended to one module of the package (the shared copy, read, edited and restored with its
    modification time under the exclusive lock: read outside it, a worker could keep and "restore" another test's
    edit): `snakemake -n` lists exactly the jobs whose scripts import it."""
    path = shared / "pkg" / "reproisar" / module
    with _locked(shared, fcntl.LOCK_EX):  # read under the lock too: another worker may be editing it
        text, st = path.read_text(), path.stat()
        try:
            path.write_text(text + "\n# an edit\n")
            out = snakemake(copy_of_built, "-n", lock=False)
        finally:
            path.write_text(text)
            os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))
    assert out.returncode == 0, (out.stdout + out.stderr)[-2000:]
    assert job_counts(out.stdout + out.stderr) == expected


def test_the_map_builds_refines_is_adopted_and_a_batch_rerun_gives_its_rows(tmp_path):
    """`snakemake maps` on the tiny config with a 3-point design in batches of 2, one bisection round and one
    neighbour per robustness candidate: every point judged once; `map_adopt` makes it the record and writes the
    chosen set; the map's tables, figures and report section then build from the record, and refuse a set file
    that is not the map's choice; a batch deleted and asked for again comes back with the same rows."""
    import yaml

    committed = {p.name: p.read_bytes() for p in (REPO / "config").glob("*.yaml")}
    phys, free = tmp_path / "physical.yaml", tmp_path / "free_space.yaml"
    for p in (phys, free):  # map_adopt rewrites them; named here, so that it never writes the checkout's config/
        shutil.copy(REPO / "tests" / "data" / "tiny_physical.yaml", p)
    body = yaml.safe_load(TINY.read_text())
    body["scenario_sets"] = {"link_budget": None, "physical": str(phys), "free_space": str(free)}
    body["maps"] = {"seed": 3, "points": 3, "batch_size": 2, "jobs": 2, "refine": {"pairs_per_claim": 1, "steps": 1},
                    "robustness": {"candidates": 1, "neighbours": 1, "radius": 0.05, "rounds": 2},
                    "dependence": {"points": 1}}
    cfg = tmp_path / "map.yaml"
    cfg.write_text(yaml.safe_dump(body))
    out = snakemake(tmp_path, "-c2", "maps", config=cfg)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    maps = tmp_path / "results" / "maps"
    points = io.read_table(maps / "points.csv")
    assert points.point.is_unique and points[points.stage == "design"].point.tolist() == [0, 1, 2]
    assert set(points.stage) <= {"design", "refine_0", "robust_0", "robust_1", "dependence", "centre"}
    assert (points.stage == "robust_0").any() and (points.stage == "robust_1").any()
    # one design point: four held parameters and the two controls (round-off, the AO's start), twice
    assert (points.stage == "dependence").sum() == 12
    # every robustness candidate (one per pool and round) judged over the start ensemble and both round-off moves
    centre = points[points.stage == "centre"]
    assert len(centre) == 3 * len(set(centre.centre)) and set(centre.check) == {"ensemble", "round_off_minus",
                                                                              "round_off_plus"}
    assert all(f"class_{c}" in centre for c in REGISTRY)
    assert set(points[points.stage == "dependence"].moved) >= {MR.ROUND_OFF, MR.START}
    assert M.no_error(points).all() and all(f"verdict_{c}" in points for c in REGISTRY)
    assert "no committed record" in (maps / "check.txt").read_text()
    out = snakemake(tmp_path, "-c2", "map_adopt", config=cfg)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    record = io.read_table(tmp_path / "config" / "map_points.csv")
    pd.testing.assert_frame_equal(record, points)
    chosen = yaml.safe_load(phys.read_text())["map_point"]
    assert chosen["seed"] == 3 and chosen["point"] in set(points.point)
    # a set the config does not name (free_space, when the choice needs loss) goes into the working directory
    assert {p.name: p.read_bytes() for p in (REPO / "config").glob("*.yaml")} == committed
    # a new seed: its map may be drawn (map_adopt rewrites the sets from it); nothing else builds on the old sets
    body["maps"]["seed"] = 4
    cfg4 = tmp_path / "map4.yaml"
    cfg4.write_text(yaml.safe_dump(body))
    out = snakemake(tmp_path, "-n", "maps", config=cfg4)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    out = snakemake(tmp_path, "-n", "report/maps.md", config=cfg4)
    assert out.returncode == 1 and "map_point.seed = 3, but the claim map's seed is 4" in out.stdout + out.stderr
    out = snakemake(tmp_path, "-c2", "report/maps.md", config=cfg)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    assert (tmp_path / "report" / "maps.md").read_text().startswith("# Where each claim holds")
    assert (tmp_path / "figures" / "maps" / "boundaries.png").stat().st_size > 0
    assert io.read_table(maps / "chosen.csv").set_index("scenario_set").point["physical"] == chosen["point"]
    adopted = phys.read_text()
    phys.write_text(adopted.replace(f"point: {chosen['point']}\n", f"point: {chosen['point'] + 1000}\n"))
    page = (tmp_path / "report" / "maps.md").read_bytes()
    out = snakemake(tmp_path, "-c2", "report/maps.md", "--forcerun", "map_summary", config=cfg)
    assert out.returncode == 1 and "snakemake -c2 map_adopt" in out.stdout + out.stderr
    assert "is not a point of config/map_points.csv" in out.stdout + out.stderr  # the guard, before any job
    # refused before any job: the page and the figures (committed in the repository) are still there
    assert (tmp_path / "report" / "maps.md").read_bytes() == page
    assert (tmp_path / "figures" / "maps" / "boundaries.png").stat().st_size > 0
    phys.write_text(adopted)
    batch = maps / "batches" / "batch_1.csv"
    before = io.read_table(batch).drop(columns="cpu_s")
    batch.unlink()  # Snakemake leaves a missing intermediate alone while its downstream is up to date: ask for it
    again = snakemake(tmp_path, "-c2", "results/maps/batches/batch_1.csv", config=cfg)
    assert again.returncode == 0, (again.stdout + again.stderr)[-3000:]
    pd.testing.assert_frame_equal(io.read_table(batch).drop(columns="cpu_s"), before)
