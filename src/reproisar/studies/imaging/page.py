"""The numbers of the report's page on the images the optimized trajectories form (every number from the sets'
imaging tables; the prose is ``imaging.md.j2``)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np
import pandas as pd

from ...output import io
from ...output.markdown import md_table
from ...output.pages import page


def _span(s: pd.Series, fmt: str = "{:.2f}") -> str:
    """The range of ``s`` over the targets measured (a PSF past the scene has NaN there: left out)."""
    s = s.dropna()
    if s.empty:
        return "not measured"
    lo, hi = float(s.min()), float(s.max())
    return fmt.format(lo) if np.isclose(lo, hi, rtol=5e-3) else f"{fmt.format(lo)}–{fmt.format(hi)}"


def _num(x: float, fmt: str = "{:.3g}") -> str:
    """A measured number, or '—' where the PSF reaches past the scene (NaN)."""
    return "—" if np.isnan(x) else fmt.format(x)


def _findings(df: pd.DataFrame) -> dict[str, Any]:
    """What one set's imaging table says (every number from the table; the prose is the template's)."""
    wide = df[df.wide_angle_index >= 0.5]
    narrow = df[df.wide_angle_index < 0.5]
    centre, grid = df[df.target == "centre"], df[df.target != "centre"]
    margin = np.nanmin(np.r_[df.d_min_range_m / df.range_width_3db_m, df.d_min_azimuth_m / df.azimuth_width_3db_m,
                             np.inf])
    return {
        "meets": "every" if df.meets_d_min.all() else f"{int(df.meets_d_min.sum())} of {len(df)}",
        "margin": f"{margin:.1f}" if np.isfinite(margin) else "not measured",
        "azimuth_centre": _span(centre.azimuth_ratio), "azimuth_grid": _span(grid.azimuth_ratio),
        "paper_vs_gradient": _span((df.range_res_gradient_m / df.range_res_paper_m - 1) * 100, "{:+.1f}"),
        "narrow": {"n": len(narrow), "ratio": _span(narrow.range_ratio)} if len(narrow) else None,
        "wide": {"n": len(wide), "angle": _span(wide.aperture_angle_deg, "{:.1f}"),
                 "index": _span(wide.wide_angle_index), "ratio": _span(wide.range_ratio)} if len(wide) else None,
        "haps_angle": f"{df.haps_aperture_angle_deg.max():.2f}", "uav_angle": f"{df.aperture_angle_deg.min():.1f}",
        "skew": f"{df.skew_deg.max():.1f}",
        "beyond": {"n": int((df.psf_beyond_scene != "no").sum()), "total": len(df),
                   "axes": sorted(set(df.psf_beyond_scene) - {"no"})}}


@page("imaging", "Do the optimized trajectories form the images C5–C6 promise?", 70,
      reads={"imaging": "{tables}/imaging.csv"})
def imaging_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Per set: do the formed images meet d_min, and how far are the paper's formulas from the measured PSF."""
    rows, detail, findings = [], [], {}
    for s, path in zip(params["sets"], inputs["imaging"]):
        df = io.read_table(path)
        findings[s] = _findings(df)
        c = df[df.target == "centre"]
        rows.append({
            "set": s, "images (CPIs × runs)": len(c), "targets": len(df),
            "meet d_min (−3 dB widths)": f"{int(df.meets_d_min.sum())} of {len(df)}",
            "range −3 dB width [m]": _span(df.range_width_3db_m),
            "azimuth −3 dB width [m]": _span(df.azimuth_width_3db_m, "{:.3g}"),
            "d_min^r, d_min^a [m]": f"{df.d_min_range_m.iloc[0]:g}, {df.d_min_azimuth_m.iloc[0]:g}",
            "range measured/predicted": _span(df.range_ratio),
            "azimuth measured/predicted": _span(df.azimuth_ratio),
            "PSLR range / azimuth [dB]": f"{_span(df.pslr_range_db, '{:.1f}')} / {_span(df.pslr_azimuth_db, '{:.1f}')}",
            "ISLR range / azimuth [dB]": f"{_span(df.islr_range_db, '{:.1f}')} / {_span(df.islr_azimuth_db, '{:.1f}')}",
            "largest peak offset [pixels]": _num(df.peak_offset_px.max(), "{:.2f}"),
            "PSF past the scene": f"{findings[s]['beyond']['n']} of {len(df)}",
        })
        for _, r in c.iterrows():
            detail.append({"set": s, "run": r.run_id, "CPI": r.cpi, "slot": int(r.slot),
                           "δ^r paper / gradient [m]": f"{r.range_res_paper_m:.3g} / {r.range_res_gradient_m:.3g}",
                           "−3 dB range [m]": _num(r.range_width_3db_m),
                           "δ^a paper [m]": f"{r.azimuth_res_paper_m:.3g}",
                           "−3 dB azimuth [m]": _num(r.azimuth_width_3db_m),
                           "ratio r / a": (f"{r.range_ratio:.2f} / {r.azimuth_ratio:.2f}" if r.psf_beyond_scene == "no"
                                           else f"PSF past the scene ({r.psf_beyond_scene})"),
                           "cut along u_r, −3 dB [m]": _num(r.range_cut_width_3db_m),
                           "skew [deg]": f"{r.skew_deg:.1f}", "bistatic angle [deg]": f"{r.bistatic_angle_deg:.1f}",
                           "speed [m/s]": f"{r.uav_speed_min_mps:.1f}–{r.uav_speed_max_mps:.1f}",
                           "heading change [deg]": f"{r.heading_change_deg:.1f}",
                           "pulses": int(r.n_pulses)})
    return {"summary": md_table(pd.DataFrame(rows)), "findings": findings, "detail": md_table(pd.DataFrame(detail)),
            "sets": list(params["sets"])}
