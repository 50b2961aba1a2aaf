"""What rain does to the rate an optimized design delivers over its missions, at three named places (the paper's
future work: "The LoS-dominated free-space communication channel may also be affected by atmospheric attenuation,
rain attenuation, shadowing, and small-scale fading, which can reduce the effective channel gain and achievable
rate", l. 1235; "environment-dependent channel models", l. 1239).

The numbers of ITU-R P.618-13 (the rain attenuation exceeded p % of an average year), P.837 (the site's rain rate),
P.839 (its rain height) and P.1853-1 (a rain attenuation time series with P.618's statistics) come from ITU-Rpy
(``itur``, the optional extra ``itu``, imported inside the functions: the library runs without it). The path is the
HAPs–user path of the design: the communication user stands at the orbit centre, so its elevation atan(H / r) is
the same in every slot; the polarization is circular (τ = 45°), as the budget's.

**The channel.** A design was solved with an assumed loss beyond free space L (``extra_loss_db``: 0 dB in the
paper's model, the attenuation budget's share in the link-budget sets). The real path has its clear-sky loss
(the budget's gas and cloud allowance at the path's elevation and its deterministic losses,
:func:`clear_sky_loss_db`) and the site's rain A(t). So slot n of a mission starting at t delivers
B log2(1 + ψ_n 10^((L − L_clear − A(t + t_n)) / 10)), ψ_n the design's own SNR (its rate, as the fading study
reads it) and t_n the slot's mid-time; the powers and the trajectory are the design's, fixed.

**The missions.** The series (``rain.days`` at ``rain.sample_s``, seeded) is cut into consecutive missions of the
design's T. A mission with no rain in it delivers the clear-sky rate; only missions with rain are computed slot by
slot, so the distribution over missions is exact for the series: its mean, its 1 % quantile (the rate 99 % of the
missions reach), its worst mission, and the share of time the user's SNR is below each required SNR (outage time).
Every share is against the design's sum rate (the paper's objective); the rain's own part is also given against
the clear-sky rate (``rain_*_share``), apart from the clear-sky losses. Nothing here writes files.
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ...core import atmosphere as atm
from ...core.constants import SPEED_OF_LIGHT_MPS
from ...core.physics import achievable_rate
from ...core.status import NO_SOLUTION
from ...study.record import RunRecord
from .fading_compute import slot_snr
from .rain_settings import RainSettings, Site

#: the polarization tilt of the path [deg]: circular, as the budget's (core.atmosphere.BUDGET_POLARIZATION_TILT_RAD)
TILT_DEG = math.degrees(atm.BUDGET_POLARIZATION_TILT_RAD)
#: the mission quantile the study reports [%]
MISSION_QUANTILE_PERCENT = 1.0


def _value(x) -> np.ndarray:
    return np.asarray(getattr(x, "value", x), dtype=float)


def frequency_ghz(scn) -> float:
    return SPEED_OF_LIGHT_MPS / scn.wavelength_m / 1e9


def site_climate(site: Site) -> dict[str, float]:
    """The site's rain rate exceeded 0.01 % of the year R0.01 [mm/h] (P.837), its rain height [m] (P.839) and its
    probability of rain [%] (P.837's P0)."""
    from itur.models import itu837, itu839

    return {"rain_rate_001_mmph": float(_value(itu837.rainfall_rate(site.latitude_deg, site.longitude_deg, 0.01))),
            "rain_height_m": 1e3 * float(_value(itu839.rain_height(site.latitude_deg, site.longitude_deg))),
            "rain_probability_percent": float(_value(itu837.rainfall_probability(site.latitude_deg,
                                                                                 site.longitude_deg)))}


def exceedance_db(site: Site, freq_ghz: float, elevation_rad: float, percents) -> np.ndarray:
    """P.618-13's rain attenuation exceeded ``percents`` % of an average year at the site [dB] (the station at sea
    level, circular polarization)."""
    from itur.models import itu618

    p = np.asarray(percents, dtype=float)
    return _value(itu618.rain_attenuation(site.latitude_deg, site.longitude_deg, freq_ghz, math.degrees(elevation_rad),
                                          hs=0.0, p=p, tau=TILT_DEG)).reshape(p.shape)


def synthesize_db(settings: RainSettings, site: Site, freq_ghz: float, elevation_rad: float) -> np.ndarray:
    """A P.1853-1 rain attenuation series at the site [dB], ``settings.samples()`` samples of ``settings.sample_s``,
    its white Gaussian input drawn from the generator seeded by (seed, the site's index): the same series on every
    run."""
    from itur.models import itu1853

    index = [s.name for s in settings.sites].index(site.name)
    n = settings.samples()
    noise = np.random.default_rng([settings.seed, index]).standard_normal(n)
    a = itu1853.rain_attenuation_synthesis(site.latitude_deg, site.longitude_deg, freq_ghz,
                                           math.degrees(elevation_rad), 0.0, n, Ts=settings.sample_s, tau=TILT_DEG,
                                           n=noise)
    out = _value(a).ravel()
    if out.shape != (n,) or not np.all(np.isfinite(out)) or out.min() < 0:
        raise ValueError(f"rain: the P.1853 series at {site.name} is not {n} finite attenuations ≥ 0")
    return out


def series_exceedance_db(series: np.ndarray, percents) -> np.ndarray:
    """The attenuation the series exceeds ``percents`` % of the time [dB] (its empirical quantiles)."""
    return np.quantile(series, 1.0 - np.asarray(percents, dtype=float) / 100.0)


def clear_sky_loss_db(scn) -> float:
    """The path's loss beyond free space without rain [dB]: the attenuation budget less its rain term (the gas and
    cloud allowance at the path's elevation and the deterministic losses, :mod:`reproisar.core.atmosphere`)."""
    el, h = scn.budget_elevation_rad, scn.haps_altitude_m
    return float(atm.attenuation_budget_db(scn.wavelength_m, el, h) - atm.budget_rain_db(
        SPEED_OF_LIGHT_MPS / scn.wavelength_m, el, h))


def mission_starts(settings: RainSettings, duration_s: float) -> np.ndarray:
    """The first sample of each whole mission of ``duration_s`` [s] in the series (consecutive missions)."""
    settings.check_mission(duration_s)
    m = int(settings.samples() * settings.sample_s // duration_s)
    return np.floor(np.arange(m) * duration_s / settings.sample_s + 1e-9).astype(np.int64)


def _missions(record: RunRecord, series: np.ndarray, settings: RainSettings, margin_db: float = 0.0
              ) -> dict[str, Any]:
    """A design over the series' missions: each slot's clear-sky SNR, the SNR of each slot of every mission with
    rain in it and those missions' sum rates, the clear-sky sum rate and the number of missions (see the module
    docstring; ``margin_db`` given back as in :func:`design_rain`)."""
    scn, slots = record.scenario, record.slots
    psi, b = slot_snr(record), scn.signal_bandwidth_hz
    g_clear = 10.0 ** ((scn.extra_loss_db + margin_db - clear_sky_loss_db(scn)) / 10.0)
    offsets = np.floor((slots.t_s.to_numpy(float) - 0.5 * scn.slot_s) / settings.sample_s + 1e-9).astype(np.int64)
    starts = mission_starts(settings, scn.duration_s)
    # a mission has rain where any sample it reads is above 0
    wet = np.maximum.reduceat(series > 0, starts) if len(starts) else np.zeros(0, bool)
    wet = wet.astype(bool) & (starts + int(offsets.max()) + 1 <= series.size)
    snr_wet = psi[None, :] * g_clear * 10.0 ** (-series[starts[wet][:, None] + offsets[None, :]] / 10.0)
    return {"psi_clear": psi * g_clear, "snr_wet": snr_wet, "rate_wet": achievable_rate(snr_wet, b).sum(axis=1),
            "clear": float(achievable_rate(psi * g_clear, b).sum()), "m": len(starts)}


def design_rain(record: RunRecord, table: str, site: Site, series: np.ndarray, settings: RainSettings,
                margin_db: float = 0.0) -> dict[str, Any]:
    """One row for a solved design at a site: its sum rate, the clear-sky rate, the mean, 1 % quantile and worst
    mission sum rate over the series (each also as a share of the design's), the share of missions with rain, and
    the outage time (share of time and hours a year) against each required SNR, beside the design's own (a run
    without a solution: its status and no rates). ``margin_db``: the fade margin the design was solved with
    (``Scenario.fade_margin_db``), given back: the real channel has no margin in it."""
    row: dict[str, Any] = {"run_id": record.run_id, "table": table, "site": site.name, "climate": site.climate,
                           "status": record.summary.get("status")}
    if row["status"] in NO_SOLUTION or record.slots.empty:
        return row
    scn, slots = record.scenario, record.slots
    design = float(slots.rate_bps.sum())
    clear_db = clear_sky_loss_db(scn)
    mr = _missions(record, series, settings, margin_db)
    psi_clear, snr_wet, rate_wet, clear, m = mr["psi_clear"], mr["snr_wet"], mr["rate_wet"], mr["clear"], mr["m"]
    n_wet = len(rate_wet)
    total = (m - n_wet) * clear + float(rate_wet.sum())
    k = max(1, math.ceil(MISSION_QUANTILE_PERCENT / 100.0 * m))  # the k-th smallest mission rate
    srt = np.sort(rate_wet)
    q = float(srt[k - 1]) if k <= n_wet else clear  # rain only lowers a mission's rate
    worst = float(srt[0]) if n_wet else clear
    row.update({"elevation_deg": math.degrees(scn.budget_elevation_rad), "design_loss_db": scn.extra_loss_db,
                "clear_sky_loss_db": clear_db, "design_sum_rate_bps": design, "clear_sum_rate_bps": clear,
                "clear_share": clear / design, "missions": m, "rainy_mission_share": n_wet / m,
                "mean_sum_rate_bps": total / m, "mean_share": total / m / design,
                "q1pct_sum_rate_bps": q, "q1pct_share": q / design, "worst_share": worst / design,
                "rain_mean_share": total / m / clear, "rain_q1pct_share": q / clear})
    for gamma_db in settings.required_snr_db:
        gamma = 10.0 ** (gamma_db / 10.0)
        low = ((m - n_wet) * int(np.sum(psi_clear < gamma)) + int(np.sum(snr_wet < gamma))) / (m * psi_clear.size)
        row[outage_column(gamma_db)] = low
        row[outage_column(gamma_db, "hours_per_year")] = low * 8766.0
        row[outage_column(gamma_db, "design_share")] = float(np.mean(slot_snr(record) < gamma))
    return row


def outage_column(required_snr_db: float, what: str = "time_share") -> str:
    """The rain table's column of the outage ``what`` ('time_share', 'hours_per_year' or 'design_share': the
    design's own share of slots below) against the required SNR ``required_snr_db`` [dB]."""
    return f"outage_{required_snr_db:g}db_{what}"


def mission_cdf(record: RunRecord, series: np.ndarray, settings: RainSettings, points: int = 200) -> pd.DataFrame:
    """The distribution of a design's mission sum rate over the series as (share of the design's rate, share of
    missions below it): the clear missions' atom and the rainy missions' sorted rates, thinned to ``points``."""
    design = float(record.slots.rate_bps.sum())
    mr = _missions(record, series, settings)
    rates, m, clear = np.sort(mr["rate_wet"]), mr["m"], mr["clear"]
    below = np.arange(1, len(rates) + 1) / m
    keep = np.unique(np.geomspace(1, max(len(rates), 1), points).astype(int) - 1) if len(rates) else np.zeros(0, int)
    return pd.DataFrame({"run_id": record.run_id, "share": np.append(rates[keep] / design, clear / design),
                         "missions_below": np.append(below[keep], 1.0)})


def site_table(site: Site, scn, series: np.ndarray, settings: RainSettings) -> pd.DataFrame:
    """The site's exceedance curve on the design's path: per probability p [%], P.618's A(p) and the series' own,
    with the site's climate (P.837, P.839) and the series' share of time above P.618's value."""
    f, el = frequency_ghz(scn), scn.budget_elevation_rad
    p = np.asarray(settings.exceedance_percent)
    a618 = exceedance_db(site, f, el, p)
    above = np.array([float(np.mean(series > a)) * 100.0 for a in a618])
    return pd.DataFrame({"site": site.name, "climate": site.climate, "latitude_deg": site.latitude_deg,
                         "longitude_deg": site.longitude_deg, **site_climate(site),
                         "elevation_deg": math.degrees(el), "frequency_ghz": f, "percent": p, "p618_db": a618,
                         "series_db": series_exceedance_db(series, p), "series_percent_above_p618": above,
                         "series_rain_percent": float(np.mean(series > 0)) * 100.0})


def rain_tables(records: Mapping[str, RunRecord], tables_of: Mapping[str, str], default_run: str,
                settings: RainSettings) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """(one row per design and site, :func:`design_rain`; each site's exceedance curve, :func:`site_table`; the
    default design's mission-rate distribution per site, :func:`mission_cdf`) of one set's designs. The series is
    synthesized once per site, on the default design's path (every design of a set shares its orbit radius, so its
    path's elevation)."""
    base = records[default_run]
    scn = base.scenario
    rows, sites, cdfs = [], [], []
    for site in settings.sites:
        series = synthesize_db(settings, site, frequency_ghz(scn), scn.budget_elevation_rad)
        sites.append(site_table(site, scn, series, settings))
        for rid, rec in records.items():
            if not math.isclose(rec.scenario.budget_elevation_rad, scn.budget_elevation_rad, rel_tol=1e-12):
                raise ValueError(f"rain: run {rid} has another path elevation than {default_run}: one series per "
                                 "site needs one orbit radius per set")
            rows.append(design_rain(rec, tables_of[rid], site, series, settings))
        if base.summary.get("status") not in NO_SOLUTION and not base.slots.empty:
            cdfs.append(mission_cdf(base, series, settings).assign(site=site.name))
    cdf = pd.concat(cdfs, ignore_index=True) if cdfs else pd.DataFrame(columns=["run_id", "share", "missions_below",
                                                                               "site"])
    return pd.DataFrame(rows), pd.concat(sites, ignore_index=True), cdf

