"""The figure of a set's fading study: the default design's ergodic and outage sum rates against K, and every Fig. 5
design's under the elevation model, all as shares of the design's LoS sum rate (drawn from the study's tables)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.checked import save_png_and_pdf  # noqa: E402
from .fading_settings import outage_column, outage_percents, quantile_column  # noqa: E402


def fading_figure(designs: pd.DataFrame, sweep: pd.DataFrame, out_png: str | Path, title: str = "") -> None:
    """Two panels: (a) the default design against a constant K: the exact ergodic share (line) with the Monte Carlo
    mean ± 2 standard errors, the exact ε-outage shares, and the mission sum's ε-quantile (one fade per slot) with
    its order-statistic interval; (b) each design of Fig. 5 (against T) under the elevation model."""
    out_png = Path(out_png)
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    ps = outage_percents(sweep.columns)
    k = sweep.k_db.to_numpy(float)
    a.plot(k, sweep.ergodic_share, "k-", label="ergodic (exact)")
    a.errorbar(k, sweep.mc_mean_share, yerr=2 * sweep.mc_se_share, fmt="ko", ms=3, capsize=2,
               label="ergodic (Monte Carlo, ±2 SE)")
    for p, style in zip(ps, ("r-", "b-", "g-")):
        a.plot(k, sweep[outage_column(p)], style, label=f"{p:g} % outage, every slot (exact)")
        q = sweep[quantile_column(p)]
        lo, hi = sweep[quantile_column(p, "_low")], sweep[quantile_column(p, "_high")]
        a.errorbar(k, q, yerr=[q - lo, hi - q], fmt=style[0] + "s--", ms=3, capsize=2,
                   label=f"mission sum's {p:g} % quantile (MC)")
    a.set_xlabel("Rician K [dB]")
    a.set_ylabel("share of the LoS sum rate")
    a.set_title("(a) the default design against K")
    a.set_ylim(0, 1.02)
    a.grid(alpha=0.3)
    a.legend(fontsize=6, loc="lower right")
    f5 = designs[(designs.table == "fig5_sum_rate_vs_T") | (designs.run_id == "default")].copy()
    f5 = f5[f5.ergodic_share.notna()] if "ergodic_share" in f5 else f5.iloc[0:0]
    if len(f5):
        t = f5.run_id.map(lambda r: float(r.split("=")[1]) if "=" in r else np.nan)
        f5 = f5.assign(t=t).dropna(subset=["t"]).sort_values("t")
    if len(f5):
        b.plot(f5.t, f5.ergodic_share, "ko-", ms=3, label="ergodic")
        for p, style in zip(outage_percents(designs.columns), ("r", "b", "g")):
            b.plot(f5.t, f5[outage_column(p)], style + "s-", ms=3, label=f"{p:g} % outage")
        b.legend(fontsize=7)
    else:
        b.text(0.5, 0.5, "no Fig. 5 design with a solution", ha="center", transform=b.transAxes)
    b.set_xlabel("T [s] (Fig. 5's designs)")
    b.set_title("(b) K from the HAPs elevation")
    b.set_ylim(0, 1.02)
    b.grid(alpha=0.3)
    save_png_and_pdf(fig, out_png, title)
