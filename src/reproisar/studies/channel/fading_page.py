"""The numbers of the report's page on small-scale fading (:mod:`reproisar.studies.channel.fading_compute`), every
number from each
set's ``fading.csv`` and ``fading_k_sweep.csv`` (no integration code imported here)."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...output.markdown import md_table
from ...output.pages import page
from .fading_settings import CONFIDENCE, outage_column, outage_percents, quantile_column


def _pct(x) -> str:
    return "—" if pd.isna(x) else f"{100 * x:.1f} %"


def _num(x, fmt: str) -> str:
    return "—" if x is None or pd.isna(x) else format(x, fmt)


def _signed(x, resolved) -> str:
    """A share with its sign, and whether it is beyond the resolution."""
    if x is None or pd.isna(x):
        return "—"
    return f"{100 * x:+.4f} %" + ("" if bool(resolved) else " (within resolution)")


@page("fading", "Small-scale fading on the rate", 78,
      reads={"designs": "results/{scenario_set}/fading.csv", "sweep": "results/{scenario_set}/fading_k_sweep.csv",
             "margin": "results/{scenario_set}/fade_margin.csv"})
def fading_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Per set: the default design's shares, one row per design of Figs. 5–6, and the K sweep with its Monte Carlo
    check (the mean's distance to the exact value in standard errors)."""
    sets, ps = [], []
    for name, d_path, s_path, m_path in zip(params["sets"], inputs["designs"], inputs["sweep"], inputs["margin"]):
        d, sw, mg = io.read_table(d_path), io.read_table(s_path), io.read_table(m_path)
        ps = outage_percents(d.columns)
        base = d[d.run_id == "default"].iloc[0]
        rows = [{"design": f"`{r['run_id']}`", "LoS sum rate [Gbit/s]": "—" if pd.isna(r.get("los_sum_rate_bps"))
                 else f"{r['los_sum_rate_bps'] / 1e9:.3f}",
                 "K [dB]": "—" if pd.isna(r.get("k_min_db")) else f"{r['k_min_db']:.1f}–{r['k_max_db']:.1f}",
                 "ergodic": _pct(r.get("ergodic_share")),
                 **{f"{p:g} % outage": _pct(r.get(outage_column(p))) for p in ps},
                 "status": r["status"]} for r in d.to_dict("records")]
        sweep = [{"K [dB]": f"{r['k_db']:g}", "ergodic (exact)": _pct(r["ergodic_share"]),
                  "ergodic (Monte Carlo)": f"{100 * r['mc_mean_share']:.2f} ± {100 * r['mc_se_share']:.2f} %",
                  "distance [SE]": f"{r['mc_z']:+.2f}",
                  **{f"{p:g} % outage, every slot": _pct(r[outage_column(p)]) for p in ps},
                  **{f"mission sum, {p:g} % quantile": (f"{100 * r[quantile_column(p)]:.1f} % "
                                                         f"({100 * r[quantile_column(p, '_low')]:.1f}–"
                                                         f"{100 * r[quantile_column(p, '_high')]:.1f})")
                     for p in ps}}
                 for r in sw.to_dict("records")] if "k_db" in sw else []
        worst_z = float(sw.mc_z.abs().max()) if "mc_z" in sw else float("nan")
        margin = [{"outage": f"{r['outage_percent']:g} %", "K_min [dB]": _num(r.get("k_min_db"), ".1f"),
                   "margin [dB]": _num(r.get("margin_db"), ".2f"), "status": r["status"],
                   "C1–C9": "verified" if r.get("verified") is True else "not verified",
                   "certified gap": _num(r.get("certified_gap_rel"), ".2e"),
                   "price (LoS rate given up)": _signed(r.get("price_share"), r.get("price_resolved")),
                   "gain (outage rate won)": _signed(r.get("outage_gain_share"), r.get("gain_resolved")),
                   "resolution": _num(r.get("resolution_rel"), ".2e")} for r in mg.to_dict("records")]
        sets.append({"name": name, "ergodic": _pct(base.get("ergodic_share")),
                     "outage": {f"{p:g}": _pct(base.get(outage_column(p))) for p in ps},
                     "k_range": ("—" if pd.isna(base.get("k_min_db"))
                                 else f"{base['k_min_db']:.1f}–{base['k_max_db']:.1f} dB"),
                     "elevation": ("—" if pd.isna(base.get("elevation_min_deg"))
                                   else f"{base['elevation_min_deg']:.1f}–{base['elevation_max_deg']:.1f}°"),
                     "designs": md_table(pd.DataFrame(rows)), "sweep": md_table(pd.DataFrame(sweep)) if sweep else "",
                     "draws": int(sw.mc_draws.iloc[0]) if "mc_draws" in sw else 0,
                     "worst_z": f"{worst_z:.2f}", "figure": f"../figures/{name}/fading.png",
                     "margin": md_table(pd.DataFrame(margin)),
                     "resolved": int(mg.get("price_resolved", pd.Series(dtype=bool)).fillna(False).astype(bool).sum()
                                     + mg.get("gain_resolved", pd.Series(dtype=bool)).fillna(False).astype(bool).sum()),
                     "compared": 2 * len(mg)})
    return {"sets": sets, "outages": [f"{p:g}" for p in ps], "confidence": f"{CONFIDENCE:.0%}"}
