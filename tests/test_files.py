"""Each rule's library inputs are its script's import closure (reproisar.jobs.files): editing a report module
reruns only the report, restyling a plot only the figures, and a claim never reruns a solve."""

from pathlib import Path

from reproisar.jobs.files import script_files

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ROOT / "workflow" / "scripts"
PKG = ROOT / "src" / "reproisar"
#: every workflow script: workflow/scripts/ and each study folder's (reproisar.studies: studies/<study>/scripts/)
ALL_SCRIPTS = sorted([*SCRIPTS.glob("*.py"), *PKG.glob("studies/*/scripts/*.py")])
#: a study folder's scripts of the default target by their names
STUDY_SCRIPTS = {"certify.py": PKG / "studies" / "certificates" / "scripts" / "certify.py",
                 "thresholds.py": PKG / "studies" / "thresholds" / "scripts" / "thresholds.py"}
DEFAULT_TARGET = ("ao_runs.py", "errata_run.py", "tables.py", "claims.py", "claims_merge.py", "figures.py",
                  "certify.py", "thresholds.py", "report_page.py", "reproduction.py")


def closure(script):
    return {str(Path(p).relative_to(PKG)) for p in script_files(STUDY_SCRIPTS.get(script, SCRIPTS / script))}


def users(module):
    return {s for s in DEFAULT_TARGET if module in closure(s)}


def test_report_code_reruns_only_the_report():
    for m in (*(f"output/pages/{p.name}" for p in (PKG / "output" / "pages").glob("*.py") if p.stem != "maps"),
              "jobs/report.py"):
        assert users(m) == {"report_page.py"}, (m, users(m))
    assert users("output/markdown.py") == {"report_page.py"}
    assert "jobs/reproduction.py" in closure("reproduction.py")
    # it concatenates: no page builder, no renderer
    assert not {"output/pages/__init__.py", "output/markdown.py"} & closure("reproduction.py")
    # the pages read tables: no AO, no cvxpy problem (the single-HAPs page's closed forms only)
    assert not {"solve/ao.py", "solve/trajectory.py", "solve/compiled.py"} & closure("report_page.py")


def test_plot_code_reruns_only_the_figures():
    assert users("output/plotting.py") == {"figures.py"}


def test_claims_and_criteria_never_rerun_a_solve():
    for m in ("study/claims/fig9.py", "study/criteria.py", "study/kinds.py", "study/demonstrations.py"):
        assert not users(m) & {"ao_runs.py", "errata_run.py"}, (m, users(m))
    # but the solver reruns everything that reads its runs
    assert {"ao_runs.py", "errata_run.py", "certify.py"} <= users("solve/trajectory.py")


def test_every_script_depends_on_what_it_imports_lazily(tmp_path):
    # a new import, even one inside a function, can never be missed
    script = tmp_path / "probe.py"
    script.write_text("def main():\n    from reproisar.output.pages import page_text\n")
    got = {str(Path(p).relative_to(PKG)) for p in script_files(script)}
    assert {"output/pages/reproduction.py", "output/pages/single_haps.py", "output/__init__.py", "__init__.py"} <= got
    assert "output/plotting.py" not in got


def test_an_import_for_annotations_only_is_no_dependency(tmp_path):
    """``if TYPE_CHECKING:`` imports never run: they are not in the closure, the ``else`` branch is."""
    script = tmp_path / "probe.py"
    script.write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from reproisar.solve import ao\n"
                      "else:\n    from reproisar.core import status\n")
    got = {str(Path(p).relative_to(PKG)) for p in script_files(script)}
    assert "core/status.py" in got and not {m for m in got if m.startswith("solve/")}


MAP_JUDGING = ("map_batch.py", "map_refine.py", "map_robust.py", "map_dependence.py", "map_centre.py")


def test_what_the_map_says_never_makes_its_judged_points_out_of_date():
    """The summary, its figures, its report section and the choice live apart from the judging: editing them
    reruns no map batch, refinement or robustness job (each a solve per claim per point)."""
    for m in ("study/map_findings.py", "jobs/map_summary.py", "jobs/map_page.py", "output/maps_figure.py",
              "output/maps_report.py", "output/pages/reproduction.py"):
        assert not {s for s in MAP_JUDGING if m in closure(s)}, m
    assert {"output/maps_report.py", "output/pages/maps.py", "output/maps_figure.py"} <= closure("map_page.py")
    # the tables' job (whose check may fail) draws nothing: the committed page and figures are the page job's
    assert not {"output/maps_report.py", "output/maps_figure.py"} & closure("map_summary.py")
    for m in ("study/map_refine.py", "jobs/maps.py"):  # the refinement's points: not the design's batches
        assert m not in closure("map_batch.py") and m in closure("map_refine.py"), m


def test_the_map_s_record_never_draws_and_the_single_haps_drop_runs_no_ao():
    """The map's design, adoption and replay read and write tables: a plot or page edit reruns none of them; the
    single-HAPs drop is closed forms and water-filling, so an AO edit does not rerun it."""
    for s in ("map_points.py", "map_adopt.py", "map_replay.py"):
        assert not {m for m in closure(s) if m == "output/plotting.py" or m.startswith("output/pages/")}, s
    assert not {"solve/ao.py", "solve/trajectory.py", "solve/compiled.py"} & closure("single_haps_drop.py")
    assert "solve/power.py" in closure("single_haps_drop.py")


