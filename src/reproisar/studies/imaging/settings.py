"""How the bistatic SAR images are simulated and measured (``imaging:`` in config/config.yaml), apart from
the simulation (:mod:`reproisar.studies.imaging.compute`) so that checking a config imports no imaging code: editing the
simulator reruns the imaging jobs, not the AO runs."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Mapping

if TYPE_CHECKING:
    from ...core.scenario import Scenario


#: the CPIs imaged per run, in time order (:func:`cpi_slots`)
CPIS = ("first", "middle", "last")


@dataclass(frozen=True)
class ImagingSettings:
    """How the images are simulated and measured (``imaging:`` in config/config.yaml); none of these is
    the paper's: they decide how finely the PSF is sampled, not what it is."""

    time_bandwidth: float = 300.0  # T_p B: the compressed LFM is a sinc once T_p B ≫ 1 [1]
    pixels: int = 128  # image side [pixels]
    pixel_fraction: float = 0.25  # pixel spacing / predicted resolution, per axis [1]
    grid_spacing_cells: float = 8.0  # spacing of the 3 × 3 target grid [predicted cells]
    azimuth_oversampling: float = 1.25  # PRF / the scene's bistatic Doppler bandwidth [1]
    range_oversampling: float = 1.25  # fast-time rate / B [1]
    cut_fraction: float = 1 / 12  # spacing of the measuring cuts / predicted resolution [1]
    cut_half_cells: float = 12.0  # half-length of a measuring cut [predicted cells]
    max_pulses: int = 20000  # a CPI needing more pulses is refused [pulses]

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "imaging") -> "ImagingSettings":
        """Settings from a config mapping; ValueError names the key, the value and the allowed range."""
        values = dict(values or {})
        unknown = sorted(set(values) - set(SETTING_RANGES))
        if unknown:
            raise ValueError(f"{origin}: unknown key(s) {unknown}; expected some of {sorted(SETTING_RANGES)}")
        for k, v in values.items():
            lo, hi, why = SETTING_RANGES[k]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not (lo <= v <= hi):
                raise ValueError(f"{origin}.{k} = {v!r}: must be a number in [{lo:g}, {hi:g}] ({why})")
            if k in ("pixels", "max_pulses") and int(v) != v:
                raise ValueError(f"{origin}.{k} = {v!r}: must be an integer in [{lo:g}, {hi:g}]")
        values = {k: (int(v) if k in ("pixels", "max_pulses") else float(v)) for k, v in values.items()}
        return cls(**values)


#: the allowed range of each imaging setting, with its reason
SETTING_RANGES: dict[str, tuple[float, float, str]] = {
    "time_bandwidth": (50.0, 5000.0, "below 50 the compressed LFM is no longer a sinc; above 5000 only slower"),
    "pixels": (16, 512, "an image side from 16 to 512 pixels"),
    "pixel_fraction": (0.05, 0.5, "at least 2 pixels per predicted cell (the PSF is sampled), at most 20"),
    "grid_spacing_cells": (3.0, 30.0, "targets apart by at least 3 cells, inside a 30-cell neighbourhood"),
    "azimuth_oversampling": (1.0, 4.0, "at least the scene's Doppler bandwidth"),
    "range_oversampling": (1.0, 4.0, "at least the LFM bandwidth (complex sampling)"),
    "cut_fraction": (0.01, 0.25, "at least 4 samples per predicted cell along a cut"),
    "cut_half_cells": (4.0, 40.0, "a cut holds the main lobe and at least three sidelobes each side"),
    "max_pulses": (100, 200000, "a bound on the work of one CPI"),
}


def cpi_slots(scn: "Scenario") -> dict[str, int]:
    """The slot n (1-based) at the centre of the first, middle and last CPI, each inside [0, T]."""
    half, dt, n_slots = scn.cpi_s / 2, scn.slot_s, scn.n_slots
    first = max(1, math.ceil(half / dt - 1e-9))
    last = min(n_slots, math.floor((scn.duration_s - half) / dt + 1e-9))
    if last < first:
        raise ValueError(f"duration_s = {scn.duration_s} s holds no CPI of cpi_s = {scn.cpi_s} s centred on a slot "
                         f"(slot_s = {dt} s): nothing to image")
    return {"first": first, "middle": (first + last) // 2, "last": last}

