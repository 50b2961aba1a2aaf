"""The checks every study's settings share (``fading:``, ``motion_errors:``, ``rain:`` in config/config.yaml): one
line naming the key, the value and the allowed range, so that a bad config stops before any job runs."""

from __future__ import annotations

import math
from typing import Any, Iterable, Mapping


def is_real(v) -> bool:
    """Whether ``v`` is a finite int or float (a bool is neither)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_keys(values: Mapping[str, Any], keys: Iterable[str], origin: str) -> None:
    """Raise ValueError naming the keys of ``values`` that are not in ``keys`` (the ones the section knows)."""
    keys = tuple(keys)
    unknown = sorted(set(values) - set(keys))
    if unknown:
        raise ValueError(f"{origin}: unknown key(s) {unknown}; expected some of {', '.join(keys)}")


def check_seed(seed, origin: str) -> int:
    """``seed`` if it is an integer in [0, 2**63) (what numpy's generators take), else ValueError naming it."""
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise ValueError(f"{origin}.seed = {seed!r}: must be an integer in [0, 2**63)")
    return seed
