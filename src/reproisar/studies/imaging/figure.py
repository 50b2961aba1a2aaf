"""The figure of a set's bistatic SAR images, drawn from its imaging table and the images it checked."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.checked import save_png_and_pdf  # noqa: E402
from .compute import CPIS  # noqa: E402
from .files import DB_FLOOR  # noqa: E402


def imaging_figure(table: pd.DataFrame, images: Mapping[str, Mapping[str, Mapping[str, np.ndarray]]],
                   out_png: str | Path, zoom_cells: float = 4.0) -> None:
    """One panel per (run, CPI): the centre target's image in dB (±``zoom_cells`` predicted cells), its −3 dB
    contour (white) and the paper's predicted resolution cell δ^a × δ^r (dashed)."""
    runs = list(images)
    fig, axes = plt.subplots(len(runs), len(CPIS), figsize=(7.5, 2.2 * len(runs) + 0.4), squeeze=False,
                             layout="constrained")
    im = None
    for i, rid in enumerate(runs):
        for j, w in enumerate(CPIS):
            ax = axes[i][j]
            d = images[rid][w]
            row = table[(table.run_id == rid) & (table.cpi == w) & (table.target == "centre")].iloc[0]
            dr, da = row.range_res_paper_m, row.azimuth_res_paper_m
            im = ax.pcolormesh(d["azimuth_axis_m"] / da, d["range_axis_m"] / dr, d["image_db"], vmin=DB_FLOOR,
                               vmax=0, cmap="viridis", shading="nearest", rasterized=True)
            ax.contour(d["azimuth_axis_m"] / da, d["range_axis_m"] / dr, d["image_db"], levels=[-3.0],
                       colors="white", linewidths=0.8)
            ax.add_patch(plt.Rectangle((-0.5, -0.5), 1.0, 1.0, fill=False, ls="--", lw=0.8, color="red"))
            ax.set_xlim(-zoom_cells, zoom_cells)
            ax.set_ylim(-zoom_cells, zoom_cells)
            measured = (f"measured/predicted: r {row.range_ratio:.2f}, a {row.azimuth_ratio:.2f}"
                        if row.get("psf_beyond_scene", "no") == "no"
                        else f"PSF past the imaged scene along {row.psf_beyond_scene}: not measured")
            ax.set_title(f"{rid} · {w} CPI (slot {int(row.slot)})\n{measured}", fontsize=6)
            ax.set_xlabel(f"azimuth / δ^a ({da:.3g} m)", fontsize=6)
            ax.set_ylabel(f"range / δ^r ({dr:.3g} m)", fontsize=6)
            ax.tick_params(labelsize=6)
            ax.grid(False)
    fig.colorbar(im, ax=axes, shrink=0.6, label="|I|² over its peak [dB]")
    fig.suptitle("Bistatic SAR images of the centre target (white: −3 dB; red dashed: the paper's cell)", fontsize=8)
    save_png_and_pdf(fig, out_png)
