"""What a rain margin costs (the rain study's robust designs, :mod:`reproisar.studies.channel.rain_compute`): the
default scenario
solved again by the AO with a margin that keeps its rate in a site's P.618 rain, against the nominal design under
the site's series. Its own module, so that the rain study's other tables (which solve nothing) stay out of the AO's
import closure."""

from __future__ import annotations

from typing import Any

import pandas as pd

from ...core.status import NO_SOLUTION
from ...study.record import RunRecord
from .rain_compute import clear_sky_loss_db, design_rain, exceedance_db, frequency_ghz, outage_column, synthesize_db
from .rain_settings import RainSettings

#: the columns of a set's rain-margin table (results/<set>/rain_margin.csv)
MARGIN_COLUMNS = ("site", "climate", "margin_percent", "rain_db", "margin_db", "status", "iterations", "verified",
                  "worst_violation", "objective_bps", "upper_bound_bps", "certified_gap_rel", "resolution_rel",
                  "nominal_clear_bps", "robust_clear_bps", "price_share", "price_resolved", "nominal_mean_share",
                  "robust_mean_share", "nominal_q1pct_share", "robust_q1pct_share")


def rain_margin_db(scn, rain_db: float) -> float:
    """The margin a design needs to keep its rate in rain of ``rain_db`` [dB]: what the real path loses beyond the
    loss the design assumed, L_clear + A − L, at least 0 (a design whose L covers the rain needs none)."""
    return max(0.0, clear_sky_loss_db(scn) + rain_db - scn.extra_loss_db)


def rain_margin_table(nominal: RunRecord, options, settings: RainSettings, percents=(0.1, 0.01),
                      progress=None, designs: dict | None = None) -> pd.DataFrame:
    """Per site and exceedance p of ``percents`` [%]: the design solved again by the same AO (the documented start)
    with a fade margin that keeps its rate in P.618's A(p) at the site (:func:`rain_margin_db`), checked on C1–C9
    and with its certified gap, against the nominal design; both under the site's series. The price is the
    clear-sky rate given up (judged against the resolution: ξ or the larger certified gap), the gain the mission
    rate's quantile and the outage time removed (``outage_*`` columns of both designs). ``designs``, if given,
    receives each design solved with a margin by its run id, for its recording."""
    from ...solve.ao import run_ao
    from ...study.run_extras import record_of
    from ...study.verification import verified
    from .fade_margin_compute import certified_gap, compared_resolution

    scn = nominal.scenario
    rows = []
    for site in settings.sites:
        series = synthesize_db(settings, site, frequency_ghz(scn), scn.budget_elevation_rad)
        base = design_rain(nominal, "default", site, series, settings)
        for p, a in zip(percents, exceedance_db(site, frequency_ghz(scn), scn.budget_elevation_rad, percents)):
            margin = rain_margin_db(scn, float(a))
            row: dict[str, Any] = {"site": site.name, "climate": site.climate, "margin_percent": p,
                                   "rain_db": float(a), "margin_db": margin}
            if nominal.summary.get("status") in NO_SOLUTION or nominal.slots.empty:
                rows.append({**row, "status": f"nominal design: {nominal.summary.get('status')}"})
                continue
            robust = nominal if margin == 0.0 else record_of(run_ao(scn.replace(fade_margin_db=margin), options),
                                                            f"rain_margin_{site.name}_{p:g}", variants=False)
            if designs is not None and robust is not nominal:
                designs[robust.run_id] = robust
            ok, worst = verified(robust, options.feasibility_tol)
            row.update({"status": robust.summary.get("status"), "iterations": robust.summary.get("iterations"),
                        "verified": ok, "worst_violation": worst})
            if row["status"] in NO_SOLUTION or not ok:
                rows.append(row)
                continue
            got = design_rain(robust, "default", site, series, settings, margin)
            objective, bound, gap = certified_gap(robust)
            resolution = compared_resolution(nominal, robust)
            price = 1.0 - got["clear_sum_rate_bps"] / base["clear_sum_rate_bps"]
            design = base["design_sum_rate_bps"]
            row.update({"objective_bps": objective, "upper_bound_bps": bound, "certified_gap_rel": gap,
                        "resolution_rel": resolution, "nominal_clear_bps": base["clear_sum_rate_bps"],
                        "robust_clear_bps": got["clear_sum_rate_bps"], "price_share": price,
                        "price_resolved": abs(price) > resolution, "nominal_mean_share": base["mean_share"],
                        "robust_mean_share": got["mean_sum_rate_bps"] / design,
                        "nominal_q1pct_share": base["q1pct_share"],
                        "robust_q1pct_share": got["q1pct_sum_rate_bps"] / design})
            for g in settings.required_snr_db:
                row[f"nominal_{outage_column(g, 'hours_per_year')}"] = base[outage_column(g, "hours_per_year")]
                row[f"robust_{outage_column(g, 'hours_per_year')}"] = got[outage_column(g, "hours_per_year")]
            rows.append(row)
            if progress is not None:
                progress(f"{site.name}, A({p:g} %) = {a:.2f} dB: margin {margin:.2f} dB, {row['status']}")
    df = pd.DataFrame(rows)
    return df.reindex(columns=[*MARGIN_COLUMNS, *[c for c in df.columns if c not in MARGIN_COLUMNS]])
