"""The report's pages, each registered once beside its context builder (as the claims are, with ``@claim``).

A page is its template ``output/templates/<name>.md.j2`` (all its prose) and a context builder
``(inputs, params) -> dict`` in a module of this package, registered with :func:`page` (or a study folder's
``page.py`` and ``<name>.md.j2``, :mod:`reproisar.studies`): its title, its place in
the report, and the files it reads. ``reads`` maps each input name to a path: a pattern with a field of
:func:`reproisar.study.scenario_sets.roots` (``"{tables}/imaging.csv"``) or the set's name
(``"results/{scenario_set}/start_runs.csv"``) stands for one file per scenario set, in the sets' order; a
path without a field is one file (``"results/claims.csv"``). The workflow derives rule ``report_page``'s inputs
from ``reads`` and nothing else, so a page added here needs no line in the workflow. A page its own rule
renders (the claim map's) registers with :func:`register_page` and no builder.

:func:`pages` imports every module of this package, so that adding a page touches only its module and its
template; the workflow's closure analysis (:mod:`reproisar.jobs.files`) counts them all as imports of this one.
REPRODUCTION.md is the ``summary`` and ``figures`` pages concatenated; the others are study pages under
``report/``.
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping

from ..markdown import render

#: read by :mod:`reproisar.jobs.files`: importing this package can import every module in it (:func:`pages`), and
#: every study folder's page (:mod:`reproisar.studies`)
DISCOVERS_SUBMODULES = True
DISCOVERS_ALSO = ("studies/*/page.py", "studies/*/*_page.py")

Context = Callable[[Mapping[str, Any], Mapping[str, Any]], dict]


@dataclass(frozen=True)
class Page:
    """One page of the report: its title, its place, the builder of its context and the files it reads."""

    name: str
    title: str
    order: int  # REPRODUCTION.md lists the study pages by it
    context: Context | None  # None: its own rule renders it
    reads: Mapping[str, str] = field(default_factory=dict)
    study: bool = True  # a study page under report/ (else a part of REPRODUCTION.md)


_REGISTRY: dict[str, Page] = {}


def register_page(name: str, title: str, order: int, context: Context | None = None,
                  reads: Mapping[str, str] | None = None, study: bool = True) -> Page:
    """Register page ``name`` (its template is ``templates/<name>.md.j2``); a second page of that name or place
    is an error."""
    if name in _REGISTRY or any(p.order == order for p in _REGISTRY.values()):
        raise ValueError(f"page {name!r} (order {order}): a page of that name or order is registered already")
    spec = Page(name, title, order, context, dict(reads or {}), study)
    _REGISTRY[name] = spec
    return spec


def page(name: str, title: str, order: int, reads: Mapping[str, str] | None = None, study: bool = True):
    """Decorator: the function is the context builder of page ``name`` (see :func:`register_page`)."""
    def register(fn: Context) -> Context:
        register_page(name, title, order, fn, reads, study)
        return fn
    return register


def pages() -> dict[str, Page]:
    """Every registered page, in the report's order (each module of this package imported once)."""
    from ...study.study_folders import role_of, studies

    for mod in pkgutil.iter_modules(__path__):
        importlib.import_module(f"{__name__}.{mod.name}")
    for study in studies().values():  # a study folder's pages (page.py, <part>_page.py) register themselves so
        for path in sorted(study.folder.glob("*.py")):
            if role_of(path.stem) == "page":
                importlib.import_module(f"reproisar.studies.{study.name}.{path.stem}")
    return dict(sorted(_REGISTRY.items(), key=lambda kv: kv[1].order))


def resolve_reads(reads: Mapping[str, str], roots: Mapping[str, Mapping[str, str]]) -> dict[str, Any]:
    """A page's ``reads`` as paths: a pattern with a field of the sets' ``roots`` (set -> root name -> path), or
    ``{scenario_set}`` (the set's name), as one path per set, in the sets' order; a path without a field as
    itself."""
    return {k: [v.format(scenario_set=s, **r) for s, r in roots.items()] if "{" in v else v
            for k, v in reads.items()}


def page_text(name: str, inputs: Mapping[str, Any], params: Mapping[str, Any]) -> str:
    """Page ``name`` rendered from its ``inputs`` (name -> path or paths) and ``params``."""
    spec = pages().get(name)
    if spec is None or spec.context is None:
        raise ValueError(f"report: no page {name!r} rendered here; the pages are "
                         f"{', '.join(p for p, s in pages().items() if s.context)}")
    return render(f"{name}.md.j2", title=spec.title, **spec.context(inputs, params))
