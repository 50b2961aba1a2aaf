"""The REPRODUCTION.md section on the images the optimized trajectories form (every number from the
sets' imaging tables)."""

from __future__ import annotations

from typing import Mapping

import numpy as np
import pandas as pd

from .markdown import md_table


def _span(s: pd.Series, fmt: str = "{:.2f}") -> str:
    lo, hi = float(s.min()), float(s.max())
    return fmt.format(lo) if np.isclose(lo, hi, rtol=5e-3) else f"{fmt.format(lo)}–{fmt.format(hi)}"


def _findings(s: str, df: pd.DataFrame) -> str:
    """What the set's table says, in one bullet (every number from the table)."""
    wide = df[df.wide_angle_index >= 0.5]
    narrow = df[df.wide_angle_index < 0.5]
    meets = "every" if df.meets_d_min.all() else f"{int(df.meets_d_min.sum())} of {len(df)}"
    margin = min((df.d_min_range_m / df.range_width_3db_m).min(), (df.d_min_azimuth_m / df.azimuth_width_3db_m).min())
    paper_vs_gradient = (df.range_res_gradient_m / df.range_res_paper_m - 1) * 100
    centre, grid = df[df.target == "centre"], df[df.target != "centre"]
    text = (f"- *{s}*: {meets} imaged target meets d_min, the tightest by a factor {margin:.1f}. Azimuth: "
            f"measured/predicted {_span(centre.azimuth_ratio)} at the scene centres, {_span(grid.azimuth_ratio)} on "
            "the grid around them (the slot's formula is the centre's; a target some cells away sees another range "
            "and squint). Range: the true range gradient makes c/(B|∇R_b|) "
            f"{_span(paper_vs_gradient, '{:+.1f}')} % from the paper's c/(B(sin α + cos β_n)) (the HAPs' and the "
            f"UAV's ground look directions differ by the bistatic geometry);")
    if len(narrow):
        text += (f" on the {len(narrow)} targets of narrow apertures ((1 − cos(Δθ/2)) f_c/B < 0.5) measured/"
                 f"predicted is {_span(narrow.range_ratio)}")
    if len(wide):
        text += (f"{';' if len(narrow) else ''} on the {len(wide)} of wide apertures (the UAV's line of sight sweeps "
                 f"{_span(wide.aperture_angle_deg, '{:.1f}')}° in one CPI, index {_span(wide.wide_angle_index)}) it is "
                 f"{_span(wide.range_ratio)}: the curvature of the aperture in wavenumber space adds range "
                 "resolution the formula, which assumes a narrow aperture, does not count")
    return text + (f". The HAPs' own line of sight sweeps at most {df.haps_aperture_angle_deg.max():.2f}° per "
                   f"CPI, against {df.aperture_angle_deg.min():.1f}° or more for the UAV; the iso-range and "
                   f"iso-Doppler lines are skewed by up to {df.skew_deg.max():.1f}°.")


def imaging_markdown(by_set: Mapping[str, pd.DataFrame]) -> list[str]:
    """Per set: do the formed images meet d_min, and how far are the paper's formulas from the measured PSF."""
    rows, detail, findings = [], [], []
    for s, df in by_set.items():
        findings.append(_findings(s, df))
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
            "largest peak offset [pixels]": f"{df.peak_offset_px.max():.2f}",
        })
        for _, r in c.iterrows():
            detail.append({"set": s, "run": r.run_id, "CPI": r.cpi, "slot": int(r.slot),
                           "δ^r paper / gradient [m]": f"{r.range_res_paper_m:.3g} / {r.range_res_gradient_m:.3g}",
                           "−3 dB range [m]": f"{r.range_width_3db_m:.3g}",
                           "δ^a paper [m]": f"{r.azimuth_res_paper_m:.3g}",
                           "−3 dB azimuth [m]": f"{r.azimuth_width_3db_m:.3g}",
                           "ratio r / a": f"{r.range_ratio:.2f} / {r.azimuth_ratio:.2f}",
                           "cut along u_r, −3 dB [m]": f"{r.range_cut_width_3db_m:.3g}",
                           "skew [deg]": f"{r.skew_deg:.1f}", "bistatic angle [deg]": f"{r.bistatic_angle_deg:.1f}",
                           "speed [m/s]": f"{r.uav_speed_min_mps:.1f}–{r.uav_speed_max_mps:.1f}",
                           "heading change [deg]": f"{r.heading_change_deg:.1f}",
                           "pulses": int(r.n_pulses)})
    return ["## Do the optimized trajectories form the images C5–C6 promise?", "",
            "Each set's Fig. 4 trajectories and default run are imaged (`reproisar.core.imaging`, "
            "`reproisar.study.imaging`): the HAPs transmits a linear-FM pulse (its time-bandwidth product is "
            "`imaging.time_bandwidth` of config/config.yaml), the UAV receives, "
            "matched filtering and time-domain back-projection form the image of a point target at the slot's "
            "beam centre and of a 3 × 3 grid around it, on the first, middle and last CPI of T_w (`cpi_s`, Table II) "
            "(`results/<set>/tables/imaging.csv`, `figures/<set>/imaging.png`, "
            "`recordings/<set>/imaging/<run>.rrd`). The measured resolution is the −3 dB width of the formed "
            "point-spread function; the paper's c/(B(sin α + cos β)) and λz/(T_w V cos α) are peak-to-first-null "
            "resolutions, whose −3 dB width is 0.886 of them for an unweighted aperture, so measured/predicted "
            "is the −3 dB width over 0.886 δ (1: the formula holds). The range response is measured along an "
            "iso-Doppler line and reported along the range gradient (a straight cut along u_r crosses the "
            "narrow azimuth lobe when the iso-range and iso-Doppler lines are skewed: the 'cut along u_r' "
            "column). Noise-free: the echo SNR is eq. (9)'s, not simulated.", "",
            md_table(pd.DataFrame(rows)), "", *findings, "",
            "Per image (centre target). 'gradient' is c/(B |∇R_b|) with the true ground range gradient, which "
            "equals the paper's c/(B(sin α + cos β_n)) only when the HAPs and the UAV look along the same "
            "ground direction:", "", md_table(pd.DataFrame(detail)), ""]
