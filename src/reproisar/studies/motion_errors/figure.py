"""The figure of a set's positioning-error study: the azimuth PSLR and the −3 dB azimuth width of the imaged target
against the error rms σ, without autofocus, with it on the reference target and carried across the scene, for each
error kind and platform (means over the draws, from the study's table)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.checked import save_png_and_pdf  # noqa: E402
from .settings import AUTOFOCUS_MODES, TRANSFER_TARGET  # noqa: E402

STYLE = {"none": ("k", "o"), "reference": ("tab:green", "s"), "transferred": ("tab:orange", "^")}
LABEL = {"none": "no autofocus", "reference": "autofocus, reference target", "transferred":
         f"autofocus carried to {TRANSFER_TARGET}"}


def motion_figure(table: pd.DataFrame, out_png: str | Path, title: str = "") -> None:
    """Two rows (PSLR, width) by one column per (kind, platform): each autofocus mode's mean over the draws against
    σ (log), a draw whose PSF reached past the scene counted as missing; the error-free PSLR and d_min dashed."""
    out_png = Path(out_png)
    t = table.assign(autofocus=table.autofocus if "autofocus" in table else "none")
    combos = list(t.groupby(["kind", "platform"], sort=True).groups)
    fig, axes = plt.subplots(2, len(combos), figsize=(2.6 * len(combos), 4.8), layout="constrained", squeeze=False)
    for j, (kind, plat) in enumerate(combos):
        g = t[(t.kind == kind) & (t.platform == plat)]
        a, b = axes[0, j], axes[1, j]
        for mode in AUTOFOCUS_MODES:
            h = g[g.autofocus == mode]
            if not len(h):
                continue
            m = h.groupby("sigma_m")[["pslr_azimuth_db", "azimuth_width_3db_m"]].mean()
            c, mk = STYLE[mode]
            a.semilogx(m.index, m.pslr_azimuth_db, marker=mk, color=c, ms=3, label=LABEL[mode])
            b.semilogx(m.index, m.azimuth_width_3db_m, marker=mk, color=c, ms=3)
        a.axhline(float(g.clean_pslr_azimuth_db.iloc[0]), color="grey", ls="--", lw=0.8)
        b.axhline(float(g.d_min_azimuth_m.iloc[0]), color="red", ls="--", lw=0.8)
        a.set_title(f"{kind}, {plat.upper() if plat == 'uav' else 'HAPs'}", fontsize=8)
        b.set_xlabel("error rms σ per axis [m]")
        a.grid(alpha=0.3, which="both")
        b.grid(alpha=0.3, which="both")
    axes[0, 0].set_ylabel("azimuth PSLR [dB]")
    axes[1, 0].set_ylabel("azimuth −3 dB width [m]\n(red: d_min)")
    axes[0, 0].legend(fontsize=6)
    save_png_and_pdf(fig, out_png, title)
