"""The registry of the study folders (:mod:`reproisar.studies`): each study registers itself in its folder's
``__init__.py`` (:func:`register_study`): its config section and the checks of it, and the per-set figures the guard
checks. Nothing outside a study's folder names it: the config check, the guard, the report's pages
(:func:`reproisar.output.pages.pages`), the templates (:func:`reproisar.output.markdown.render`) and the workflow
(``Snakefile`` includes every ``rules.smk``) find it here. The registry lives in this layer, below every study
file that imports it, so that no import runs back up; it finds the folders by name and imports their
``__init__`` only (a study's other files are imported where they are used).

See CONTRIBUTING.md, "A study (its jobs and its report page): one folder".
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

#: read by :mod:`reproisar.jobs.files`: importing this module can import every study's ``__init__`` (:func:`studies`)
DISCOVERS_ALSO = ("studies/*/__init__.py",)
#: the layer of each file name a study folder may hold (the package's layers, :mod:`reproisar`); a study of several
#: parts names a part's file ``<part>_<role>`` (``rain_compute``, ``fading_figure_job``: :func:`role_of`)
ROLES = {"__init__": "study", "model": "core", "settings": "study", "compute": "study", "figure": "output",
         "page": "output", "files": "output", "checks": "study", "job": "jobs", "figure_job": "jobs",
         "page_job": "jobs", "guard": "jobs"}
FOLDER = Path(__file__).parents[1] / "studies"
PACKAGE = "reproisar.studies"


def role_of(module_name: str) -> str | None:
    """The role (a key of :data:`ROLES`) of a study folder's module ``module_name``: the name itself, or the longest
    role it ends with after an underscore (``rain_margin_compute`` -> ``compute``, ``fading_figure_job`` ->
    ``figure_job``); None if it has none."""
    if module_name in ROLES:
        return module_name
    ends = [r for r in ROLES if r != "__init__" and module_name.endswith(f"_{r}")]
    return max(ends, key=len) if ends else None


@dataclass(frozen=True)
class Study:
    """One registered study: its folder's name, its config sections, each with the module:function that checks it
    (``config``: section -> ``check(section, config, origin)``, a ValueError in one line naming the key), the
    function that checks them against one scenario set's config (``check_set(set_config, origin)``), the figures it
    draws per set (``figures/<set>/<figure>.png``, checked by the guard), the committed files it writes outside
    the sets' trees with their checksums (``outputs``, checked by the guard when an invocation asks for them) and
    the command-line targets that ask for them (``targets``: a rule's name, a file, or a path's beginning ending
    in ``/``), the module:function the guard calls before the DAG is built (``guard(set_configs)``: set -> its
    config, returning :class:`reproisar.jobs.verify.Rebuild` plans for the study's files that disagree with their
    checksums or with each other), and the studies whose folders its files may import (``requires``: a study
    built on another's computation, such as the robust design imaging its plan under positioning errors; no other
    study folder may be imported, and requirements never loop)."""

    name: str
    config: Mapping[str, str] = field(default_factory=dict)
    check_set: str | None = None
    set_figures: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    targets: tuple[str, ...] = ()
    requires: tuple[str, ...] = ()
    guard: str | None = None

    def asked(self, argv) -> bool:
        """Whether a Snakemake command line (``argv``) names one of the study's :attr:`targets`."""
        return any(a in self.targets or any(t.endswith("/") and a.startswith(t) for t in self.targets)
                   for a in argv)

    @property
    def folder(self) -> Path:
        return FOLDER / self.name

    def call(self, target: str | None, *args: Any) -> Any:
        """Call the study's ``module:function`` ``target`` (imported only now) with ``args``; None if no target."""
        if target is None:
            return None
        module, _, function = target.partition(":")
        return getattr(importlib.import_module(f"{PACKAGE}.{self.name}.{module}"), function)(*args)


_REGISTRY: dict[str, Study] = {}


