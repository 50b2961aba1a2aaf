"""What a fade margin costs (the paper's future work: "robust trajectory–power optimization under such uncertainties
is left for future work", l. 435; "robust and efficient HAPs mission operations", l. 1123).

The robust design keeps a **fade margin** in the channel gain of (P1): the same AO (Algorithm 1, the documented
start) solves the scenario with ``fade_margin_db`` = M_ε, the depth of the ε-fade of the unit-mean Rician power at
the lowest elevation of the nominal design (its smallest K, so the deepest ε-fade of any slot:
M_ε = −10 log10 F⁻¹(ε; K_min)). A fade margin rather than a chance constraint: (P1)'s objective is a sum of per-slot
rates, and with independent fades a per-slot chance constraint on the rate is exactly a deterministic margin on
that slot's gain, so the same AO, constraints and certificate apply unchanged; one margin for every slot, the deepest
(at the smallest K), is the conservative single value (P1)'s scenario can carry. The robust design's objective is
then a rate it delivers in every slot whose fade is no deeper than M_ε (with probability at least 1 − ε per slot).

Against the nominal design (``fade_margin_db`` = 0, the set's default run), per ε: the **price**, the share of the
nominal LoS sum rate the robust design gives up in the LoS channel, and the **gain**, its ε-outage sum rate (exact,
every slot's own K, :func:`reproisar.core.fading.outage_rate_bps`) against the nominal design's; each is judged
against the resolution, the larger of ξ and the two designs' certified gaps (a smaller difference is no evidence).
Each robust design is checked on C1–C9 again and carries its certified gap to the closed-form reachable bound.
Nothing here writes files.
"""

from __future__ import annotations

import math
from typing import Any

import pandas as pd

from ...core import fading
from ...core.physics import achievable_rate
from ...core.scenario import Scenario
from ...core.status import NO_SOLUTION
from ...study.record import RunRecord
from ...study.verification import verified
from .fading_compute import slot_elevation_rad, slot_snr
from .fading_settings import FadingSettings

#: the columns of a set's table (results/<set>/fade_margin.csv)
COLUMNS = ("outage_percent", "k_min_db", "margin_db", "status", "iterations", "verified", "worst_violation",
           "objective_bps", "upper_bound_bps", "certified_gap_rel", "nominal_los_bps", "robust_los_bps",
           "price_share", "nominal_outage_bps", "robust_outage_bps", "outage_gain_share", "resolution_rel",
           "price_resolved", "gain_resolved")


def margin_db(slots: pd.DataFrame, outage_percent: float, settings: FadingSettings) -> tuple[float, float]:
    """(K_min [dB], M_ε [dB]): the smallest K of a design's slots under the elevation model and the depth of the
    unit-mean Rician power's ε-fade there."""
    k = fading.rician_k_factor(slot_elevation_rad(slots), settings.k_horizon_db, settings.k_zenith_db)
    k_min = float(k.min())
    fade = float(fading.rician_power_quantile(outage_percent / 100.0, k_min))
    return 10.0 * math.log10(k_min), -10.0 * math.log10(fade)


def outage_sum_bps(record: RunRecord, gain_factor: float, outage_percent: float, settings: FadingSettings) -> float:
    """The ε-outage sum rate of a design in the channel whose gain is its own times ``gain_factor`` (10^(M/10) for a
    design solved with margin M, seen in the channel without it) [bit/s], every slot with its own K."""
    psi = slot_snr(record) * gain_factor
    k = fading.rician_k_factor(slot_elevation_rad(record.slots), settings.k_horizon_db, settings.k_zenith_db)
    return float(fading.outage_rate_bps(psi, k, outage_percent / 100.0, record.scenario.signal_bandwidth_hz).sum())


def los_sum_bps(record: RunRecord, gain_factor: float) -> float:
    """The LoS sum rate of a design in the channel whose gain is its own times ``gain_factor`` [bit/s]."""
    psi = slot_snr(record) * gain_factor
    return float(achievable_rate(psi, record.scenario.signal_bandwidth_hz).sum())


