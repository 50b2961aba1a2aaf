"""The numbers of the report's page on positioning errors (:mod:`reproisar.studies.motion_errors.compute`), every
number from each set's ``motion_errors.csv`` and ``motion_tolerances.csv`` (no imaging code imported here)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np
import pandas as pd

from ...output import io
from ...output.markdown import md_table
from ...output.pages import page
from .settings import AUTOFOCUS_MODES, CONFIDENCE, PSLR_LOSS_DB, TRANSFER_TARGET

_CRITERIA = {"fails_d_min": "the −3 dB width above d_min (C5–C6's promise)",
             "loses_pslr": f"{PSLR_LOSS_DB:g} dB of azimuth PSLR"}


_PLATFORM = {"uav": "UAV", "haps": "HAPs"}
_MODE = {"none": "none", "reference": "on the centre target", "transferred": f"carried to {TRANSFER_TARGET}"}


def _mm(x) -> str:
    return "beyond the grid" if pd.isna(x) else f"{x:.3g} m" if x >= 1 else f"{1e3 * x:.3g} mm"


@page("motion_errors", "Positioning errors on the image", 75,
      reads={"table": "results/{scenario_set}/motion_errors.csv",
             "tolerances": "results/{scenario_set}/motion_tolerances.csv"})
def motion_errors_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Per set: σ* per error kind, platform and criterion with its interval, and the centre target's mean peak loss
    and azimuth PSLR against σ (with the standard error of the mean over the draws)."""
    sets, meta = [], {}
    for name, t_path, s_path in zip(params["sets"], inputs["table"], inputs["tolerances"]):
        t, tol = io.read_table(t_path), io.read_table(s_path)
        meta = {"draws": int(t.draw.max()) + 1, "cpi": t.cpi.iloc[0], "tau": f"{t.drift_tau_s.iloc[0]:g}",
                "sigmas": f"{1e3 * t.sigma_m.min():g} mm to {t.sigma_m.max():g} m ({t.sigma_m.nunique()} values)",
                "lambda8": _mm(t.wavelength_m.iloc[0] / 8)}
        modes = list(tol.autofocus.unique()) if "autofocus" in tol else ["none"]
        star = [{"error": f"{r.kind} on the {_PLATFORM[r.platform]}", "criterion": _CRITERIA[r.criterion],
                 "autofocus": _MODE.get(getattr(r, "autofocus", "none"), "none"), "σ*": _mm(r.sigma_star_m),
                 "interval": ("—" if r.beyond_grid else f"({_mm(r.sigma_below_m)}, {_mm(r.sigma_star_m)}]; failing "
                              f"{r.share_failing:.0%} ({CONFIDENCE:.0%}: {r.share_low:.0%}–{r.share_high:.0%})")}
                for r in tol.sort_values(["criterion", "kind", "platform"], kind="stable").itertuples()]
        curve = []
        t = t.assign(autofocus=t.autofocus if "autofocus" in t else "none")
        for (kind, plat, sigma), g in t.groupby(["kind", "platform", "sigma_m"], sort=True):
            row = {"error": f"{kind} on the {_PLATFORM[plat]}", "σ": _mm(sigma),
                   "LOS residual rms": _mm(g.los_residual_rms_m.mean())}
            for m in (m for m in AUTOFOCUS_MODES if m in modes):
                h = g[g.autofocus == m]
                loss = h.peak_loss_db.dropna()
                pslr = (f"{h.pslr_azimuth_db.mean():.1f}" if h.pslr_azimuth_db.notna().all()
                        else f"{h.pslr_azimuth_db.mean():.1f} ({h.pslr_azimuth_db.isna().sum()} past)")
                row[f"PSLR [dB], peak loss [dB]: {_MODE[m]}"] = (
                    f"{pslr}, {loss.mean():.2f} ± {loss.std(ddof=1) / np.sqrt(len(loss)):.2f}" if len(loss) > 1
                    else f"{pslr}, —")
                row[f"fail d_min / lose PSLR: {_MODE[m]}"] = (f"{h.fails_d_min.astype(bool).mean():.0%} / "
                                                              f"{h.loses_pslr.astype(bool).mean():.0%}")
            curve.append(row)
        sets.append({"name": name, "run": t.run_id.iloc[0], "figure": f"../figures/{name}/motion_errors.png",
                     "clean_pslr": f"{t.clean_pslr_azimuth_db.iloc[0]:.2f}",
                     "star": md_table(pd.DataFrame(star)), "curve": md_table(pd.DataFrame(curve))})
    return {**meta, "sets": sets, "pslr_loss": f"{PSLR_LOSS_DB:g} dB", "confidence": f"{CONFIDENCE:.0%}",
            "transfer": TRANSFER_TARGET}
