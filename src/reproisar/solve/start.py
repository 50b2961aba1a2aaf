"""The start of Algorithm 1: a documented feasible initial trajectory, or the constraint that blocks it."""

from __future__ import annotations

import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.docstrings import fill
from ..core.feasibility import check_solution
from ..core.model import min_power_speed
from ..core.scenario import Scenario
from .power import PowerCase, capped_water_filling


class ScenarioInfeasible(Exception):
    """No feasible initial point: ``constraint`` names the binding constraint(s)."""

    def __init__(self, constraint: str, message: str):
        self.constraint = constraint
        super().__init__(message)


@fill()
def initial_trajectory(scn: Scenario, heading_rad: float | None = None, heading_offset_rad: float = 0.0,
                       speed_factor: float = 1.0, profile: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """A feasible start for Algorithm 1, or :class:`ScenarioInfeasible` naming the constraint.

    Construction (documented assumption of this reproduction, the paper gives
    none): straight flight from q_0 towards the HAPs ground track at the first
    slot (rotated by ``heading_offset_rad``; or along a fixed ``heading_rad``),
    at ``speed_factor`` times the speed of minimum propulsion power, raised to
    what C6 needs at z_0. ``profile``: 'level' (constant z_0), 'descend' (to
    z_min at 45°), 'climb' (to z_max at 45°), or 'auto' (level, else descend
    if C4 fails at z_0). Every candidate is checked against C1–C9 with the
    water-filling powers.

    %(scenario)s
    heading_rad : float, optional
        A fixed flight direction [rad].
    heading_offset_rad : float, optional
        Rotation from the direction to the HAPs [rad].
    speed_factor : float, optional
        Multiple of the minimum-power speed [1].
    profile : {'auto', 'level', 'descend', 'climb'}, optional
        The altitude profile [-].

    Returns
    -------
    tuple of (N, 3) and (N,) arrays
        The trajectory [m] and the speeds [m/s].
    """
    if profile not in ("auto", "level", "descend", "climb"):
        raise ValueError(f"profile must be 'auto', 'level', 'descend' or 'climb'; got {profile!r}")
    if not speed_factor > 0:
        raise ValueError(f"speed_factor must be > 0; got {speed_factor!r}")
    q0 = scn.uav_start_m
    p1 = scn.haps_m[0]
    if heading_rad is None:
        d = p1[:2] - q0[:2]
        gamma = (float(np.arctan2(d[1], d[0])) if np.hypot(*d) > 1e-9 else 0.0) + heading_offset_rad
    else:
        gamma = float(heading_rad)
    v_mp = min_power_speed(scn)
    v_c6 = scn.min_speed_for_azimuth_per_m * max(scn.uav_z0_m, scn.z_max_m if profile == "climb" else 0.0)
    v = min(max(v_mp * speed_factor, v_c6 * (1 + 1e-9)), scn.v_max_mps)
    if v_c6 > scn.v_max_mps:
        raise ScenarioInfeasible("C6 with C2", f"C6 (azimuth resolution) needs V ≥ {v_c6:.6g} m/s at z0 = "
                                 f"{scn.uav_z0_m} m, above the speed limit V = {scn.v_max_mps} m/s (C2)")
    N, d_s = scn.n_slots, scn.slot_s
    e = float(N * d_s * model.propulsion_power(scn, v))
    if e > scn.uav_energy_j:
        raise ScenarioInfeasible("C3 with C6", f"C3: even at the minimum-power speed meeting C6 ({v:.4g} m/s) "
                                 f"the propulsion energy N δ P(V) = {e:.6g} J exceeds E = {scn.uav_energy_j:.6g} J")
    n = np.arange(1, N + 1)[:, None]
    direction = np.array([np.cos(gamma), np.sin(gamma), 0.0])

    def sloped(target_z):
        vh = v / np.sqrt(2.0)
        q = q0[None, :] + n * vh * d_s * direction
        step = n[:, 0] * vh * d_s
        q[:, 2] = (np.maximum(scn.uav_z0_m - step, target_z) if target_z < scn.uav_z0_m
                   else np.minimum(scn.uav_z0_m + step, target_z))
        return q

    level = q0[None, :] + n * v * d_s * direction
    candidates = {"level": [level], "descend": [sloped(scn.z_min_m)], "climb": [sloped(scn.z_max_m)],
                  "auto": [level] + ([sloped(scn.z_min_m)] if scn.uav_z0_m > scn.z_min_m else [])}[profile]
    last = None
    for q in candidates:
        speed = np.full(N, v)
        geo = model.geometry(scn, q, heading_rad)
        floor = model.bistatic_power_floor(scn, geo)
        alloc = capped_water_filling(ph.comm_gain_per_watt(scn.comm_gain_constant, geo.haps_to_beam_sq_m2), floor,
                                     scn.p_max_w, scn.isarac_energy_j, scn.slot_s)
        if alloc.case is PowerCase.INFEASIBLE:
            last = alloc.infeasibility.message()
            continue
        rep = check_solution(scn, q, speed, alloc.power_w, geo.heading_rad)
        if rep.feasible:
            return q, speed
        last = rep.summary()
    raise ScenarioInfeasible("C4" if last and "C4" in last else "initial trajectory",
                             f"no feasible initial trajectory: {last}")