def _names_script(text: str, script: Path) -> bool:
    """Whether a test module's ``text`` names ``script`` where its closure can be meant: ``"<script>.py"`` in a
    module that also names the script's folder (``"workflow"`` for workflow/scripts, the study's name for a study
    folder's), so that two scripts of one name in two folders (studies/beyond/scripts/figures.py beside
    workflow/scripts/figures.py) are each named by a test of their own."""
    folder = "workflow" if script.parent == SCRIPTS else script.parts[-3]
    return f'"{script.name}"' in text and (f'"{folder}"' in text or f"studies/{folder}" in text)


def test_every_workflow_script_is_named_by_a_closure_test():
    """Each workflow script (workflow/scripts and every study folder's) is named (``"<script>.py"``) in a test
    module that checks import closures (here, or its study's own test module, which imports ``script_files``) and
    names the script's folder: a new script is classified when it is added, by whoever adds it."""
    checking = [p.read_text(encoding="utf-8") for p in Path(__file__).parent.glob("test_*.py")]
    checking = [t for t in checking if "script_files" in t]
    unnamed = [str(p.relative_to(ROOT)) for p in ALL_SCRIPTS if not any(_names_script(t, p) for t in checking)]
    assert not unnamed, f"workflow scripts no closure test names: {unnamed}"
    assert set(DEFAULT_TARGET) | set(MAP_JUDGING) <= {p.name for p in SCRIPTS.glob("*.py")} | set(STUDY_SCRIPTS)


def test_a_study_script_is_not_named_by_its_workflow_namesake_s_test():
    """The naming rule tells two scripts of one name apart: a module naming workflow/scripts/figures.py does not
    name studies/beyond/scripts/figures.py, and one naming the study's does."""
    study = PKG / "studies" / "beyond" / "scripts" / "figures.py"
    workflow = 'SCRIPTS = ROOT / "workflow" / "scripts"\nclosure("figures.py")'
    assert _names_script(workflow, SCRIPTS / "figures.py") and not _names_script(workflow, study)
    assert _names_script('PKG / "studies" / "beyond"\n_closure("figures.py")', study)


def test_no_workflow_script_reads_the_config():
    """A script reads only what its rule passes (input, output, params, wildcards, log): the config values a job
    uses are its rule's params, so a change to them, and only to them, reruns it."""
    import re

    bad = [p.name for p in ALL_SCRIPTS if re.search(r"\b(?:sm|snakemake)\.config\b", p.read_text())]
    assert not bad, bad


def test_reading_tables_to_judge_or_draw_never_imports_the_solver():
    """The claims, their merge, the figures and the imaging read tables and run outputs only: no solver module in
    their closures, so a solver edit reruns the runs and what reads them, not the judging of tables by itself."""
    for s in ("claims.py", "claims_merge.py", "figures.py", "reproduction.py"):
        assert not {m for m in closure(s) if m.startswith("solve/")}, s


def test_the_guard_is_in_no_job_s_closure():
    """The guard runs before the DAG (workflow/rules/guard.smk), never inside a job: editing it reruns nothing."""
    assert not [p.name for p in SCRIPTS.glob("*.py") if "jobs/guard.py" in closure(p.name)]


def test_every_page_module_is_in_the_report_s_closure():
    """The pages register themselves (reproisar.output.pages imports every module beside it at run time): the
    closure counts each of them, so that editing a page's builder reruns its page."""
    pages = {f"output/pages/{p.name}" for p in (PKG / "output" / "pages").glob("*.py")}
    assert len(pages) > 5 and pages <= closure("report_page.py")
    assert "output/pages/maps.py" in closure("map_page.py")


def test_every_page_reads_only_what_the_workflow_can_name():
    """Each page's ``reads``: a fixed path, or a pattern over the roots of a scenario set (one file per set); a
    field no root has would fail at DAG build."""
    import string

    from reproisar.output.pages import pages, resolve_reads
    from reproisar.study.scenario_sets import roots

    fields = set(roots("x")) | {"scenario_set"}
    for name, spec in pages().items():
        for key, pattern in spec.reads.items():
            used = {f for _, f, _, _ in string.Formatter().parse(pattern) if f}
            assert used <= fields, (name, key, pattern)
        for key, paths in resolve_reads(spec.reads, {s: roots(s) for s in ("a", "b")}).items():
            assert isinstance(paths, str) or [p.split("/")[1] for p in paths] == ["a", "b"], (name, key, paths)
            assert all(p.endswith(".csv") for p in ([paths] if isinstance(paths, str) else paths)), (name, key)


def test_the_imaging_simulator_reruns_no_solve_judge_or_map_point():
    """Checking a config needs which slots the CPIs are centred on, not the simulator: editing the simulation
    (core/imaging, the imaging study's computation) reruns none of the default target's solves or judges, and no
    map point (the imaging jobs' own closures: tests/test_imaging.py)."""
    for m in ("core/imaging.py", "studies/imaging/compute.py"):
        assert not users(m) - {"report_page.py"}, (m, users(m))
        assert not {s for s in MAP_JUDGING if m in closure(s)}, m


def test_the_map_centre_judges_and_the_report_never_reads_the_wider_region():
    """The map's centre stage judges points (so it is a judging job: editing the map's summary reruns it not). The
    study folders' closures are in their own test modules (tests/test_rain.py, tests/test_motion.py, ...)."""
    assert "study/judge.py" in closure("map_centre.py") and "study/map_findings.py" not in closure("map_centre.py")
    assert "study/wider_region.py" not in closure("report_page.py")
