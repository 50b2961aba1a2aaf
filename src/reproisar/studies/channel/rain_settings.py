"""The settings of the rain study (``rain:`` in config/config.yaml; the study is
:mod:`reproisar.studies.channel.rain_compute`), apart
from it so that checking a config imports neither ITU-Rpy nor the study.

A site is a named place with its climate: ITU-R P.837 (its rain rate), P.839 (its rain height) and P.618 (its
attenuation exceeded p % of an average year) read their digital maps at its latitude and longitude. The defaults
are the three climates the issue names, each a city where the 10 GHz rain fade at 60° of elevation is known:
Thuwal (arid, Red Sea coast), Munich (temperate) and Singapore (tropical).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Mapping

from ...study.settings_checks import check_keys, check_seed, is_real

#: the exceedance probabilities of P.618's rain method [%] (P.618-13 §2.2.1.1: 0.001 % to 5 %)
P618_PERCENT_RANGE = (0.001, 5.0)
#: a site's name: a column value and a label
NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_ -]{0,31}$")
#: the fewest and most days a synthesized series may span: a mission needs the series to be longer than it, and a
#: rain statistic at 0.01 % of the time needs a year or so (a few rain events)
DAYS_RANGE = (1.0, 3660.0)
#: the user SNRs a receiver may need [dB]
REQUIRED_SNR_RANGE_DB = (-20.0, 40.0)


@dataclass(frozen=True)
class Site:
    """A place: its name, latitude and longitude [deg] and the climate it stands for."""

    name: str
    latitude_deg: float
    longitude_deg: float
    climate: str


DEFAULT_SITES = (Site("Thuwal", 22.30, 39.10, "arid"), Site("Munich", 48.14, 11.58, "temperate"),
                 Site("Singapore", 1.35, 103.82, "tropical"))


@dataclass(frozen=True)
class RainSettings:
    """The study (``rain:``): its sites, the exceedance curve's probabilities [%], the synthesized series' length
    [days], sample time [s] and seed, and the user SNRs [dB] against which the outage time is counted.

    ``required_snr_db``: the SNR the user's receiver needs (assumed, the paper states none): 0 dB, about the
    threshold of a robust low-rate mode, and 10 dB, about 16-QAM at a moderate code rate.
    """

    sites: tuple[Site, ...] = DEFAULT_SITES
    exceedance_percent: tuple[float, ...] = (0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)
    days: float = 365.0
    sample_s: float = 1.0
    seed: int = 20261224
    required_snr_db: tuple[float, ...] = (0.0, 10.0)

    def site(self, name: str) -> Site:
        for s in self.sites:
            if s.name == name:
                return s
        raise ValueError(f"rain: no site named {name!r}; expected one of {[s.name for s in self.sites]}")

    def samples(self) -> int:
        """The series' length [samples]."""
        return int(round(self.days * 86400.0 / self.sample_s))

    def check_mission(self, duration_s: float, origin: str = "rain") -> None:
        """ValueError in one line unless the series is longer than a mission of ``duration_s`` [s]."""
        if self.samples() * self.sample_s <= duration_s:
            raise ValueError(f"{origin}.days = {self.days:g}: the series ({self.samples() * self.sample_s:g} s) must "
                             f"be longer than the mission T = {duration_s:g} s")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, origin: str = "rain") -> "RainSettings":
        """Settings from a config mapping; ValueError in one line naming the key, the value and the allowed range."""
        v = dict(values or {})
        check_keys(v, ("sites", "exceedance_percent", "days", "sample_s", "seed", "required_snr_db"), origin)
        sites = cls.sites
        if "sites" in v:
            raw = v["sites"]
            if not isinstance(raw, Mapping) or not 1 <= len(raw) <= 12:
                raise ValueError(f"{origin}.sites = {raw!r}: must map 1 to 12 site names to latitude_deg, "
                                 "longitude_deg, climate")
            sites = tuple(_site(name, e, f"{origin}.sites.{name}") for name, e in raw.items())
        lo, hi = P618_PERCENT_RANGE
        p = v.get("exceedance_percent", cls.exceedance_percent)
        if (not isinstance(p, (list, tuple)) or not p or not all(is_real(x) and lo <= x <= hi for x in p)
                or list(p) != sorted(set(p))):
            raise ValueError(f"{origin}.exceedance_percent = {p!r}: must be increasing probabilities in "
                             f"[{lo:g}, {hi:g}] % (P.618's rain method)")
        days = v.get("days", cls.days)
        if not is_real(days) or not DAYS_RANGE[0] <= days <= DAYS_RANGE[1]:
            raise ValueError(f"{origin}.days = {days!r}: must be a length in [{DAYS_RANGE[0]:g}, {DAYS_RANGE[1]:g}] "
                             "days")
        ts = v.get("sample_s", cls.sample_s)
        if not is_real(ts) or not 0.1 <= ts <= 10.0:
            raise ValueError(f"{origin}.sample_s = {ts!r}: must be a sample time in [0.1, 10] s (P.1853 is defined "
                             "at 1 s)")
        seed = check_seed(v.get("seed", cls.seed), origin)
        snr = v.get("required_snr_db", cls.required_snr_db)
        a, b = REQUIRED_SNR_RANGE_DB
        if (not isinstance(snr, (list, tuple)) or not snr or not all(is_real(x) and a <= x <= b for x in snr)
                or list(snr) != sorted(set(snr))):
            raise ValueError(f"{origin}.required_snr_db = {snr!r}: must be increasing SNRs in [{a:g}, {b:g}] dB")
        out = cls(sites, tuple(float(x) for x in p), float(days), float(ts), seed, tuple(float(x) for x in snr))
        if out.samples() > 10**9:
            raise ValueError(f"{origin}: days = {days:g} at sample_s = {ts:g} is {out.samples()} samples a site, more "
                             "than 1e9")
        return out


