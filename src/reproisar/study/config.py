"""The workflow configuration's meaning: its semantic checks, the runs it asks for, and their ids.

The structure of ``config/config.yaml`` (keys, types, required sections) is checked by the JSON
schema ``workflow/schemas/config.schema.yaml`` (Snakemake's ``validate``); :func:`validate_config`
adds what a schema cannot say: every override and every sweep point is a valid
:class:`~reproisar.core.scenario.Scenario` whose trajectory step fits in memory, every AO option
is valid, and every errata variant and sensitivity parameter exists. It is called once, when the
DAG is built (and by :func:`load_config`).

Run ids name one AO run by the single scenario parameter it changes: ``default`` or
``<parameter>=<value>`` (e.g. ``duration_s=20``, ``snr_min_db=-10``); a value equal to the
configured default maps to ``default``, so a point shared by several figures is solved once.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Mapping

from ..core.parameters import SPECS, Provenance
from ..core.scenario import Scenario, ScenarioError, parse_assignment
from ..core.yamlfile import load_yaml
from ..solve.options import AOOptions, Errata, ProblemTooLarge, check_problem_size

#: sweep grid key of the config -> the scenario parameter it sweeps (the paper gives none of the grids
#: in full; see config/config.yaml for the reasons of each range)
GRIDS = {"fig4_durations_s": "duration_s", "fig5_durations_s": "duration_s", "fig6_p_max_w": "p_max_w",
         "fig7_p_max_w": "p_max_w", "fig9_snr_min_db": "snr_min_db"}



class ConfigError(ValueError):
    """A workflow configuration value is invalid (the message names it and says what is allowed)."""


def validate_config(cfg: Mapping[str, Any], origin: str = "config") -> dict[str, Any]:
    """Check every value of the workflow config that the schema cannot; returns it as plain dicts."""
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"{origin}: the config must be a mapping; got {type(cfg).__name__}")
    from . import study_folders  # each study folder's config section (reproisar.studies)

    known = {"scenario", "ao", "figures", "errata_variants", "box", "scenario_sets", "maps", "start_ensemble",
             *study_folders.config_sections()}
    unknown = sorted(set(cfg) - known)
    if unknown:
        raise ConfigError(f"{origin}: unknown key(s) {unknown}; expected {sorted(known)}")
    out = {k: (dict(cfg.get(k) or {}) if k != "errata_variants" else list(cfg.get(k) or [])) for k in known}
    _check_box_ranges(out["box"], origin)
    for name in out["box"]:
        if name not in SPECS:
            raise ConfigError(f"{origin}: box: {name!r} is not a scenario parameter (the sweep "
                              "grids are fixed before the search, not searched)")
        if SPECS[name].provenance.kind == "derived":
            raise ConfigError(f"{origin}: box: {name!r} is derived "
                              f"({SPECS[name].provenance.source}), not searched")
    _check_maps(out["maps"], origin)
    try:
        if out["start_ensemble"]:
            from .start_settings import EnsembleSettings

            EnsembleSettings.from_mapping(out["start_ensemble"], out["ao"], f"{origin}: start_ensemble")
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    base_scenario(out)
    _check_box_budget(out, origin)
    opts = ao_options(out)
    bad = sorted(set(out["figures"]) ^ set(GRIDS))
    if bad:
        raise ConfigError(f"{origin}: figures must hold exactly the grids {sorted(GRIDS)}; unknown or missing: {bad}")
    for key, values in out["figures"].items():
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{origin}: figures.{key} must be a non-empty list; got {values!r}")
        seen: dict[str, Any] = {}
        for v in values:
            rid = run_id(out, GRIDS[key], v)  # validates each point as a scenario
            if rid in seen:  # two points of one grid would be one run: one of them silently dropped
                raise ConfigError(f"{origin}: figures.{key}: the points {seen[rid]!r} and {v!r} are the same run "
                                  f"{rid!r} (run ids keep 12 significant digits); give each point once")
            seen[rid] = v
            try:
                check_problem_size(scenario_for(out, rid), opts)
            except ProblemTooLarge as exc:
                raise ConfigError(f"{origin}: figures.{key} point {v!r}: {exc}") from None
    from .errata import ERRATA_VARIANTS  # the registry of variants

    for name in out["errata_variants"]:
        if name not in ERRATA_VARIANTS:
            raise ConfigError(f"{origin}: errata_variants: unknown variant {name!r}; expected some of "
                              f"{sorted(ERRATA_VARIANTS)}")
        errata_options(out, name)
    try:  # each study's section last: its checks may build the base scenario and the runs of the figures' grids
        study_folders.check_config(out, origin)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    return out


def check_workflow_config(cfg: Mapping[str, Any], origin: str = "config") -> None:
    """What the workflow needs beyond a valid config (a library caller may leave these out): at least one
    errata variant, since the errata runs are part of REPRODUCTION.md (each study's checks against a scenario
    set, such as a CPI that every imaged run holds, are its own:
    :func:`reproisar.study.study_folders.check_set_config`)."""
    from .errata import ERRATA_VARIANTS

    if not cfg.get("errata_variants"):
        raise ConfigError(f"{origin}: errata_variants is empty; name at least one of {sorted(ERRATA_VARIANTS)} "
                          "(the errata runs are part of REPRODUCTION.md)")


def _check_box_ranges(params: Mapping[str, Any], origin: str) -> None:
    """Each searched range: two numbers, low below high, inside the parameter's documented range (a log
    scale needs a positive low end)."""
    for name, entry in params.items():
        if name not in SPECS or not isinstance(entry, Mapping):
            continue  # named by the caller's next check (or the schema)
        rng = entry.get("range")
        if (not isinstance(rng, (list, tuple)) or len(rng) != 2
                or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in rng)):
            raise ConfigError(f"{origin}: box.{name}.range = {rng!r} must be [low, high]")
        lo, hi = float(rng[0]), float(rng[1])
        doc = SPECS[name].valid
        if not lo < hi:
            raise ConfigError(f"{origin}: box.{name}.range = [{lo:g}, {hi:g}] is reversed or "
                              "empty (low must be below high)")
        if not (doc.contains(lo) and doc.contains(hi)):
            raise ConfigError(f"{origin}: box.{name}.range = [{lo:g}, {hi:g}] leaves the "
                              f"parameter's documented range {doc.text()} {SPECS[name].unit} ({doc.reason})")
        if entry.get("scale") == "log" and lo <= 0:
            raise ConfigError(f"{origin}: box.{name}: a log scale needs a positive low end; "
                              f"got {lo:g}")


#: the least attenuation budget over a radius range, by (λ [m], H [m], r_lo [m], r_hi [m]): (radius [m], budget [dB])
_LEAST_BUDGET: dict[tuple[float, float, float, float], tuple[float, float]] = {}


def _least_budget(base: Scenario, r_lo: float, r_hi: float) -> tuple[float, float]:
    """(radius, budget) where the attenuation budget of ``base`` is least over the orbit radii [r_lo, r_hi]: 65
    log-spaced radii, the ends included, then a bounded minimization between the least one's neighbours. The budget
    depends on λ, H and the elevation atan(H / r) alone, so the answer is kept by those (validating a config runs
    this, and the judges validate many configs of one set)."""
    key = (base.wavelength_m, base.haps_altitude_m, float(r_lo), float(r_hi))
    if key not in _LEAST_BUDGET:
        import numpy as np

        def budget(r):
            return base.replace(haps_radius_m=float(r), extra_loss_db=0.0).attenuation_budget_db

        radii = np.unique(np.geomspace(float(r_lo), float(r_hi), 65))
        budgets = [budget(r) for r in radii]
        k = int(np.argmin(budgets))
        least = (float(radii[k]), float(budgets[k]))
        if 0 < k < len(radii) - 1:  # the least between the grid's neighbours of its least point
            from scipy.optimize import minimize_scalar

            best = minimize_scalar(budget, bounds=(radii[k - 1], radii[k + 1]), method="bounded",
                                   options={"xatol": 1e-3})
            if best.fun < least[1]:
                least = (float(best.x), float(best.fun))
        _LEAST_BUDGET[key] = least
    return _LEAST_BUDGET[key]


def _check_box_budget(cfg: Mapping[str, Any], origin: str) -> None:
    """The box's extra loss stays inside the attenuation budget (:mod:`reproisar.core.atmosphere`) at every orbit
    radius of the box (:func:`_least_budget`)."""
    box = cfg["box"]
    if "extra_loss_db" not in box:
        return
    top = float(box["extra_loss_db"]["range"][1])
    base = base_scenario(cfg)
    r_lo, r_hi = (box.get("haps_radius_m") or {}).get("range", [base.haps_radius_m] * 2)
    radius, least = _least_budget(base, r_lo, r_hi)
    if top > least:
        raise ConfigError(f"{origin}: box.extra_loss_db.range reaches {top:g} dB, above the attenuation budget "
                          f"{least:.2f} dB at haps_radius_m = {radius:.6g} m (the least over the box's radii "
                          f"[{float(r_lo):g}, {float(r_hi):g}] m): lower its high end to at most {least:.2f} dB")


def schema_error(cfg: Mapping[str, Any], schema_path: str | Path) -> str:
    """The first violation of the JSON schema as one line naming the key, e.g. ``ao.dpp: 'x' is not one of ...``."""
    import jsonschema

    schema = load_yaml(schema_path)
    err = min(jsonschema.Draft202012Validator(schema).iter_errors(cfg), key=lambda e: len(e.path), default=None)
    if err is None:
        return "the config does not match workflow/schemas/config.schema.yaml"
    where = ".".join(str(p) for p in err.absolute_path) or "(top level)"
    return f"{where}: {' '.join(err.message.split())} (workflow/schemas/config.schema.yaml)"


def load_config(path: str | Path) -> dict[str, Any]:
    """Read and check a workflow config file (one-line :class:`ConfigError` naming the file or key)."""
    path = Path(path)
    try:
        data = load_yaml(path)
    except ScenarioError as exc:
        raise ConfigError(str(exc)) from None
    return validate_config(data or {}, str(path))


#: the last base scenarios built, by their overrides (a Scenario is immutable): validating a config builds
#: its base scenario once per run id, and a judge validates many configs of one set
_BASE: dict[str, Scenario] = {}


def _check_maps(m: Mapping[str, Any], origin: str) -> None:
    """The claim map's settings (reproisar.study.maps, reproisar.study.map_refine): an integer seed, 1-100 000
    design points in batches of 1-10 000, 1-1 000 jobs per stage, 0-100 pairs per claim bisected 0-20 times, 1-100
    robustness candidates of 0-10 000 neighbours each within a radius in (0, 0.5]."""
    if not m:  # a config without a map (the library's own use, a tiny test config)
        return
    ints = (("points", m, 1, 100_000), ("batch_size", m, 1, 10_000), ("jobs", m, 1, 1000),
            ("refine.pairs_per_claim", m.get("refine") or {}, 0, 100), ("refine.steps", m.get("refine") or {}, 0, 20),
            ("robustness.candidates", m.get("robustness") or {}, 1, 100),
            ("robustness.neighbours", m.get("robustness") or {}, 0, 10_000),
            ("robustness.rounds", m.get("robustness") or {}, 1, 10),
            ("dependence.points", m.get("dependence") or {}, 0, 100_000))
    for key, where, lo, hi in ints:
        v = where.get(key.split(".")[-1])
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            raise ConfigError(f"{origin}: maps.{key} = {v!r}; expected an integer in [{lo}, {hi}]")
    seed = m.get("seed")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise ConfigError(f"{origin}: maps.seed = {seed!r}; expected an integer in [0, 2**63) (the Sobol "
                          "scrambling's seed)")
    r = m["robustness"].get("radius")
    if isinstance(r, bool) or not isinstance(r, (int, float)) or not 0 < r <= 0.5:
        raise ConfigError(f"{origin}: maps.robustness.radius = {r!r}; expected a number in (0, 0.5] (a share of each "
                          "coordinate's drawn range)")


def base_scenario(cfg: Mapping[str, Any]) -> Scenario:
    """The library defaults with the config's ``scenario`` overrides."""
    over = cfg.get("scenario") or {}
    key = json.dumps(over, sort_keys=True, default=repr)
    if key not in _BASE:
        try:
            scn = Scenario.from_dict(over, origin="the workflow config")
        except ScenarioError as exc:
            raise ConfigError(f"scenario: {exc}") from None
        if len(_BASE) >= 64:
            _BASE.pop(next(iter(_BASE)))
        _BASE[key] = scn
    return _BASE[key]


