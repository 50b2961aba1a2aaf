"""The figures of BEYOND.md (``figures/beyond/``), each drawn from its table, in the style of the paper's
(:mod:`reproisar.output.plotting`)."""

from __future__ import annotations

from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.plotting import COLUMN_IN, STYLE, save  # noqa: E402


def multistart(summary: pd.DataFrame, trajectories: pd.DataFrame, outputs) -> None:
    """Left: the ground tracks the multi-start AO reaches (default T); right: the spread per T."""
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(1, 2, figsize=(2 * COLUMN_IN, 2.8))
        for start, d in trajectories.groupby("start"):
            ax.plot(d.x_m, d.y_m, "-", lw=0.6, alpha=0.7)
            ax.plot(d.beam_x_m, d.beam_y_m, ":", lw=0.5, alpha=0.5)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("UAV tracks (solid) and beam centres (dotted), all starts", fontsize=7)
        ax.set_aspect("equal", adjustable="datalim")
        ax2.semilogy(summary.duration_s, summary.spread_rel, "o-", label="(max − min) / max over starts")
        ax2.semilogy(summary.duration_s, summary.best_gain_over_default_rel.clip(lower=1e-12), "s--",
                     label="best start vs default start")
        ax2.set_xlabel("T [s]")
        ax2.set_ylabel("relative sum-rate difference")
        ax2.legend()
        save(fig, outputs)


def long_apertures(table: pd.DataFrame, outputs) -> None:
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.6))
        n, w = table.n_slots.to_numpy(float), table.wall_s.to_numpy(float)
        ax.loglog(n, w, "o-", label="AO wall time (measured)")
        ax.loglog(n, table.solve_s, "s--", label="Clarabel solve time (sum)")
        ax.loglog(n, w[0] * (n / n[0]) ** 3, "k:", label="∝ N³ (paper's analysis)")
        k = np.polyfit(np.log(n), np.log(w), 1)[0]
        ax.set_title(f"fitted AO time ∝ N^{k:.2f}", fontsize=7)
        ax.set_xlabel("number of slots N")
        ax.set_ylabel("time [s]")
        ax.legend()
        save(fig, outputs)


def sensitivity(points: pd.DataFrame, params: Sequence[str], outputs, default: pd.DataFrame | None = None,
                       default_values: dict | None = None) -> None:
    """Verdict grid (value × claim) for the given assumed parameters; the default scenario as one row."""
    code = {"reproduced": 2, "not testable": 1, "not reproduced": 0}
    from matplotlib.colors import ListedColormap

    cmap = ListedColormap(["#cf222e", "#d4a72c", "#1a7f37"])
    with plt.rc_context(STYLE):
        fig, axes = plt.subplots(len(params), 1, figsize=(2 * COLUMN_IN, 1.0 + 0.9 * len(params) * 1.6),
                                 squeeze=False)
        for i, (ax, name) in enumerate(zip(axes[:, 0], params)):
            d = points[points.parameter == name]
            if default is not None and default_values and name in default_values:
                d = pd.concat([d, default.assign(parameter=name, value=default_values[name])], ignore_index=True)
            claims = list(dict.fromkeys(d.claim_id))
            values = sorted(d.value.unique())
            grid = np.array([[code[d[(d.value == v) & (d.claim_id == c)].verdict.iloc[0]] for c in claims]
                             for v in values])
            ax.imshow(grid, cmap=cmap, vmin=0, vmax=2, aspect="auto")
            dv = (default_values or {}).get(name)
            ax.set_yticks(range(len(values)), [f"{v:g}" + (" (default)" if v == dv else "") for v in values])
            last = i == len(params) - 1
            ax.set_xticks(range(len(claims)), claims if last else [], rotation=60, ha="right", fontsize=5)
            ax.grid(False)
            ax.set_ylabel(name)
        axes[0, 0].set_title("green: reproduced, red: not reproduced, yellow: not testable", fontsize=7)
        save(fig, outputs)