def register_study(name: str, config: Mapping[str, str] | None = None, check_set: str | None = None,
                   set_figures: tuple[str, ...] = (), outputs: tuple[str, ...] = (),
                   targets: tuple[str, ...] = (), requires: tuple[str, ...] = (), guard: str | None = None) -> Study:
    """Register the study of folder ``name`` (see :class:`Study`); a second study of that name, a config section
    another study reads, outputs without a target that asks for them, and a study requiring itself are errors
    (:func:`requirements` checks the rest: each required study exists, no requirement loops)."""
    config = dict(config or {})
    taken = sorted(set(config) & {k for s in _REGISTRY.values() for k in s.config})
    if name in _REGISTRY or taken:
        raise ValueError(f"study {name!r} (config sections {sorted(config)}): registered already ({taken or name})")
    if outputs and not targets:
        raise ValueError(f"study {name!r}: outputs {list(outputs)} need the targets that ask for them")
    if name in requires:
        raise ValueError(f"study {name!r}: requires itself")
    spec = Study(name, config, check_set, tuple(set_figures), tuple(outputs), tuple(targets), tuple(requires), guard)
    _REGISTRY[name] = spec
    return spec


def studies() -> dict[str, Study]:
    """Every registered study, by name (each study folder's ``__init__`` imported once)."""
    for mod in pkgutil.iter_modules([str(FOLDER)]):
        if mod.ispkg:
            importlib.import_module(f"{PACKAGE}.{mod.name}")
    return dict(sorted(_REGISTRY.items()))


def requirements() -> dict[str, frozenset[str]]:
    """Study -> every study its files may import: those it requires, and theirs (the transitive closure). A
    required study that is not registered, and a requirement that loops, are errors (ValueError naming them)."""
    registered = studies()
    out: dict[str, frozenset[str]] = {}

    def closure(name: str, path: tuple[str, ...]) -> frozenset[str]:
        if name in path:
            raise ValueError(f"study requirements loop: {' -> '.join((*path, name))}")
        if name not in out:
            missing = [r for r in registered[name].requires if r not in registered]
            if missing:
                raise ValueError(f"study {name!r} requires {missing}, which no study folder registers")
            out[name] = frozenset(registered[name].requires).union(
                *(closure(r, (*path, name)) for r in registered[name].requires))
        return out[name]

    for name in registered:
        closure(name, ())
    return out


def config_sections() -> dict[str, Study]:
    """Config section -> the study that reads it."""
    return {k: s for s in studies().values() for k in s.config}


def check_config(cfg: Mapping[str, Any], origin: str) -> None:
    """Every study's check of each of its config sections (ValueError in one line naming the key)."""
    for section, study in config_sections().items():
        study.call(study.config[section], dict(cfg.get(section) or {}), cfg, f"{origin}: {section}")


def check_set_config(set_cfg: Mapping[str, Any], origin: str) -> None:
    """Every study's check of its config section against one scenario set's config."""
    for study in studies().values():
        study.call(study.check_set, set_cfg, origin)


def set_figures() -> tuple[str, ...]:
    """The per-set figures of every study (``figures/<set>/<name>.png`` and ``.pdf``)."""
    return tuple(f for s in studies().values() for f in s.set_figures)


def asked_outputs(argv) -> list[str]:
    """The committed outputs of every study whose targets the Snakemake command line ``argv`` names
    (:attr:`Study.outputs`), for the guard to check."""
    return [f for s in studies().values() if s.asked(argv) for f in s.outputs]


def guard_plans(set_cfgs: Mapping[str, Mapping[str, Any]]) -> list:
    """Every study's guard (:attr:`Study.guard`) on the scenario sets' configs (set -> its config): the rebuild plans
    of the study files that disagree with their checksums or with each other."""
    return [plan for s in studies().values() for plan in (s.call(s.guard, set_cfgs) or [])]


def rule_files() -> list[Path]:
    """Every study's rule file (``studies/<name>/rules.smk``), for the workflow to include."""
    return sorted(s.folder / "rules.smk" for s in studies().values() if (s.folder / "rules.smk").is_file())


def template_folders() -> list[Path]:
    """Every study's folder, where its report template lies (``<page>.md.j2``)."""
    return [s.folder for s in studies().values()]
