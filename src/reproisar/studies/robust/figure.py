"""The figure of a set's robust-trajectory study: the price of robustness (the best robust design's sum rate
against the nominal's) and the designs' worst sensing margin over the ball, against the ball radius ε (from the
study's table)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from ...output.checked import save_png_and_pdf  # noqa: E402


def robust_figure(table: pd.DataFrame, out_png: str | Path, title: str = "") -> None:
    """Left: the measured price 1 − R_robust / R_nominal [%] and its certified ceiling 1 − R_robust / U against ε
    (symmetric-log axis), with the resolution shaded and each ball without a robust design marked at the top; right:
    the exact worst normalized violation of C4–C6 over the ball of the robust design and of the nominal one (≤ 0: met
    for every position in the ball)."""
    out_png = Path(out_png)
    t = table.sort_values("ball_m")
    fig, (a, b) = plt.subplots(1, 2, figsize=(8.0, 3.2), layout="constrained")
    ok = t[t.best_from != "none"]
    a.fill_between(ok.ball_m, -100 * ok.resolution_rel, 100 * ok.resolution_rel, color="grey", alpha=0.25,
                   label="resolution (ξ, certified gaps)")
    a.plot(ok.ball_m, 100 * ok.price_share, "o-", color="tab:blue", ms=4, label="measured price (best robust design)")
    a.plot(ok.ball_m, 100 * ok.price_at_most, "^--", color="tab:green", ms=4, label="certified ceiling 1 − R / U")
    none = t[t.best_from == "none"]
    if len(none):
        top = float(np.nanmax(100 * ok.resolution_rel)) if len(ok) else 1.0
        a.plot(none.ball_m, np.full(len(none), top), "x", color="tab:red", label="no robust design found")
    a.set_xscale("symlog", linthresh=0.01)
    a.set_xlabel("ball radius ε [m]")
    a.set_ylabel("sum rate given up [%]")
    a.grid(alpha=0.3)
    a.legend(fontsize=6)
    solved = t[t.exact_worst.notna()]
    b.plot(solved.ball_m, solved.exact_worst, "o-", color="tab:blue", ms=4, label="robust design")
    b.plot(t.ball_m, t.nominal_exact_worst, "s--", color="k", ms=3, label="nominal design")
    b.axhline(0.0, color="red", lw=0.8)
    b.set_yscale("symlog", linthresh=0.1)
    b.set_xscale("symlog", linthresh=0.01)
    for ax in (a, b):
        ax.set_xlim(0.0, 1.3 * float(t.ball_m.max()))
    b.set_xlabel("ball radius ε [m]")
    b.set_ylabel("worst C4–C6 violation over the ball [1]\n(≤ 0: met)")
    b.grid(alpha=0.3)
    b.legend(fontsize=6)
    save_png_and_pdf(fig, out_png, title)
