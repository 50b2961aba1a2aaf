"""What small-scale fading does to the rate an optimized design delivers (the paper's future work: "small-scale
fading, such as Rician fading for LoS-dominant air-to-ground channels", l. 409; "time-varying channel uncertainties
mainly affect the effective communication channel gain and achievable rate", l. 435; "the LoS-dominated free-space
communication channel may also be affected by ... small-scale fading, which can reduce the effective channel gain
and achievable rate", l. 1235).

For each solved design (a run's slots: its powers and geometry, fixed), each slot's LoS SNR ψ_n follows from its rate
(R_n = B log2(1 + ψ_n)), and the channel power gain is ψ_n's times a unit-mean Rician |h_n|² (:mod:`reproisar.core.
fading`), independent from slot to slot (a slot of 0.5 s holds hundreds of coherence times at 10 GHz):

* the **ergodic sum rate** Σ_n E[B log2(1 + ψ_n |h_n|²)], exact by one-dimensional integration slot by slot, with K
  from the elevation model at each slot's HAPs elevation;
* the **ε-outage sum rate** Σ_n B log2(1 + ψ_n F⁻¹(ε)), exact: what the design delivers when every slot's codeword
  (within one coherence time) must succeed with probability 1 − ε;
* a **Monte Carlo** check of the ergodic sum (seeded, its standard error beside it), and the empirical ε-quantile of
  the mission's sum rate when each slot sees one fade (a whole slot in one coherence time: the slow-fading end), with
  its order-statistic interval (:data:`reproisar.studies.channel.fading_settings.CONFIDENCE`): no closed form exists
  for the
  distribution of a sum of Rician rates.

Every share is against the design's LoS sum rate (the paper's objective). Nothing here writes files.
"""

from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from ...core import fading
from ...core.physics import achievable_rate
from ...core.status import NO_SOLUTION
from ...study.record import RunRecord
from .fading_settings import Z_CONFIDENCE, FadingSettings, outage_column, quantile_column


def slot_snr(record: RunRecord) -> np.ndarray:
    """Each slot's LoS SNR ψ_n = 2^(R_n / B) − 1 of a solved run [1] (its rate column and the scenario's B)."""
    b = record.scenario.signal_bandwidth_hz
    return np.expm1(record.slots.rate_bps.to_numpy(float) * math.log(2.0) / b)


def slot_elevation_rad(slots: pd.DataFrame) -> np.ndarray:
    """The HAPs' elevation seen from the served ground point (the beam centre) in each slot [rad]."""
    dx = slots.haps_x_m.to_numpy(float) - slots.beam_x_m.to_numpy(float)
    dy = slots.haps_y_m.to_numpy(float) - slots.beam_y_m.to_numpy(float)
    return np.arctan2(slots.haps_z_m.to_numpy(float), np.hypot(dx, dy))


def design_rates(record: RunRecord, table: str, settings: FadingSettings = FadingSettings()) -> dict[str, Any]:
    """One row for a solved design: its LoS sum rate, the elevation model's K range, and the ergodic and ε-outage
    sum rates with their shares of the LoS rate (a run without a solution: its status and no rates)."""
    row: dict[str, Any] = {"run_id": record.run_id, "table": table, "status": record.summary.get("status")}
    if row["status"] in NO_SOLUTION or record.slots.empty:
        return row
    psi, b = slot_snr(record), record.scenario.signal_bandwidth_hz
    el = slot_elevation_rad(record.slots)
    k = fading.rician_k_factor(el, settings.k_horizon_db, settings.k_zenith_db)
    los = float(record.slots.rate_bps.sum())
    erg = float(fading.ergodic_rate_bps(psi, k, b).sum())
    row.update({"los_sum_rate_bps": los, "elevation_min_deg": float(np.degrees(el.min())),
                "elevation_max_deg": float(np.degrees(el.max())), "k_min_db": float(10 * np.log10(k.min())),
                "k_max_db": float(10 * np.log10(k.max())), "ergodic_sum_rate_bps": erg, "ergodic_share": erg / los})
    for p in settings.outage_percent:
        out = float(fading.outage_rate_bps(psi, k, p / 100.0, b).sum())
        row[outage_column(p, "sum_rate_bps")] = out
        row[outage_column(p)] = out / los
    return row


