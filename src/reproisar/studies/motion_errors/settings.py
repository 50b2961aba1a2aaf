"""The settings of the positioning-error study (``motion_errors:`` in config/config.yaml; the study is
:mod:`reproisar.studies.motion_errors.compute`), apart from it so that checking a config imports no imaging code."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from ...study.intervals import CONFIDENCE as CONFIDENCE  # the intervals' confidence, re-exported for the study
from ...study.settings_checks import check_keys, check_seed
from ..imaging.settings import CPIS

#: a PSLR rise above the error-free image's that counts as a loss [dB] (a criterion of the study, fixed before it ran)
PSLR_LOSS_DB = 1.0
#: the autofocus's steps (:func:`reproisar.core.autofocus.point_autofocus`; a known error is removed in one to two)
AUTOFOCUS_ITERATIONS = 4
#: the target the autofocus's correction, estimated on the centre target, is carried to: the grid's corner, a grid
#: spacing away along both axes (:data:`reproisar.studies.imaging.settings.ImagingSettings.grid_spacing_cells`)
TRANSFER_TARGET = "r+1a+1"
#: the image modes of the study: no autofocus (the centre target), the autofocus on the centre target measured on
#: it (the best case: the scatterer the estimate was taken on), and the same correction on the transfer target
AUTOFOCUS_MODES = ("none", "reference", "transferred")


@dataclass(frozen=True)
class MotionSettings:
    """The sweep (``motion_errors:`` in config/config.yaml): the error rms grid, the draws per point, the seed, the
    drift's correlation time and the CPI imaged."""

    sigmas_m: tuple[float, ...] = (0.001, 0.002, 0.004, 0.008, 0.016, 0.032, 0.064, 0.125, 0.25, 0.5, 1.0, 2.0)
    draws: int = 10
    seed: int = 20261224
    drift_tau_s: float = 10.0
    cpi: str = "middle"

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "motion_errors") -> "MotionSettings":
        """Settings from a config mapping; ValueError in one line naming the key, the value and the allowed range."""
        v = dict(values or {})
        check_keys(v, ("cpi", "draws", "drift_tau_s", "seed", "sigmas_m"), origin)
        s = v.get("sigmas_m", cls.sigmas_m)
        if (not isinstance(s, (list, tuple)) or not s
                or not all(isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) and 0 < x <= 100
                           for x in s) or list(s) != sorted(set(s))):
            raise ValueError(f"{origin}.sigmas_m = {s!r}: must be increasing error rms values in (0, 100] m")
        d = v.get("draws", cls.draws)
        if isinstance(d, bool) or not isinstance(d, int) or not 1 <= d <= 1000:
            raise ValueError(f"{origin}.draws = {d!r}: must be an integer in [1, 1000] (draws per error rms)")
        seed = check_seed(v.get("seed", cls.seed), origin)
        tau = v.get("drift_tau_s", cls.drift_tau_s)
        if isinstance(tau, bool) or not isinstance(tau, (int, float)) or not (math.isfinite(tau) and 0 < tau <= 1e5):
            raise ValueError(f"{origin}.drift_tau_s = {tau!r}: must be a correlation time in (0, 1e5] s")
        cpi = v.get("cpi", cls.cpi)
        if cpi not in CPIS:
            raise ValueError(f"{origin}.cpi = {cpi!r}: must be one of {list(CPIS)}")
        return cls(tuple(float(x) for x in s), d, seed, float(tau), cpi)


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The config's ``motion_errors:`` section as :meth:`MotionSettings.from_mapping` reads it (the study's
    registered check, :func:`reproisar.study.study_folders.check_config`); ValueError in one line naming the key."""
    MotionSettings.from_mapping(section, origin)
