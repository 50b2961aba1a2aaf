"""The REPRODUCTION.md section of the continuation along the user SNR (:mod:`reproisar.study.continuation`),
every number from each set's ``continuation.csv``."""

from __future__ import annotations

import pandas as pd

from ..study.continuation_claims import needs
from .markdown import md_table


def continuation_markdown(by_set: dict[str, pd.DataFrame]) -> list[str]:
    """For each set and each claim it does not reproduce: the first extra loss on the walk at which the claim
    holds, with the user SNR at P_max there and how far beyond the attenuation budget that is."""
    out = ["## What each claim not reproduced would need along the user SNR", "",
           "Each set's loss beyond free space (`extra_loss_db`) walked upwards from its own value "
           "(`results/<set>/continuation.csv`, config `continuation`; `reproisar.study.continuation`), every claim "
           "judged at each point. Along this line the user SNR at P_max falls by the loss; the first point at "
           "which a claim holds is the smallest departure along it, at the walk's resolution. A point beyond the "
           "ITU-R attenuation budget (`reproisar.core.atmosphere`) is outside physics: what the claim would take, "
           "not an assumption of any set. The walk moves one knob: the box reaches the same user SNR through the "
           "user's noise figure, antenna gain, the bandwidth, P_max and the orbit radius, so each claim's need is "
           "read against the lowest user SNR the box reaches from the set (its corner named) and the set's user "
           "SNR in the paper's free-space model (extra loss 0). The walk's step is its resolution. A claim that "
           "holds nowhere on the walk needs something other than a weaker link (or more than the walk's largest "
           "loss).", ""]
    for s, walk in by_set.items():
        if walk is None or walk.empty:
            continue
        need = needs(walk)
        step = float(walk.extra_loss_db.diff().median()) if len(walk) > 1 else 0.0
        outside = walk[walk.beyond_budget_db > 0]
        budget = (f"the points above {float(outside.extra_loss_db.iloc[0] - outside.beyond_budget_db.iloc[0]):.1f} dB "
                  "(the attenuation budget) are outside physics" if len(outside) else "every point is inside the "
                  "attenuation budget")
        out += [f"### {s}", "",
                f"{len(walk)} points, extra loss {walk.extra_loss_db.min():.1f}..{walk.extra_loss_db.max():.1f} dB in "
                f"{step:g} dB steps; user SNR at P_max {walk.user_snr_at_pmax_db.max():.1f} → "
                f"{walk.user_snr_at_pmax_db.min():.1f} dB; {budget}.", ""]
        errors = walk[walk.error.fillna("") != ""]
        if len(errors):
            out += [f"{len(errors)} points could not be judged: " + "; ".join(
                f"{r.extra_loss_db:g} dB: {r.error}" for r in errors.itertuples()), ""]
        if need.empty:
            out += ["Every claim holds at the set itself.", ""]
            continue
        rows = []
        for r in need.itertuples():
            if pd.isna(r.first_extra_loss_db):
                first = "nowhere on the walk"
                reading = "-"
            else:
                first = f"{r.first_extra_loss_db:.1f} dB (holds at {r.holds_at_points} of {r.points} points)"
                box = getattr(r, "box_min_user_snr_db", None)
                reading = (f"needs a user SNR at P_max ≤ {r.user_snr_at_pmax_db:.1f} dB (set: {r.set_user_snr_db:.1f} "
                           "dB" + ("" if pd.isna(getattr(r, "free_space_user_snr_db", None)) else
                                   f", {r.free_space_user_snr_db:.1f} dB in free space") + ")"
                           + ("" if box is None or pd.isna(box) else
                              f"; the box reaches {box:.1f} dB ({r.box_weakest_corner}), so it is "
                              + ("inside the box" if box <= r.user_snr_at_pmax_db else "beyond the box")))
            rows.append({"claim": r.claim_id, "at the set": r.verdict_at_set, "first extra loss where it holds": first,
                         "physical reading": reading})
        out += [md_table(pd.DataFrame(rows)), ""]
    return out
