"""The imaging study's guard (registered: the guard calls it before Snakemake builds its DAG), apart from the jobs
so that they do not import the config's meaning (editing it reruns no imaging)."""

from __future__ import annotations

from typing import Any, Mapping

from .job import corrupt_images


def guard_plans(set_cfgs: Mapping[str, Mapping[str, Any]]) -> list:
    """The study's guard (registered, :func:`reproisar.study.study_folders.guard_plans`): the rebuild plans of every
    imaged run of the sets (``set_cfgs``: set -> its config) whose table, images or recording is edited, partial or
    swapped (:func:`reproisar.studies.imaging.job.corrupt_images`)."""
    from ...study import config as C
    from ...study import scenario_sets as S

    return corrupt_images([(f"{S.roots(s)['imaging']}/{r}.csv", f"{S.roots(s)['imaging']}/{r}.npz",
                            f"{S.roots(s)['recordings']}/imaging/{r}.rrd")
                           for s, cfg in set_cfgs.items() for r in C.imaged_run_ids(cfg)])
