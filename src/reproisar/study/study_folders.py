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
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

#: read by :mod:`reproisar.jobs.files`: importing this module can import every study's ``__init__`` (:func:`studies`)
DISCOVERS_ALSO = ("studies/*/__init__.py",)
#: the layer of each file name a study folder may hold (the package's layers, :mod:`reproisar`)
ROLES = {"__init__": "study", "model": "core", "settings": "study", "compute": "study", "figure": "output",
         "page": "output", "job": "jobs", "figure_job": "jobs",
         "page_job": "jobs"}
FOLDER = Path(__file__).parents[1] / "studies"
PACKAGE = "reproisar.studies"


@dataclass(frozen=True)
class Study:
    """One registered study: its folder's name, its config section (None: it reads none), the module:function
    that checks that section (``check(section, config, origin)``, a ValueError in one line naming the key) and the
    one that checks it against one scenario set's config (``check_set(set_config, origin)``), the figures it
    draws per set (``figures/<set>/<figure>.png``, checked by the guard), the committed files it writes outside
    the sets' trees with their checksums (``outputs``, checked by the guard when an invocation asks for them) and
    the command-line targets that ask for them (``targets``: a rule's name, a file, or a path's beginning ending
    in ``/``)."""

    name: str
    config_section: str | None = None
    check: str | None = None
    check_set: str | None = None
    set_figures: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    targets: tuple[str, ...] = ()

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


def register_study(name: str, config_section: str | None = None, check: str | None = None,
                   check_set: str | None = None, set_figures: tuple[str, ...] = (), outputs: tuple[str, ...] = (),
                   targets: tuple[str, ...] = ()) -> Study:
    """Register the study of folder ``name`` (see :class:`Study`); a second study of that name or config section is
    an error, and so are outputs without a target that asks for them."""
    if name in _REGISTRY or (config_section and any(s.config_section == config_section for s in _REGISTRY.values())):
        raise ValueError(f"study {name!r} (config section {config_section!r}): registered already")
    if outputs and not targets:
        raise ValueError(f"study {name!r}: outputs {list(outputs)} need the targets that ask for them")
    spec = Study(name, config_section, check, check_set, tuple(set_figures), tuple(outputs), tuple(targets))
    _REGISTRY[name] = spec
    return spec


def studies() -> dict[str, Study]:
    """Every registered study, by name (each study folder's ``__init__`` imported once)."""
    for mod in pkgutil.iter_modules([str(FOLDER)]):
        if mod.ispkg:
            importlib.import_module(f"{PACKAGE}.{mod.name}")
    return dict(sorted(_REGISTRY.items()))


def config_sections() -> dict[str, Study]:
    """Config section -> the study that reads it."""
    return {s.config_section: s for s in studies().values() if s.config_section}


def check_config(cfg: Mapping[str, Any], origin: str) -> None:
    """Every study's check of its config section (ValueError in one line naming the key)."""
    for study in config_sections().values():
        study.call(study.check, dict(cfg.get(study.config_section) or {}), cfg, f"{origin}: {study.config_section}")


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


def rule_files() -> list[Path]:
    """Every study's rule file (``studies/<name>/rules.smk``), for the workflow to include."""
    return sorted(s.folder / "rules.smk" for s in studies().values() if (s.folder / "rules.smk").is_file())


def template_folders() -> list[Path]:
    """Every study's folder, where its report template lies (``<page>.md.j2``)."""
    return [s.folder for s in studies().values()]
