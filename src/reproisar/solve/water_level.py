"""The water level of capped water-filling (Prop. 1) without cancellation, for any a_n in the documented ranges.

P_n = [μ − 1/a_n]_{L_n}^{P_max} depends on μ − 1/a_n only, so the level may be found in any frame 1/a_n − c;
:func:`anchored_level` picks the frame of a slot at the water line. Used by
:func:`reproisar.solve.power.capped_water_filling`.
"""

from __future__ import annotations

import numpy as np

from ..core.docstrings import fill

#: the entries of the water level's problem its solvers share (:mod:`reproisar.core.docstrings`)
_FLOORS = """\
lower : (N,) array
    Sensing floors L̃_n [W].
p_max : float
    Peak power P_max [W].
target : float
    Σ P_n, E^s/δ [W].
"""
_DOC = {"floors": _FLOORS, "level": "inv : (N,) array\n    1/a_n in any frame [W].\n" + _FLOORS}


@fill(_DOC)
def anchored_level(a, inv, lower, p_max, target):
    """The water level in the frame of a slot r at the water line: (r, d, μ') with d_n = 1/a_n − 1/a_r.

    P_n depends on μ − 1/a_n only, so any frame 1/a_n − c gives the same powers. With 1/a_n ≫ P_n (a weak
    link) and 1/a_n of many magnitudes, μ − 1/a_n and prefix sums over the breakpoints cancel
    catastrophically. Here (1) the breakpoint bracketing the level is found by bisection over the sorted
    breakpoints, S at each evaluated slot by slot in the frame of the breakpoint's own slot (O(N log N));
    (2) r is that breakpoint's slot, so the level lies within P_max of 1/a_r; (3) in r's frame, d_n =
    (a_r − a_n)/(a_n a_r) is formed without the large terms, every slot with d_n > W (W = 2 P_max + max L plus
    the round-off of step 1) sits on its floor, every slot with d_n < −W at P_max, and the rest, all of one
    magnitude, are solved by the breakpoint search. None when a check of that split fails.

    Parameters
    ----------
    a : (N,) array
        Gain per watt a_n > 0 [1/W].
    inv : (N,) array
        1/a_n [W].
    %(floors)s

    Returns
    -------
    tuple
        (r, d, μ'): the anchor slot [1], d_n = 1/a_n − 1/a_r [W] and the level in r's frame [W].
    """
    n = a.size
    owner = np.concatenate([np.arange(n), np.arange(n)])
    offset = np.concatenate([lower, np.full(n, p_max)])  # breakpoint = 1/a_owner + offset
    order = np.argsort(np.concatenate([lower + inv, p_max + inv]), kind="stable")
    cand, owner, offset = np.concatenate([lower + inv, p_max + inv])[order], owner[order], offset[order]

    def frame(r):
        return ((a[r] - a) / a) / a[r]  # 1/a_n − 1/a_r without forming 1/a_n: exact where a_n is close to a_r

    def s_at(k):  # S at breakpoint k, in the frame of its slot: Σ [offset_k − (1/a_n − 1/a_r)]
        return float(np.sum(np.clip(offset[k] - frame(owner[k]), lower, p_max)))

    k = 0
    if s_at(0) < target:  # the largest breakpoint index k with S(cand_k) < target
        lo_k, hi_k = 0, cand.size - 1
        while hi_k - lo_k > 1:
            mid = (lo_k + hi_k) // 2
            if s_at(mid) < target:
                lo_k = mid
            else:
                hi_k = mid
        k = lo_k
    eps = 8.0 * n * float(np.spacing(float(np.max(np.abs(cand[max(k - 1, 0):k + 2]))) + p_max))
    return solve_in_frame(a, int(owner[k]), lower, p_max, target, eps)


