"""The claim map's figures: how many claims hold at each map point, over the two pairs of coordinates that
matter most (user SNR × start distance, user SNR × κ), the paper's free-space model (extra loss 0) marked."""

from __future__ import annotations

from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from .checked import save_figure  # noqa: E402


def _save(fig, outputs: Sequence[str], dpi: int) -> None:
    """Each output, with no timestamp in a PDF (the same table gives the same bytes)."""
    for out in outputs:
        save_figure(fig, out, dpi=dpi, metadata={"CreationDate": None} if str(out).endswith(".pdf") else {})
    plt.close(fig)


PANELS = (("user_snr_at_pmax_db", "start_distance_m", "user SNR at P_max [dB]", "UAV start from the orbit centre [m]"),
          ("user_snr_at_pmax_db", "kappa", "user SNR at P_max [dB]", "κ = P_max T / E^s"))


def verdict_count(points: pd.DataFrame, n_claims: int, outputs: Sequence[str]) -> None:
    """Scatter of the number of ``n_claims`` discriminating claims holding at each point (``holding``); points
    without extra loss (the paper's free-space model) ringed; points that could not be judged as crosses."""
    bad = points.error.notna() & (points.error != "")  # a point that could not be judged keeps its reason
    ok, bad = points[~bad], points[bad]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), constrained_layout=True)
    for ax, (x, y, xl, yl) in zip(axes, PANELS):
        sc = ax.scatter(ok[x], ok[y], c=ok.holding, cmap="viridis", vmin=0, vmax=n_claims, s=22)
        free = ok[ok.extra_loss_db.fillna(0.0) == 0.0] if "extra_loss_db" in ok else ok
        ax.scatter(free[x], free[y], facecolors="none", edgecolors="k", s=48, linewidths=0.6,
                   label="extra loss 0 (free space)")
        if len(bad) and x in bad and y in bad:
            ax.scatter(bad[x], bad[y], marker="x", c="r", s=20, label="not judged")
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.legend(loc="best", fontsize=8)
    fig.colorbar(sc, ax=axes, label=f"discriminating claims holding (of {n_claims})")
    _save(fig, outputs, 150)


def boundaries_figure(points: pd.DataFrame, bounds: pd.DataFrame, outputs: Sequence[str]) -> None:
    """Per refined claim, two panels (user SNR × start distance, user SNR × κ): the map points where it holds
    (blue) and fails (grey), and each bisected boundary pair as a red segment from its last holding point to its
    last failing one (its length is the boundary's resolution there); free-space points ringed."""
    from ..study.maps import holds, judged

    claims = list(dict.fromkeys(bounds.claim_id))
    if not claims:
        claims = ["(no boundary)"]
    rows = -(-len(claims) // 2)
    fig, axes = plt.subplots(rows, 4, figsize=(13, 2.3 * rows + 0.6), squeeze=False, constrained_layout=True)
    for k, c in enumerate(claims):
        b = bounds[bounds.claim_id == c]
        j, h = (judged(points, c), holds(points, c)) if c in set(bounds.claim_id) else (points.point < 0,) * 2
        for col, (x, y, xl, yl) in enumerate(PANELS):
            ax = axes[k // 2][2 * (k % 2) + col]
            ax.scatter(points[j & ~h][x], points[j & ~h][y], s=6, c="0.75", label="fails")
            ax.scatter(points[h][x], points[h][y], s=6, c="tab:blue", label="holds")
            free = points[(j) & (points.extra_loss_db.fillna(0.0) == 0.0)] if "extra_loss_db" in points else points[j]
            ax.scatter(free[x], free[y], s=14, facecolors="none", edgecolors="k", linewidths=0.3,
                       label="extra loss 0")
            for r in b.itertuples():
                ax.plot([getattr(r, f"{x}_hold"), getattr(r, f"{x}_fail")],
                        [getattr(r, f"{y}_hold"), getattr(r, f"{y}_fail")], c="r", lw=1.2)
            ax.set_title(c if col == 0 else "", fontsize=7, loc="left")
            ax.set_xlabel(xl, fontsize=7)
            ax.set_ylabel(yl, fontsize=7)
            ax.tick_params(labelsize=6)
    for k in range(len(claims), 2 * rows):
        for col in range(2):
            axes[k // 2][2 * (k % 2) + col].axis("off")
    axes[0][0].legend(fontsize=6, loc="best")
    _save(fig, outputs, 110)