def _site(name, entry, where: str) -> Site:
    if not isinstance(name, str) or not NAME.match(name):
        raise ValueError(f"{where}: the name {name!r} must be letters, digits, spaces, _ or - (at most 32, a letter "
                         "first)")
    known = {s.name: s for s in DEFAULT_SITES}
    if entry is None or entry == {}:  # a known site by its name alone
        if name not in known:
            raise ValueError(f"{where}: unknown site (the known ones are {', '.join(known)}); give its latitude_deg, "
                             "longitude_deg and climate")
        return known[name]
    if not isinstance(entry, Mapping):
        raise ValueError(f"{where} = {entry!r}: must map latitude_deg, longitude_deg, climate to values")
    bad = sorted(set(entry) - {"latitude_deg", "longitude_deg", "climate"})
    if bad:
        raise ValueError(f"{where}: unknown key(s) {bad}; expected latitude_deg, longitude_deg, climate")
    lat, lon = entry.get("latitude_deg"), entry.get("longitude_deg")
    if not is_real(lat) or not -90 <= lat <= 90:
        raise ValueError(f"{where}.latitude_deg = {lat!r}: must be a latitude in [-90, 90] deg")
    if not is_real(lon) or not -180 <= lon <= 360:
        raise ValueError(f"{where}.longitude_deg = {lon!r}: must be a longitude in [-180, 360] deg")
    climate = entry.get("climate", "")
    if not isinstance(climate, str) or not climate:
        raise ValueError(f"{where}.climate = {climate!r}: must name the climate the site stands for")
    return Site(name, float(lat), float(lon), climate)


def rain_settings(cfg: Mapping[str, Any]) -> RainSettings:
    """The rain study's settings of a config (its ``rain`` section, defaults where absent)."""
    return RainSettings.from_mapping(cfg.get("rain"))


def check_section(section: Mapping[str, Any], cfg: Mapping[str, Any], origin: str) -> None:
    """The config's ``rain:`` section as :meth:`RainSettings.from_mapping` reads it, and the longest mission the
    config solves (its scenario's T and Fig. 5's) within the series' span (:meth:`RainSettings.check_mission`; the
    study's registered check, :func:`reproisar.study.study_folders.check_config`); ValueError in one line naming the
    key."""
    rain = RainSettings.from_mapping(section, origin)
    longest = max([float((cfg.get("scenario") or {}).get("duration_s", 30.0)),
                   *[float(t) for t in ((cfg.get("figures") or {}).get("fig5_durations_s") or [])]])
    rain.check_mission(longest, origin)
