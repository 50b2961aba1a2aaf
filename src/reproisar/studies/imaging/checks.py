"""The imaging study's registered config checks (:func:`reproisar.study.study_folders.check_config` and
:func:`~reproisar.study.study_folders.check_set_config`), apart from the settings so that the imaging jobs, which
import the settings, do not import the config's meaning (editing it reruns no imaging)."""

from __future__ import annotations

from typing import Any, Mapping

from .settings import ImagingSettings, cpi_slots


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The config's ``imaging:`` section as :meth:`ImagingSettings.from_mapping` reads it (the study's registered
    check, :func:`reproisar.study.study_folders.check_config`); ValueError in one line naming the key."""
    ImagingSettings.from_mapping(section, origin)


def check_set(set_cfg: Mapping[str, Any], origin: str) -> None:
    """A CPI (``cpi_s``) that every imaged run of the scenario set holds: its first, middle and last CPI inside
    [0, T] (:func:`cpi_slots`); ValueError in one line naming the run, ``cpi_s`` and T."""
    from ...study.config import imaged_run_ids, scenario_for

    for rid in imaged_run_ids(set_cfg):
        scn = scenario_for(set_cfg, rid)
        try:
            cpi_slots(scn)
        except ValueError:
            raise ValueError(f"{origin}: cpi_s = {scn.cpi_s:g} s does not fit the imaged run {rid!r} "
                             f"(T = {scn.duration_s:g} s): each imaged run needs its three CPIs inside [0, T]; "
                             "shorten cpi_s or the Fig. 4 durations") from None
