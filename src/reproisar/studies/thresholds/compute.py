"""What each claim a scenario set does not reproduce needs, in the one quantity that decides it.

A claim whose verdict a single effective coordinate decides (:data:`DECIDED_BY`, from the registrations'
``decided_by``) is judged along a path through the box that moves that coordinate and nothing
else the claim reads, from the set's value to the box's end in the direction the claim needs:

* ``user_snr_at_pmax_db``: the user SNR at P_max, G_t G_r^c ρ0 10^(−L/10) P_max / (k T0 B F_u d²) [dB], moved by
  the four link parameters that reach the user only (``extra_loss_db``, ``user_noise_figure_db``,
  ``user_rx_gain_dbi``, ``signal_bandwidth_hz``: the issue's observation that they collapse into this one number),
  each moved in step from the set's value to its range's end (linearly, the bandwidth in log);
* ``kappa``: κ = P_max T / E^s [1], moved by ``p_max_w``;
* ``floor_scale_db``: 10 log10(SNR_min / G_p) [dB], the scale of every sensing floor of eq (9) against the budget,
  moved by the processing gain (log);
* ``processing_gain_db``: 10 log10 G_p [dB], moved by the processing gain (log): the coordinate of the claims read
  on the Fig. 9 sweep, which sets SNR_min itself along its fixed grid, so that only G_p moves their floors (a
  threshold in the floor scale at the set's SNR_min would name a quantity the sweep never reads).

If the claim holds at the box's end, the threshold is found by bisection on the path to ``RESOLUTION_DB`` of the
coordinate (κ in dB of P_max); if it does not, the path is scanned at ``SCAN_POINTS`` evenly spaced points (a claim
can hold on a band before its runs turn infeasible) and bisected after the first holding one; if none holds, the
box does not reach it along this coordinate at those points (the finding names them). Every point of
the path is a scenario ``Scenario`` accepts without ``allow_unphysical``. Beside each threshold: the range of the
coordinate the box reaches from the set (every corner of the box's dimensions that move it; the extremes named)
and, for the user SNR, the set's value under the paper's own free-space model (extra loss 0). Nothing here
writes files.
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass
from typing import Any, Callable, Mapping

import numpy as np
import pandas as pd

from ...core.scenario import Scenario
from ...study.claims import DEPENDS_ON, REGISTRY, REPRODUCED
from ...study.config import base_scenario, validate_config, without_sensitivity
from ...study.coordinates import floor_scale_db, kappa, processing_gain_db, user_snr_at_pmax_db

#: the bisection's resolution in the coordinate [dB] (κ: dB of P_max)
RESOLUTION_DB = 0.25
#: where the claim does not hold at the box's end, it is judged at this many evenly spaced points of the path
#: (the end included) before the box is said not to reach it along the coordinate
SCAN_POINTS = 8


@dataclass(frozen=True)
class Coordinate:
    name: str
    label: str
    unit: str
    dims: tuple[str, ...]  # the box's dimensions that move it (and nothing else a claim reads)
    log_dims: tuple[str, ...]  # those moved in log
    value: Callable[[Scenario], float]
    as_db: Callable[[float], float]  # the coordinate in dB, for the resolution


COORDINATES: dict[str, Coordinate] = {
    "user_snr_at_pmax_db": Coordinate("user_snr_at_pmax_db", "user SNR at P_max", "dB",
                                      ("extra_loss_db", "user_noise_figure_db", "user_rx_gain_dbi",
                                       "signal_bandwidth_hz"), ("signal_bandwidth_hz",), user_snr_at_pmax_db,
                                      lambda v: v),
    "kappa": Coordinate("kappa", "κ = P_max T / E^s", "1", ("p_max_w",), (), kappa, lambda v: 10 * math.log10(v)),
    "floor_scale_db": Coordinate("floor_scale_db", "floor scale SNR_min / G_p", "dB", ("processing_gain",),
                                 ("processing_gain",), floor_scale_db, lambda v: v),
    "processing_gain_db": Coordinate("processing_gain_db", "processing gain G_p", "dB", ("processing_gain",),
                                     ("processing_gain",), processing_gain_db, lambda v: v),
}

#: claim -> (the coordinate that decides it, the direction it needs: -1 lower, +1 higher), for the claims whose
#: kind names one quantity (each registration's ``decided_by``); explanations follow their phenomenon
DECIDED_BY: dict[str, tuple[str, int]] = {c: r.decided_by for c, r in REGISTRY.items() if r.decided_by}


def _end(coord: Coordinate, box: Mapping[str, Any], base: Scenario, direction: int) -> dict[str, float]:
    """The box's end of every dimension of ``coord`` in the direction that moves it by ``direction``."""
    out = {}
    for d in coord.dims:
        lo, hi = (float(x) for x in box[d]["range"])
        out[d] = max((lo, hi), key=lambda v: direction * coord.value(base.replace(**{d: v})))
    return out


