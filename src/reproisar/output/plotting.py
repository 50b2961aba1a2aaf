"""Figures of Sec. IV, each drawn only from its saved table (see :mod:`reproisar.pipeline`).

Figures are sized for one column of the paper (3.5 in wide) and saved as PNG
and PDF. Infeasible sweep points are drawn as red crosses on the axis floor
with the label "infeasible", never dropped.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from ..core.status import NO_SOLUTION  # noqa: E402

COLUMN_IN = 3.5
STYLE = {"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7, "ytick.labelsize": 7,
         "axes.grid": True, "grid.alpha": 0.3, "lines.linewidth": 1.2, "lines.markersize": 4,
         "savefig.dpi": 200, "figure.dpi": 100}


def _save(fig, outputs: Sequence[str | Path]) -> None:
    for out in outputs:
        Path(out).parent.mkdir(parents=True, exist_ok=True)
        # no timestamps in the files: the same table gives the same bytes
        meta = {"CreationDate": None} if str(out).endswith(".pdf") else {}
        fig.savefig(out, bbox_inches="tight", metadata=meta)
    plt.close(fig)


def _mark_infeasible(ax, x):
    if len(x) == 0:
        return
    lo = ax.get_ylim()[0]
    ax.plot(x, np.full(len(x), lo), "x", color="crimson", markersize=7, mew=1.5, label="infeasible",
            clip_on=False, zorder=5)


def fig2(table: pd.DataFrame, outputs) -> None:
    """HAPs orbit (red), sensing arc (blue) and the beam's ground coverage (shaded)."""
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(COLUMN_IN, 3.0))
        ax = fig.add_subplot(projection="3d")
        km = 1e-3
        o = table[table.kind == "orbit"]
        ax.plot(o.x_m * km, o.y_m * km, o.z_m * km, color="red", label="HAPs orbit")
        a = table[table.kind == "sensing_arc"]
        ax.plot(a.x_m * km, a.y_m * km, a.z_m * km, color="blue", lw=3, label="sensing duration")
        for i, kind in enumerate(k for k in table.kind.unique() if k.startswith("footprint")):
            f = table[table.kind == kind]
            verts = [list(zip(f.x_m * km, f.y_m * km, np.zeros(len(f))))]
            ax.add_collection3d(Poly3DCollection(verts, alpha=0.15, facecolor="tab:blue", edgecolor="tab:blue",
                                                 linewidth=0.5, label="beam coverage (half-power)" if i == 0
                                                 else None))
        ax.set_xlabel("x [km]")
        ax.set_ylabel("y [km]")
        ax.set_zlabel("z [km]")
        ax.legend(loc="upper left")
        _save(fig, outputs)


def fig3(table: pd.DataFrame, outputs) -> None:
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.4))
        ax.plot(table.iteration, table.sum_rate_bps / 1e6, "o-", label="proposed AO (true objective)")
        ax.set_xlabel("AO iteration k (0 = initial trajectory)")
        ax.set_ylabel("sum rate [Mbit/s]")
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.legend()
        _save(fig, outputs)


def fig4(table: pd.DataFrame, outputs) -> None:
    """UAV 3D trajectory (dashed) and beam-centre ground projection (red) for each duration."""
    durations = sorted(table.duration_s.unique())
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(COLUMN_IN * len(durations) * 0.75, 2.8))
        for i, T in enumerate(durations):
            d = table[table.duration_s == T]
            ax = fig.add_subplot(1, len(durations), i + 1, projection="3d")
            ax.set_title(f"({chr(97 + i)}) T = {T:g} s", fontsize=8)
            if d.status.iloc[0] in NO_SOLUTION:
                ax.text2D(0.5, 0.5, "infeasible", transform=ax.transAxes, ha="center", color="crimson")
                continue
            ax.plot(d.x_m, d.y_m, d.z_m, "--", color="k", label="UAV trajectory")
            s = d[d.slot > 0]
            ax.plot(s.beam_x_m, s.beam_y_m, 0 * s.beam_x_m, "-", color="red", label="beam-centre projection")
            ax.scatter([d.x_m.iloc[0]], [d.y_m.iloc[0]], [d.z_m.iloc[0]], marker="o", color="green", label="start")
            ax.scatter([d.x_m.iloc[-1]], [d.y_m.iloc[-1]], [d.z_m.iloc[-1]], marker="s", color="purple",
                       label="end")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
            ax.set_zlabel("z [m]")
            if i == 0:
                ax.legend(loc="upper left", fontsize=6)
        _save(fig, outputs)


def _sweep_plot(table, xcol, xlabel, outputs):
    with plt.rc_context(STYLE):
        fig, (ax, ax2) = plt.subplots(2, 1, figsize=(COLUMN_IN, 3.4), sharex=True,
                                      gridspec_kw={"height_ratios": [2, 1]})
        ok = ~table.isarac_status.isin(NO_SOLUTION)
        ax.plot(table[xcol][ok], table.isarac_sum_rate_bps[ok] / 1e6, "o-", label="proposed ISARAC (AO)")
        okc = ~table.comm_only_status.isin(NO_SOLUTION)
        ax.plot(table[xcol][okc], table.comm_only_sum_rate_bps[okc] / 1e6, "s--", label="communication-only")
        has_ub = "upper_bound_bps" in table
        if has_ub:
            ax.plot(table[xcol], table.upper_bound_bps / 1e6, ":", color="k", label="upper bound (reachable)")
        _mark_infeasible(ax, table[xcol][~ok].to_numpy())
        ax.set_ylabel("sum rate [Mbit/s]")
        ax.legend()
        both = ok & okc
        ax2.plot(table[xcol][both], (table.isarac_sum_rate_bps[both] - table.comm_only_sum_rate_bps[both]) / 1e6,
                 "o-", color="tab:blue", label="ISARAC (AO)")
        if has_ub:
            ax2.plot(table[xcol][okc], (table.upper_bound_bps[okc] - table.comm_only_sum_rate_bps[okc]) / 1e6,
                     ":", color="k", label="upper bound")
            ax2.legend(fontsize=6)
        ax2.axhline(0, color="k", lw=0.6)
        ax2.set_ylabel("minus comm.-only\n[Mbit/s]")
        ax2.set_xlabel(xlabel)
        _save(fig, outputs)


