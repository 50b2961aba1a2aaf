"""The verdict record shared by every check: :class:`Claim`, and how a check builds one."""

from __future__ import annotations

from dataclasses import dataclass

import pandas as pd

from ...core.status import NO_SOLUTION

REPRODUCED, NOT_REPRODUCED, NOT_TESTABLE = "reproduced", "not reproduced", "not testable"


@dataclass(frozen=True)
class Claim:
    claim_id: str
    figure: str
    claim: str
    evidence: str
    criterion: str
    verdict: str
    margin: float = float("nan")  # signed distance past the threshold (see _c); NaN when not testable
    quote: str = ""  # the sentence(s) of the paper it encodes, with their lines in the LaTeX source
    kind: str = ""  # structural | unreachable | discriminating | unclassified (reproisar.study.kinds)
    depends_on: str = ""  # the claim whose phenomenon this one explains (judged only where that one holds)
    reading: str = ""  # for an interpretive claim: the reading it takes, and what a failure means


def _c(cid, fig, text, evidence, criterion, ok, margin):
    """A judged claim; ``margin`` is how far past its threshold it is (> 0 reproduced, < 0 not), in units of the
    threshold's own scale, so that a search over assumptions has a slope (it never decides the verdict)."""
    return Claim(cid, fig, text, evidence, criterion, REPRODUCED if ok else NOT_REPRODUCED, float(margin))


def _nt(cid, fig, text, criterion, reason):
    return Claim(cid, fig, text, f"not testable: {reason}", criterion, NOT_TESTABLE)


def _feasible(df: pd.DataFrame, col: str = "isarac_status") -> pd.DataFrame:
    return df[~df[col].isin(NO_SOLUTION)]
