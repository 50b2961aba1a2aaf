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

from . import fig3_4, fig5_6, fig7_8, fig9, future_work  # noqa: F401  (each registers its claims)
from .base import FUTURE_WORK, NOT_REPRODUCED, NOT_TESTABLE, REGISTRY, REPRODUCED, Claim, Registration

__all__ = ["CLAIM_TABLES", "Claim", "DEPENDS_ON", "FUTURE_WORK", "FUTURE_WORK_TABLES", "NOT_REPRODUCED",
           "NOT_TESTABLE", "REGISTRY", "REPRODUCED", "Registration", "evaluate", "evaluate_future_work", "judge",
           "judged_together", "verdict_columns"]

#: the tables some claim is judged on, in the order of the claims
CLAIM_TABLES = tuple(dict.fromkeys(r.table for r in REGISTRY.values()))
#: the studies' tables some future-work claim is judged on (results/<set>/<table>.csv), in the order of the claims
FUTURE_WORK_TABLES = tuple(dict.fromkeys(r.table for r in FUTURE_WORK.values()))

#: explanatory claim -> the claim stating the phenomenon it explains (each registration's ``depends_on``). An
#: explanation ("this saturation effect is attributed to C9") is judged only where its phenomenon is reproduced;
#: elsewhere it is ``not testable`` and counts in neither direction.
DEPENDS_ON: dict[str, str] = {c: r.depends_on for c, r in REGISTRY.items() if r.depends_on}


def __getattr__(name: str):
    """A registered check by its claim id (``claims.<claim id>(table)``)."""
    if name in REGISTRY:
        return REGISTRY[name].check
    if name in FUTURE_WORK:
        return FUTURE_WORK[name].check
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
            out[cid] = _not_testable(r, f"table {r.table} missing")
    for cid, phenomenon in DEPENDS_ON.items():
        if cid in out:
            out[cid] = _with_dependency(out[cid], out[phenomenon])
    return {c: out[c] for c in ids}


def _not_testable(r: Registration, reason: str) -> Claim:
    return Claim(r.claim_id, r.figure, r.claim, f"not testable: {reason}", r.criterion, NOT_TESTABLE, quote=r.quote,
                 kind=r.kind, depends_on=r.depends_on)


def evaluate_future_work(tables: Mapping[str, pd.DataFrame], claim_ids=None) -> pd.DataFrame:
    """The future-work claims ``claim_ids`` (default: all of :data:`FUTURE_WORK`) on one set's study tables (name →
    DataFrame, :data:`FUTURE_WORK_TABLES`), one row each as :func:`evaluate` gives; a missing table makes its
    claims not testable."""
    ids = list(FUTURE_WORK) if claim_ids is None else list(claim_ids)
    unknown = [c for c in ids if c not in FUTURE_WORK]
    if unknown:
        raise ValueError(f"future-work claims: unknown id(s) {unknown}; expected some of {list(FUTURE_WORK)}")
    rows = [FUTURE_WORK[c].check(tables[FUTURE_WORK[c].table]) if FUTURE_WORK[c].table in tables
            else _not_testable(FUTURE_WORK[c], f"table {FUTURE_WORK[c].table} missing") for c in ids]
    return pd.DataFrame([asdict(c) for c in rows], columns=list(Claim.__dataclass_fields__))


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
