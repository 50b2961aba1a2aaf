"""CHANNEL.md, the page of the channel the paper leaves out (rain over a mission, ``snakemake -c2 channel``): the
template ``channel.md.j2`` beside it filled from the rain study's tables (every number from a table)."""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import pandas as pd

from ...output.markdown import md_table
from .rain_settings import RainSettings


def _pct(x: float, digits: int = 1) -> str:
    return "—" if pd.isna(x) else f"{100 * x:.{digits}f} %"


def _outage_cols(df: pd.DataFrame) -> list[float]:
    return [float(c[len("outage_"):-len("db_time_share")]) for c in df.columns
            if c.startswith("outage_") and c.endswith("db_time_share")]


def channel_context(rain: Mapping[str, pd.DataFrame], sites: Mapping[str, pd.DataFrame],
                    settings: RainSettings, margins: Mapping[str, pd.DataFrame] | None = None,
                    claims: Sequence[pd.DataFrame] = ()) -> dict[str, Any]:
    """The page's context: per set, the default design at each site and the range over its designs; the sites'
    climate and exceedance curves at 0.01 % and 1 %; the future-work claims judged on rain (``claims``: each set's
    judged table, :func:`reproisar.output.future_work.claim_sections`)."""
    from ...output.future_work import claim_sections
    from .rain_compute import MISSION_QUANTILE_PERCENT, outage_column

    first = next(iter(sites.values()))
    site_rows = []
    for n, s in first.groupby("site", sort=False):
        at = s.set_index("percent")
        row = {"site": n, "climate": s.climate.iloc[0], "R0.01 [mm/h] (P.837)": f"{s.rain_rate_001_mmph.iloc[0]:.1f}",
               "rain height [km] (P.839)": f"{s.rain_height_m.iloc[0] / 1e3:.2f}",
               "rain [% of time] (P.837 / series)": f"{s.rain_probability_percent.iloc[0]:.2f} / "
                                                    f"{s.series_rain_percent.iloc[0]:.2f}"}
        for p in (0.01, 1.0):
            if p in at.index:
                row[f"A({p:g} %) [dB] P.618 / series"] = f"{at.p618_db[p]:.2f} / {at.series_db[p]:.2f}"
        site_rows.append(row)
    sets = []
    for name, df in rain.items():
        ok = df[df.mean_share.notna()] if "mean_share" in df else df.iloc[0:0]
        snrs = _outage_cols(ok)
        d = ok[ok.run_id == "default"]
        rows = []
        for r in d.itertuples():
            row = {"site": r.site, "clear sky": _pct(r.clear_share), "mean": _pct(r.mean_share),
                   f"{MISSION_QUANTILE_PERCENT:g} % of missions below": _pct(r.q1pct_share),
                   "worst mission": _pct(r.worst_share),
                   f"rain alone: mean / {MISSION_QUANTILE_PERCENT:g} %":
                       f"{_pct(r.rain_mean_share, 2)} / {_pct(r.rain_q1pct_share, 2)}",
                   "missions with rain": _pct(r.rainy_mission_share, 2)}
            for g in snrs:
                row[f"below {g:g} dB [h/year] (design)"] = (
                    f"{getattr(r, outage_column(g, 'hours_per_year')):.1f} "
                    f"({100 * getattr(r, outage_column(g, 'design_share')):.0f} % of slots)")
            rows.append(row)
        span = [{"site": n, "designs": len(g), "mean, lowest": _pct(g.mean_share.min()),
                 "mean, highest": _pct(g.mean_share.max()),
                 f"{MISSION_QUANTILE_PERCENT:g} %, lowest": _pct(g.q1pct_share.min())}
                for n, g in ok.groupby("site", sort=False)]
        loss = d.iloc[0] if len(d) else None
        margin_rows = []
        for r in (margins or {}).get(name, pd.DataFrame()).itertuples():
            if not isinstance(getattr(r, "price_share", None), float) or pd.isna(r.price_share):
                margin_rows.append({"site": r.site, "A(p) of P.618": f"{r.rain_db:.2f} dB at {r.margin_percent:g} %",
                                    "margin": f"{r.margin_db:.2f} dB",
                                    "status": f"{r.status} (verified: {r.verified})"})
                continue
            m = {"site": r.site, "A(p) of P.618": f"{r.rain_db:.2f} dB at {r.margin_percent:g} %",
                 "margin": f"{r.margin_db:.2f} dB",
                 "price (clear sky)": f"{_pct(r.price_share, 2)}{'' if r.price_resolved else ' (within resolution)'}",
                 "mean: nominal → robust": f"{_pct(r.nominal_mean_share)} → {_pct(r.robust_mean_share)}",
                 f"{MISSION_QUANTILE_PERCENT:g} %: nominal → robust":
                     f"{_pct(r.nominal_q1pct_share)} → {_pct(r.robust_q1pct_share)}"}
            for g in settings.required_snr_db:
                col = outage_column(g, "hours_per_year")
                m[f"below {g:g} dB [h/year]"] = (f"{getattr(r, 'nominal_' + col):.1f} → "
                                                 f"{getattr(r, 'robust_' + col):.1f}")
            m["certified gap"] = f"{r.certified_gap_rel:.1e}"
            margin_rows.append(m)
        sets.append({"name": name, "margin": md_table(pd.DataFrame(margin_rows)) if margin_rows else "",
                     "default": md_table(pd.DataFrame(rows)) if rows else "",
                     "span": md_table(pd.DataFrame(span)) if span else "",
                     "design_loss": f"{loss.design_loss_db:.1f}" if loss is not None else "—",
                     "clear_loss": f"{loss.clear_sky_loss_db:.1f}" if loss is not None else "—",
                     "elevation": f"{loss.elevation_deg:.1f}" if loss is not None else "—",
                     "missions": int(loss.missions) if loss is not None else 0})
    return {"sites": md_table(pd.DataFrame(site_rows)), "sets": sets, "days": f"{settings.days:g}",
            "sample_s": f"{settings.sample_s:g}", "seed": settings.seed,
            "frequency": f"{first.frequency_ghz.iloc[0]:g}",
            "required": ", ".join(f"{g:g} dB" for g in settings.required_snr_db),
            "q_pct": f"{MISSION_QUANTILE_PERCENT:g}", "claims": claim_sections(list(claims))}
