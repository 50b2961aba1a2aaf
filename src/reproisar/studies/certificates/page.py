"""The certified optimality gaps (from each scenario set's certificates.csv, written by
:mod:`reproisar.studies.certificates.job`): reading them, and the numbers of the report's page on them."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...output.markdown import fmt_rate, md_table
from ...output.pages import page
from ...study.criteria import TARGET_GAP_REL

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


@page("certificates", "How far from optimal: certified gaps at the sweep points of Figs. 5–6", 80,
      reads={"certificates": "{certificates}"})
def certificates_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """The certified gap at every sweep point of Figs. 5–6, per scenario set, against the target; and what
    limits it (the linearized headings' gain, where the closed-form bound is the tighter)."""
    certs = {s: read_certificates(p) for s, p in zip(params["sets"], inputs["certificates"])}
    sets = []
    for i, (s, df) in enumerate(certs.items()):
        worst = df.loc[df.certified_gap_rel.idxmax()]
        sets.append({"name": s, "worst": f"{worst.certified_gap_rel:.3%}", "at": worst.run_id,
                     "frozen": f"{df.frozen_gap_rel.max():.3%}",
                     "met": bool((df.certified_gap_rel <= TARGET_GAP_REL).all()),
                     "table": "" if i == 0 else md_table(pd.DataFrame({
                         "point": df.run_id, "AO frozen [Mbit/s]": df.frozen_sum_rate_bps.map(fmt_rate),
                         "AO linearized [Mbit/s]": df.linearized_sum_rate_bps.map(fmt_rate),
                         "reachable bound": df.reachable_bound_bps.map(fmt_rate),
                         "relaxed bound": df.relaxed_bound_bps.map(fmt_rate),
                         "certified gap": df.certified_gap_rel.map(lambda x: f"{x:.3%}")}))})
    gains = pd.concat([(d.linearized_sum_rate_bps / d.frozen_sum_rate_bps - 1) for d in certs.values()])
    closed = pd.concat([d[(d.tighter_bound == "reachable") & d.run_id.str.startswith("duration_s=")]
                        for d in certs.values()])
    t_closed = closed.run_id.str.split("=").str[1].astype(float).min() if len(closed) else None
    return {"target": f"{TARGET_GAP_REL:.1%}", "sets": sets, "gain_lo": f"{gains.min():+.2%}",
            "gain_hi": f"{gains.max():+.2%}", "t_closed": None if t_closed is None else f"{t_closed:g}"}
