"""The claim registry: each claim of the paper is registered once, by :func:`claim` on its check.

A registration holds everything about one claim: its id (the check's name), figure, the table it is judged
on, what it says and the criterion that encodes it, the sentence(s) of the paper with their lines, its kind
with the derivation or what decides it, the demonstration scenarios of a discriminating claim, the
coordinate that decides it, the phenomenon an explanation depends on, an interpretive reading and the audits
that changed its criterion. Everything else (claims.csv, the kinds, the quote test, the demonstrations, the
report, the maps) reads :data:`REGISTRY`.

A check returns an :class:`Outcome` (:func:`judged` or :func:`untestable`); the registered function wraps it
into the :class:`Claim` record with the registration's fields.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Callable

import pandas as pd

from ...core.status import NO_SOLUTION
from ..kinds import DISCRIMINATING, KIND_NAMES, STRUCTURAL, UNCLASSIFIED, UNREACHABLE

REPRODUCED, NOT_REPRODUCED, NOT_TESTABLE = "reproduced", "not reproduced", "not testable"
#: what a claim is about (reproisar.study.start_ensemble): the optimum of (P1), or Algorithm 1's path to it
ABOUT = ("optimum", "path")


@dataclass(frozen=True)
class Claim:
    """One claim as judged on one set of tables (a row of claims.csv)."""

    claim_id: str
    figure: str
    claim: str
    evidence: str
    criterion: str
    verdict: str
    margin: float = float("nan")  # signed distance past the threshold (see judged); NaN when not testable
    quote: str = ""  # the sentence(s) of the paper it encodes, with their lines in the LaTeX source
    kind: str = ""  # structural | unreachable | discriminating | unclassified (reproisar.study.kinds)
    depends_on: str = ""  # the claim whose phenomenon this one explains (judged only where that one holds)
    reading: str = ""  # for an interpretive claim: the reading it takes, and what a failure means
    #: what the optimizer resolves, in the margin's units, where the criterion compares objectives (a margin
    #: within it decides nothing: reproisar.study.start_ensemble); NaN where the criterion reads no objective
    resolution: float = float("nan")


@dataclass(frozen=True)
class Outcome:
    """What a check found: its evidence, whether the criterion holds (``None``: not testable) and the margin."""

    evidence: str
    ok: bool | None
    margin: float = float("nan")
    resolution: float = float("nan")


def judged(evidence: str, ok, margin, resolution: float = float("nan")) -> Outcome:
    """A judged outcome; ``margin`` is how far past its threshold the claim is (> 0 reproduced, < 0 not), in units
    of the threshold's own scale, so that a map over assumptions has a slope (it never decides the verdict).
    ``resolution``: for a criterion that compares objectives, what the optimizer resolves in the margin's units
    (the larger of ξ and the certified gap of the runs compared); a margin within it is no evidence either way."""
    return Outcome(evidence, bool(ok), float(margin), float(resolution))


def untestable(reason: str) -> Outcome:
    """The tables do not allow judging the claim (``reason`` says why)."""
    return Outcome(f"not testable: {reason}", None)


@dataclass(frozen=True)
class Registration:
    """Everything about one claim, written once (:func:`claim`)."""

    claim_id: str
    figure: str
    table: str
    claim: str
    criterion: str
    quotes: tuple[tuple[int, str], ...]  # (line in the LaTeX source, verbatim sentence)
    kind: str
    reason: str  # the derivation (structural, unreachable), what decides it (discriminating), or why neither
    check: Callable[..., Claim]
    demonstrations: tuple[str, str] | None = None  # (scenario where it holds, where it fails): discriminating
    decided_by: tuple[str, int] | None = None  # (effective coordinate, the direction it needs: -1 lower, +1 higher)
    depends_on: str = ""  # the claim whose phenomenon this explanation explains
    reading: tuple[str, str] | None = None  # (the reading the criterion takes, what a failure means)
    changes: tuple[tuple[int, str, str, str], ...] = ()  # (audit, before, after, the sentence that motivated it)
    #: 'optimum' (rates, powers, binding constraints, features of the optimized trajectory: judged on the best
    #: solution over the start ensemble and from every start) or 'path' (Algorithm 1's iterations: judged from
    #: every start against ``path_share``), reproisar.study.start_ensemble
    about: str = "optimum"
    #: a path claim holds (fails) when reproduced (not reproduced) from at least this share of the starts
    path_share: float = 1.0

    @property
    def quote(self) -> str:
        """The quote(s) as one line: ``l. 1105: "..."; l. 1106: "..."``."""
        return "; ".join(f'l. {line}: "{q}"' for line, q in self.quotes)


#: claim id -> its registration, in the order the claims are reported: the claims of Section IV and the Conclusion,
#: judged on the runs' tables (the map, the start ensemble and the demonstrations judge these)
REGISTRY: dict[str, Registration] = {}
#: claim id -> its registration: the sentences in which the paper names what it leaves to future work (positioning
#: errors, fading, rain, a robust design), judged per scenario set on the tables of the studies that measure them
#: (reproisar.study.claims.future_work); a discriminating one names two scenario sets' designs as its demonstrations
FUTURE_WORK: dict[str, Registration] = {}


def claim(figure: str, table: str, *, claim: str, criterion: str, quotes, kind: str, reason: str,
          demonstrations=None, decided_by=None, depends_on=None, reading=None, changes=(), about="optimum",
          path_share=1.0, registry=None):
    """Register the decorated check as a claim; its name is the claim id.

    The decorated function takes the table (and optional keywords) and returns an :class:`Outcome`; the
    registered function returns the :class:`Claim`. ``depends_on`` is the registered check of the phenomenon
    this claim explains (registered before it). Raises ``ValueError`` at import for an inconsistent
    registration: an unknown kind, a discriminating claim without its two demonstrations, a kind without its
    reason, no quote, an id registered twice (in either registry). ``registry`` is where it goes: :data:`REGISTRY`
    (the default) or :data:`FUTURE_WORK`.
    """
    target = REGISTRY if registry is None else registry
    if target is not REGISTRY and target is not FUTURE_WORK:
        raise ValueError("claim: registry must be REGISTRY or FUTURE_WORK")

    def register(fn: Callable[..., Outcome]) -> Callable[..., Claim]:
        cid = fn.__name__
        dep = getattr(depends_on, "claim_id", depends_on) or ""
        problems = [p for p, bad in (
            (f"kind {kind!r} not one of {KIND_NAMES}", kind not in KIND_NAMES),
            ("a discriminating claim needs (holds, fails) demonstrations",
             (kind == DISCRIMINATING) != (demonstrations is not None and len(demonstrations) == 2)),
            ("no reason (derivation, what decides it, or why unclassified)", not reason.strip()),
            ("no quote", not quotes),
            ("registered twice", cid in REGISTRY or cid in FUTURE_WORK),
            (f"depends on {dep!r}, which is not registered before it", bool(dep) and dep not in target),
            ("unclassified without 'no derivation' in its reason", kind == UNCLASSIFIED and "no derivation"
             not in reason),
            (f"about {about!r} not 'optimum' or 'path'", about not in ABOUT),
            (f"path_share {path_share!r} not in (0.5, 1]", not (isinstance(path_share, (int, float))
                                                               and 0.5 < path_share <= 1)),
        ) if bad]
        if problems:
            raise ValueError(f"claim {cid}: " + "; ".join(problems))

        @functools.wraps(fn)
        def check(t: pd.DataFrame, **kw) -> Claim:
            out = fn(t, **kw)
            verdict = NOT_TESTABLE if out.ok is None else REPRODUCED if out.ok else NOT_REPRODUCED
            return Claim(cid, figure, claim, out.evidence, criterion, verdict,
                         float("nan") if out.ok is None else out.margin, reg.quote, kind, dep,
                         "; a failure means: ".join(reading) if reading else "",
                         float("nan") if out.ok is None else out.resolution)

        reg = Registration(cid, figure, table, claim, criterion, tuple(quotes), kind, reason, check,
                           tuple(demonstrations) if demonstrations else None,
                           tuple(decided_by) if decided_by else None, dep,
                           tuple(reading) if reading else None, tuple(changes), about, float(path_share))
        check.claim_id = cid
        target[cid] = reg
        return check
    return register


def _feasible(df: pd.DataFrame, col: str = "isarac_status") -> pd.DataFrame:
    return df[~df[col].isin(NO_SOLUTION)]


__all__ = ["Claim", "DISCRIMINATING", "FUTURE_WORK", "NOT_REPRODUCED", "NOT_TESTABLE", "Outcome", "REGISTRY",
           "REPRODUCED",
           "Registration", "STRUCTURAL", "UNCLASSIFIED", "UNREACHABLE", "claim", "judged", "untestable"]
