"""Scenario sets: the same figures under different assumptions, side by side (one registry).

``link_budget`` is the library's documented defaults with the workflow config's overrides; every other set
applies an overrides file (``scenario`` entries with their provenance, and sweep ``figures`` grids) on top
of it. The config's ``scenario_sets`` maps each set to build to its overrides file (``null`` for the
link-budget set), e.g. ``physical: config/physical.yaml`` (written by ``snakemake -c2 calibrate``).
Each set's outputs live under its own roots, one layout for all sets (:func:`roots`).
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any, Mapping

from ..core.scenario import ScenarioError
from ..core.yamlfile import load_yaml
from .config import ConfigError, validate_config, without_sensitivity

LINK_BUDGET = "link_budget"
#: folders of results/, figures/ and recordings/ that are not scenario sets (results/runs/: python -m reproisar;
#: results/report/: the report pages' staging and tables)
RESERVED = frozenset({"beyond", "maps", "errata", "benchmarks", "runs", "report"})


def roots(name: str) -> dict[str, str]:
    """Where a set's outputs go, the same layout for every set: ``results/<set>/`` (run folders, tables,
    verdicts, check, certified gaps; the manifests of the AO jobs, ``sweeps/<sweep>.json`` and ``starts.json``, each
    listing the runs its job wrote), ``figures/<set>/`` and ``recordings/<set>/``. With ``name =
    "{scenario_set}"`` these are the workflow's path patterns."""
    base = f"results/{name}"
    return {"runs": f"{base}/runs", "tables": f"{base}/tables", "figures": f"figures/{name}",
            "recordings": f"recordings/{name}", "verdicts": f"{base}/verdicts", "claims": f"{base}/claims.csv",
            "check": f"{base}/check.txt", "certificates": f"{base}/certificates.csv",
            "imaging": f"{base}/imaging", "thresholds": f"{base}/thresholds",
            "ensemble": f"{base}/start_ensemble.csv", "start_runs": f"{base}/start_runs.csv",
            "starts": f"{base}/starts", "sweeps": f"{base}/sweeps", "starts_manifest": f"{base}/starts.json",
            "ensemble_recording": f"recordings/{name}/start_ensemble.rrd"}


def set_names(cfg: Mapping[str, Any]) -> list[str]:
    """The sets the config asks for, the link-budget set first. A set other than link_budget given as null is not
    built: a config merged over another (``snakemake --configfile``) can only add keys, so null drops a set."""
    given = cfg.get("scenario_sets") or {LINK_BUDGET: None}
    names = [n for n, v in given.items() if n == LINK_BUDGET or v is not None]
    for n in names:  # a set's name becomes a folder name: letters, digits, '_' and '-', not a path
        if not isinstance(n, str) or not re.fullmatch(r"[A-Za-z][A-Za-z0-9_-]{0,63}", n):
            raise ConfigError(f"scenario_sets: name {n!r} must start with a letter and hold only letters, digits, '_' "
                              "or '-' (at most 64 characters): it names the set's output folders")
    clash = sorted(set(names) & RESERVED)
    if clash:
        raise ConfigError(f"scenario_sets: name(s) {clash} are taken by other outputs (results/<name>/ holds "
                          f"them); a set may not be named any of {sorted(RESERVED)}")
    if LINK_BUDGET not in names:
        raise ConfigError(f"scenario_sets must include {LINK_BUDGET!r} (the documented defaults); got {names}")
    return [LINK_BUDGET] + [n for n in names if n != LINK_BUDGET]


def overrides_path(cfg: Mapping[str, Any], name: str, base_dir: str | Path) -> Path | None:
    entry = (cfg.get("scenario_sets") or {}).get(name)
    if name == LINK_BUDGET or entry is None:
        return None
    p = Path(entry)
    return p if p.is_absolute() else Path(base_dir) / p


def set_config(cfg: Mapping[str, Any], name: str, base_dir: str | Path) -> dict[str, Any]:
    """The validated workflow config of scenario set ``name`` (its overrides applied to ``cfg``)."""
    path = overrides_path(cfg, name, base_dir)
    if path is None:
        return validate_config(cfg)
    try:
        over = load_yaml(path) or {}
    except ScenarioError as exc:
        raise ConfigError(f"scenario_sets.{name}: {exc}") from None
    if not isinstance(over, Mapping):
        raise ConfigError(f"scenario_sets.{name}: {path} holds a {type(over).__name__}, not a mapping of description, "
                          "scenario, figures and map_point")
    bad = sorted(set(over) - {"description", "scenario", "figures", "map_point"})
    if bad:
        raise ConfigError(f"{path}: unknown key(s) {bad}; a scenario set holds description, scenario, figures "
                          "and (when chosen from the claim map) map_point")
    if "allow_unphysical" in (over.get("scenario") or {}):
        raise ConfigError(f"{path}: scenario.allow_unphysical: a scenario set of the pipeline must be physically "
                          "consistent; the override is for studies outside physics only")
    merged = {**without_sensitivity(cfg), "scenario": {**(cfg.get("scenario") or {}), **(over.get("scenario") or {})},
              "figures": {**(cfg.get("figures") or {}), **(over.get("figures") or {})}}
    return validate_config(merged, f"scenario set {name} ({path})")
