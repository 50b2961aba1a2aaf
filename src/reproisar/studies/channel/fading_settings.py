"""The settings of the fading study (``fading:`` in config/config.yaml; the study is
:mod:`reproisar.studies.channel.fading_compute`),
apart from it so that checking a config imports no integration code."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from ...study.settings_checks import check_keys, check_seed, is_real

#: K at the horizon and at zenith [dB] (assumed: a scattered power equal to the LoS power near the horizon, and a
#: strongly LoS-dominated link overhead, as measured for air-to-ground links at high elevation)
K_HORIZON_DB, K_ZENITH_DB = 0.0, 15.0

#: the confidence of the order-statistic interval of an empirical quantile, and its z-value
CONFIDENCE, Z_CONFIDENCE = 0.95, 1.959963984540054
#: the range a Rician factor may take in the config [dB]: from nearly Rayleigh (−30 dB) to nearly no fading
K_RANGE_DB = (-30.0, 40.0)


def outage_column(outage_percent: float, what: str = "share") -> str:
    """The column of a fading table holding the ``what`` ('share' or 'sum_rate_bps') at ε = ``outage_percent`` %."""
    return f"outage_{outage_percent:g}pct_{what}"


def quantile_column(outage_percent: float, bound: str = "", what: str = "share") -> str:
    """The column of the mission sum's ε-quantile (``bound``: '', '_low' or '_high', its interval) as ``what``."""
    return f"mission_q{outage_percent:g}pct{bound}_{what}"


def outage_percents(columns) -> list[float]:
    """The outage probabilities [%] a fading table holds, from its ``outage_<p>pct_share`` columns (in order)."""
    return [float(c[len("outage_"):-len("pct_share")]) for c in columns
            if c.startswith("outage_") and c.endswith("pct_share")]


@dataclass(frozen=True)
class FadingSettings:
    """The study (``fading:``): the elevation model's K at the horizon and at zenith [dB], the K of the sweep [dB],
    the outage probabilities [%], and the Monte Carlo check's draws and seed."""

    k_horizon_db: float = K_HORIZON_DB
    k_zenith_db: float = K_ZENITH_DB
    k_sweep_db: tuple[float, ...] = (0.0, 5.0, 10.0, 15.0, 20.0, 30.0)
    outage_percent: tuple[float, ...] = (1.0, 10.0)
    mc_draws: int = 4000
    seed: int = 20261224

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "fading") -> "FadingSettings":
        """Settings from a config mapping; ValueError in one line naming the key, the value and the allowed range."""
        v = dict(values or {})
        check_keys(v, ("k_horizon_db", "k_zenith_db", "k_sweep_db", "outage_percent", "mc_draws", "seed"), origin)
        lo, hi = K_RANGE_DB
        for key in ("k_horizon_db", "k_zenith_db"):
            x = v.get(key, getattr(cls, key))
            if not is_real(x) or not lo <= x <= hi:
                raise ValueError(f"{origin}.{key} = {x!r}: must be a Rician factor in [{lo:g}, {hi:g}] dB")
        sweep = v.get("k_sweep_db", cls.k_sweep_db)
        if (not isinstance(sweep, (list, tuple)) or not sweep or not all(is_real(x) and lo <= x <= hi for x in sweep)
                or list(sweep) != sorted(set(sweep))):
            raise ValueError(f"{origin}.k_sweep_db = {sweep!r}: must be increasing Rician factors in [{lo:g}, {hi:g}] "
                             "dB")
        outage = v.get("outage_percent", cls.outage_percent)
        if (not isinstance(outage, (list, tuple)) or not outage or not all(is_real(x) and 0 < x < 100 for x in outage)
                or list(outage) != sorted(set(outage))):
            raise ValueError(f"{origin}.outage_percent = {outage!r}: must be increasing probabilities in (0, 100) %")
        draws = v.get("mc_draws", cls.mc_draws)
        if isinstance(draws, bool) or not isinstance(draws, int) or not 100 <= draws <= 10**6:
            raise ValueError(f"{origin}.mc_draws = {draws!r}: must be an integer in [100, 1000000]")
        seed = check_seed(v.get("seed", cls.seed), origin)
        return cls(float(v.get("k_horizon_db", cls.k_horizon_db)), float(v.get("k_zenith_db", cls.k_zenith_db)),
                   tuple(float(x) for x in sweep), tuple(float(x) for x in outage), draws, seed)


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The config's ``fading:`` section as :meth:`FadingSettings.from_mapping` reads it (the study's registered
    check, :func:`reproisar.study.study_folders.check_config`); ValueError in one line naming the key."""
    FadingSettings.from_mapping(section, origin)
