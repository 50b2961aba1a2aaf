"""The workflow's config checked as a whole, in one place: what ``common.smk`` runs on the config Snakemake
read, and what ``python -m reproisar.jobs.workflow_config FILE...`` runs on config files before they are
handed to ``snakemake --configfile``.

Why the command: Snakemake reads a ``--configfile`` itself, before any of the project's code runs, so a file
that is not a regular UTF-8 file (a FIFO, ``/dev/zero``, a directory) hangs it or ends in its traceback. The
command reads each file with the project's reader (:func:`reproisar.core.yamlfile.load_yaml`: a regular file
of at most 1 MiB, UTF-8, no duplicate key), merges them over ``config/config.yaml`` as Snakemake does, and
runs every check the workflow runs: exit 0 with one line naming the scenario sets, or exit 2 with one line
naming the file or key.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Mapping, Sequence

from ..core.scenario import ScenarioError
from ..core.yamlfile import load_yaml
from ..study import config as C
from ..study import scenario_sets as S
from ..study import study_folders

SCHEMA = Path("workflow") / "schemas" / "config.schema.yaml"


def validated_workflow_config(config: dict, base_dir: str | Path) -> tuple[dict, list[str], dict[str, dict]]:
    """Every check of the workflow's config: the JSON schema (with its defaults filled in, as Snakemake's
    ``validate`` does), :func:`reproisar.study.config.validate_config`, what the workflow needs beyond it, and
    each scenario set's config. Returns (the validated config, the set names, set -> its config); raises
    :class:`reproisar.study.config.ConfigError` or :class:`ScenarioError` with one line naming the key."""
    from snakemake.exceptions import WorkflowError
    from snakemake.utils import validate

    try:
        validate(config, str(Path(base_dir) / SCHEMA))
    except WorkflowError:  # Snakemake's message does not name the key: the first violation does
        raise C.ConfigError(C.schema_error(config, Path(base_dir) / SCHEMA)) from None
    cfg = C.validate_config(config, "config")
    C.check_workflow_config(cfg, "config")
    _check_map_size(cfg["maps"], "config")
    sets = S.set_names(cfg)
    set_cfg = {s: S.set_config(cfg, s, base_dir) for s in sets}
    for s in sets:
        C.check_workflow_config(set_cfg[s], f"scenario set {s}")
        try:  # each study's check against the set (study_folders: the robust study's balls within its limit)
            study_folders.check_set_config(set_cfg[s], f"scenario set {s}")
        except ValueError as exc:
            raise C.ConfigError(str(exc)) from None
    return cfg, sets, set_cfg


def _check_map_size(m: Mapping, origin: str) -> None:
    """A map estimated to take more than :data:`reproisar.study.map_refine.MAX_MAP_CPU_S` (from the per-point cost in
    docs/benchmarks.md), or with more jobs than a DAG builds in reasonable time, is refused."""
    if not m:
        return
    from ..study.map_refine import MAP_POINT_CPU_S, MAX_MAP_CPU_S, MAX_MAP_JOBS, map_size

    points, jobs = map_size(m)
    if jobs > MAX_MAP_JOBS:
        raise C.ConfigError(f"{origin}: maps: {jobs} jobs (maps.points / maps.batch_size design batches, and maps.jobs "
                            "per refinement step, robustness round and the dependence stage), more than the "
                            f"{MAX_MAP_JOBS} a map may have (the DAG alone would take minutes to build): raise "
                            "maps.batch_size or lower maps.jobs")
    if points * MAP_POINT_CPU_S > MAX_MAP_CPU_S:
        raise C.ConfigError(f"{origin}: maps: up to {points} points (design, refinement, robustness and dependence) "
                            f"at about {MAP_POINT_CPU_S} CPU-s each (docs/benchmarks.md) is an estimated "
                            f"{points * MAP_POINT_CPU_S / 3600:.0f} CPU-h, more than the {MAX_MAP_CPU_S / 3600:.0f} "
                            "CPU-h (a day on 2 cores) a map may take: fewer points, pairs, steps or neighbours")


def merged_config(paths: Sequence[str | Path], base_dir: str | Path) -> dict:
    """``config/config.yaml`` with each file of ``paths`` merged over it in turn, each read by the project's
    reader (:class:`ScenarioError` naming the file), merged as Snakemake merges ``--configfile``s."""
    from snakemake.utils import update_config

    config = load_yaml(Path(base_dir) / "config" / "config.yaml") or {}
    for p in paths:
        data = load_yaml(Path(p))
        if data is None:
            continue
        if not isinstance(data, Mapping):
            raise C.ConfigError(f"{p}: a config file must be a mapping of keys; got {type(data).__name__}")
        update_config(config, data)
    return config


def main(argv: Sequence[str] | None = None) -> int:
    """The command: check config files before ``snakemake --configfile`` reads them (see the module docstring).

    Parameters
    ----------
    argv : sequence of str, optional
        The config files (default: the command line) [-].

    Returns
    -------
    int
        The exit code: 0 (valid) or 2 (bad input) [-].
    """
    paths = list(sys.argv[1:] if argv is None else argv)
    if not paths or any(p.startswith("-") for p in paths):
        print("usage: python -m reproisar.jobs.workflow_config CONFIG.yaml [CONFIG.yaml ...] (run from the "
              "checkout; exit 0 valid, 2 bad input)", file=sys.stderr)
        return 2
    try:
        _, sets, _ = validated_workflow_config(merged_config(paths, Path.cwd()), Path.cwd())
    except (C.ConfigError, ScenarioError) as exc:
        print(f"error: bad config: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    print(f"config ok: scenario sets {', '.join(sets)}; pass the same files to snakemake --configfile")
    return 0


if __name__ == "__main__":
    sys.exit(main())
