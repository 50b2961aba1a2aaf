"""The config's ``beyond:`` section (config/config.yaml): the multi-start grid, the cross-check's aperture, the long
apertures' slot lengths and the sensitivity parameters with their values, checked as scenarios before any job runs."""

from __future__ import annotations

from typing import Any, Mapping

from ...core.parameters import SPECS
from ...core.scenario import ScenarioError


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The ``beyond:`` section against the rest of the config ``cfg`` (the study's registered check,
    :func:`reproisar.study.study_folders.check_config`): the multi-start grid one of the figures' grids, each
    cross-check duration and long-aperture slot length a valid scenario of the base one that fits in memory, each
    sensitivity parameter a scenario parameter and each of its values a valid run; ValueError in one line naming
    the key and the value."""
    from ...solve.options import check_problem_size
    from ...study.config import GRIDS, ao_options, base_scenario, run_id

    grid = section.get("multistart_grid")
    if grid is not None and grid not in GRIDS:
        raise ValueError(f"{origin}.multistart_grid = {grid!r} must be one of {sorted(GRIDS)}")
    base, opts = base_scenario(cfg), ao_options(cfg)
    checks = [("crosscheck_duration_s", "duration_s", [section["crosscheck_duration_s"]])
              if "crosscheck_duration_s" in section else None,
              ("long_aperture_slots_s", "slot_s", list(section.get("long_aperture_slots_s") or []))]
    for key, param, values in filter(None, checks):
        for v in values:
            try:
                check_problem_size(base.replace(**{param: v}), opts)
            except (ScenarioError, ValueError, TypeError) as exc:
                raise ValueError(f"{origin}.{key} value {v!r}: {' '.join(str(exc).split())}") from None
    for name, entry in (section.get("sensitivity") or {}).items():
        if name not in SPECS:
            raise ValueError(f"{origin}.sensitivity: unknown scenario parameter {name!r}")
        for v in entry["values"]:
            run_id(cfg, name, v)