def path_overrides(cfg: Mapping[str, Any], coord: Coordinate, end: Mapping[str, float], t: float) -> dict[str, Any]:
    """The set's scenario overrides moved a fraction ``t`` ∈ [0, 1] of the way to ``end`` in every dimension of
    ``coord`` (log where the coordinate says)."""
    base = base_scenario(cfg)
    o = dict(cfg["scenario"])
    for d, v_end in end.items():
        v0 = float(getattr(base, d))
        if d in coord.log_dims:
            v = float(np.exp((1 - t) * np.log(v0) + t * np.log(v_end)))
        else:
            v = (1 - t) * v0 + t * v_end
        o[d] = float(np.clip(v, min(v0, v_end), max(v0, v_end)))  # exp(log(x)) can round past the range's end
    return o


def _at(cfg: Mapping[str, Any], overrides: Mapping[str, Any]) -> dict[str, Any]:
    return validate_config({**without_sensitivity(cfg), "scenario": dict(overrides)}, "thresholds")


def box_range(cfg: Mapping[str, Any], coord: Coordinate) -> tuple[float, str, float, str]:
    """The lowest and highest value of ``coord`` the box reaches from the set: every corner of the box's ranges
    in its dimensions, the set's other values held; (low, its corner, high, its corner)."""
    box, base = cfg["box"], base_scenario(cfg)
    dims = [d for d in coord.dims if d in box]
    found = [(coord.value(base.replace(**dict(zip(dims, c)))), dict(zip(dims, c)))
             for c in itertools.product(*[[float(x) for x in box[d]["range"]] for d in dims])]
    lo, hi = min(found, key=lambda x: x[0]), max(found, key=lambda x: x[0])

    def name(o):
        return ", ".join(f"{k}={v:g}" for k, v in o.items())

    return lo[0], name(lo[1]), hi[0], name(hi[1])


