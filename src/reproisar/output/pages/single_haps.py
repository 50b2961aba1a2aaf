"""The numbers of the single-HAPs derivation's page (:mod:`reproisar.study.single_haps`)."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...core.status import NO_SOLUTION
from ...study.criteria import CLEAR
from .. import io
from ..markdown import md_table
from . import page


@page("single_haps", "The single-HAPs rate of Fig. 9(a): a cliff for κ ≤ 1, a narrow degradation for κ > 1", 60,
      reads={"drop": "results/single_haps_drop.csv", "fig9": "{tables}/fig9_single_haps.csv"})
def single_haps_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """The single-HAPs derivation's numbers (:mod:`reproisar.study.single_haps`): the largest drop before
    infeasibility per κ and spread, what a clear drop needs, and what applies to each scenario set (its largest
    κ and spread of d_H,n over its Fig. 9 runs)."""
    from ...study.single_haps import (
        EDGE_SPAN_DB,
        EDGE_STEP_DB,
        OUTSIDE_THE_FAMILY,
        PROFILES,
        USER_SNR_DB,
        table_drop_at,
    )

    drop = io.read_table(inputs["drop"])
    wide = drop.pivot(index="kappa", columns="spread", values="largest_drop")
    shown = pd.DataFrame({"κ = P_max T / E^s": [f"{k:g}" for k in wide.index],
                          **{f"spread {s:.0%}": [f"{v:.2%}" if v > 1e-9 else "0" for v in wide[s]]
                             for s in wide.columns}})
    need = []
    for k, row in wide.iterrows():
        ok = row[row >= CLEAR]
        need.append({"kappa": f"{k:g}", "spread": f"{ok.index.min():.0%}" if len(ok) else None})
    sets = []
    for name, path in zip(params["sets"], inputs["fig9"]):
        f = io.read_table(path)
        f = f.dropna(subset=["haps_scene_spread"]) if "kappa" in f else f.iloc[0:0]
        if f.empty:
            continue
        k, spread = float(f.kappa.max()), float(f.haps_scene_spread.max())
        b = table_drop_at(drop, k, spread)
        y = f.single_haps_sum_rate_bps[~f.single_haps_status.isin(NO_SOLUTION)]
        sets.append({"name": name, "kappa": f"{k:.3g}", "spread": f"{spread:.2%}", "at_most_one": k <= 1 + 1e-12,
                     "bound": None if b is None else f"{b:.2%}",
                     "seen": f"{(y.iloc[0] - y.iloc[-1]) / y.iloc[0]:.2e}" if len(y) > 1 else "nan"})
    o = OUTSIDE_THE_FAMILY
    return {"step_db": f"{EDGE_STEP_DB:g}", "span_db": f"{EDGE_SPAN_DB:g}", "snr_lo": f"{min(USER_SNR_DB):g}",
            "snr_hi": f"{max(USER_SNR_DB):g}", "profiles": ", ".join(PROFILES),
            "worst_snr": ", ".join(f"{v:g}" for v in sorted(drop[drop.largest_drop > 1e-9].at_user_snr_db.unique())),
            "table": md_table(shown), "outside": {"slots": len(o["u"]), "user_snr_db": f"{o['user_snr_db']:g}",
                                                  "kappa": f"{o['kappa']:g}", "spread": f"{o['spread']:.0%}"},
            "clear": f"{CLEAR:.0%}", "need": need, "sets": sets}
