"""The numbers of BEYOND.md (the studies beyond the paper; the prose is ``beyond.md.j2`` beside it)."""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np
import pandas as pd

from ...output.markdown import fmt_rate, md_table


def beyond_context(t: Mapping[str, pd.DataFrame]) -> dict[str, Any]:
    """BEYOND.md's tables and numbers from the beyond-the-paper tables ``t`` (bounds, multistart, crosscheck,
    long, sensitivity)."""
    bounds, ms, long_ap, sens = t["bounds"], t["multistart"], t["long"], t["sensitivity"]
    n, w = long_ap.n_slots.to_numpy(float), long_ap.wall_s.to_numpy(float)
    return {
        "bounds": md_table(pd.DataFrame({"T [s]": bounds.duration_s,
                                         "AO [Mbit/s]": bounds.isarac_sum_rate_bps.map(fmt_rate),
                                         "upper bound [Mbit/s]": bounds.upper_bound_bps.map(fmt_rate),
                                         "gap to bound": bounds.gap_to_bound_rel.map(lambda x: f"{x:.2e}")})),
        "starts": int(ms.starts.iloc[0]),
        "multistart": md_table(pd.DataFrame({
            "T [s]": ms.duration_s, "feasible starts": ms.feasible_starts, "min [Mbit/s]": ms.min_bps.map(fmt_rate),
            "max [Mbit/s]": ms.max_bps.map(fmt_rate), "spread": ms.spread_rel.map(lambda x: f"{x:.2e}"),
            "best start": ms.best_start,
            "best vs default start": ms.best_gain_over_default_rel.map(lambda x: f"{x:+.2e}")})),
        "crosscheck": md_table(t["crosscheck"][["n_slots", "ao_variant", "start", "ao_iterations", "slsqp_message",
                                                "ao_sum_rate_bps", "slsqp_sum_rate_bps", "slsqp_minus_ao_rel",
                                                "slsqp_worst_violation", "slsqp_violated"]]),
        "sensitivity": md_table(sens), "top": ", ".join(sens.head(2).parameter.tolist()),
        "slot_min_s": f"{long_ap.slot_s.min():g}", "exponent": f"{float(np.polyfit(np.log(n), np.log(w), 1)[0]):.2f}",
        "long": md_table(long_ap)}