@fill(_DOC)
def solve_in_frame(a, r, lower, p_max, target, eps):
    """(r, d, μ') solved in slot r's frame d_n = 1/a_n − 1/a_r (see :func:`anchored_level`), or None when the
    split into floor, cap and near slots does not hold up (r is not at the water line). ``eps`` bounds how far
    the level may be from r's band beyond 2 P_max.

    Parameters
    ----------
    a : (N,) array
        Gain per watt a_n > 0 [1/W].
    r : int
        The anchor slot [1].
    %(floors)s
    eps : float
        How far the level may lie from r's band beyond 2 P_max [W].

    Returns
    -------
    tuple or None
        (r, d, μ') as :func:`anchored_level` [1, W, W], or None.
    """
    d = ((a[r] - a) / a) / a[r]  # 1/a_n − 1/a_r without forming 1/a_n: exact where a_n is close to a_r
    w = 2.0 * p_max + float(np.max(lower)) + 4.0 * eps
    at_floor, at_cap = d > w, d < -w
    near = ~(at_floor | at_cap)
    t = target - float(lower[at_floor].sum()) - p_max * int(at_cap.sum())
    if not near.any() or not float(lower[near].sum()) <= t <= p_max * int(near.sum()):
        return None
    mu_r = water_level(d[near], lower[near], p_max, t)
    if np.any(mu_r - d[at_floor] > lower[at_floor]) or np.any(mu_r - d[at_cap] < p_max):
        return None
    return r, d, mu_r


@fill(_DOC)
def water_level(inv, lower, p_max, target) -> float:
    """The water level μ with Σ_n [μ − inv_n]_{L_n}^{P_max} = target, by the breakpoint search (see
    :func:`capped_water_filling`), in the frame of ``inv`` (any shift of 1/a_n).

    Parameters
    ----------
    %(level)s

    Returns
    -------
    float
        μ [W].
    """
    lo = np.sort(lower + inv)  # breakpoints where a slot leaves its floor (slope +1)
    hi = np.sort(inv + p_max)  # breakpoints where a slot reaches P_max (slope -1)
    n = lo.size
    c_lo = np.empty(n + 1)
    c_lo[0] = 0.0
    np.cumsum(lo, out=c_lo[1:])
    c_hi = np.empty(n + 1)
    c_hi[0] = 0.0
    np.cumsum(hi, out=c_hi[1:])
    base = float(lower.sum())  # S(μ) for μ below every breakpoint
    cand = np.concatenate([lo, hi])
    i = np.searchsorted(lo, cand, side="right")
    j = np.searchsorted(hi, cand, side="right")
    s_cand = base + (i - j) * cand - c_lo[i] + c_hi[j]  # S at every breakpoint
    below = s_cand < target
    if not below.any():  # target = Σ L_n: every slot sits on its floor
        return float(lo[0])
    k = int(np.argmax(np.where(below, cand, -np.inf)))
    mu0, slope = float(cand[k]), int(i[k] - j[k])
    if slope > 0:
        return mu0 + (target - float(s_cand[k])) / slope
    return bisect_level(inv, lower, p_max, target)  # round-off in the prefix sums put a flat piece below the target


@fill(_DOC)
def bisect_level(inv, lower, p_max, target, rtol=0.0, max_iter=200) -> float:
    """The water level by bisection on S(μ) = Σ_n [μ − inv_n]_{L_n}^{P_max} = target (the paper's footnote to
    Prop. 1), in the frame of ``inv``; stops after ``max_iter`` halvings or at a relative width ``rtol``.

    Parameters
    ----------
    %(level)s
    rtol : float, optional
        Relative width at which it stops [1].
    max_iter : int, optional
        Most halvings [1].

    Returns
    -------
    float
        μ [W].
    """
    lo_mu, hi_mu = float(np.min(lower + inv)), float(np.max(p_max + inv))
    for _ in range(max_iter):
        mid = 0.5 * (lo_mu + hi_mu)
        if float(np.sum(np.clip(mid - inv, lower, p_max))) < target:
            lo_mu = mid
        else:
            hi_mu = mid
        if hi_mu - lo_mu <= rtol * hi_mu:
            break
    return 0.5 * (lo_mu + hi_mu)
