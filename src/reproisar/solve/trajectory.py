"""The convex trajectory subproblem (P8), built once per AO run and re-solved with new parameters.

Decision variables (scaled so that Clarabel's tolerances mean something):

* ``x, y, z`` -- UAV position q_n in **km**;
* ``nu``      -- speed V_n / V (C2 becomes 0 ≤ ν ≤ 1);
* ``h``       -- the induced-velocity slack h_n of eqs (20)-(21), dimensionless;
* ``s``       -- an epigraph slack s_n ≥ g5 + g6 [km] for the C4 surrogate (so that
  the convex (g5 + g6)² is written as s², which is DCP);
* ``t, u``    -- only in the paper-literal C5 form.

Everything that changes between AO iterations -- the linearization point, the
powers P_t^(k)(n), the headings γ_n and the trust region -- is a
``cp.Parameter`` so that the problem is DPP: cvxpy compiles it once and each
later solve only refills the numbers.

Headings. The beam centre (eq 3) depends on the heading γ_n, which the paper
defines as the flight direction; that makes q_c^n non-affine in q_n. Inside
one step γ_n is **frozen** at the previous iterate's flight direction (or at a
fixed heading, ``AOOptions.heading_rad``), which makes q_c^n affine in q_n.
The AO re-evaluates the true objective and constraints with the new
headings and rejects a step that is worse or infeasible.

Surrogates (k = linearization point):

* objective R̃ (Sec. III, before P4): Σ M_n − N_n (‖p_n − q_c^n‖² − ‖p_n − q_c^{n,k}‖²);
  the solver minimizes Σ w_n ‖p_n − q_c^n‖² with w_n = N_n / max N (constants dropped);
* C3a: Σ P̃_n(V_n, h_n) δ ≤ E (convex); C3b: h_n⁻² ≤ g̃4 (first-order lower
  bound of h² + V²/v0², so C3b implies h_n ≥ h(V_n) and P̃_n ≥ P_n);
* C4: s_n² − g̃5²(q_n) − g̃6²(z_n) ≤ 2 √(P_n ζ) (corrected; the paper's eq 25
  drops the 2, which ``c4_form="paper"`` reproduces and which asks for
  SNR ≥ 4·SNR_min). g̃5² uses the gradient of eq (28) *with* the factor 2
  (Appendix A); ``g5_gradient="paper"`` uses eq (28) as printed;
* C5: cos β_n ≥ κ with κ = c/(B d_min^r) − sin α. For κ ≤ 0 it always holds
  (cos β ≥ 0) and is omitted. For κ > 0 it is the reverse-convex
  ‖p_n − q_c^n‖² ≥ H²/(1 − κ²), restricted by the first-order lower bound of
  the left side (affine). ``c5_form="paper"`` builds the paper's slacks
  t_n ≥ ‖p_n − q_c^n‖², [u_n H; H t_n] ⪰ 0, u_n ≤ 1 − κ², which t_n can
  satisfy by growing: the constraint is then vacuous;
* C1, C2, C6, C7: exact (C6 is linear: λ z_n ≤ d_min^a T_w cos α V_n).

Phase I's form (``phase_one=True``, used by :func:`reproisar.solve.infeasibility.phase_one`): the same
variables, surrogates and trust region with the powers as variables too (ϖ_n = P_n / P_max, with
ς_n ≤ √ϖ_n so that C̃4's right side 2 √(ζ P_max) ς_n is concave), and one slack w, the largest normalized
violation, minimized:

* C1: ‖q_n − q_{n−1}‖ ≤ V δ (ν_n + w); C3a: Σ P̃_n δ / E ≤ 1 + w; C6: λ z_n ≤ d_min^a T_w cos α V (ν_n + w);
* C5 (κ > 0): the affine lower bound of ‖p_n − q_c^n‖² ≥ (1 − w) H²/(1 − κ²);
* C8: ϖ_n ≤ 1 + w; C9: δ P_max Σ ϖ_n / E^s ≤ 1 + w;
* C2, C3b, C̃4 and C7 exact, with the corrected errata whatever the run's (phase I looks for a point of (P1)).

Every constraint either holds exactly or carries w, so the problem is feasible at any linearization point;
C1, C3, C8 and C9 carry w with the normalization of :mod:`reproisar.core.feasibility`, C5 and C6 with their
own (the check judges every step on C1–C9 anyway).
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import Literal

import cvxpy as cp
import numpy as np

from ..core import physics as ph
from ..core.docstrings import fill
from ..core.scenario import Scenario
from .options import DPP_MAX_SLOTS, Errata
from .surrogates import rate_slope, rate_surrogate

KM = 1000.0


@dataclass(frozen=True)
class Linearization:
    """The point (q^k, V^k, h^k, γ^k, P^k) around which P8 is built."""

    uav_m: np.ndarray
    speed_mps: np.ndarray
    h: np.ndarray
    heading_rad: np.ndarray
    power_w: np.ndarray


@dataclass(frozen=True)
class StepResult:
    status: str
    uav_m: np.ndarray | None
    speed_mps: np.ndarray | None
    h: np.ndarray | None
    surrogate_bps: float | None  # Σ R̃ at the new point [bit/s]
    compile_s: float
    solve_s: float
    #: phase I's form only: w at the solution, the surrogate's largest normalized violation [1]
    worst_bound: float | None = None


@fill()
def structure_key(scn: Scenario, errata: Errata, solver_options: dict | None, dpp: str, heading_model: str,
                  phase_one: bool = False) -> tuple:
    """What :meth:`TrajectoryProblem.set_scenario` cannot change: N, the errata, whether the DPP fast path is
    used, the heading model, whether C5 is a constraint (the corrected form needs it only for κ > 0), the
    solver options and whether it is phase I's form.

    %(scenario)s
    errata : Errata
        Which printed forms (P8) uses [-].
    solver_options : dict or None
        Clarabel's options [-].
    dpp : str
        The DPP choice [-].
    heading_model : str
        How the heading enters the step [-].
    phase_one : bool, optional
        Phase I's form (:class:`TrajectoryProblem`) [-].

    Returns
    -------
    tuple
        The key [-].
    """
    if phase_one:
        errata = Errata()  # phase I's form always has the corrected errata, whatever the run's
    use_dpp = dpp == "always" or (dpp == "auto" and scn.n_slots <= DPP_MAX_SLOTS)
    has_c5 = errata.c5_form == "corrected" and scn.range_cos_beta_min > 0
    return (scn.n_slots, errata, use_dpp, heading_model, has_c5, repr(sorted((solver_options or {}).items())),
            bool(phase_one))


def _steps(v, v0):
    """q_n − q_{n−1} along one axis for n = 1..N, with q_0 = ``v0`` (also for N = 1, where diff is empty)."""
    return v[:1] - v0 if v.shape[0] == 1 else cp.hstack([v[:1] - v0, cp.diff(v)])


class TrajectoryProblem:
    """(P8) for one scenario: build once, then :meth:`solve` at successive linearization points."""

    #: up to this many slots the DPP fast path is used by default (see :meth:`solve`)
    DPP_MAX_SLOTS = DPP_MAX_SLOTS

    def __init__(self, scn: Scenario, errata: Errata = Errata(), solver_options: dict | None = None,
                 dpp: Literal["auto", "always", "never"] = "auto",
                 heading_model: Literal["frozen", "linearized"] = "frozen", phase_one: bool = False):
        if dpp not in ("auto", "always", "never"):
            raise ValueError(f"dpp must be 'auto', 'always' or 'never'; got {dpp!r}")
        if heading_model not in ("frozen", "linearized"):
            raise ValueError(f"heading_model must be 'frozen' or 'linearized'; got {heading_model!r}")
        self.heading_model = heading_model
        #: phase I's form (see the module docstring): the powers are variables and w is minimized
        self.phase_one = bool(phase_one)
        if self.phase_one:
            errata = Errata()
        #: what fixes the compiled problem (:func:`structure_key`): a scenario with the same key reuses it
        self.key = structure_key(scn, errata, solver_options, dpp, heading_model, self.phase_one)
        self.use_dpp = self.key[2]
        self.errata = errata
        self.solver_options = dict(solver_options or {})
        self.N = scn.n_slots
        self.has_c5 = self.key[4]  # whether C5 is a constraint of this problem
        self._build_variables()
        self._build_parameters()
        #: the constraints of (P8) keyed by the paper's labels (C1 ... C7, with C3a/C3b the split of C3 and
        #: the epigraphs and trust region named as such); the conic ones share one SOC object (see
        #: :attr:`cone_columns`)
        self.constraints = self._build_constraints()
        flat = []
        for c in self.constraints.values():
            flat.extend(c if isinstance(c, list) else [c])
        # objective: Σ w_n ‖p_n − q_c^n‖² in km² (constant H² dropped), w_n = N_n / max N; phase I: w
        objective = self.worst if self.phase_one else self.p_w @ self.r
        self.problem = cp.Problem(cp.Minimize(objective), flat)
        if not self.problem.is_dpp():
            raise RuntimeError("internal error: (P8) is not DPP")
        self.set_scenario(scn)

    def set_scenario(self, scn: Scenario) -> None:
        """Fill the scenario's constants (the HAPs orbit, the start, C1's step, C3a's coefficients, C6, C7, C5's
        bound): the problem built for one scenario is re-solved for another of the same :meth:`structure`
        without a new compile."""
        key = structure_key(scn, self.errata, self.solver_options, "always" if self.use_dpp else "never",
                            self.heading_model, self.phase_one)
        if key != self.key:
            raise ValueError(f"(P8) was built for (N, C5 present) = {self.key[0], self.key[4]}; the scenario has "
                             f"{key[0], key[4]}")
        self.scn = scn
        # cvxpy keeps the last Clarabel solver and updates its data in place on the next solve (warm_start);
        # a run starts with a new solver, so its result is the same whichever runs this process solved before
        self.problem._solver_cache.clear()
        self.haps_m = scn.haps_m
        self.start_m = scn.uav_start_m
        self.tan_a = math.tan(scn.observation_angle_rad)
        self.c6 = 1.0 / math.cos(scn.observation_angle_rad)
        self.kappa = scn.range_cos_beta_min
        N, V = self.N, scn.v_max_mps
        self.s_xp.value, self.s_yp.value = self.haps_m[:, 0] / KM, self.haps_m[:, 1] / KM
        hk = scn.haps_altitude_m / KM
        self.s_H.value, self.s_2H.value = np.full(N, hk), np.full(N, 2 * hk)
        self.s_vd.value = scn.v_max_mps * scn.slot_s / KM
        self.s_x0.value, self.s_y0.value, self.s_z0.value = self.start_m / KM
        self.s_c6.value = self.c6
        self.s_k0.value = N * scn.slot_s * scn.p0_w / scn.uav_energy_j
        self.s_k2.value = scn.slot_s * scn.p0_w * 3 * V ** 2 / (scn.u_tip_mps ** 2 * scn.uav_energy_j)
        self.s_k3.value = (scn.slot_s * 0.5 * scn.fuselage_drag_ratio * scn.air_density_kgpm3 * scn.rotor_solidity
                           * scn.rotor_disc_area_m2 * V ** 3 / scn.uav_energy_j)
        self.s_k1.value = scn.slot_s * scn.p1_w / scn.uav_energy_j
        self.s_lam.value = scn.wavelength_m * KM
        self.s_c6rhs.value = scn.azimuth_resolution_min_m * scn.cpi_s * math.cos(scn.observation_angle_rad) * V
        self.s_zmin.value, self.s_zmax.value = scn.z_min_m / KM, scn.z_max_m / KM
        if self.errata.c5_form == "paper":
            self.s_c5u.value = 1 - self.kappa ** 2
            self.s_H2.value = np.full(N, hk ** 2)
        elif self.has_c5:
            self.s_c5b.value = hk ** 2 / (1 - self.kappa ** 2)
        if self.phase_one:
            self.s_c4p.value = 2.0 * math.sqrt(scn.zeta * scn.p_max_w) / KM ** 2
            self.s_c9.value = scn.slot_s * scn.p_max_w / scn.isarac_energy_j

    def constraint(self, label: str) -> list:
        """The cvxpy constraints of one label of :attr:`constraints` (a cone label gives the shared SOC
        object; :attr:`cone_columns` says which of its columns are that label's)."""
        if label in self.cone_columns:
            return [self.constraints["cones"]]
        if label not in self.constraints:
            labels = sorted(self.constraints) + sorted(self.cone_columns)
            raise KeyError(f"no constraint {label!r} in (P8); labels: {labels}")
        c = self.constraints[label]
        return c if isinstance(c, list) else [c]

    # ------------------------------------------------------------------ build
    def _build_variables(self) -> None:
        """The variables of (P8), scaled to km (positions) and to V (speeds)."""
        N = self.N
        self.x = cp.Variable(N, name="x_km")
        self.y = cp.Variable(N, name="y_km")
        self.z = cp.Variable(N, name="z_km")
        self.cx = cp.Variable(N, name="beam_x_km")  # q_c^n, tied to q_n by the frozen heading
        self.cy = cp.Variable(N, name="beam_y_km")
        if self.phase_one:
            self.worst = cp.Variable(name="worst_violation")  # w
            self.pw = cp.Variable(N, nonneg=True, name="power_over_pmax")  # ϖ_n = P_n / P_max
            self.sp = cp.Variable(N, name="sqrt_power")  # ς_n ≤ √ϖ_n
        else:
            self.r = cp.Variable(N, name="horizontal_sq_km2")  # epigraph of ‖p_n − q_c^n‖² − H²
        self.nu = cp.Variable(N, name="speed_over_vmax")
        self.nu2 = cp.Variable(N, name="speed_sq")  # ≥ ν²
        self.nu3 = cp.Variable(N, name="speed_cube")  # ≥ ν³
        self.h = cp.Variable(N, name="h")
        self.j = cp.Variable(N, name="inv_h")  # ≥ 1/h
        self.s = cp.Variable(N, name="s_km")  # ≥ g5 + g6
        if self.errata.c5_form == "paper":
            self.t = cp.Variable(N, name="t_km2")
            self.u = cp.Variable(N, name="u")

    def _build_parameters(self) -> None:
        """The parameters of (P8): they enter only linear expressions, so the problem is DPP."""
        N = self.N
        P = lambda name, **kw: cp.Parameter(N, name=name, **kw)  # noqa: E731
        self.p_sg, self.p_cg = P("tan_a_sin_gamma"), P("tan_a_cos_gamma")
        # linearized heading (extension, see set_point): Jacobian of the beam offset w.r.t. the displacement;
        # only built when used, so the paper's frozen-heading problem keeps its smaller compile
        if self.heading_model == "linearized":
            self.p_m11, self.p_m12, self.p_m21 = P("offset_jac_11"), P("offset_jac_12"), P("offset_jac_21")
            # the Jacobian times the start q_0 (slot 1's displacement is q_1 − q_0; DPP takes no product of
            # the two parameters, so the product is one parameter of its own, zero after slot 1)
            self.p_mx0, self.p_my0 = P("offset_jac_start_x"), P("offset_jac_start_y")
        self.p_w = P("objective_weight", nonneg=True)
        self.p_g5x, self.p_g5y = P("g5sq_grad_beam_x"), P("g5sq_grad_beam_y")
        self.p_g6a = P("g6sq_slope")
        self.p_c4c = P("c4_const")  # 2√(Pζ) + constant parts of g̃5² and g̃6²
        self.p_g4h, self.p_g4v, self.p_g4c = P("g4_dh"), P("g4_dnu"), P("g4_const")
        self.p_xk, self.p_yk, self.p_zk = P("x_k"), P("y_k"), P("z_k")
        self.p_tr = cp.Parameter(nonneg=True, name="trust_region_km")
        if self.has_c5:
            self.p_c5c = P("c5_const")
        # the scenario's constants (set_scenario): one compiled problem serves every scenario of its structure
        S = lambda name, **kw: cp.Parameter(name=name, **kw)  # noqa: E731
        self.s_xp, self.s_yp = P("haps_x_km"), P("haps_y_km")
        self.s_H, self.s_2H = P("haps_altitude_km", nonneg=True), P("twice_haps_altitude_km", nonneg=True)
        self.s_vd = S("step_max_km", nonneg=True)
        self.s_x0, self.s_y0, self.s_z0 = S("start_x_km"), S("start_y_km"), S("start_z_km")
        self.s_c6 = S("sec_alpha", nonneg=True)
        self.s_k0, self.s_k1, self.s_k2, self.s_k3 = (S(f"c3a_k{i}", nonneg=True) for i in range(4))
        self.s_lam = S("wavelength_mm", nonneg=True)
        self.s_c6rhs = S("c6_speed_coefficient", nonneg=True)
        self.s_zmin, self.s_zmax = S("z_min_km"), S("z_max_km")
        if self.errata.c5_form == "paper":
            self.s_c5u = S("c5_u_max")
            self.s_H2 = P("haps_altitude_sq_km2", nonneg=True)
        elif self.has_c5:
            self.s_c5b = S("c5_bound_km2")
        if self.phase_one:
            self.s_c4p = S("c4_power_coefficient", nonneg=True)
            self.s_c9 = S("c9_coefficient", nonneg=True)

    def _build_constraints(self) -> dict:
        """C1–C7 of (P8) (C8, C9 belong to the power step), keyed by label, in a fixed order."""
        N, errata = self.N, self.errata
        x, y, z, cx, cy, nu, h, s = self.x, self.y, self.z, self.cx, self.cy, self.nu, self.h, self.s
        # phase I's slack w enters only phase I's form, so (P8) is compiled exactly as without it
        nu_w = nu + self.worst if self.phase_one else nu
        one_w = 1 + self.worst if self.phase_one else 1
        ex, ey = cx - self.s_xp, cy - self.s_yp
        Hv = self.s_H
        dx, dy, dz = (_steps(v, v0) for v, v0 in ((x, self.s_x0), (y, self.s_y0), (z, self.s_z0)))
        zero, one = np.zeros(N), np.ones(N)
        # C̃4 right side minus left side's linear part: s² ≤ A4
        a4 = self.p_c4c + cp.multiply(self.p_g5x, cx) + cp.multiply(self.p_g5y, cy) + cp.multiply(self.p_g6a, z)
        if self.phase_one:
            a4 = a4 + self.s_c4p * self.sp
        # g̃4 (C̃3b): h⁻² ≤ G
        g4 = cp.multiply(self.p_g4h, h) + cp.multiply(self.p_g4v, nu) + self.p_g4c

        # Every conic constraint goes into ONE second-order-cone object of 4-dim cones
        # ‖X[:, i]‖ ≤ t_i: cvxpy's per-cone-object restructuring of the DPP tensor costs
        # O(#variables · #parameters) each, so one object keeps the one-time compile small.
        # Rotated cones use a² ≤ b·c ⇔ ‖(2a, b − c)‖ ≤ b + c (b, c ≥ 0).
        cones = [
            ("C1", self.s_vd * nu_w, (dx, dy, dz)),  # ‖q_n − q_{n−1}‖ ≤ V_n δ
            ("C4_epi", s - self.s_c6 * z, (ex, ey, Hv)),  # g5 + g6 ≤ s
        ]
        if self.phase_one:  # ς² ≤ ϖ
            cones.append(("sqrt_power", self.pw + 1, (2 * self.sp, self.pw - 1, zero)))
        else:  # ex² + ey² ≤ r
            cones.append(("objective_epi", self.r + 1, (2 * ex, 2 * ey, self.r - 1)))
        cones += [
            ("C4", a4 + 1, (2 * s, a4 - 1, zero)),  # s² ≤ A4
            ("nu_sq", self.nu2 + 1, (2 * nu, self.nu2 - 1, zero)),  # ν² ≤ ν2
            ("nu_cube", nu + self.nu3, (2 * self.nu2, nu - self.nu3, zero)),  # ν2² ≤ ν ν3 ⇒ ν³ ≤ ν3
            ("inv_h", h + self.j, (2 * one, h - self.j, zero)),  # 1 ≤ h j
            ("C3b", g4 + 1, (2 * self.j, g4 - 1, zero)),  # j² ≤ G ⇒ h⁻² ≤ g̃4
        ]
        if errata.c5_form == "paper":
            tt = self.t - self.s_H2
            cones += [("C5b", tt + 1, (2 * ex, 2 * ey, tt - 1)),  # t ≥ ‖p − q_c‖²
                      ("C5c", self.u + self.t, (self.s_2H, self.u - self.t, zero))]  # [u H; H t] ⪰ 0
        #: cone label -> the columns of the shared SOC object that hold its N cones
        self.cone_columns = {label: slice(i * N, (i + 1) * N) for i, (label, _, _) in enumerate(cones)}
        t_all = cp.hstack([c[1] for c in cones])
        X_all = cp.vstack([cp.hstack([c[2][i] for c in cones]) for i in range(3)])
        # eq (3) at the frozen heading, plus (heading_model='linearized') the first-order change of the
        # beam offset with the slot's displacement (dx, dy) through the heading
        beam_x, beam_y = x + cp.multiply(self.p_sg, z), y - cp.multiply(self.p_cg, z)
        if self.heading_model == "linearized":
            ux, uy = _steps(x, 0.0), _steps(y, 0.0)  # the displacements with q_0 taken out (p_mx0, p_my0)
            beam_x = beam_x + cp.multiply(self.p_m11, ux) + cp.multiply(self.p_m12, uy) - self.p_mx0
            beam_y = beam_y + cp.multiply(self.p_m21, ux) - cp.multiply(self.p_m11, uy) - self.p_my0
        cons = {
            "cones": cp.SOC(t_all, X_all, axis=0),
            "beam_x": cx == beam_x,
            "beam_y": cy == beam_y,
            "C2": [nu >= 0, nu <= 1],
            "C3a": self.s_k0 + self.s_k2 * cp.sum(self.nu2) + self.s_k3 * cp.sum(self.nu3) + self.s_k1 * cp.sum(h)
            <= one_w,
            "C6": self.s_lam * z <= self.s_c6rhs * nu_w,
            "C7": [z >= self.s_zmin, z <= self.s_zmax],
            "trust_region": [x - self.p_xk <= self.p_tr, self.p_xk - x <= self.p_tr,
                             y - self.p_yk <= self.p_tr, self.p_yk - y <= self.p_tr,
                             z - self.p_zk <= self.p_tr, self.p_zk - z <= self.p_tr],
        }
        if errata.c5_form == "paper":
            cons["C5a"] = self.u <= self.s_c5u
        elif self.has_c5:  # g̃5² ≥ H²/(1−κ²), affine in the beam centre
            cons["C5"] = (self.p_c5c + cp.multiply(self.p_g5x, cx) + cp.multiply(self.p_g5y, cy)
                          >= (self.s_c5b - self.s_c5b * self.worst if self.phase_one else self.s_c5b))
        if self.phase_one:
            cons["C8"] = self.pw <= one_w
            cons["C9"] = self.s_c9 * cp.sum(self.pw) <= one_w
        return cons

    # ------------------------------------------------------------------ parameters
    def set_point(self, lin: Linearization, trust_region_m: float) -> None:
        """Fill every parameter from the linearization point (all numpy, no cvxpy expression)."""
        scn = self.scn
        q = np.asarray(lin.uav_m, float)
        g = np.asarray(lin.heading_rad, float)
        sg, cg = self.tan_a * np.sin(g), self.tan_a * np.cos(g)
        c = ph.beam_center(q, g, scn.observation_angle_rad)
        d2 = ph.squared_distance(self.haps_m, c)  # m²
        slope = rate_slope(scn, lin.power_w, d2)
        self.p_sg.value, self.p_cg.value = sg, cg
        # offset o = z tan α R d/‖d‖ (R: rotation by −90°); d(o)/d(d) at d_k = z_k tan α/‖d_k‖ R (I − d̂ d̂ᵀ),
        # which maps d_k itself to 0, so the linearized beam centre equals eq (3) at the point
        if self.heading_model == "linearized":
            prev = ph.previous_positions(q, self.start_m)
            dk = np.hypot(q[:, 0] - prev[:, 0], q[:, 1] - prev[:, 1])
            kap = np.where(dk > 1.0, q[:, 2] * self.tan_a / np.maximum(dk, 1.0), 0.0)  # off below 1 m steps
            c_, s_ = np.cos(g), np.sin(g)
            m11, m12, m21 = -kap * c_ * s_, kap * c_ ** 2, -kap * s_ ** 2
            self.p_m11.value, self.p_m12.value, self.p_m21.value = m11, m12, m21
            x0, y0 = self.start_m[0] / KM, self.start_m[1] / KM
            first = np.zeros(self.N)
            first[0] = 1.0
            self.p_mx0.value = first * (m11[0] * x0 + m12[0] * y0)
            self.p_my0.value = first * (m21[0] * x0 - m11[0] * y0)
        self.p_w.value = slope / np.max(slope)
        qk = q / KM
        # g̃5² = D_k² + ∇_{q_c} D² · (q_c − q_c^k): with q_c affine in q at the frozen heading this is
        # exactly the first-order expansion in q with the gradient of Appendix A (eq 28 with its factor 2)
        f = 1.0 if self.errata.g5_gradient == "paper" else 2.0
        ex_k = (c[:, 0] - self.haps_m[:, 0]) / KM
        ey_k = (c[:, 1] - self.haps_m[:, 1]) / KM
        self.p_g5x.value, self.p_g5y.value = f * ex_k, f * ey_k
        g5c = d2 / KM ** 2 - f * ex_k * c[:, 0] / KM - f * ey_k * c[:, 1] / KM
        zk = qk[:, 2]
        self.p_g6a.value = 2 * self.c6 ** 2 * zk  # g̃6² = c6² (2 z_k z − z_k²)
        factor = 2.0 if self.errata.c4_form == "corrected" else 1.0
        rhs = factor * np.sqrt(np.asarray(lin.power_w, float) * scn.zeta) / KM ** 2
        if self.phase_one:  # the powers are variables: C̃4's right side is s_c4p ς_n
            rhs = np.zeros(self.N)
        self.p_c4c.value = rhs + g5c - self.c6 ** 2 * zk ** 2
        if hasattr(self, "p_c5c"):
            self.p_c5c.value = g5c
        V, v0 = scn.v_max_mps, scn.v0_mps
        hk, vk = np.asarray(lin.h, float), np.asarray(lin.speed_mps, float)
        self.p_g4h.value = 2 * hk
        self.p_g4v.value = 2 * vk * V / v0 ** 2
        self.p_g4c.value = -hk ** 2 - vk ** 2 / v0 ** 2
        self.p_xk.value, self.p_yk.value, self.p_zk.value = qk[:, 0], qk[:, 1], qk[:, 2]
        self.p_tr.value = trust_region_m / KM
        self._d2 = d2

    # ------------------------------------------------------------------ solve
    def _solve_once(self, opts: dict, note: str = "") -> str:
        """One Clarabel solve of the problem as set; its status (a solver error as ``solver_error: ...``, never
        raised to the user)."""
        try:
            with warnings.catch_warnings():
                # cvxpy warns "Solution may be inaccurate" for status optimal_inaccurate; that status is
                # returned with the step, which is then judged on C1–C9, so the warning carries no extra information
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.solve(**opts)
            return str(self.problem.status)
        except cp.error.SolverError as exc:
            return f"solver_error: {note}{exc}"

    def solve(self, lin: Linearization, trust_region_m: float) -> StepResult:
        """Solve (P8) around ``lin``; returns values in SI units and the timings.

        ``compile_s`` is cvxpy's time to (re)build the solver's data (the full
        compile on the first call, the DPP parameter refill afterwards);
        ``solve_s`` is the time Clarabel reports.

        DPP or not: the problem is always DPP and built once. With ``use_dpp``
        cvxpy compiles it once and later only refills the parameters (~2 ms).
        The one-time DPP compile, though, costs O(#variables · #parameters)
        time and memory in cvxpy's cone restructuring (measured with all cones
        in one SOC block: 0.05 s at N = 60, 0.3 s at N = 240, 7.7 s and 3.6 GB
        at N = 1200), while compiling the same problem with the parameters as
        constants costs 0.03-0.15 s at any N up to 2400. So beyond
        :attr:`DPP_MAX_SLOTS` slots the default re-canonicalizes at every
        solve (``ignore_dpp=True``).
        """
        self.set_point(lin, trust_region_m)
        t0 = time.perf_counter()
        opts = {"solver": cp.CLARABEL, "ignore_dpp": not self.use_dpp, **self.solver_options}
        status = self._solve_once(opts)
        if status.startswith("solver_error"):
            # Clarabel failed on the data cvxpy updated in place in the solver of the previous solves: once more
            # from a new solver. Only this failure path differs; a solve that succeeds the first time is untouched
            status = self._solve_once({**opts, "warm_start": False}, "also from a new solver: ")
        wall = time.perf_counter() - t0
        # Clarabel's 'almost solved' point is a candidate like any other: the AO (and phase I) judge every step on
        # the original constraints C1–C9 and the true objective (reproisar.solve.ao.trajectory_step), so the
        # solver's accuracy cannot make an accepted step wrong, only a rejected one more likely
        usable = (cp.OPTIMAL, cp.OPTIMAL_INACCURATE)
        stats = self.problem.solver_stats if status in usable else None
        solve_s = float(stats.solve_time) if stats is not None and stats.solve_time is not None else 0.0
        comp = self.problem.compilation_time if self.problem.compilation_time is not None else wall - solve_s
        if status not in usable:
            return StepResult(str(status), None, None, None, None, float(comp), solve_s)
        q = np.stack([self.x.value, self.y.value, self.z.value], axis=1) * KM
        v = np.asarray(self.nu.value, float) * self.scn.v_max_mps
        h = np.asarray(self.h.value, float)
        if self.phase_one:
            return StepResult(str(status), q, v, h, None, float(comp), solve_s, float(self.worst.value))
        c_frozen = ph.beam_center(q, lin.heading_rad, self.scn.observation_angle_rad)
        new_d2 = ph.squared_distance(self.haps_m, c_frozen)
        sur = float(np.sum(rate_surrogate(self.scn, lin.power_w, self._d2, new_d2)))
        return StepResult(str(status), q, v, h, sur, float(comp), solve_s)