def fig5(table: pd.DataFrame, outputs) -> None:
    _sweep_plot(table, "duration_s", "synthetic aperture time T [s]", outputs)


def fig6(table: pd.DataFrame, outputs) -> None:
    _sweep_plot(table, "p_max_w", "maximum transmit power P_max [W]", outputs)


def _traces(table, col, ylabel, outputs, cap=False):
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.5))
        styles = ["-", "--", "-.", ":"]
        for i, (pm, d) in enumerate(table.groupby("p_max_w")):
            color = f"C{i}"
            if d.status.iloc[0] in NO_SOLUTION:
                ax.plot([], [], "x", color="crimson", label=f"P_max = {pm:g} W: infeasible")
                continue
            # distinct line styles: curves that coincide stay visible
            ax.plot(d.t_s, d[col], styles[i % 4], color=color, lw=1.6 - 0.25 * (i % 4), label=f"P_max = {pm:g} W")
            if cap:
                ax.axhline(pm, color=color, ls=":", lw=0.6)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        ax.legend(ncol=2)
        _save(fig, outputs)


def fig7(table: pd.DataFrame, outputs) -> None:
    _traces(table, "power_w", "HAPs transmit power [W] (dotted: P_max)", outputs, cap=True)


def fig8(table: pd.DataFrame, outputs) -> None:
    _traces(table, "speed_mps", "UAV speed V_n [m/s]", outputs)


def fig9a(table: pd.DataFrame, outputs) -> None:
    """Sum rate vs SNR_min, bistatic vs single HAPs; infeasible points marked."""
    okb = ~table.bistatic_status.isin(NO_SOLUTION)
    oks = ~table.single_haps_status.isin(NO_SOLUTION)
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.5))
        ax.plot(table.snr_min_db[okb], table.bistatic_sum_rate_bps[okb] / 1e6, "o-", label="HAPs-UAV bistatic (AO)")
        ax.plot(table.snr_min_db[oks], table.single_haps_sum_rate_bps[oks] / 1e6, "s--", label="single HAPs")
        ax.ticklabel_format(axis="y", useOffset=False)
        infeasible = np.r_[table.snr_min_db[~okb].to_numpy(), table.snr_min_db[~oks].to_numpy()]
        _mark_infeasible(ax, np.unique(infeasible))
        ax.set_xlabel("SAR SNR threshold SNR_min [dB]")
        ax.set_ylabel("sum rate [Mbit/s]")
        ax.legend()
        _save(fig, outputs)


def fig9b(table: pd.DataFrame, outputs) -> None:
    """Normalized sensing energy floor Σ L_n δ / E^s vs SNR_min, with the budget line at 1."""
    okb = ~table.bistatic_status.isin(NO_SOLUTION)
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.5))
        ax.semilogy(table.snr_min_db, table.bistatic_floor_ratio.where(okb), "o-", label="HAPs-UAV bistatic")
        ax.semilogy(table.snr_min_db, table.single_haps_floor_ratio, "s--", label="single HAPs")
        ax.axhline(1.0, color="crimson", lw=1, label="budget E^s (above: infeasible)")
        ax.set_xlabel("SAR SNR threshold SNR_min [dB]")
        ax.set_ylabel("energy floor Σ L_n δ / E^s")
        ax.legend()
        _save(fig, outputs)


# --------------------------------------------------------------------------- beyond the paper
def beyond_multistart(summary: pd.DataFrame, trajectories: pd.DataFrame, outputs) -> None:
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
        _save(fig, outputs)


def beyond_long_apertures(table: pd.DataFrame, outputs) -> None:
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
        _save(fig, outputs)


def beyond_sensitivity(points: pd.DataFrame, params: Sequence[str], outputs, default: pd.DataFrame | None = None,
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
        _save(fig, outputs)


def calibration_map(candidates: pd.DataFrame, x: str, y: str, n_claims: int, outputs) -> None:
    """Claims reproduced by every calibration candidate over the two most influential assumptions."""
    plt.rcParams.update(STYLE)
    fig, ax = plt.subplots(figsize=(COLUMN_IN * 1.3, COLUMN_IN * 1.0))
    sc = ax.scatter(candidates[x], candidates[y], c=candidates.reproduced, cmap="viridis", vmin=0, vmax=n_claims,
                    s=18, edgecolors="none")
    base, best = candidates.iloc[0], candidates.sort_values(["reproduced", "margin_score", "departure"],
                                                            ascending=[False, False, True]).iloc[0]
    ax.plot(base[x], base[y], "s", mfc="none", mec="crimson", ms=9, label=f"link-budget set ({base.reproduced})")
    ax.plot(best[x], best[y], "*", color="crimson", ms=11, label=f"best candidate ({best.reproduced})")
    fig.colorbar(sc, ax=ax, label=f"claims reproduced (of {n_claims})")
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.legend(loc="best")
    _save(fig, outputs)