def ao_options(cfg: Mapping[str, Any], **changes: Any) -> AOOptions:
    """The config's AO options (``ao``), with ``changes`` applied (``errata`` entries merged)."""
    o = dict(cfg.get("ao") or {})
    errata = {**(o.pop("errata", None) or {}), **changes.pop("errata", {})}
    o.update(changes)
    try:
        return AOOptions(errata=Errata(**errata), **o)
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"ao: {' '.join(str(exc).split())}") from None


def _fmt(v: float) -> str:
    """A sweep value in a run id: 12 significant digits, so that close grid points keep distinct ids."""
    return f"{float(v):.12g}"


def run_id(cfg: Mapping[str, Any], param: str, value: float) -> str:
    """Canonical id of the run that sets ``param`` to ``value`` on the config's base scenario."""
    if param not in SPECS:
        raise ConfigError(f"unknown scenario parameter {param!r} in a run id")
    base = base_scenario(cfg)
    try:
        base.replace(**{param: value})
    except ScenarioError as exc:
        raise ConfigError(f"run {param}={value!r}: {exc}") from None
    if float(value) == getattr(base, param):
        return "default"
    return f"{param}={_fmt(value)}"


def parse_run_id(rid: str) -> dict[str, float]:
    """``default`` → {}; ``<parameter>=<value>`` → {parameter: value}."""
    if rid == "default":
        return {}
    try:
        name, value = parse_assignment(rid)
    except ScenarioError as exc:
        raise ConfigError(f"run id {rid!r} is neither 'default' nor '<parameter>=<value>': {exc}") from None
    return {name: value}


