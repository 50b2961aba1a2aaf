"""The certified optimality gaps of REPRODUCTION.md (from each scenario set's certificates.csv, written by
:mod:`reproisar.jobs.certify`)."""

from __future__ import annotations

import pandas as pd

from ..study.certify import TARGET_GAP_REL
from . import io
from .markdown import fmt_rate, md_table

CERTIFICATE_COLUMNS = ("table", "run_id", "frozen_sum_rate_bps", "linearized_sum_rate_bps", "reachable_bound_bps",
                       "relaxed_bound_bps", "upper_bound_bps", "tighter_bound", "best_from", "frozen_gap_rel",
                       "certified_gap_rel")


def read_certificates(path) -> pd.DataFrame:
    """A set's certificates.csv, checked before anything is built from it (columns, no missing bound)."""
    df = io.read_table(path)
    missing = [c for c in CERTIFICATE_COLUMNS if c not in df]
    if missing or df.empty or df.upper_bound_bps.isna().any():
        raise ValueError(f"{path}: not a complete certificates table (missing columns {missing}, "
                         f"{len(df)} rows); rerun its certify rule")
    return df


def certificates_markdown(certs: dict) -> list[str]:
    """The certified gap at every sweep point of Figs. 5–6, per scenario set (the certified-gap target)."""
    out = ["## How far from optimal: certified gaps at the sweep points of Figs. 5–6", "",
           "At every point, the optimum of (P1) lies between the best verified answer (the paper's AO with frozen "
           "headings, or the AO with linearized headings from the same start) and the smaller of two valid upper "
           "bounds: the closed-form reachable bound (each slot's best case on its own) and a convex relaxation "
           "that keeps one trajectory and one energy budget for all slots (`reproisar.solve.relaxation`). The "
           f"certified gap is (bound − best) / best. Target: {TARGET_GAP_REL:.1%} at every point of the physical "
           "set.", ""]
    for s, df in certs.items():
        worst = df.loc[df.certified_gap_rel.idxmax()]
        met = bool((df.certified_gap_rel <= TARGET_GAP_REL).all())
        out += [f"### {s}", "",
                f"Largest certified gap {worst.certified_gap_rel:.3%} (at {worst.run_id}); the paper's AO alone: "
                f"{df.frozen_gap_rel.max():.3%}. The {TARGET_GAP_REL:.1%} target is "
                + ("met." if met else "**not met**."), ""]
        if s == "link_budget":
            continue
        out += [md_table(pd.DataFrame({
            "point": df.run_id, "AO frozen [Mbit/s]": df.frozen_sum_rate_bps.map(fmt_rate),
            "AO linearized [Mbit/s]": df.linearized_sum_rate_bps.map(fmt_rate),
            "reachable bound": df.reachable_bound_bps.map(fmt_rate),
            "relaxed bound": df.relaxed_bound_bps.map(fmt_rate),
            "certified gap": df.certified_gap_rel.map(lambda x: f"{x:.3%}")})), ""]
    gains = pd.concat([(d.linearized_sum_rate_bps / d.frozen_sum_rate_bps - 1) for d in certs.values()])
    closed = pd.concat([d[(d.tighter_bound == "reachable") & d.run_id.str.startswith("duration_s=")]
                        for d in certs.values()])
    t_closed = (closed.run_id.str.split("=").str[1].astype(float).min() if len(closed) else None)
    long_ap = (f"Over long apertures (T ≥ {t_closed:g} s, the shortest where it is) the closed-form bound is the "
               "tighter one" if t_closed is not None else "Where the closed-form bound is the tighter one")
    out += [f"What limits the gap. The linearized headings change the AO's answer by {gains.min():+.2%} to "
            f"{gains.max():+.2%} over the paper's AO. Whether the rest "
            "is the AO's or the bound's is not settled here, but the bound gives away a known part: the relaxation "
            "lets the beam centre lie anywhere within z tan α of the "
            "UAV, so the beam can lead the UAV towards the HAPs while the UAV flies straight at it; the paper's "
            "beam looks to the right of the flight direction and cannot do both. That heading–progress coupling "
            "is not convex. " + long_ap + ": the rate is far "
            "from jointly concave in power and distance (nearly bilinear on a weak link), and the relaxation's "
            "concave overestimate of it costs more than the coupled geometry gains (keeping the powers as variables "
            "with tangent cuts, instead of a multiplier on C9, was measured to give the same values).",
            ""]
    return out
