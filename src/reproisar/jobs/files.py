"""Which library files each rule depends on, derived from the code: the import closure of the workflow
script the rule runs, so that Snakemake reruns a rule when a module it can execute changes, and only then.

A script's closure is every ``reproisar`` module it imports, and every module those import, lazy imports
inside functions included, imports under ``if TYPE_CHECKING:`` (for annotations, never run) left out, and every
module of a package that imports its modules by discovery (read with :mod:`ast`, nothing is executed). Nothing
here is kept by hand: a new import can never be missed.
"""

from __future__ import annotations

import ast
from functools import lru_cache
from pathlib import Path

_PKG = Path(__file__).resolve().parents[1]  # src/reproisar
_SRC = _PKG.parent


def _module_path(name: str) -> Path | None:
    """The source file of the dotted module ``name``, or None if it is not one of the package's."""
    rel = Path(*name.split("."))
    for p in (_SRC / rel.with_suffix(".py"), _SRC / rel / "__init__.py"):
        if p.is_file():
            return p
    return None


def _is_type_checking(node: ast.AST) -> bool:
    """``if TYPE_CHECKING:`` (or ``typing.TYPE_CHECKING``): a block that never runs."""
    test = node.test if isinstance(node, ast.If) else None
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _executed_nodes(tree: ast.AST):
    """Every node of ``tree`` except the bodies of ``if TYPE_CHECKING:`` blocks (imports for annotations only,
    which never execute; their ``else`` branch does)."""
    todo = [tree]
    while todo:
        node = todo.pop()
        yield node
        if _is_type_checking(node):
            todo.extend(node.orelse)
            continue
        todo.extend(ast.iter_child_nodes(node))


def _discovers_submodules(tree: ast.Module) -> bool:
    """A package ``__init__`` that imports every module beside it by name at run time (``pkgutil``; a registry
    whose entries register themselves, as :mod:`reproisar.output.pages`) says so with a module-level
    ``DISCOVERS_SUBMODULES = True``."""
    return any(isinstance(n, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "DISCOVERS_SUBMODULES"
                                                  for t in n.targets)
               and isinstance(n.value, ast.Constant) and n.value.value is True for n in tree.body)


def _discovers_also(tree: ast.Module) -> tuple[str, ...]:
    """The globs (relative to the package's folder) of a module-level ``DISCOVERS_ALSO = (...)``: the modules
    outside its own folder that a registry imports by discovery (:mod:`reproisar.studies`: each study's
    ``__init__``; :mod:`reproisar.output.pages`: each study's page)."""
    for n in tree.body:
        if (isinstance(n, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "DISCOVERS_ALSO" for t in n.targets)
                and isinstance(n.value, ast.Tuple)):
            return tuple(e.value for e in n.value.elts if isinstance(e, ast.Constant) and isinstance(e.value, str))
    return ()


@lru_cache(maxsize=None)
def _imported(path: Path, package: str) -> frozenset[str]:
    """The ``reproisar`` modules ``path`` imports (``from m import x`` counts ``m.x`` when it is a module); an
    import under ``if TYPE_CHECKING:`` is not one (it never runs); a package that discovers its modules
    (:func:`_discovers_submodules`) imports each of them. Each file is read once per process: the closures of
    the workflow's scripts share most of their modules, and Snakemake computes them at every invocation."""
    out: set[str] = set()
    base = package.split(".") if package else []
    tree = ast.parse(path.read_text(encoding="utf-8"))
    if path.name == "__init__.py" and _discovers_submodules(tree):
        out |= {f"{package}.{p.stem}" for p in path.parent.glob("*.py") if p.stem != "__init__"}
    for pattern in _discovers_also(tree):  # modules elsewhere in the package it imports by discovery
        out |= {".".join(("reproisar", *p.relative_to(_PKG).with_suffix("").parts)).removesuffix(".__init__")
                for p in sorted(_PKG.glob(pattern))}
    for node in _executed_nodes(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                root = base[: len(base) - node.level + 1]
                mod = ".".join(root + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            names = [mod] + [f"{mod}.{a.name}" for a in node.names]
        else:
            continue
        for n in names:
            while n and _module_path(n) is None:
                n = n.rpartition(".")[0]
            if n.startswith("reproisar"):
                out.add(n)
    return frozenset(out)


@lru_cache(maxsize=None)
def _closure(module: str) -> frozenset[str]:
    seen, todo = set(), [module]
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        path = _module_path(m)
        if path is None:
            continue
        package = m if path.name == "__init__.py" else m.rpartition(".")[0]
        todo.extend(_imported(path, package) - seen)
        parent = m.rpartition(".")[0]  # importing a submodule runs its packages' __init__ too
        while parent:
            todo.append(parent)
            parent = parent.rpartition(".")[0]
    return frozenset(seen)


def script_files(script: str | Path) -> list[str]:
    """Absolute paths of the library modules a workflow script can execute (its import closure)."""
    mods: set[str] = set()
    for m in _imported(Path(script), ""):
        mods |= _closure(m)
    return sorted(str(_module_path(m)) for m in mods if _module_path(m) is not None)
