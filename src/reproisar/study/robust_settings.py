"""The settings of the robust-trajectory study (``robust:`` in config/config.yaml; the study is
:mod:`reproisar.study.robust`), apart from it so that checking a config imports no solver."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from .settings_checks import check_keys, check_seed, is_real


@dataclass(frozen=True)
class RobustSettings:
    """The sweep (``robust:`` in config/config.yaml): the balls' radii ε, the uniform draws per slot at which each
    design is checked (beside each slot's three worst directions) and their seed."""

    balls_m: tuple[float, ...] = (0.0, 0.03, 0.3, 1.5, 3.0, 5.0, 7.0, 8.0, 8.5, 9.0, 9.5, 10.0)
    samples: int = 64
    seed: int = 20261225

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "robust") -> "RobustSettings":
        """Settings from a config mapping; ValueError in one line naming the key, the value and the allowed range
        (a ball's upper end depends on the set's scenario: :meth:`check_scenario`)."""
        v = dict(values or {})
        check_keys(v, ("balls_m", "samples", "seed"), origin)
        b = v.get("balls_m", cls.balls_m)
        if (not isinstance(b, (list, tuple)) or not b or not all(is_real(x) and x >= 0 for x in b)
                or list(b) != sorted(set(b)) or b[0] != 0):
            raise ValueError(f"{origin}.balls_m = {b!r}: must be increasing ball radii ≥ 0 m starting at 0 "
                             "(the nominal design the price is measured from)")
        n = v.get("samples", cls.samples)
        if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 10000:
            raise ValueError(f"{origin}.samples = {n!r}: must be an integer in [1, 10000] (uniform draws per slot)")
        return cls(tuple(float(x) for x in b), n, check_seed(v.get("seed", cls.seed), origin))

    def check_scenario(self, scn, origin: str = "robust") -> None:
        """ValueError in one line if a ball is past the largest a robust design of ``scn`` can have
        (:func:`reproisar.core.robust.ball_limit_m`)."""
        from ..core.errors import ScenarioError
        from ..core.robust import check_ball

        for b in self.balls_m:
            try:
                check_ball(scn, b, f"{origin}.balls_m")
            except ScenarioError as exc:
                raise ValueError(str(exc)) from None