def grid_run_ids(cfg: Mapping[str, Any], key: str) -> list[str]:
    """The run ids of one sweep grid of the config, in its order."""
    return [run_id(cfg, GRIDS[key], v) for v in cfg["figures"][key]]


def without_sensitivity(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """``cfg`` without the beyond-the-paper sensitivity values: they are one-at-a-time changes of the link-budget
    set, checked there, and no part of a config built on another scenario (a set, a candidate, a demonstration,
    a sensitivity point)."""
    return {**cfg, "beyond": {**(cfg.get("beyond") or {}), "sensitivity": {}}}


def all_run_ids(cfg: Mapping[str, Any]) -> list[str]:
    """Every run the figures need, each once (``default`` first)."""
    ids = ["default"]
    for key in sorted(GRIDS):
        ids += grid_run_ids(cfg, key)
    return sorted(set(ids), key=ids.index)


def run_batches(cfg: Mapping[str, Any]) -> dict[str, list[str]]:
    """:func:`all_run_ids` grouped by the parameter each run sweeps (``default`` alone, whose job also solves
    the AO variants): the runs one workflow job solves in one process, so the interpreter, the imports and
    (for runs of one N) the compile are paid once per sweep rather than once per run."""
    out: dict[str, list[str]] = {}
    for rid in all_run_ids(cfg):
        out.setdefault(next(iter(parse_run_id(rid)), "default"), []).append(rid)
    return out


def imaged_run_ids(cfg: Mapping[str, Any]) -> list[str]:
    """The runs whose images are formed (reproisar.studies.imaging): the default run and Fig. 4's trajectories."""
    ids = ["default"] + grid_run_ids(cfg, "fig4_durations_s")
    return sorted(set(ids), key=ids.index)


def scenario_for(cfg: Mapping[str, Any], rid: str) -> Scenario:
    """The scenario of run ``rid``: the base scenario with the run's one change, recorded as a sweep point."""
    base = base_scenario(cfg)
    over = parse_run_id(rid)
    if not over:
        return base
    (name, value), = over.items()
    prov = dict(base.provenance)
    prov[name] = Provenance("assumed", f"sweep point of run {rid}")
    return Scenario(provenance=prov, allow_unphysical=base.allow_unphysical, **{**base.values(), name: value})


def errata_options(cfg: Mapping[str, Any], variant: str) -> tuple[Scenario, AOOptions]:
    """Scenario and AO options of one errata variant on the config's base scenario."""
    from .errata import ERRATA_VARIANTS

    if variant not in ERRATA_VARIANTS:
        raise ConfigError(f"unknown errata variant {variant!r}; expected one of {sorted(ERRATA_VARIANTS)}")
    v = ERRATA_VARIANTS[variant]
    base = base_scenario(cfg)
    scn = base.replace(**v.scenario) if v.scenario else base
    try:
        return scn, ao_options(cfg, **dict(v.ao))
    except ConfigError as exc:
        raise ConfigError(f"errata variant {variant}: {exc}") from None
