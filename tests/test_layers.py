"""The package's layers, and that imports point one way only (core → solve → study → output → jobs)."""

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "reproisar"
#: a module may import from its own layer and the layers before it, never from a later one
LAYERS = ("core", "solve", "study", "output", "jobs")
#: the most lines of code a module may hold, docstrings not counted: the numpydoc of one function per equation
#: (pvlib's way) must never force a module to be split
MAX_LINES = 400


def code_lines(path: Path) -> int:
    """The module's lines less those of its docstrings (module, class and function)."""
    text = path.read_text()
    doc = 0
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(getattr(first.value, "value", None), str):
                doc += first.end_lineno - first.lineno + 1
    return len(text.splitlines()) - doc


def _study_layer(rest: list[str]) -> int:
    """The layer of a module of a study folder (the parts after ``studies``) by its name (study_folders.ROLES):
    the registry and a study's ``__init__`` are study-layer, its workflow scripts sit above every layer."""
    from reproisar.study.study_folders import ROLES, role_of

    if len(rest) <= 1 or rest[1] == "__init__":
        return LAYERS.index("study")
    if rest[1] == "scripts":
        return len(LAYERS)
    role = role_of(rest[1])
    assert role, f"studies/{'/'.join(rest)}: a study's file must be one of {sorted(ROLES)} or <part>_<one of them>"
    return LAYERS.index(ROLES[role])


