"""Maps of the box in the few effective coordinates that decide the verdicts: where each claim holds.

The raw box (``box``: 13 dimensions) collapses, for the claims, into seven coordinates
(:data:`MAP_COORDINATES`), each with its derivation from the model:

* ``user_snr_at_pmax_db`` = 10 log10(G_t G_r^c ρ0 10^(−L/10) P_max / (k T0 B F_u (H² + r²))) [dB]: the
  communication-only user's SNR at P_max (:func:`reproisar.study.coordinates.user_snr_at_pmax_db`). The link
  parameters reach the user only through it. Going down it is carried by the user's noise figure F_u, then its
  receive gain G_r^c, and only then by the extra loss L; going up by F_u, then G_r^c; each is moved from its
  link-budget value to its range's end in that order (:data:`SNR_CARRIERS`) until the target is met. The
  receiver goes first so that the paper's free-space model (L = 0) covers as much of the SNR range as the box's
  receivers allow: a point with L > 0 needs the loss. The bandwidth B is held, because it also sets C5's range
  resolution and the rate's scale. The coordinate is drawn as a fraction of the range these three reach at the
  point's P_max and r; the row records the value in dB.
* ``kappa`` = P_max T / E^s [1]: above 1 the energy budget C9 binds before the cap C8. It is carried by
  P_max (T and E^s are fixed by the paper).
* ``floor_scale_db`` = 10 log10(SNR_min / G_p) [dB]: every sensing floor of eq (9) scales with it. It is carried
  by the processing gain G_p at the point's SNR_min (drawn as G_p's log share of its range).
* ``snr_min_db``: the image-quality threshold SNR_min [dB], carried by itself. At a fixed floor scale it still
  matters: the Fig. 9 sweep sets SNR_min itself along its grid (so there only G_p moves the floors), and the
  default runs' floors are SNR_min / G_p, so a point is the pair (SNR_min, G_p), not their ratio alone.
* ``start_distance_m``, ``start_bearing_rad``: the UAV start relative to the orbit centre, around which the
  HAPs nadir circles at radius r. They are carried by (x_0, y_0) = d (cos φ, sin φ), with d up to the box's
  half-width, so every bearing stays inside the square.
* ``haps_radius_m``: the orbit radius r, carried by itself.

Every other raw parameter keeps its link-budget value. :func:`point_overrides` turns a point of the unit cube
into those overrides; every point is a scenario ``Scenario`` accepts without ``allow_unphysical``
(tests/test_maps.py). The design is a scrambled Sobol sequence (scipy.stats.qmc), seeded. Batch k holds the
design's points [k B, (k + 1) B), so its content follows from its index alone. Nothing here writes files.
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
import pandas as pd

from ..core.errors import one_line
from .claims import REGISTRY, REPRODUCED
from .config import base_scenario, validate_config, without_sensitivity
from .coordinates import floor_scale_db, kappa, user_snr_at_pmax_db

#: the raw parameters that carry the user SNR, in the order they are moved (each to its range's end before
#: the next moves). Going down: a noisier and then a weaker receiver, then loss beyond free space. Going up: a
#: quieter and then a more directive receiver.
SNR_CARRIERS = {"down": (("user_noise_figure_db", +1), ("user_rx_gain_dbi", -1), ("extra_loss_db", +1)),
                "up": (("user_noise_figure_db", -1), ("user_rx_gain_dbi", +1))}


@dataclass(frozen=True)
class MapCoordinate:
    name: str
    label: str
    unit: str
    carried_by: str


MAP_COORDINATES = (
    MapCoordinate("user_snr_at_pmax_db", "user SNR at P_max", "dB",
                  "user_noise_figure_db, then user_rx_gain_dbi, then extra_loss_db"),
    MapCoordinate("kappa", "κ = P_max T / E^s", "1", "p_max_w"),
    MapCoordinate("floor_scale_db", "floor scale SNR_min / G_p", "dB", "processing_gain"),
    MapCoordinate("start_distance_m", "UAV start from the orbit centre", "m", "uav_x0_m, uav_y0_m"),
    MapCoordinate("start_bearing_rad", "bearing of the UAV start", "rad", "uav_x0_m, uav_y0_m"),
    MapCoordinate("haps_radius_m", "HAPs orbit radius", "m", "haps_radius_m"),
    MapCoordinate("snr_min_db", "image-quality threshold SNR_min", "dB", "snr_min_db"),
)
NAMES = tuple(c.name for c in MAP_COORDINATES)


def _range(box: Mapping[str, Any], name: str) -> tuple[float, float]:
    lo, hi = (float(x) for x in box[name]["range"])
    return lo, hi


def _log(u: float, lo: float, hi: float) -> float:
    return float(math.exp(math.log(lo) + u * (math.log(hi) - math.log(lo))))


def snr_range_db(cfg: Mapping[str, Any], overrides: Mapping[str, Any]) -> tuple[float, float]:
    """The lowest and highest user SNR at P_max [dB] the carriers reach with the other coordinates as in
    ``overrides`` (each carrier at its range's end, the others at their link-budget values)."""
    box, base = cfg["box"], base_scenario(cfg).replace(**overrides)
    ends = {}
    for way, carriers in SNR_CARRIERS.items():
        changes = {}
        for name, sign in carriers:
            lo, hi = _range(box, name)
            changes[name] = hi if sign > 0 else lo
        ends[way] = user_snr_at_pmax_db(base.replace(**changes))
    return ends["down"], ends["up"]


def _carry_snr(cfg: Mapping[str, Any], overrides: Mapping[str, Any], target_db: float) -> dict[str, float]:
    """The carrier values that put the user SNR at ``target_db`` (one carrier moved, those before it at their
    ends): the SNR is affine in each carrier's dB value."""
    box, base = cfg["box"], base_scenario(cfg).replace(**overrides)
    now = user_snr_at_pmax_db(base)
    way = "down" if target_db < now else "up"
    out: dict[str, float] = {}
    for name, sign in SNR_CARRIERS[way]:
        lo, hi = _range(box, name)
        v0, end = float(getattr(base, name)), (hi if sign > 0 else lo)
        at_end = user_snr_at_pmax_db(base.replace(**out, **{name: end}))
        if (way == "down" and at_end <= target_db) or (way == "up" and at_end >= target_db):
            slope = (at_end - now) / (end - v0) if end != v0 else 0.0
            out[name] = float(np.clip(v0 + (target_db - now) / slope, min(v0, end), max(v0, end))) if slope else v0
            return out
        out[name], now = end, at_end
    return out


def point_overrides(cfg: Mapping[str, Any], u) -> dict[str, float]:
    """The raw scenario overrides of the unit-cube point ``u`` (one value in [0, 1] per :data:`MAP_COORDINATES`
    entry, in its order): what carries each coordinate, every other parameter at its link-budget value."""
    u = np.asarray(u, float)
    if u.shape != (len(NAMES),) or not np.all((u >= 0) & (u <= 1)):
        raise ValueError(f"a map point is {len(NAMES)} values in [0, 1] ({', '.join(NAMES)}); got {u.tolist()}")
    box = cfg["box"]
    p_lo, p_hi = _range(box, "p_max_w")
    g_lo, g_hi = _range(box, "processing_gain")
    r_lo, r_hi = _range(box, "haps_radius_m")
    s_lo, s_hi = _range(box, "snr_min_db")
    d_max = min(max(abs(x) for x in _range(box, "uav_x0_m")), max(abs(y) for y in _range(box, "uav_y0_m")))
    distance, bearing = u[3] * d_max, u[4] * 2 * math.pi
    out = {"p_max_w": float(p_lo + u[1] * (p_hi - p_lo)),
           "processing_gain": _log(u[2], g_lo, g_hi),
           "uav_x0_m": float(np.clip(distance * math.cos(bearing), -d_max, d_max)),
           "uav_y0_m": float(np.clip(distance * math.sin(bearing), -d_max, d_max)),
           "haps_radius_m": _log(u[5], r_lo, r_hi),
           "snr_min_db": float(s_lo + u[6] * (s_hi - s_lo))}
    lo, hi = snr_range_db(cfg, out)
    out.update(_carry_snr(cfg, out, lo + u[0] * (hi - lo)))
    return out


def _bearing(x: float, y: float) -> float:
    """atan2(y, x) in [0, 2π) [rad]."""
    b = math.atan2(y, x) + 0.0
    b = b + 2 * math.pi if b < 0 else b
    return 0.0 if b >= 2 * math.pi else b  # a tiny negative angle rounds to 2π


def coordinates(scn) -> dict[str, float]:
    """The seven coordinates of a scenario (their definitions above)."""
    return {"user_snr_at_pmax_db": user_snr_at_pmax_db(scn), "kappa": kappa(scn), "floor_scale_db": floor_scale_db(scn),
            "start_distance_m": float(math.hypot(scn.uav_x0_m, scn.uav_y0_m)),
            "start_bearing_rad": _bearing(scn.uav_x0_m, scn.uav_y0_m),
            "haps_radius_m": float(scn.haps_radius_m), "snr_min_db": float(scn.snr_min_db)}


def coordinate_ranges(cfg: Mapping[str, Any]) -> pd.DataFrame:
    """Each coordinate's lowest and highest value over the map (at the unit cube's 128 corners, where every
    coordinate is monotone in its carriers), with the raw overrides of the corner that reaches it."""
    corners = [np.array([(k >> i) & 1 for i in range(len(NAMES))], float) for k in range(2 ** len(NAMES))]
    found = []
    for u in corners:
        over = point_overrides(cfg, u)
        found.append((coordinates(base_scenario({**cfg, "scenario": {**cfg["scenario"], **over}})), over))
    rows = []
    for c in MAP_COORDINATES:
        if c.name == "start_bearing_rad":  # periodic: the corners u = 0 and 1 are the same bearing
            rows.append({"coordinate": c.name, "label": c.label, "unit": c.unit, "carried_by": c.carried_by,
                         "min": 0.0, "min_at": "every bearing is drawn", "max": 2 * math.pi,
                         "max_at": "(excluded: the same bearing as 0)"})
            continue
        lo = min(found, key=lambda f: f[0][c.name])
        hi = max(found, key=lambda f: f[0][c.name])
        rows.append({"coordinate": c.name, "label": c.label, "unit": c.unit, "carried_by": c.carried_by,
                     "min": lo[0][c.name], "min_at": _named(lo[1]), "max": hi[0][c.name], "max_at": _named(hi[1])})
    return pd.DataFrame(rows)


def _named(over: Mapping[str, float]) -> str:
    return ", ".join(f"{k}={v:.6g}" for k, v in over.items())


def design(seed: int, first: int, n: int) -> np.ndarray:
    """Points [first, first + n) of the scrambled Sobol sequence of the map's dimension, seeded: the same rows
    whichever batch asks for them."""
    from scipy.stats import qmc

    engine = qmc.Sobol(d=len(NAMES), scramble=True, seed=seed)
    if first:
        engine.fast_forward(first)
    with warnings.catch_warnings():  # a batch is a slice of the design: the balance that scipy's warning is
        # about belongs to the whole design, whose size the config sets (a power of 2 keeps it)
        warnings.filterwarnings("ignore", message="The balance properties of Sobol")
        return engine.random(n)


def batch_points(map_cfg: Mapping[str, Any], batch: int) -> tuple[int, np.ndarray]:
    """(index of the batch's first point, its unit-cube points) of batch ``batch`` of the map ``map_cfg``."""
    size, total = int(map_cfg["batch_size"]), int(map_cfg["points"])
    first = batch * size
    if not 0 <= first < total:
        raise ValueError(f"maps: batch {batch} is outside the map's {n_batches(map_cfg)} batches")
    return first, design(int(map_cfg["seed"]), first, min(size, total - first))


def n_batches(map_cfg: Mapping[str, Any]) -> int:
    """How many batches the map has."""
    return -(-int(map_cfg["points"]) // int(map_cfg["batch_size"]))


def judge_point(cfg: Mapping[str, Any], index: int, u) -> dict[str, Any]:
    """One map point: its unit-cube point, coordinates, raw overrides, every claim's verdict and margin, the
    CPU time of its judging, and an error (never raises: a point that cannot be judged keeps its reason)."""
    from .judge import judge_scenario

    row: dict[str, Any] = {"point": index, **{f"u_{n}": float(x) for n, x in zip(NAMES, u)}}
    t = time.process_time()
    try:
        over = point_overrides(cfg, u)
        c = validate_config({**without_sensitivity(cfg), "scenario": {**cfg["scenario"], **over}}, f"map point {index}")
        row.update({k: float(v) for k, v in coordinates(base_scenario(c)).items()})
        row.update(over)
        claims, _ = judge_scenario(c)
        row["error"] = ""
        for r in claims.itertuples():
            row[f"verdict_{r.claim_id}"], row[f"margin_{r.claim_id}"] = r.verdict, float(r.margin)
    except Exception as exc:  # noqa: BLE001 - a point that cannot be judged is kept, with the reason
        row["error"] = one_line(exc)
    row["reproduced"] = sum(row.get(f"verdict_{c}") == REPRODUCED for c in REGISTRY)
    row["cpu_s"] = time.process_time() - t
    return row


def judge_batch(cfg: Mapping[str, Any], batch: int, progress=None) -> pd.DataFrame:
    """Every point of batch ``batch`` of the config's map, judged in this process, in the design's order."""
    first, pts = batch_points(cfg["maps"], batch)
    rows = []
    for k, u in enumerate(pts):
        rows.append(judge_point(cfg, first + k, u))
        if progress is not None:
            progress(rows[-1])
    return pd.DataFrame(rows)


# ---------------------------------------------------------------------------------------------- what it says
def no_error(df: pd.DataFrame) -> pd.Series:
    """Whether each point was judged without an error (a column read back empty is NaN)."""
    return df.error.isna() | (df.error == "")


def judged(df: pd.DataFrame, claim_id: str) -> pd.Series:
    """Whether each point judged ``claim_id`` (a verdict other than not testable; errors excluded)."""
    v = df.get(f"verdict_{claim_id}")
    if v is None:
        return pd.Series(False, index=df.index)
    return no_error(df) & v.notna() & (v != "not testable")


def holds(df: pd.DataFrame, claim_id: str) -> pd.Series:
    return df.get(f"verdict_{claim_id}", pd.Series("", index=df.index)) == REPRODUCED