def price_row(nominal: RunRecord, robust: RunRecord, outage_percent: float, k_min_db: float, margin: float,
              settings: FadingSettings, tol: float) -> dict[str, Any]:
    """One row of the table: the robust design (solved with ``margin``) against the nominal one, at ε."""
    row: dict[str, Any] = {"outage_percent": outage_percent, "k_min_db": k_min_db, "margin_db": margin,
                           "status": robust.summary.get("status"), "iterations": robust.summary.get("iterations")}
    ok, worst = verified(robust, tol)
    row.update({"verified": ok, "worst_violation": worst})
    los0 = float(nominal.slots.rate_bps.sum())
    out0 = outage_sum_bps(nominal, 1.0, outage_percent, settings)
    row.update({"nominal_los_bps": los0, "nominal_outage_bps": out0})
    if row["status"] in NO_SOLUTION or not ok:
        return row
    factor = 10.0 ** (margin / 10.0)
    objective, bound, gap = certified_gap(robust)
    los = los_sum_bps(robust, factor)
    out = outage_sum_bps(robust, factor, outage_percent, settings)
    resolution = compared_resolution(nominal, robust)
    price, gain = 1.0 - los / los0, out / out0 - 1.0
    row.update({"objective_bps": objective, "upper_bound_bps": bound, "certified_gap_rel": gap,
                "robust_los_bps": los, "price_share": price, "robust_outage_bps": out, "outage_gain_share": gain,
                "resolution_rel": resolution, "price_resolved": abs(price) > resolution,
                "gain_resolved": abs(gain) > resolution})
    return row


def certified_gap(record: RunRecord) -> tuple[float, float, float]:
    """(objective [bit/s], the closed-form reachable bound [bit/s], their relative gap [1]) of a solved run (the
    gap NaN where the run carries no bound)."""
    objective = float(record.summary["sum_rate_bps"])
    bound = float((record.summary.get("bounds") or {}).get("reachable_bps") or math.inf)
    return objective, bound, (bound - objective) / objective if math.isfinite(bound) else math.nan


def compared_resolution(nominal: RunRecord, robust: RunRecord) -> float:
    """What the AO resolves between two designs [1]: ξ, or the larger certified gap of the two (a difference below
    it compares two answers the solver does not tell apart)."""
    gaps = (certified_gap(robust)[2], certified_gap(nominal)[2])
    return max(tol_xi(nominal), *(g for g in gaps if math.isfinite(g)))


def tol_xi(record: RunRecord) -> float:
    """The AO's stopping tolerance ξ of a run (its summary's options)."""
    return float((record.summary.get("options") or {}).get("tol") or 0.0)


def fade_margin_table(nominal: RunRecord, scn: Scenario, options, settings: FadingSettings = FadingSettings(),
                      progress=None, designs: dict | None = None) -> pd.DataFrame:
    """One row per ε of ``settings.outage_percent``: the robust design of ``scn`` (the nominal run's scenario) with the
    margin M_ε, solved by the AO with ``options`` (the documented start), against the nominal design ``nominal``.
    ``designs``, if given, receives each design's run record by its id (``margin_<ε>pct``), for its recording."""
    from ...solve.ao import run_ao
    from ...study.run_extras import record_of

    if nominal.summary.get("status") in NO_SOLUTION or nominal.slots.empty:
        return pd.DataFrame([{"outage_percent": p, "status": f"nominal design: {nominal.summary.get('status')}"}
                             for p in settings.outage_percent])
    rows = []
    for p in settings.outage_percent:
        k_min_db, margin = margin_db(nominal.slots, p, settings)
        robust = record_of(run_ao(scn.replace(fade_margin_db=margin), options), f"margin_{p:g}pct", extras=True,
                           variants=False)
        rows.append(price_row(nominal, robust, p, k_min_db, margin, settings, options.feasibility_tol))
        if designs is not None:
            designs[robust.run_id] = robust
        if progress is not None:
            progress(f"{p:g} % outage: margin {margin:.2f} dB, {robust.summary.get('status')}")
    return pd.DataFrame(rows).reindex(columns=list(COLUMNS))