def find_threshold(cfg: Mapping[str, Any], claim_id: str, judge: Callable[[Mapping[str, Any], str], str],
                   progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """The threshold of ``claim_id`` along its coordinate from the set ``cfg`` (where it does not hold).

    ``judge(cfg_at, claim_id)`` returns the claim's verdict on a validated config. The claim is judged at the
    box's end in the direction it needs; if it holds there, the path is bisected until the two sides lie within
    :data:`RESOLUTION_DB` of the coordinate. Returns the row of :func:`thresholds`."""
    name, direction = DECIDED_BY[claim_id]
    coord, box, base = COORDINATES[name], cfg["box"], base_scenario(cfg)
    end = _end(coord, box, base, direction)
    lo_v, lo_c, hi_v, hi_c = box_range(cfg, coord)
    row: dict[str, Any] = {"claim_id": claim_id, "coordinate": name, "label": coord.label, "unit": coord.unit,
                           "direction": "lower" if direction < 0 else "higher", "set_value": coord.value(base),
                           "path_end": ", ".join(f"{k}={v:g}" for k, v in end.items()),
                           "box_min": lo_v, "box_min_corner": lo_c, "box_max": hi_v, "box_max_corner": hi_c,
                           "free_space_value": coord.value(base.replace(extra_loss_db=0.0))
                           if name == "user_snr_at_pmax_db" else float("nan"),
                           "threshold": float("nan"), "resolution_db": float("nan"), "evaluations": 0,
                           "finding": ""}

    def verdict(t: float) -> tuple[str, float]:
        t0 = time.process_time()
        c = _at(cfg, path_overrides(cfg, coord, end, t))
        v = judge(c, claim_id)
        row["evaluations"] += 1
        value = coord.value(base_scenario(c))
        if progress is not None:
            progress(f"{claim_id}: {coord.label} = {value:.3f} {coord.unit}: {v} "
                     f"({time.process_time() - t0:.1f} CPU-s)")
        return v, value

    v_end, value_end = verdict(1.0)
    lo_t, hi_t = 0.0, 1.0  # the claim does not hold at lo_t (the set) and holds at hi_t
    lo_val, hi_val = coord.value(base), value_end
    if v_end != REPRODUCED:  # it may hold on a band before the end (e.g. before its runs turn infeasible): scan
        for k in range(1, SCAN_POINTS):
            v, value = verdict(k / SCAN_POINTS)
            if v == REPRODUCED:
                lo_t, hi_t, hi_val = (k - 1) / SCAN_POINTS, k / SCAN_POINTS, value
                lo_val = coord.value(base_scenario(_at(cfg, path_overrides(cfg, coord, end, lo_t))))
                break
        else:
            row["finding"] = (f"not reached along {coord.label}: not reproduced at any of {SCAN_POINTS} evenly "
                              f"spaced points of the path from the set to the box's end ({_fmt(value_end, coord)}, "
                              f"{row['path_end']}; {v_end} there)")
            return row
    while abs(coord.as_db(hi_val) - coord.as_db(lo_val)) > RESOLUTION_DB:
        mid = (lo_t + hi_t) / 2
        v, value = verdict(mid)
        if v == REPRODUCED:
            hi_t, hi_val = mid, value
        else:
            lo_t, lo_val = mid, value
    row.update(threshold=hi_val, resolution_db=abs(coord.as_db(hi_val) - coord.as_db(lo_val)),
               finding=f"holds from {_fmt(hi_val, coord)} (it fails at {_fmt(lo_val, coord)})")
    return row


def _fmt(v: float, coord: Coordinate) -> str:
    return f"{v:.2f}" + ("" if coord.unit == "1" else f" {coord.unit}")


THRESHOLD_COLUMNS = ("claim_id", "verdict_at_set", "coordinate", "label", "unit", "direction", "set_value",
                     "threshold", "resolution_db", "box_min", "box_min_corner", "box_max", "box_max_corner",
                     "free_space_value", "path_end", "evaluations", "finding")


def thresholds(cfg: Mapping[str, Any], verdicts: Mapping[str, str], judge: Callable[[Mapping[str, Any], str], str],
               progress: Callable[[str], None] | None = None) -> pd.DataFrame:
    """One row per claim the set does not reproduce (``verdicts``: claim -> the set's verdict): for a claim of
    :data:`DECIDED_BY`, its threshold or the finding that the box does not reach it along its coordinate; for an
    explanation, the phenomenon it follows; for any other, what decides it (its kind's reason) and the
    demonstration where it holds."""
    rows = []
    for cid, reg in REGISTRY.items():
        if cid not in verdicts or verdicts[cid] == REPRODUCED:
            continue
        if cid in DECIDED_BY:
            rows.append({**find_threshold(cfg, cid, judge, progress), "verdict_at_set": verdicts[cid]})
            continue
        if cid in DEPENDS_ON:
            finding = f"an explanation: judged where {DEPENDS_ON[cid]} holds, it needs what that claim needs"
        else:
            held = (reg.demonstrations or ("", ""))[0]
            finding = (f"no single deciding quantity: {reg.reason}"
                       + (f"; it holds in the demonstration {held}" if held else ""))
        rows.append({"claim_id": cid, "verdict_at_set": verdicts[cid], "coordinate": "", "finding": finding,
                     "evaluations": 0})
    return pd.DataFrame(rows, columns=list(THRESHOLD_COLUMNS))
