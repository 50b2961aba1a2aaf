"""Figures of Sec. IV, each drawn only from its saved table (:mod:`reproisar.study.tables`).

Figures are sized for one column of the paper (3.5 in wide) and saved as PNG
and PDF. Infeasible sweep points are drawn as red crosses (below the data axis
where the axis is relative), with the label "infeasible", never dropped. Traces
that coincide are drawn so that each stays visible and annotated with their
largest difference; legends sit outside the data.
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
from .checked import save_figure  # noqa: E402

COLUMN_IN = 3.5
STYLE = {"font.size": 8, "axes.labelsize": 8, "legend.fontsize": 7, "xtick.labelsize": 7, "ytick.labelsize": 7,
         "axes.grid": True, "grid.alpha": 0.3, "lines.linewidth": 1.2, "lines.markersize": 4,
         "savefig.dpi": 200, "figure.dpi": 100}


def save(fig, outputs: Sequence[str | Path]) -> None:
    """``fig`` saved to each of ``outputs`` (its format from the suffix, no timestamp, its checksum beside it) and
    closed."""
    for out in outputs:
        # no timestamps in the files: the same table gives the same bytes; each with its checksum beside it
        meta = {"CreationDate": None} if str(out).endswith(".pdf") else {}
        save_figure(fig, out, bbox_inches="tight", metadata=meta)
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
        ax.legend(loc="upper left", bbox_to_anchor=(0.0, 1.12), fontsize=6, frameon=False, ncol=2)
        save(fig, outputs)


def fig3(table: pd.DataFrame, outputs) -> None:
    """Relative improvement over the initial trajectory per AO iteration: the AO with its monotone safeguard
    and Algorithm 1 as printed (no safeguard), with the total change stated (the axis is zoomed)."""
    if "variant" not in table:
        table = table.assign(variant="safeguarded")
    styles = {"safeguarded": ("o-", "proposed AO (with the monotone safeguard)"),
              "unguarded": ("^--", "Algorithm 1 as printed (no safeguard)"),
              "tol_paper": ("s:", "with the paper's ξ = 1e-10")}
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.6))
        base = table[table.variant == "safeguarded"].sum_rate_bps.dropna()
        r0 = float(base.iloc[0]) if len(base) else 1.0
        notes = []
        for v, (fmt, label) in styles.items():
            d = table[table.variant == v].dropna(subset=["sum_rate_bps"])
            if d.empty:
                continue
            rel = (d.sum_rate_bps.to_numpy(float) / r0 - 1) * 100
            ax.plot(d.iteration, rel, fmt, ms=3 if v != "safeguarded" else 4, label=label, alpha=0.9)
            notes.append(f"{v}: {d.iterations.iloc[0]:.0f} it., +{rel[-1]:.3g} %")
        ax.set_xlabel("AO iteration k (0 = initial trajectory)")
        ax.set_ylabel("sum rate − R(0)  [% of R(0)]")
        ax.set_title(f"R(0) = {r0 / 1e6:.4f} Mbit/s; " + "; ".join(notes), fontsize=6)
        ax.legend(loc="upper left", bbox_to_anchor=(0, -0.25), fontsize=6, ncol=1, frameon=False)
        save(fig, outputs)


def fig4(table: pd.DataFrame, outputs) -> None:
    """UAV 3D trajectory (dashed) and beam-centre ground projection (red) for each duration."""
    durations = sorted(table.duration_s.unique())
    ok = table[~table.status.isin(NO_SOLUTION)]
    lims = {}
    if not ok.empty:  # one set of limits for every panel, so that ranges compare across durations
        xs = pd.concat([ok.x_m, ok.beam_x_m.dropna()]) if "beam_x_m" in ok else ok.x_m
        ys = pd.concat([ok.y_m, ok.beam_y_m.dropna()]) if "beam_y_m" in ok else ok.y_m
        lims = {"x": (xs.min(), xs.max()), "y": (ys.min(), ys.max()), "z": (0.0, ok.z_m.max() * 1.05)}
    with plt.rc_context(STYLE):
        fig = plt.figure(figsize=(COLUMN_IN * len(durations) * 0.75, 3.1))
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
            if lims:
                ax.set_xlim(*lims["x"])
                ax.set_ylim(*lims["y"])
                ax.set_zlim(*lims["z"])
        handles, labels = next((a.get_legend_handles_labels() for a in fig.axes if a.get_legend_handles_labels()[0]),
                               ([], []))
        if handles:
            fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=6, frameon=False,
                       bbox_to_anchor=(0.5, -0.02))
        fig.text(0.5, 0.97, "same axis limits in every panel", ha="center", fontsize=6)
        save(fig, outputs)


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
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6, frameon=False)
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
        save(fig, outputs)


def fig5(table: pd.DataFrame, outputs) -> None:
    _sweep_plot(table, "duration_s", "synthetic aperture time T [s]", outputs)


def fig6(table: pd.DataFrame, outputs) -> None:
    _sweep_plot(table, "p_max_w", "maximum transmit power P_max [W]", outputs)


def coincidences(traces: dict, rtol: float = 1e-3) -> list[str]:
    """Groups of traces (label -> array) that coincide, each pair within ``rtol`` of the larger magnitude,
    with the group's largest pairwise difference (what a reader cannot see on the plot)."""
    keys = list(traces)
    group = {k: k for k in keys}  # union-find: each label points towards its group's first label
    pairs = []

    def root(k):
        while group[k] != k:
            k = group[k]
        return k

    for i, a in enumerate(keys):
        for b in keys[i + 1:]:
            ya, yb = np.asarray(traces[a], float), np.asarray(traces[b], float)
            if ya.shape != yb.shape:
                continue
            diff = float(np.max(np.abs(ya - yb)))
            if diff <= rtol * max(float(np.max(np.abs(ya))), 1e-300):
                pairs.append((a, diff))
                group[root(b)] = root(a)
    out = []
    for r in dict.fromkeys(root(k) for k in keys):
        names = [k for k in keys if root(k) == r]
        if len(names) > 1:
            worst = max(d for a, d in pairs if root(a) == r)
            out.append(", ".join(names[:-1]) + f" and {names[-1]} coincide (largest difference {worst:.2g})")
    return out