def _layer(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "reproisar" or len(parts) == 1:
        return None  # third-party, or the package root (its __version__)
    if parts[1] in ("__main__", "api"):
        return len(LAYERS)
    if parts[1] == "studies":
        return _study_layer(parts[2:])
    return LAYERS.index(parts[1]) if parts[1] in LAYERS else None  # e.g. reproisar.__version__


def _imports(path: Path, root: Path = SRC.parent):
    """Absolute names of every reproisar module imported by ``path`` (also inside functions)."""
    rel = path.relative_to(root).with_suffix("")
    package = list(rel.parts[:-1]) if rel.name != "__init__" else list(rel.parts[:-1])
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[: len(package) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
                if node.module is None:  # from . import x: each name is a module
                    yield from (f"{mod}.{a.name}" for a in node.names)
                    continue
                yield mod
            else:
                yield node.module


MODULES = sorted(p for p in SRC.rglob("*.py"))
#: the modules above every layer: the command line, and the public face that names what the examples use
TOP = ("__main__.py", "api.py")


def test_nothing_in_the_package_imports_its_public_face():
    """reproisar.api only gathers names for users: a module importing it would run the layers backwards."""
    for path in MODULES:
        assert "reproisar.api" not in set(_imports(path)), path


#: the optional extras' packages, and the modules allowed to import them (the rain study, which the default target
#: never runs: snakemake -c2 channel); the library, its default pipeline and the quick loop must run without them
OPTIONAL = {"itur": tuple(f"studies/channel/{m}.py" for m in ("rain_compute", "rain_job", "rain_margin_job")),
            "astropy": (), "pyproj": ()}


def test_no_module_imports_an_optional_extra():
    """The default pipeline and the quick loop run without the optional extra ``itu``: no module of the package
    imports its packages (at the top or inside a function), except where OPTIONAL names it."""
    for path in MODULES:
        rel = str(path.relative_to(SRC))
        for name in _imports(path):
            top = (name or "").split(".")[0]
            assert top not in OPTIONAL or rel in OPTIONAL[top], (rel, name)


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_imports_point_one_way(path):
    rel = path.relative_to(SRC)
    # the command line and the public face (reproisar.api) sit above every layer
    own = len(LAYERS) if rel.name in TOP else (None if len(rel.parts) == 1 else _layer(
        ".".join(("reproisar", *rel.with_suffix("").parts)).removesuffix(".__init__")))
    if own is None:  # the package root: it may import only core (Scenario) and its version
        assert all(_layer(m) in (None, 0) for m in _imports(path)), path
        return
    for mod in _imports(path):
        layer = _layer(mod)
        assert layer is None or layer <= own, f"{rel} imports {mod} from a later layer"


def test_every_module_is_in_a_layer_and_short():
    for path in MODULES:
        rel = path.relative_to(SRC)
        assert len(rel.parts) == 1 and rel.name in ("__init__.py", *TOP) or rel.parts[0] in (*LAYERS, "studies"), rel
        if rel.parts[0] == "studies":  # a study's file is named by its role, so its layer is known
            assert _layer(".".join(("reproisar", *rel.with_suffix("").parts))) is not None, rel
        assert code_lines(path) <= MAX_LINES, f"{rel} is over {MAX_LINES} lines of code"


def test_docstrings_are_not_counted_as_code(tmp_path):
    p = tmp_path / "m.py"
    p.write_text('"""A module.\n\nMore."""\n\n\ndef f():\n'
                 '    """F.\n\n    Returns\n    -------\n    int [1]\n    """\n    return 1\n')
    assert code_lines(p) == 13 - 3 - 6


def test_the_solver_layers_know_nothing_of_files_workflow_or_plots():
    banned = ("snakemake", "matplotlib", "rerun", "reproisar.output", "reproisar.jobs")
    for path in MODULES:
        rel = path.relative_to(SRC)
        if rel.parts[0] in ("core", "solve"):
            for mod in _imports(path):
                assert not mod.startswith(banned), f"{rel} imports {mod}"


def test_the_import_scan_sees_a_violation(tmp_path):
    # the scan itself must be able to fail: relative and lazy imports from a later layer are named
    bad = tmp_path / "reproisar" / "core" / "probe.py"
    bad.parent.mkdir(parents=True)
    bad.write_text("from ..output import io\n\ndef f():\n    from reproisar.jobs import runs\n")
    assert set(_imports(bad, tmp_path)) == {"reproisar.output", "reproisar.jobs"}


def _module_name(path: Path, root: Path) -> str:
    rel = path.relative_to(root).with_suffix("")
    parts = list(rel.parts[:-1]) if rel.name == "__init__" else list(rel.parts)
    return ".".join(parts)


def import_graph(root: Path = SRC.parent) -> dict[str, set[str]]:
    """module -> the package's modules it imports (lazy imports included; ``from pkg import name`` counts the
    submodule ``pkg.name`` when it exists, else the package)."""
    mods = {_module_name(p, root): p for p in sorted(root.rglob("*.py"))}
    graph = {}
    for name, path in mods.items():
        out = set()
        for m in _imports(path, root):
            if m is None:
                continue
            while m and m not in mods:  # a name imported from a module: keep the module
                m = m.rpartition(".")[0]
            if m and m != name:
                out.add(m)
        graph[name] = out
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycles():
    found = cycles(import_graph())
    assert not found, f"import cycles (lazy imports count): {found}"


def test_the_cycle_check_sees_a_planted_cycle(tmp_path):
    pkg = tmp_path / "reproisar" / "study"
    pkg.mkdir(parents=True)
    (pkg / "a.py").write_text("def f():\n    from .b import g\n")
    (pkg / "b.py").write_text("from .a import f\n")
    (pkg / "c.py").write_text("from .a import f\n")
    assert cycles(import_graph(tmp_path)) == [["reproisar.study.a", "reproisar.study.b"]]


def test_no_short_alias_names_two_modules():
    """An alias of one or two letters (``import ... as R``) names one module across the whole project: the source,
    the workflow's scripts and rules, the tests and the benchmarks."""
    import collections
    import re

    root = SRC.parents[1]
    files = [*SRC.rglob("*.py"), *(root / "workflow").rglob("*.py"), *(root / "workflow").rglob("*.smk"),
             *(root / "tests").glob("*.py"), *(root / "benchmarks").glob("*.py"), root / "Snakefile"]
    bound = collections.defaultdict(set)
    for path in files:
        rel = path.relative_to(SRC.parent).with_suffix("").parts if path.is_relative_to(SRC) else ()
        for frm, name, alias in re.findall(r"^\s*(?:from ([\w.]+) )?import ([\w.]+) as (\w+)", path.read_text(), re.M):
            if frm.startswith("."):  # a relative import: resolve it against the module's package
                level = len(frm) - len(frm.lstrip("."))
                frm = ".".join([*rel[:len(rel) - level], *([frm.lstrip(".")] if frm.lstrip(".") else [])])
            if len(alias) <= 2:
                bound[alias].add(f"{frm}.{name}" if frm else name)
    assert {a: sorted(m) for a, m in bound.items() if len(m) > 1} == {}


def test_the_report_s_summary_learns_of_the_studies_only_through_their_registration(tmp_path):
    """REPRODUCTION.md's pages (output/pages/reproduction.py) list the study pages through ``pages()``, the registry:
    they import no study's page module (a new study then edits no central file), and the check sees one that does."""
    def page_imports(path: Path, root: Path = SRC.parent) -> set[str]:
        return {m for m in _imports(path, root) if m.startswith("reproisar.output.pages.")
                and m not in ("reproisar.output.pages.page", "reproisar.output.pages.pages")}

    assert page_imports(SRC / "output" / "pages" / "reproduction.py") == set()
    planted = tmp_path / "reproisar" / "output" / "pages" / "reproduction.py"
    planted.parent.mkdir(parents=True)
    planted.write_text("from .fading import fading_context\nfrom . import page, pages\n")
    assert page_imports(planted, tmp_path) == {"reproisar.output.pages.fading"}


def _foreign_study_imports(path: Path, root: Path, allowed) -> list[str]:
    """The study-folder modules ``path`` imports that lie outside its own folder and outside the folders of the
    studies its own study requires (``allowed``: study -> the studies it may import)."""
    rel = path.relative_to(root / "reproisar")
    own = rel.parts[1] if rel.parts[0] == "studies" and len(rel.parts) > 2 else None
    bad = []
    for mod in _imports(path, root):
        parts = (mod or "").split(".")
        folder = root / "reproisar" / "studies" / parts[2] if len(parts) > 2 else None
        if parts[:2] == ["reproisar", "studies"] and folder is not None and folder.is_dir():
            if parts[2] != own and parts[2] not in allowed.get(own, ()):
                bad.append(mod)
    return bad


def test_a_study_is_named_only_in_its_folder():
    """Nothing outside a study's folder imports it: the config check, the guard, the pages, the templates and the
    workflow find it through its registration (reproisar.studies), so adding one edits no central code; a study
    imports another only when its registration requires it (study_folders.requirements). The summary, in
    particular, imports no study's page."""
    from reproisar.study.study_folders import requirements

    allowed = requirements()
    for path in MODULES:
        assert not _foreign_study_imports(path, SRC.parent, allowed), path
    summary = set(_imports(SRC / "output" / "pages" / "reproduction.py"))
    assert not {m for m in summary if m.startswith("reproisar.studies")}, summary


def test_the_study_layer_rule_sees_a_page_imported_by_a_computation(tmp_path):
    """Inside a study's folder the layers hold too: a computation importing the study's page is named."""
    bad = tmp_path / "reproisar" / "studies" / "probe" / "compute.py"
    bad.parent.mkdir(parents=True)
    bad.write_text("from .page import context\n")
    (mod,) = _imports(bad, tmp_path)
    assert mod == "reproisar.studies.probe.page" and _layer(mod) > _layer("reproisar.studies.probe.compute")


def test_a_study_importing_one_it_does_not_require_is_named(tmp_path):
    """The folder rule can fail: a study's job importing another study's computation is named unless its
    registration requires that study; the centre (study, output, jobs) may import none."""
    for name in ("probe", "other"):
        (tmp_path / "reproisar" / "studies" / name).mkdir(parents=True)
    job = tmp_path / "reproisar" / "studies" / "probe" / "job.py"
    job.write_text("from ..other.compute import f\n")
    central = tmp_path / "reproisar" / "output" / "pages" / "reproduction.py"
    central.parent.mkdir(parents=True)
    central.write_text("from ...studies.other.page import context\n")
    assert _foreign_study_imports(job, tmp_path, {}) == ["reproisar.studies.other.compute"]
    assert _foreign_study_imports(job, tmp_path, {"probe": {"other"}}) == []
    assert _foreign_study_imports(central, tmp_path, {"probe": {"other"}}) == ["reproisar.studies.other.page"]


def test_study_requirements_are_registered_and_never_loop(monkeypatch):
    """requirements() names a study required but not registered, and a loop of requirements."""
    from reproisar.study import study_folders as sf

    real = sf.studies()
    assert "motion_errors" in sf.requirements()["robust"]
    monkeypatch.setattr(sf, "studies", lambda: {**real, "a": sf.Study("a", requires=("b",)),
                                                "b": sf.Study("b", requires=("a",))})
    with pytest.raises(ValueError, match="loop: a -> b -> a"):
        sf.requirements()
    monkeypatch.setattr(sf, "studies", lambda: {**real, "a": sf.Study("a", requires=("nowhere",))})
    with pytest.raises(ValueError, match="requires \\['nowhere'\\]"):
        sf.requirements()
