"""Does a scenario set's verdict rest on the AO's start? Every claim judged again from two other feasible starts.

Algorithm 1 is a local method: it climbs from the start heuristic's trajectory (:mod:`reproisar.solve.start`) to a
local optimum of (P1). The claim map found that restarting it from that heuristic's heading turned by 120° or 240°
(``AOOptions.start_heading_offset_deg``; :data:`reproisar.study.map_refine.START_OFFSETS_DEG`, the map's start
control) changes at least one verdict at most points where it was tried. This study asks the same of each scenario
set: the set's scenario and grids unchanged, every run of every claim's table solved from each other start, and
every claim judged on those tables. A claim whose verdict differs from the set's (the documented start, read from
the set's claims.csv) is one whose verdict is the AO's local optimum there, not a property of the scenario; one
whose verdict is the same from all three starts does not rest on the start, at these three. Nothing here writes
files.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import pandas as pd

from .claims import REGISTRY
from .map_refine import START_OFFSETS_DEG, at_start

#: the columns of a set's start-control table: one row per claim
COLUMNS = ("claim_id", "figure", "kind", "verdict", *(f"verdict_start_{int(o)}deg" for o in START_OFFSETS_DEG),
           "margin", *(f"margin_start_{int(o)}deg" for o in START_OFFSETS_DEG), "rests_on_start")


def start_control(cfg: Mapping[str, Any], claims: pd.DataFrame,
                  judge: Callable[[Mapping[str, Any]], pd.DataFrame],
                  progress: Callable[[str], None] | None = None) -> pd.DataFrame:
    """One row per claim of the set ``cfg``: its verdict and margin at the documented start (``claims``, the set's
    claims.csv) and from each start of :data:`START_OFFSETS_DEG`, and whether any of them differs
    (``rests_on_start``). ``judge(cfg)`` returns the claims table of a validated config
    (:func:`reproisar.study.judge.judge_scenario`'s first item)."""
    base = claims.set_index("claim_id")
    missing = [c for c in REGISTRY if c not in base.index]
    if missing:
        raise ValueError(f"start control: the set's claims table lacks {missing}; rebuild its verdicts")
    out = pd.DataFrame({"claim_id": list(REGISTRY), "figure": [r.figure for r in REGISTRY.values()],
                        "kind": [r.kind for r in REGISTRY.values()],
                        "verdict": [base.verdict[c] for c in REGISTRY], "margin": [base.margin[c] for c in REGISTRY]})
    moved = pd.Series(False, index=out.index)
    for off in START_OFFSETS_DEG:
        other = judge(at_start(cfg, off)).set_index("claim_id")
        out[f"verdict_start_{int(off)}deg"] = [other.verdict[c] for c in REGISTRY]
        out[f"margin_start_{int(off)}deg"] = [other.margin[c] for c in REGISTRY]
        moved |= out[f"verdict_start_{int(off)}deg"] != out.verdict
        if progress is not None:
            progress(f"start turned by {off:g} deg: {int((out[f'verdict_start_{int(off)}deg'] != out.verdict).sum())}"
                     f" of {len(out)} verdicts differ from the documented start's")
    out["rests_on_start"] = moved
    return out[list(COLUMNS)]
