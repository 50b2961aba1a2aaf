"""Each claim of Section IV (and the Conclusion), judged on the pipeline's tables by a written-down criterion.

Each claim is registered once, in the module of its figure (:func:`reproisar.study.claims.base.claim`): its
quote, criterion, kind and demonstrations live in that registration, and :data:`REGISTRY` is what everything
else reads. Every check returns a :class:`Claim` with the numbers it was judged on and a verdict:
``reproduced``, ``not reproduced`` or ``not testable`` (with the reason). A claim that does not reproduce is a
finding, not an error; nothing here raises because of a verdict. The thresholds live in
:mod:`reproisar.study.criteria` (the strength words), the kinds in :mod:`reproisar.study.kinds`. Each check is
tested on synthetic tables for both verdicts (tests/test_claims.py).
"""

from __future__ import annotations

from dataclasses import asdict, replace
from typing import Mapping

import pandas as pd

from . import fig3_4, fig5_6, fig7_8, fig9  # noqa: F401  (each registers its claims)
from .base import NOT_REPRODUCED, NOT_TESTABLE, REGISTRY, REPRODUCED, Claim, Registration

__all__ = ["CLAIM_TABLES", "Claim", "DEPENDS_ON", "NOT_REPRODUCED", "NOT_TESTABLE", "REGISTRY", "REPRODUCED",
           "Registration", "evaluate", "judge", "judged_together", "verdict_columns"]

#: the tables some claim is judged on, in the order of the claims
CLAIM_TABLES = tuple(dict.fromkeys(r.table for r in REGISTRY.values()))

#: explanatory claim -> the claim stating the phenomenon it explains (each registration's ``depends_on``). An
#: explanation ("this saturation effect is attributed to C9") is judged only where its phenomenon is reproduced;
#: elsewhere it is ``not testable`` and counts in neither direction.
DEPENDS_ON: dict[str, str] = {c: r.depends_on for c, r in REGISTRY.items() if r.depends_on}


def __getattr__(name: str):
    """A registered check by its claim id (``claims.<claim id>(table)``)."""
    if name in REGISTRY:
        return REGISTRY[name].check
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def judged_together(claim_ids) -> list[str]:
    """``claim_ids`` with the phenomena their explanations depend on (:data:`DEPENDS_ON`), in registry order."""
    want = set(claim_ids) | {DEPENDS_ON[c] for c in claim_ids if c in DEPENDS_ON}
    return [c for c in REGISTRY if c in want]


def _with_dependency(claim: Claim, phenomenon: Claim) -> Claim:
    """An explanatory ``claim`` as judged: itself where its ``phenomenon`` is reproduced, else not testable (its
    own test's evidence kept beside the reason)."""
    if phenomenon.verdict == REPRODUCED or claim.verdict == NOT_TESTABLE:
        return claim
    return replace(claim, verdict=NOT_TESTABLE, margin=float("nan"),
                   evidence=f"not testable: the phenomenon it explains is {phenomenon.verdict} here "
                            f"(its own test: {claim.verdict}; {claim.evidence})")


def judge(tables: Mapping[str, pd.DataFrame], claim_ids=None) -> dict[str, Claim]:
    """The claims ``claim_ids`` (default: all) judged on ``tables`` (name → DataFrame), each explanation only where
    its phenomenon holds; a missing table makes its claims not testable."""
    ids = list(REGISTRY) if claim_ids is None else list(claim_ids)
    out: dict[str, Claim] = {}
    for cid in judged_together(ids):
        r = REGISTRY[cid]
        if r.table in tables:
            out[cid] = r.check(tables[r.table])
        else:
            out[cid] = Claim(cid, r.figure, r.claim, f"not testable: table {r.table} missing", r.criterion,
                             NOT_TESTABLE, quote=r.quote, kind=r.kind, depends_on=r.depends_on)
    for cid, phenomenon in DEPENDS_ON.items():
        if cid in out:
            out[cid] = _with_dependency(out[cid], out[phenomenon])
    return {c: out[c] for c in ids}


def evaluate(tables: Mapping[str, pd.DataFrame]) -> pd.DataFrame:
    """Every claim on the given tables (name → DataFrame), one row each with its quote, kind and the claim it
    depends on (:func:`judge`)."""
    return pd.DataFrame([asdict(c) for c in judge(tables).values()])


def verdict_columns(claims: pd.DataFrame | None) -> dict[str, object]:
    """``verdict_<claim>`` and ``margin_<claim>`` of every claim of :func:`evaluate`'s ``claims``, for one row
    of a table of candidates or points; ``None`` (the runs could not be solved) gives 'error' and no margin."""
    if claims is None:
        claims = pd.DataFrame({"claim_id": list(REGISTRY), "verdict": "error", "margin": float("nan")})
    out: dict[str, object] = {}
    for c in claims.itertuples():
        out[f"verdict_{c.claim_id}"] = c.verdict
        out[f"margin_{c.claim_id}"] = float(c.margin)
    return out