def monte_carlo(psi: np.ndarray, k, bandwidth_hz: float, draws: int, seed: Sequence[int],
                outage_percent: Sequence[float]) -> dict[str, float]:
    """The mission's sum rate Σ_n B log2(1 + ψ_n |h_n|²) over ``draws`` seeded draws of independent fades (one per
    slot): its mean with the standard error of the mean, and each ε-quantile with its order-statistic interval
    (:data:`reproisar.studies.channel.fading_settings.CONFIDENCE`) [bit/s]."""
    rng = np.random.default_rng(list(seed))
    h2 = fading.rician_power_samples(np.broadcast_to(k, psi.shape), (draws, psi.size), rng)
    total = achievable_rate(psi[None, :] * h2, bandwidth_hz).sum(axis=1)
    out = {"mc_draws": draws, "mc_mean_bps": float(total.mean()),
           "mc_se_bps": float(total.std(ddof=1) / math.sqrt(draws))}
    srt = np.sort(total)
    for p in outage_percent:
        q = p / 100.0
        half = Z_CONFIDENCE * math.sqrt(draws * q * (1 - q))
        lo, hi = (int(np.clip(math.floor(draws * q - half), 0, draws - 1)),
                  int(np.clip(math.ceil(draws * q + half), 0, draws - 1)))
        out[quantile_column(p, what="bps")] = float(np.quantile(total, q))
        out[quantile_column(p, "_low", "bps")], out[quantile_column(p, "_high", "bps")] = float(srt[lo]), float(srt[hi])
    return out


def k_sweep(record: RunRecord, settings: FadingSettings = FadingSettings()) -> pd.DataFrame:
    """One row per K of ``settings.k_sweep_db`` (the same K in every slot) for a solved design: the ergodic and
    ε-outage shares of its LoS sum rate, exact, and the Monte Carlo mean (with its standard error) and the mission
    sum's ε-quantiles, all as shares of the LoS rate; the draws are seeded by (seed, K index)."""
    psi, b = slot_snr(record), record.scenario.signal_bandwidth_hz
    los = float(record.slots.rate_bps.sum())
    rows = []
    for i, k_db in enumerate(settings.k_sweep_db):
        k = 10.0 ** (k_db / 10.0)
        erg = float(fading.ergodic_rate_bps(psi, k, b).sum())
        row = {"run_id": record.run_id, "k_db": k_db, "los_sum_rate_bps": los, "ergodic_share": erg / los}
        for p in settings.outage_percent:
            row[outage_column(p)] = float(fading.outage_rate_bps(psi, k, p / 100.0, b).sum()) / los
        mc = monte_carlo(psi, k, b, settings.mc_draws, (settings.seed, i), settings.outage_percent)
        row.update({"mc_draws": mc["mc_draws"], "mc_seed": f"{settings.seed},{i}",
                    "mc_mean_share": mc["mc_mean_bps"] / los, "mc_se_share": mc["mc_se_bps"] / los,
                    "mc_z": (mc["mc_mean_bps"] - erg) / mc["mc_se_bps"] if mc["mc_se_bps"] > 0 else 0.0})
        for p in settings.outage_percent:
            for tag in ("", "_low", "_high"):
                row[quantile_column(p, tag)] = mc[quantile_column(p, tag, "bps")] / los
        rows.append(row)
    return pd.DataFrame(rows)


def fading_tables(records: Mapping[str, RunRecord], tables_of: Mapping[str, str], default_run: str,
                  settings: FadingSettings = FadingSettings()) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(one row per design of ``records``, :func:`design_rates`; the K sweep of ``default_run``, :func:`k_sweep`).
    ``tables_of``: run id → the figure table it belongs to (for the rows)."""
    rows = pd.DataFrame([design_rates(records[r], tables_of[r], settings) for r in records])
    base = records[default_run]
    if base.summary.get("status") in NO_SOLUTION or base.slots.empty:
        return rows, pd.DataFrame({"run_id": [default_run], "status": [base.summary.get("status")]})
    return rows, k_sweep(base, settings)