def _traces(table, col, ylabel, unit, outputs, cap=False):
    with plt.rc_context(STYLE):
        fig, ax = plt.subplots(figsize=(COLUMN_IN, 2.7))
        styles = [("-", None), ("--", None), ("-.", "^"), ("-", "o")]
        shown = {}
        for i, (pm, d) in enumerate(table.groupby("p_max_w")):
            color = f"C{i}"
            if d.status.iloc[0] in NO_SOLUTION:
                ax.plot([], [], "x", color="crimson", label=f"P_max = {pm:g} W: infeasible")
                continue
            ls, marker = styles[i % 4]
            # distinct line styles and sparse markers: curves that coincide stay visible
            ax.plot(d.t_s, d[col], ls=ls, marker=marker, markevery=max(1, len(d) // 8), color=color,
                    lw=2.2 - 0.45 * (i % 4), label=f"P_max = {pm:g} W", zorder=3 + i)
            shown[f"{pm:g} W"] = d[col].to_numpy()
            if cap:  # the cap as a thin grey reference, not in the traces' styles
                ax.axhline(pm, color="0.55", ls=(0, (1, 3)), lw=0.7, zorder=1)
                ax.annotate(f"{pm:g} W cap", (1.0, pm), xycoords=("axes fraction", "data"), fontsize=5,
                            color="0.4", ha="right", va="bottom")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(ylabel)
        note = coincidences(shown)
        if note:
            ax.set_title("\n".join(n.replace(")", f" {unit})") for n in note), fontsize=5)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6, frameon=False)
        save(fig, outputs)


def fig7(table: pd.DataFrame, outputs) -> None:
    _traces(table, "power_w", "HAPs transmit power [W]", "W", outputs, cap=True)


def fig8(table: pd.DataFrame, outputs) -> None:
    _traces(table, "speed_mps", "UAV speed V_n [m/s]", "m/s", outputs)


def fig9a(table: pd.DataFrame, outputs) -> None:
    """Sum rate vs SNR_min as the change against the lowest SNR_min [%], bistatic vs single HAPs, with the AO's
    stopping tolerance as a band; infeasible points in a strip below the data axis; coinciding traces noted."""
    table = table.sort_values("snr_min_db")
    okb = ~table.bistatic_status.isin(NO_SOLUTION)
    oks = ~table.single_haps_status.isin(NO_SOLUTION)
    ref = table.bistatic_sum_rate_bps[okb]
    r0 = float(ref.iloc[0]) if len(ref) else 1.0
    tol = float(table.ao_tol.iloc[0]) if "ao_tol" in table else None
    with plt.rc_context(STYLE):
        fig, (ax, strip) = plt.subplots(2, 1, figsize=(COLUMN_IN, 2.9), sharex=True,
                                        gridspec_kw={"height_ratios": [5, 1], "hspace": 0.08})
        x = table.snr_min_db
        if tol is not None:
            ax.axhspan(-tol * 100, tol * 100, color="0.85", zorder=0, label=f"AO stopping tolerance ±ξ = {tol:g}")
        rb = (table.bistatic_sum_rate_bps[okb] / r0 - 1) * 100
        rs = (table.single_haps_sum_rate_bps[oks] / r0 - 1) * 100
        ax.plot(x[okb], rb, "o-", lw=2.2, ms=5, label="HAPs-UAV bistatic (AO)", zorder=3)
        ax.plot(x[oks], rs, "s--", lw=1.0, ms=3, color="C1", label="single HAPs (same scene)", zorder=4)
        both = okb & oks
        if both.any():
            d = float(np.max(np.abs(table.bistatic_sum_rate_bps[both] - table.single_haps_sum_rate_bps[both])))
            ax.set_title(f"R at the lowest SNR_min = {r0 / 1e6:.4f} Mbit/s; where both are feasible the curves "
                         f"differ by at most {d:.3g} bit/s", fontsize=5.5)
        ax.set_ylabel("change vs lowest SNR_min [%]")
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6, frameon=False)
        strip.set_ylim(-0.5, 1.5)
        strip.set_yticks([0, 1], ["single", "bistatic"], fontsize=6)
        strip.grid(False)
        for row, mask in ((1, ~okb), (0, ~oks)):
            strip.plot(x[mask], np.full(int(mask.sum()), row), "x", color="crimson", ms=5, mew=1.3)
        strip.set_ylabel("infeasible (×)", fontsize=6)
        strip.set_xlabel("SAR SNR threshold SNR_min [dB]")
        save(fig, outputs)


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
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=6, frameon=False)
        save(fig, outputs)
