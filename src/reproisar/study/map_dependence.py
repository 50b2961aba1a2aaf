"""Whether a verdict depends on more than the map's coordinates: each raw parameter that no coordinate carries moved
to its range's ends, with the seven coordinates held.

The map's coordinates (:mod:`reproisar.study.maps`) leave four raw parameters of the box at their link-budget values
(:data:`HELD`). For each of the design's first ``maps.dependence.points`` points and each held parameter, both ends
of its range (:func:`values`) are judged with every coordinate held at the point's value:

* ``signal_bandwidth_hz`` also sets the user's noise k T0 B F_u, so the user SNR is carried back to the point's value
  by the SNR carriers (the unit-cube value u0 re-solved in the range the carriers reach at the new B);
* ``haps_speed_mps``, ``haps_theta0_rad`` and ``uav_z0_m`` enter no coordinate;
* the round-off control (:data:`ROUND_OFF`) moves the processing gain by one part in 10^12: a verdict that changes
  under it is decided by rounding at that point, and no parameter's share of changes is evidence below its share;
* the start control (:data:`START`) keeps the scenario and starts the AO from the start heuristic rotated by 120°
  and 240° (``AOOptions.start_heading_offset_deg``): a verdict that changes under it is the AO's local optimum
  at that point, not the scenario's.

An end the coordinates cannot be held at (the carried value would leave its range) is kept with the reason, never
dropped. The share of moves that change a discriminating claim's verdict is the measured dependence on that
parameter beyond the coordinates. Point indices follow from the settings alone (:func:`first_index`).
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from . import maps as M
from .config import base_scenario
from .map_refine import HELD, ROUND_OFF, ROUND_OFF_REL, START, START_OFFSETS_DEG, at_start, layout


def first_index(map_cfg: Mapping[str, Any]) -> int:
    """The index of the first dependence point: after the design, the refinement rounds and the first robustness
    round's neighbours (:func:`reproisar.study.map_refine.layout`)."""
    return layout(map_cfg)["first_dependence"]


#: a periodic parameter, whose range's two ends are one orbit phase: moved to its low end and half-way instead
PERIODIC = ("haps_theta0_rad",)


def values(box: Mapping[str, Any], name: str) -> tuple[float, float]:
    """The two values a held parameter is moved to: its range's ends (for a periodic one, its low end and half-way;
    for the round-off control, the relative moves −1e-12 and +1e-12; for the start control, the heading offsets
    [deg])."""
    if name == ROUND_OFF:
        return -ROUND_OFF_REL, ROUND_OFF_REL
    if name == START:
        return START_OFFSETS_DEG
    lo, hi = (float(x) for x in box[name]["range"])
    return (lo, (lo + hi) / 2) if name in PERIODIC else (lo, hi)


def moves(map_cfg: Mapping[str, Any], box: Mapping[str, Any]) -> list[tuple[int, int, str, float]]:
    """(index, design point, parameter, value) of every move: the design's first ``dependence.points`` points, each
    held parameter of the box and each control at its two :func:`values`."""
    first = first_index(map_cfg)
    out = []
    for p in range(min(int(map_cfg["dependence"]["points"]), int(map_cfg["points"]))):
        for name in (*HELD, ROUND_OFF, START):
            for value in values(box, name):
                out.append((first + len(out), p, name, value))
    return out


def held_point(cfg: Mapping[str, Any], u, name: str, value: float) -> tuple[dict[str, Any], np.ndarray]:
    """(config, unit-cube point) judging design point ``u`` with ``name`` at ``value`` and the seven coordinates held;
    raises ValueError naming the coordinate that cannot be held (its carrier would leave its range)."""
    u = np.asarray(u, float).copy()
    if name == START:
        return at_start(cfg, value), u
    if name == ROUND_OFF:
        g_lo, g_hi = (float(x) for x in cfg["box"]["processing_gain"]["range"])
        u[2] += math.log1p(value) / (math.log(g_hi) - math.log(g_lo))
        if not 0.0 <= u[2] <= 1.0:
            raise ValueError(f"{ROUND_OFF} = {value:g}: the processing gain is at its range's end")
        return cfg, u
    cfg2 = {**cfg, "scenario": {**cfg["scenario"], name: value}}
    target = M.coordinates(base_scenario({**cfg, "scenario": {**cfg["scenario"], **M.point_overrides(cfg, u)}}))
    if name == "signal_bandwidth_hz":
        fixed = {k: v for k, v in M.point_overrides(cfg, u).items() if k not in dict(M.SNR_CARRIERS["down"])}
        lo, hi = M.snr_range_db(cfg2, fixed)
        u[0] = (target["user_snr_at_pmax_db"] - lo) / (hi - lo)
        if not 0.0 <= u[0] <= 1.0:
            raise ValueError(f"signal_bandwidth_hz = {value:g}: the user SNR {target['user_snr_at_pmax_db']:.2f} dB "
                             f"is outside the {lo:.2f}..{hi:.2f} dB its carriers reach there")
    return cfg2, np.clip(u, 0.0, 1.0)


def judge_move(cfg: Mapping[str, Any], index: int, of_point: int, u, name: str, value: float) -> dict[str, Any]:
    """Design point ``of_point`` (at ``u``) with ``name`` moved to ``value``, judged as map point ``index``
    (:func:`reproisar.study.maps.judge_point`); a move whose coordinates cannot be held keeps that reason as its
    error."""
    tag = {"of_point": of_point, "moved": name, "moved_value": value}
    try:
        cfg2, u2 = held_point(cfg, u, name, value)
    except ValueError as exc:
        return {"point": index, **{f"u_{n}": float(x) for n, x in zip(M.NAMES, u)}, "error": str(exc),
                "reproduced": 0, "cpu_s": 0.0, **tag}
    return {**M.judge_point(cfg2, index, u2), **tag}
