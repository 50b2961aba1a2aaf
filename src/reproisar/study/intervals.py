"""Confidence intervals of a share, for every study that counts successes among draws or neighbours (the
positioning-error study's failing draws, the claim map's neighbourhoods)."""

from __future__ import annotations

import math
from statistics import NormalDist

#: the two-sided confidence of the intervals the reports give [1]
CONFIDENCE = 0.95


def wilson_interval(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float]:
    """The Wilson score interval of a share k / n at a two-sided ``confidence``.

    Parameters
    ----------
    k : int
        Successes, 0 ≤ k ≤ n [1].
    n : int
        Trials, n ≥ 1 [1].
    confidence : float, optional
        The two-sided confidence, in (0, 1) [1].

    Returns
    -------
    tuple of float
        (low, high) of the share [1].
    """
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (0.0 if k == 0 else max(0.0, centre - half)), (1.0 if k == n else min(1.0, centre + half))
