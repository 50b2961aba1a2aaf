"""The library is documented the pvlib way: every public function of every module of core/ and solve/ has a
numpydoc docstring whose Parameters section names every argument, in the signature's order, each with its unit in
brackets ([-] for an object that carries its own), and a Returns section with its unit. The docstring checked is the
one a user reads, with the shared entries of :mod:`reproisar.core.docstrings` filled in."""

import ast
import importlib
import inspect
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted(p for layer in ("core", "solve") for p in (ROOT / "src" / "reproisar" / layer).glob("*.py"))
UNIT = re.compile(r"\[[^\]]+\]")
ENTRY = re.compile(r"^(\S[^:]*?)\s:\s")  # "name : type" or "a, b : type" at the section's indentation


def public_functions(path):
    return [n for n in ast.parse(path.read_text(encoding="utf-8")).body
            if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")]


def section(doc: str, name: str) -> list[str]:
    """The lines of numpydoc section ``name`` (after its underline, up to the next section), or []."""
    lines = doc.splitlines()
    for i, line in enumerate(lines[:-1]):
        if line.strip() == name and lines[i + 1].strip() and set(lines[i + 1].strip()) == {"-"}:
            out = []
            for j, rest in enumerate(lines[i + 2:], start=i + 2):
                if j + 1 < len(lines) and lines[j + 1].strip() and set(lines[j + 1].strip()) == {"-"}:
                    break
                out.append(rest)
            return out
    return []


def entries(lines: list[str]) -> list[tuple[list[str], str]]:
    """(names, text of the entry with its description) of each entry of a Parameters section."""
    out = []
    for line in lines:
        m = ENTRY.match(line)
        if m:
            out.append(([n.strip() for n in m.group(1).split(",")], line))
        elif out:
            out[-1] = (out[-1][0], out[-1][1] + " " + line.strip())
    return out


CASES = [(p, f) for p in MODULES for f in public_functions(p)]


#: a wrapper's one line (pvlib's habit): "uses :func:`reproisar.core.physics.<name>`", whose docstring has the block
USES = re.compile(r"[Uu]ses\s+:func:`reproisar\.core\.physics\.(\w+)`")
PHYSICS = {f.name: f for f in public_functions(ROOT / "src" / "reproisar" / "core" / "physics.py")}


@pytest.mark.parametrize("path, fn", CASES, ids=[f"{p.stem}.{f.name}" for p, f in CASES])
def test_each_equation_documents_its_parameters_in_order_with_units(path, fn):
    # the docstring a user reads: shared entries filled in (reproisar.core.docstrings), as help() and Sphinx show it
    doc = inspect.getdoc(getattr(importlib.import_module(f"reproisar.{path.parent.name}.{path.stem}"), fn.name)) or ""
    assert doc, f"{fn.name}: no docstring"
    a = fn.args
    args = [x.arg for x in a.args + a.kwonlyargs] + ([f"*{a.vararg.arg}"] if a.vararg else []) \
        + ([f"**{a.kwarg.arg}"] if a.kwarg else [])
    wraps = USES.search(doc)
    if wraps and path.name == "model.py" and not section(doc, "Parameters"):
        # a wrapper of one physics equation: it names each of its arguments and the units of what it returns, and
        # the equation it uses is documented in full (this same test)
        assert wraps.group(1) in PHYSICS, f"{fn.name}: uses physics.{wraps.group(1)}, which does not exist"
        for name in args:
            assert f"``{name}``" in doc, f"{fn.name}: the one-line docstring does not name ``{name}``"
        assert UNIT.search(doc), f"{fn.name}: no unit in brackets"
        return
    found = entries(section(doc, "Parameters"))
    assert [n for names, _ in found for n in names] == args, f"{fn.name}: Parameters differ from the signature {args}"
    for names, text in found:
        assert UNIT.search(text), f"{fn.name}: {', '.join(names)} has no unit in brackets"
    returns = section(doc, "Returns")
    assert returns and UNIT.search(" ".join(returns)), f"{fn.name}: no Returns section with a unit"


def test_the_checker_sees_a_missing_parameter_and_a_missing_unit():
    src = ('def f(a_m, b):\n    """F.\n\n    Parameters\n    ----------\n    a_m : float\n        A [m].\n\n'
           '    Returns\n    -------\n    float [m]\n    """\n')
    fn = ast.parse(src).body[0]
    found = entries(section(ast.get_docstring(fn), "Parameters"))
    assert [n for names, _ in found for n in names] == ["a_m"] != ["a_m", "b"]
    assert not UNIT.search(entries(["b : float", "    B."])[0][1])


def test_a_shared_entry_is_filled_in_at_its_indentation_and_an_unknown_one_is_refused():
    from reproisar.core.docstrings import entry, fill, substitute

    doc = substitute("F.\n\n    Parameters\n    ----------\n    %(a)s\n", {"a": entry("a_m", "float", "A [m].")})
    assert doc == "F.\n\n    Parameters\n    ----------\n    a_m : float\n        A [m].\n"
    with pytest.raises(KeyError, match="%\\(b\\)s has no entry"):
        fill({})(type("G", (), {"__doc__": "    %(b)s"}))
