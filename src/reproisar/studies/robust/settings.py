"""The settings of the robust-trajectory study (``robust:`` in config/config.yaml; the study is
:mod:`reproisar.studies.robust.compute`), apart from it so that checking a config imports no solver."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from ...study.settings_checks import check_keys, check_seed, is_real


@dataclass(frozen=True)
class RobustSettings:
    """The sweep (``robust:`` in config/config.yaml): the balls' radii ε, given two ways, the uniform draws per slot at
    which each design is checked (beside each slot's three worst positions) and their seed.

    ``balls_m`` are radii on a positioning receiver's scale (RTK to standalone GNSS and beyond), the same for every
    set; ``limit_fractions`` are shares of each set's own closed-form limit
    (:func:`reproisar.studies.robust.model.ball_limit_m`), so that each set's sweep reaches the radius past which no
    design can exist (:meth:`balls_for`)."""

    balls_m: tuple[float, ...] = (0.0, 0.03, 0.3, 1.5, 3.0, 5.0, 7.0, 8.0, 9.0, 10.0)
    limit_fractions: tuple[float, ...] = (0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0)
    samples: int = 64
    seed: int = 20261225

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "robust") -> "RobustSettings":
        """Settings from a config mapping; ValueError in one line naming the key, the value and the allowed range
        (a ball's upper end depends on the set's scenario: :meth:`balls_for`)."""
        v = dict(values or {})
        check_keys(v, ("balls_m", "limit_fractions", "samples", "seed"), origin)
        b = v.get("balls_m", cls.balls_m)
        if (not isinstance(b, (list, tuple)) or not b or not all(is_real(x) and x >= 0 for x in b)
                or list(b) != sorted(set(b)) or b[0] != 0):
            raise ValueError(f"{origin}.balls_m = {b!r}: must be increasing ball radii ≥ 0 m starting at 0 "
                             "(the nominal design the price is measured from)")
        f = v.get("limit_fractions", cls.limit_fractions)
        if (not isinstance(f, (list, tuple)) or not all(is_real(x) and 0 < x <= 1 for x in f)
                or list(f) != sorted(set(f))):
            raise ValueError(f"{origin}.limit_fractions = {f!r}: must be increasing shares in (0, 1] of a set's "
                             "largest possible ball")
        n = v.get("samples", cls.samples)
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 10000:
            raise ValueError(f"{origin}.samples = {n!r}: must be an integer in [1, 10000] (uniform draws per slot)")
        return cls(tuple(float(x) for x in b), tuple(float(x) for x in f), n, check_seed(v.get("seed", cls.seed),
                                                                                         origin))

    def balls_for(self, limit_m: float, reason: str = "the closed-form limit", origin: str = "robust"
                  ) -> tuple[float, ...]:
        """The radii of one set whose largest possible ball is ``limit_m`` [m] (set by ``reason``): ``balls_m`` and
        each fraction of the limit, in increasing order; ValueError in one line if a ball of ``balls_m`` is past it."""
        past = [b for b in self.balls_m if b > limit_m]
        if past:
            raise ValueError(f"{origin}.balls_m = {past[0]:g} m: must lie in [0, {limit_m:.6g}] m for this scenario "
                             f"(set by {reason}; beyond it no design meets C4–C6 over the ball)")
        return tuple(sorted({*self.balls_m, *(_at_most(f * limit_m) for f in self.limit_fractions)}))


def _at_most(x_m: float) -> float:
    """``x_m`` [m] to six significant digits, rounded down when rounding to nearest would pass it: a fraction 1 of
    the limit is a ball at the limit, never one a rounding puts past it (which the model refuses)."""
    v = float(f"{x_m:.6g}")
    if v > x_m > 0.0:
        v = float(f"{v - 10.0 ** (math.floor(math.log10(x_m)) - 5):.6g}")
    return v


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The config's ``robust:`` section as :meth:`RobustSettings.from_mapping` reads it (the study's registered
    check, :func:`reproisar.study.study_folders.check_config`); ValueError in one line naming the key."""
    RobustSettings.from_mapping(section, origin)


def check_set(set_cfg: Mapping[str, Any], origin: str) -> None:
    """Every ball of the sweep within the range a robust design of the set's default scenario can have
    (:func:`reproisar.studies.robust.model.ball_limit_m`, :meth:`RobustSettings.balls_for`): checked for the scenario
    sets the robust rule runs on, not for every scenario a study moves to (the thresholds, the map)."""
    from ...study.config import base_scenario
    from .model import ball_limit_m

    RobustSettings.from_mapping(set_cfg.get("robust")).balls_for(*ball_limit_m(base_scenario(set_cfg)),
                                                                 origin=f"{origin}: robust")
