"""The numbers of the report's page on the robust trajectory (:mod:`reproisar.studies.robust.compute`), every number
from each set's ``robust.csv``, ``robust_motion_tolerances.csv`` and (for the nominal design's σ*)
``motion_tolerances.csv`` (no solver imported here)."""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ...core.feasibility import DEFAULT_TOL
from ...core.motion import POSITIONING_PRESETS
from ...output import io
from ...output.markdown import md_table
from ...output.pages import page
from ..motion_errors.settings import PSLR_LOSS_DB

_MODE = {"none": "none", "reference": "on the centre target", "transferred": "carried across the scene"}
_CRIT = {"fails_d_min": "width above d_min", "loses_pslr": f"{PSLR_LOSS_DB:g} dB of PSLR"}


def _num(x, fmt: str) -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, fmt)


def _sigma(x) -> str:
    return "beyond the grid" if pd.isna(x) else f"{x:.3g} m" if x >= 1 else f"{1e3 * x:.3g} mm"


def _rms_3d_m(preset) -> float:
    """The 3-D rms of a positioning preset, white and drift together [m]."""
    return float(np.sqrt(np.sum(np.square(preset.white_sigma_m)) + np.sum(np.square(preset.drift_sigma_m))))


@page("robust", "A trajectory robust to positioning errors", 76,
      reads={"table": "results/{scenario_set}/robust.csv",
             "image": "results/{scenario_set}/robust_motion_tolerances.csv",
             "nominal_image": "results/{scenario_set}/motion_tolerances.csv"})
def robust_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Per set: the sweep (tightening, status, checks, price, certificate), its findings (the largest ball the
    nominal design meets already, the first without a robust design, the largest price and whether it is resolved)
    and σ* of the most robust design beside the nominal design's, for the UAV's errors."""
    sets = []
    for name, t_path, i_path, n_path in zip(params["sets"], inputs["table"], inputs["image"], inputs["nominal_image"]):
        t, img, nom = io.read_table(t_path), io.read_table(i_path), io.read_table(n_path)
        rows = [{"ε [m]": f"{r.ball_m:g}" + ("" if r.ball_source == "balls_m" else " (share of the limit)"),
                 "SNR_min + [dB]": f"{r.snr_margin_db:.2f}",
                 "d_min^r', d_min^a' [m]": f"{r.range_resolution_min_m:.3g}, {r.azimuth_resolution_min_m:.3g}",
                 "status": r.status, "verified": "yes" if bool(r.verified) else "no",
                 "worst over the ball: exact, sampled": (f"{_num(r.exact_worst, '.3g')}, "
                                                          f"{_num(r.sampled_worst, '.3g')} ({r.exact_binding})"
                                                          if pd.notna(r.exact_worst) else "—"),
                 "lowest z [m]": _num(r.lowest_altitude_m, ".1f"),
                 "nominal design meets the ball": "yes" if bool(r.nominal_robust) else
                 f"no ({_num(r.nominal_exact_worst, '.3g')})",
                 "best robust": r.best_from, "price": _num(r.price_share, ".2e"),
                 "resolution": _num(r.resolution_rel, ".2e"),
                 "certified gap": _num(r.certified_gap_rel, ".2e"),
                 "price at most": _num(r.price_at_most, ".2e")} for r in t.itertuples()]
        meets = t[t.nominal_robust.astype(bool)]
        none = t[t.best_from == "none"]
        ok = t[t.best_from != "none"]
        top = ok.loc[ok.ball_m.idxmax()] if len(ok) else None
        small = ok[ok.ball_source == "balls_m"]
        checked = bool(((ok.best_from == "nominal design")
                        | (ok.verified.astype(bool) & (ok.exact_worst <= DEFAULT_TOL)
                           & (ok.sampled_worst <= DEFAULT_TOL))).all())
        image = []
        for crit in ("fails_d_min", "loses_pslr"):
            for kind in ("white", "drift"):
                for mode in ("none", "reference", "transferred"):
                    a = img[(img.criterion == crit) & (img.kind == kind) & (img.autofocus == mode)]
                    b = nom[(nom.criterion == crit) & (nom.kind == kind) & (nom.autofocus == mode)
                            & (nom.platform == "uav")]
                    if len(a) and len(b):
                        image.append({"criterion": _CRIT[crit], "error on the UAV": kind, "autofocus": _MODE[mode],
                                      "σ* nominal design": _sigma(b.sigma_star_m.iloc[0]),
                                      "σ* robust design": _sigma(a.sigma_star_m.iloc[0])})
        sets.append({
            "name": name, "table": md_table(pd.DataFrame(rows)), "figure": f"../figures/{name}/robust.png",
            "meets_up_to": f"{meets.ball_m.max():g} m" if len(meets) else "no ball",
            "meets_all": len(meets) == len(t),
            "limit": f"{t.ball_limit_m.iloc[0]:.4g} m", "limit_by": str(t.limit_set_by.iloc[0]),
            "first_none": f"{none.ball_m.min():g} m" if len(none) else None,
            "none_status": ", ".join(f"`{x}`" for x in none.status.unique()) if len(none) else None,
            "top_ball": f"{top.ball_m:g} m" if top is not None else "—",
            "top_ceiling": _num(None if top is None else float(top.price_at_most), ".2e"),
            "small_ceiling": _num(float(small.price_at_most.max()) if len(small) else None, ".2e"),
            "receiver_max": f"{small.ball_m.max():g} m" if len(small) else "—", "checked": checked,
            "imaged_ball": f"{img.ball_m.iloc[0]:g} m" if len(img) else None,
            "image": md_table(pd.DataFrame(image)) if image else ""})
    first = io.read_table(inputs["table"][0]) if inputs["table"] else pd.DataFrame()
    return {"sets": sets, "tol": f"{DEFAULT_TOL:g}",
            "balls": ", ".join(f"{b:g}" for b in first[first.ball_source == "balls_m"].ball_m) if len(first) else "",
            "samples": int(first.samples_per_slot.iloc[0]) - 3 if len(first) else 0,
            "presets": ", ".join(f"`{k}` {_rms_3d_m(p):.2g} m"
                                 for k, p in POSITIONING_PRESETS.items())}
