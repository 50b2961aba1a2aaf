"""The rain study's figure (CHANNEL.md): each site's exceedance curve, P.618 against the synthesized series, and
each set's default design's mission sum rate over the series, as the share of missions below a share of its
design rate (drawn from the study's tables)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.checked import save_png_and_pdf  # noqa: E402

COLOURS = ("tab:orange", "tab:green", "tab:blue", "tab:red", "tab:purple", "tab:brown")
STYLES = ("-", "--", ":", "-.")


def rain_figure(sites: Mapping[str, pd.DataFrame], cdfs: Mapping[str, pd.DataFrame], out_png: str | Path) -> None:
    """Two panels: (a) A(p) of each site on the first set's path, P.618-13 (line) and the P.1853 series (markers);
    (b) for each set (line style) and site (colour), the share of missions whose sum rate is below a share of the
    default design's rate (log scale: the clear missions are the jump at the clear-sky share)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9.0, 3.6), layout="constrained")
    first = next(iter(sites.values()))
    names = list(dict.fromkeys(first.site))
    colour = {n: COLOURS[i % len(COLOURS)] for i, n in enumerate(names)}
    for n in names:
        s = first[first.site == n]
        a.loglog(s.percent, s.p618_db.clip(lower=1e-3), "-", color=colour[n], label=f"{n} ({s.climate.iloc[0]}), "
                 "P.618")
        a.loglog(s.percent, s.series_db.clip(lower=1e-3), "o", ms=3, color=colour[n])
    a.set_xlabel("time the attenuation is exceeded [% of the year]")
    a.set_ylabel("rain attenuation [dB]")
    a.set_title(f"(a) A(p) at {first.elevation_deg.iloc[0]:.1f}° (o: P.1853 series)", fontsize=9)
    a.grid(alpha=0.3, which="both")
    a.legend(fontsize=6)
    for k, (name, cdf) in enumerate(cdfs.items()):
        for n in names:
            c = cdf[cdf.site == n].sort_values("share")
            if len(c):
                b.semilogy(c.share, c.missions_below, STYLES[k % len(STYLES)], color=colour[n], drawstyle="steps-post",
                           label=f"{name}, {n}")
    b.set_xlabel("mission sum rate / design sum rate")
    b.set_ylabel("share of missions below")
    b.set_title("(b) the default design over the series", fontsize=9)
    b.grid(alpha=0.3, which="both")
    b.legend(fontsize=5, ncol=2)
    save_png_and_pdf(fig, out_png)
