"""The imaging study's guard (registered: the guard calls it before Snakemake builds its DAG), apart from the jobs
so that they do not import the config's meaning (editing it reruns no imaging)."""

from __future__ import annotations

from typing import Any, Mapping

from .job import corrupt_images


def run_files(roots: Mapping[str, str], run_id: str) -> tuple[str, str, str]:
    """The imaging outputs of one run, (its table rows, its images, its recording), under a scenario set's roots
    (:func:`reproisar.study.scenario_sets.roots`): the paths the guard checks and the set's table reads."""
    return (f"{roots['imaging']}/{run_id}.csv", f"{roots['imaging']}/{run_id}.npz",
            f"{roots['recordings']}/imaging/{run_id}.rrd")


def guard_plans(set_cfgs: Mapping[str, Mapping[str, Any]]) -> list:
    """The study's guard (registered, :func:`reproisar.study.study_folders.guard_plans`): the rebuild plans of every
    imaged run of the sets (``set_cfgs``: set -> its config) whose table, images or recording is edited, partial or
    swapped (:func:`reproisar.studies.imaging.job.corrupt_images`)."""
    from ...study import config as C
    from ...study import scenario_sets as S

    return corrupt_images([run_files(S.roots(s), r) for s, cfg in set_cfgs.items() for r in C.imaged_run_ids(cfg)])
