"""What a claim a scenario set does not reproduce would need, along the one quantity that decides the
link-budget claims: the user SNR at P_max, moved by the loss beyond free space.

With the Table II gains and a free-space link the user SNR at P_max is high; Figs. 5 and 7 look like a weak
link (see docs/calibration.md). This study walks the set's ``extra_loss_db`` upwards from its own value in
fixed steps (the config's ``continuation`` section) and solves the claims' tables at each point;
:mod:`reproisar.study.continuation_claims` judges them and gives, for each claim the set does not
reproduce, the first loss at which it holds: the smallest departure along this line,
with its physical reading (the user SNR at P_max there, and how far beyond the ITU-R attenuation budget of
:mod:`reproisar.core.atmosphere` it lies). Points beyond the budget are outside physics by construction: each
is built with ``allow_unphysical`` and says so (``beyond_budget_db`` > 0); they answer "what would it take",
and no scenario set uses them. The walk moves one knob; the same user SNR is reached inside the box through the
user's noise figure, antenna gain, the bandwidth, P_max and the orbit radius, so each point also carries the
range of the user SNR the box reaches for the set (:func:`box_user_snr_range_db`, its corners named) and the
set's user SNR in the paper's free-space model (extra loss 0). Nothing here writes files.
"""

from __future__ import annotations

import math
import time
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ..core.errors import one_line
from .config import base_scenario, validate_config, without_sensitivity
from .solving import solve_tables


def losses_db(cfg: Mapping[str, Any]) -> list[float]:
    """The extra losses of the walk [dB]: the set's own, then ``step_db`` more each, up to ``max_db``."""
    c = cfg.get("continuation") or {}
    if not {"step_db", "max_db"} <= set(c):
        raise ValueError("continuation: the config needs continuation.step_db and continuation.max_db [dB]")
    start, step, top = float(base_scenario(cfg).extra_loss_db), float(c["step_db"]), float(c["max_db"])
    n = max(0, int(math.floor((top - start) / step + 1e-9)))
    return [start + k * step for k in range(n + 1)]


def user_snr_at_pmax_db(scn) -> float:
    """The communication-only user's SNR at P_max from the first HAPs position [dB]: the one number the link
    parameters collapse into, G_t G_r^c ρ0 10^(−L/10) P_max / (k T0 B F_u (H² + r²))."""
    from ..core import model

    d2 = float(((model.haps_orbit(scn)[0] - model.comm_user(scn)) ** 2).sum())
    return float(10 * np.log10(scn.comm_gain_constant * scn.p_max_w / d2))


#: the box's parameters that move the user SNR at P_max (the rest of the set held)
LINK_DIMENSIONS = ("extra_loss_db", "user_noise_figure_db", "user_rx_gain_dbi", "signal_bandwidth_hz", "p_max_w",
                   "haps_radius_m")


def box_user_snr_range_db(cfg: Mapping[str, Any]) -> dict[str, Any]:
    """The lowest and highest user SNR at P_max the box reaches from the set ``cfg`` [dB]: every corner of the
    box's ranges (the config's ``calibration.parameters``) in :data:`LINK_DIMENSIONS`, the set's other values
    held, each a scenario ``Scenario`` accepts without ``allow_unphysical``; with the corner of each extreme."""
    import itertools

    box = cfg["calibration"]["parameters"]
    dims = [d for d in LINK_DIMENSIONS if d in box]
    base, found = base_scenario(cfg), []
    for corner in itertools.product(*[[float(x) for x in box[d]["range"]] for d in dims]):
        o = dict(zip(dims, corner))
        found.append((user_snr_at_pmax_db(base.replace(**o)), o))  # Scenario's checks refuse a corner outside
    lo, hi = min(found, key=lambda x: x[0]), max(found, key=lambda x: x[0])
    name = ", ".join
    return {"box_min_user_snr_db": lo[0], "box_weakest_corner": name(f"{k}={v:g}" for k, v in lo[1].items()),
            "box_max_user_snr_db": hi[0], "box_strongest_corner": name(f"{k}={v:g}" for k, v in hi[1].items()),
            "free_space_user_snr_db": user_snr_at_pmax_db(base_scenario(point_config(cfg, 0.0)))}


def point_config(cfg: Mapping[str, Any], loss_db: float) -> dict[str, Any]:
    """``cfg`` with the extra loss ``loss_db`` (validated; ``allow_unphysical`` beyond the budget; without the
    sensitivity study, which the claims do not need)."""
    budget = float(base_scenario(cfg).attenuation_budget_db)
    scenario = {**cfg["scenario"], "extra_loss_db": float(loss_db)}
    if loss_db > budget:
        scenario["allow_unphysical"] = True
    return validate_config({**without_sensitivity(cfg), "scenario": scenario}, "continuation")


def solve_point(cfg: Mapping[str, Any], step: int, table_names) -> tuple[dict[str, Any],
                                                                         dict[str, pd.DataFrame] | None]:
    """The tables ``table_names`` (the claims': ``CLAIM_TABLES``, passed in so that solving does not depend on
    the criteria) at point ``step`` of :func:`losses_db`, and the point (its loss, how far beyond the budget,
    the user SNR at P_max, the error if its runs could not be solved: then no tables). Judging is
    :mod:`reproisar.study.continuation_claims`."""

    loss = losses_db(cfg)[step]
    pc = point_config(cfg, loss)
    scn = base_scenario(pc)
    point: dict[str, Any] = {"step": step, "extra_loss_db": loss,
                             "beyond_budget_db": max(0.0, loss - float(scn.attenuation_budget_db)),
                             "user_snr_at_pmax_db": user_snr_at_pmax_db(scn), **box_user_snr_range_db(cfg),
                             "error": ""}
    t = time.perf_counter()
    try:
        tables = solve_tables(pc, table_names)
    except Exception as exc:  # noqa: BLE001 - a point that cannot be solved is reported, with the reason
        tables = None
        point["error"] = one_line(exc)
    point["wall_s"] = time.perf_counter() - t
    return point, tables
