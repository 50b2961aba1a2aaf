"""The two benchmark systems of Section IV, solved exactly by capped water-filling.

* :func:`communication_only` -- (P9): the HAPs only serves a user at "the beam
  center of the HAPs". The paper does not locate that point; the scenario
  puts it at ``(comm_user_x_m, comm_user_y_m)``, by default the orbit centre,
  the ground point a station-keeping HAPs steers its beam to. No sensing
  floor (L_n = 0).
* :func:`single_haps_isarac` -- (P_H), Appendix B: the HAPs transmits and
  receives its own echo from the scene centre s_n; floor L_H,n from the
  monostatic SNR (d_H⁴), user at the scene centre.

Both return a :class:`BaselineResult` whose powers have passed
:func:`~reproisar.core.feasibility.check_power_only`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core import physics as ph
from ..core.docstrings import fill
from ..core.feasibility import FeasibilityReport, check_power_only
from ..core.scenario import Scenario
from .power import PowerAllocation, PowerCase, capped_water_filling


@dataclass(frozen=True)
class BaselineResult:
    """Per-slot power and rate of a benchmark system (None when infeasible, never NaN)."""

    system: str
    status: str  # 'optimal' or 'infeasible'
    power_w: np.ndarray | None
    rate_bps: np.ndarray | None
    sum_rate_bps: float | None
    floor_energy_ratio: float  # Σ L_n δ / E^s
    allocation: PowerAllocation
    feasibility: FeasibilityReport | None
    reason: str = ""


def _result(system, scn, a, floor, snr_fn) -> BaselineResult:
    alloc = capped_water_filling(a, floor, scn.p_max_w, scn.isarac_energy_j, scn.slot_s)
    ratio = float(np.sum(floor) * scn.slot_s / scn.isarac_energy_j)
    if alloc.case is PowerCase.INFEASIBLE:
        return BaselineResult(system, "infeasible", None, None, None, ratio, alloc, None,
                              alloc.infeasibility.message())
    P = alloc.power_w
    rep = check_power_only(scn, P, None if snr_fn is None else snr_fn(P)).raise_if_infeasible()
    r = ph.achievable_rate(P * a, scn.comm_bandwidth_hz)
    return BaselineResult(system, "optimal", P, r, float(np.sum(r)), ratio, alloc, rep)


@fill()
def communication_only(scn: Scenario) -> BaselineResult:
    """(P9): max Σ R(n) s.t. C8, C9 with the user at the HAPs beam centre (see module doc).

    %(scenario)s

    Returns
    -------
    BaselineResult
        The powers [W], the sum rate [bit/s] and the status [-].
    """
    d2 = ph.squared_distance(scn.haps_m, scn.comm_user_m)
    return _result("communication-only", scn, ph.comm_gain_per_watt(scn.comm_gain_constant, d2), np.zeros(scn.n_slots),
                   None)


@fill()
def single_haps_isarac(scn: Scenario, scene_m=None) -> BaselineResult:
    """(P_H), Appendix B: monostatic HAPs ISARAC over scene centres ``scene_m`` (N, 2|3) [m].

    ``scene_m`` defaults to the communication-only user position in every
    slot; pass the bistatic beam centres q_c^n to compare on the same scene
    (Sec. IV-B: "the illuminated ground scene [is] kept the same").

    %(scenario)s
    scene_m : (N, 2) or (N, 3) array, optional
        Scene centres [m].

    Returns
    -------
    BaselineResult
        The powers [W], the sum rate [bit/s], the floor's energy ratio [1] and the status [-].
    """
    p = scn.haps_m
    if scene_m is None:
        scene_m = np.broadcast_to(scn.comm_user_m, p.shape)
    s = np.asarray(scene_m, dtype=float)
    if s.shape[0] != scn.n_slots:
        raise ValueError(f"scene_m must have N = {scn.n_slots} rows; got shape {s.shape}")
    d2 = ph.squared_distance(p, s)
    d = np.sqrt(d2)
    floor = ph.monostatic_power_floor(d, scn.snr_min, scn.sar_link_constant)
    return _result("single-HAPs ISARAC", scn, ph.comm_gain_per_watt(scn.comm_gain_constant, d2), floor,
                   lambda P: ph.monostatic_snr(P, d, scn.sar_link_constant))
