"""The future-work claims as the report shows them (the page ``future_work`` and CHANNEL.md): per claim its
quote, criterion and kind from the registry (:data:`reproisar.study.claims.FUTURE_WORK`), and per set its verdict,
margin and evidence from the sets' judged tables (``results/<set>/future_work*.csv``)."""

from __future__ import annotations

from typing import Any, Sequence

import pandas as pd

from ..study.claims import FUTURE_WORK
from .markdown import md_table


def claim_sections(judged: Sequence[pd.DataFrame]) -> list[dict[str, Any]]:
    """One section per claim the tables ``judged`` (one per set, a ``scenario_set`` column) hold, in the registry's
    order: its id, claim, quote, criterion, kind and reason, a reading where it takes one, and a table of the
    sets' verdicts."""
    df = pd.concat(list(judged), ignore_index=True) if judged else pd.DataFrame(columns=["claim_id"])
    out = []
    for cid in (c for c in FUTURE_WORK if c in set(df.claim_id)):
        r = FUTURE_WORK[cid]
        rows = df[df.claim_id == cid]
        table = pd.DataFrame({"set": [f"`{s}`" for s in rows.scenario_set], "verdict": rows.verdict.tolist(),
                              "margin": ["—" if pd.isna(m) else f"{m:+.3g}" for m in rows.margin],
                              "evidence": rows.evidence.tolist()})
        demos = (f"holds in the `{r.demonstrations[0]}` set's design, fails in the `{r.demonstrations[1]}` set's"
                 if r.demonstrations else "")
        out.append({"id": cid, "figure": r.figure, "claim": r.claim, "quote": r.quote, "criterion": r.criterion,
                    "kind": r.kind, "reason": r.reason, "demonstrations": demos,
                    "reading": r.reading[0] if r.reading else "", "failure": r.reading[1] if r.reading else "",
                    "verdicts": md_table(table)})
    return out
