"""Shared numpydoc entries (scipy's ``doccer`` habit): a parameter that several functions take with the same
meaning is described once, in a module's table of entries, and each docstring names it by a line holding only
``%(name)s``, which :func:`fill` replaces with the entry, indented as the line. What a user reads (``help``, the API
reference) is the whole docstring; the source holds each description once.
"""

from __future__ import annotations

import re
from typing import Callable, Mapping, TypeVar

F = TypeVar("F", bound=Callable)

_PLACEHOLDER = re.compile(r"^(\s*)%\((\w+)\)s\s*$")

#: the entries every module may use: the Parameters section of a function of the scenario alone (with further
#: entries after it, if the function takes more), the library's most common signature
COMMON = {
    "scenario": "Parameters\n----------\nscn : Scenario\n    The scenario [-].",
    "scenario_self": "Parameters\n----------\nself : Scenario\n    The scenario [-].",
}


def entry(name, kind, description):
    """One numpydoc Parameters entry: ``name : kind`` and its description on the next line, indented by 4.

    Parameters
    ----------
    name : str
        The parameter's name [-].
    kind : str
        Its type as numpydoc writes it ("float or array, optional") [-].
    description : str
        What it is, with its unit in brackets [-].

    Returns
    -------
    str
        The entry, two lines [-].
    """
    return f"{name} : {kind}\n    {description}"


def substitute(doc, entries):
    """``doc`` with every line holding only ``%(name)s`` replaced by ``entries[name]``, each of its lines indented
    as the placeholder; a name not in ``entries`` is a :class:`KeyError` naming it (at import, for :func:`fill`).

    Parameters
    ----------
    doc : str
        A docstring with placeholders [-].
    entries : mapping of str to str
        Placeholder name -> the text it stands for (one or more entries of :func:`entry`) [-].

    Returns
    -------
    str
        The docstring filled in [-].
    """
    out = []
    for line in doc.splitlines():
        m = _PLACEHOLDER.match(line)
        if m is None:
            out.append(line)
            continue
        if m.group(2) not in entries:
            raise KeyError(f"docstring placeholder %({m.group(2)})s has no entry; known: {sorted(entries)}")
        out += [m.group(1) + part if part else part for part in entries[m.group(2)].splitlines()]
    return "\n".join(out) + ("\n" if doc.endswith("\n") else "")


def fill(entries: Mapping[str, str] | None = None) -> Callable[[F], F]:
    """A decorator: the function's docstring with its placeholders filled from ``entries`` and :data:`COMMON`
    (:func:`substitute`).

    Parameters
    ----------
    entries : mapping of str to str, optional
        Placeholder name -> the text it stands for, beside :data:`COMMON` [-].

    Returns
    -------
    callable
        The decorator, which returns the function it decorates with its docstring filled in [-].
    """

    def deco(f: F) -> F:
        f.__doc__ = substitute(f.__doc__ or "", {**COMMON, **(entries or {})})
        return f

    return deco
