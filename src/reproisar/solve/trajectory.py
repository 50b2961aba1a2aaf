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
"""

from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass
from typing import Literal

import cvxpy as cp
import numpy as np

from ..core import model
from ..core import physics as ph
from ..core.scenario import Scenario
from .options import DPP_MAX_SLOTS, Errata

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


def rate_slope(scn: Scenario, power_w, haps_to_beam_sq_m2):
    """N^(k)(n) = B log2(e) P c / (D⁴ + D² P c), c = G_t G_r^c ρ0 / σ̃0² [bit/s per m²] (text after P3).

    Minus the derivative of R(n) with respect to D² = ‖p_n − q_c^n‖²; with
    M^(k)(n) = R(n) at D², R̃ = M − N (D² − D_k²) ≤ R (R is convex in D²).
    """
    d2 = np.asarray(haps_to_beam_sq_m2, float)
    pc = np.asarray(power_w, float) * scn.comm_gain_constant
    return scn.comm_bandwidth_hz * math.log2(math.e) * pc / (d2 ** 2 + d2 * pc)


def rate_surrogate(scn: Scenario, power_w, ref_sq_m2, new_sq_m2):
    """R̃(n) = M − N (D² − D_k²) [bit/s]: the first-order lower bound of R(n) in D² (before P4)."""
    a = model.comm_gain_per_watt(scn, ref_sq_m2)
    m = model.rate_bps(scn, power_w, a)
    return m - rate_slope(scn, power_w, ref_sq_m2) * (np.asarray(new_sq_m2) - np.asarray(ref_sq_m2))


def g4_linearization(h_k, speed_k_mps, h, speed_mps, v0_mps):
    """g̃4 = h_k² + V_k²/v0² + 2h_k (h − h_k) + 2V_k/v0² (V − V_k): first-order lower bound of g4 (C̃3b)."""
    return (h_k ** 2 + speed_k_mps ** 2 / v0_mps ** 2 + 2 * h_k * (h - h_k)
            + 2 * speed_k_mps / v0_mps ** 2 * (speed_mps - speed_k_mps))


def g5_sq_gradient(haps_m, uav_m, heading_rad, alpha_rad, paper_form: bool = False):
    """∇_q ‖p_n − q_c^n‖² at fixed heading (Appendix A), shape (N, 3).

    [2(x_c − x_p), 2(y_c − y_p), 2 tan α ((x_c − x_p) sin γ − (y_c − y_p) cos γ)];
    ``paper_form`` returns eq (28) as printed (without the factor 2).
    """
    c = ph.beam_center(uav_m, heading_rad, alpha_rad)
    ex = c[:, 0] - haps_m[:, 0]
    ey = c[:, 1] - haps_m[:, 1]
    ta = math.tan(alpha_rad)
    g = np.stack([ex, ey, ta * (ex * np.sin(heading_rad) - ey * np.cos(heading_rad))], axis=1)
    return g if paper_form else 2.0 * g


def c4_surrogate_lhs(haps_m, uav_m, heading_rad, alpha_rad, lin_uav_m, paper_gradient: bool = False):
    """(g5 + g6)² − g̃5² − g̃6² [m²] at ``uav_m``, linearized at ``lin_uav_m`` (C̃4; both at the same heading).

    With the corrected gradient this upper-bounds (g5+g6)² − g5² − g6² = 2 g5 g6.
    """
    c = ph.beam_center(uav_m, heading_rad, alpha_rad)
    g5sq = ph.squared_distance(haps_m, c)
    c6 = 1.0 / math.cos(alpha_rad)
    g6 = c6 * uav_m[:, 2]
    ck = ph.beam_center(lin_uav_m, heading_rad, alpha_rad)
    g5sq_k = ph.squared_distance(haps_m, ck)
    grad = g5_sq_gradient(haps_m, lin_uav_m, heading_rad, alpha_rad, paper_gradient)
    g5sq_lin = g5sq_k + np.sum(grad * (uav_m - lin_uav_m), axis=1)
    zk = lin_uav_m[:, 2]
    g6sq_lin = c6 ** 2 * (zk ** 2 + 2 * zk * (uav_m[:, 2] - zk))
    return (np.sqrt(g5sq) + g6) ** 2 - g5sq_lin - g6sq_lin


def _steps(v, v0):
    """q_n − q_{n−1} along one axis for n = 1..N, with q_0 = ``v0`` (also for N = 1, where diff is empty)."""
    return v[:1] - v0 if v.shape[0] == 1 else cp.hstack([v[:1] - v0, cp.diff(v)])


class TrajectoryProblem:
    """(P8) for one scenario: build once, then :meth:`solve` at successive linearization points."""

    #: up to this many slots the DPP fast path is used by default (see :meth:`solve`)
    DPP_MAX_SLOTS = DPP_MAX_SLOTS

    def __init__(self, scn: Scenario, errata: Errata = Errata(), solver_options: dict | None = None,
                 dpp: Literal["auto", "always", "never"] = "auto",
                 heading_model: Literal["frozen", "linearized"] = "frozen"):
        if dpp not in ("auto", "always", "never"):
            raise ValueError(f"dpp must be 'auto', 'always' or 'never'; got {dpp!r}")
        if heading_model not in ("frozen", "linearized"):
            raise ValueError(f"heading_model must be 'frozen' or 'linearized'; got {heading_model!r}")
        self.heading_model = heading_model
        self.scn = scn
        self.use_dpp = dpp == "always" or (dpp == "auto" and scn.n_slots <= self.DPP_MAX_SLOTS)
        self.errata = errata
        self.solver_options = dict(solver_options or {})
        self.N = scn.n_slots
        self.haps_m = model.haps_orbit(scn)
        self.start_m = model.uav_start(scn)
        self.tan_a = math.tan(scn.observation_angle_rad)
        self.c6 = 1.0 / math.cos(scn.observation_angle_rad)
        self.kappa = scn.range_cos_beta_min
        self._build_variables()
        self._build_parameters()
        #: the constraints of (P8) keyed by the paper's labels (C1 ... C7, with C3a/C3b the split of C3 and
        #: the epigraphs and trust region named as such); the conic ones share one SOC object (see
        #: :attr:`cone_columns`)
        self.constraints = self._build_constraints()
        flat = []
        for c in self.constraints.values():
            flat.extend(c if isinstance(c, list) else [c])
        # objective: Σ w_n ‖p_n − q_c^n‖² in km² (constant H² dropped), w_n = N_n / max N
        self.problem = cp.Problem(cp.Minimize(self.p_w @ self.r), flat)
        if not self.problem.is_dpp():
            raise RuntimeError("internal error: (P8) is not DPP")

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
        self.p_w = P("objective_weight", nonneg=True)
        self.p_g5x, self.p_g5y = P("g5sq_grad_beam_x"), P("g5sq_grad_beam_y")
        self.p_g6a = P("g6sq_slope")
        self.p_c4c = P("c4_const")  # 2√(Pζ) + constant parts of g̃5² and g̃6²
        self.p_g4h, self.p_g4v, self.p_g4c = P("g4_dh"), P("g4_dnu"), P("g4_const")
        self.p_xk, self.p_yk, self.p_zk = P("x_k"), P("y_k"), P("z_k")
        self.p_tr = cp.Parameter(nonneg=True, name="trust_region_km")
        if self.kappa > 0 and self.errata.c5_form == "corrected":
            self.p_c5c = P("c5_const")

    def _build_constraints(self) -> dict:
        """C1–C7 of (P8) (C8, C9 belong to the power step), keyed by label, in a fixed order."""
        scn, N, errata = self.scn, self.N, self.errata
        x, y, z, cx, cy, r, nu, h, s = self.x, self.y, self.z, self.cx, self.cy, self.r, self.nu, self.h, self.s
        xp, yp = self.haps_m[:, 0] / KM, self.haps_m[:, 1] / KM
        Hk = scn.haps_altitude_m / KM
        ex, ey = cx - xp, cy - yp
        vd_km = scn.v_max_mps * scn.slot_s / KM
        x0, y0, z0 = self.start_m / KM
        dx, dy, dz = (_steps(v, v0) for v, v0 in ((x, x0), (y, y0), (z, z0)))
        V = scn.v_max_mps
        k0 = N * scn.slot_s * scn.p0_w / scn.uav_energy_j
        k2 = scn.slot_s * scn.p0_w * 3 * V ** 2 / (scn.u_tip_mps ** 2 * scn.uav_energy_j)
        k3 = (scn.slot_s * 0.5 * scn.fuselage_drag_ratio * scn.air_density_kgpm3 * scn.rotor_solidity
              * scn.rotor_disc_area_m2 * V ** 3 / scn.uav_energy_j)
        k1 = scn.slot_s * scn.p1_w / scn.uav_energy_j
        zero, one, Hv = np.zeros(N), np.ones(N), np.full(N, Hk)
        # C̃4 right side minus left side's linear part: s² ≤ A4
        a4 = self.p_c4c + cp.multiply(self.p_g5x, cx) + cp.multiply(self.p_g5y, cy) + cp.multiply(self.p_g6a, z)
        # g̃4 (C̃3b): h⁻² ≤ G
        g4 = cp.multiply(self.p_g4h, h) + cp.multiply(self.p_g4v, nu) + self.p_g4c

        # Every conic constraint goes into ONE second-order-cone object of 4-dim cones
        # ‖X[:, i]‖ ≤ t_i: cvxpy's per-cone-object restructuring of the DPP tensor costs
        # O(#variables · #parameters) each, so one object keeps the one-time compile small.
        # Rotated cones use a² ≤ b·c ⇔ ‖(2a, b − c)‖ ≤ b + c (b, c ≥ 0).
        cones = [
            ("C1", vd_km * nu, (dx, dy, dz)),  # ‖q_n − q_{n−1}‖ ≤ V_n δ
            ("C4_epi", s - self.c6 * z, (ex, ey, Hv)),  # g5 + g6 ≤ s
            ("objective_epi", r + 1, (2 * ex, 2 * ey, r - 1)),  # ex² + ey² ≤ r
            ("C4", a4 + 1, (2 * s, a4 - 1, zero)),  # s² ≤ A4
            ("nu_sq", self.nu2 + 1, (2 * nu, self.nu2 - 1, zero)),  # ν² ≤ ν2
            ("nu_cube", nu + self.nu3, (2 * self.nu2, nu - self.nu3, zero)),  # ν2² ≤ ν ν3 ⇒ ν³ ≤ ν3
            ("inv_h", h + self.j, (2 * one, h - self.j, zero)),  # 1 ≤ h j
            ("C3b", g4 + 1, (2 * self.j, g4 - 1, zero)),  # j² ≤ G ⇒ h⁻² ≤ g̃4
        ]
        if errata.c5_form == "paper":
            tt = self.t - Hk ** 2
            cones += [("C5b", tt + 1, (2 * ex, 2 * ey, tt - 1)),  # t ≥ ‖p − q_c‖²
                      ("C5c", self.u + self.t, (2 * Hv, self.u - self.t, zero))]  # [u H; H t] ⪰ 0
        #: cone label -> the columns of the shared SOC object that hold its N cones
        self.cone_columns = {label: slice(i * N, (i + 1) * N) for i, (label, _, _) in enumerate(cones)}
        t_all = cp.hstack([c[1] for c in cones])
        X_all = cp.vstack([cp.hstack([c[2][i] for c in cones]) for i in range(3)])
        # eq (3) at the frozen heading, plus (heading_model='linearized') the first-order change of the
        # beam offset with the slot's displacement (dx, dy) through the heading
        beam_x, beam_y = x + cp.multiply(self.p_sg, z), y - cp.multiply(self.p_cg, z)
        if self.heading_model == "linearized":
            beam_x = beam_x + cp.multiply(self.p_m11, dx) + cp.multiply(self.p_m12, dy)
            beam_y = beam_y + cp.multiply(self.p_m21, dx) - cp.multiply(self.p_m11, dy)
        cons = {
            "cones": cp.SOC(t_all, X_all, axis=0),
            "beam_x": cx == beam_x,
            "beam_y": cy == beam_y,
            "C2": [nu >= 0, nu <= 1],
            "C3a": k0 + cp.sum(k2 * self.nu2 + k3 * self.nu3 + k1 * h) <= 1,
            "C6": scn.wavelength_m * KM * z <= (scn.azimuth_resolution_min_m * scn.cpi_s
                                               * math.cos(scn.observation_angle_rad) * V) * nu,
            "C7": [z >= scn.z_min_m / KM, z <= scn.z_max_m / KM],
            "trust_region": [x - self.p_xk <= self.p_tr, self.p_xk - x <= self.p_tr,
                             y - self.p_yk <= self.p_tr, self.p_yk - y <= self.p_tr,
                             z - self.p_zk <= self.p_tr, self.p_zk - z <= self.p_tr],
        }
        if errata.c5_form == "paper":
            cons["C5a"] = self.u <= 1 - self.kappa ** 2
        elif self.kappa > 0:  # g̃5² ≥ H²/(1−κ²), affine in the beam centre
            cons["C5"] = (self.p_c5c + cp.multiply(self.p_g5x, cx) + cp.multiply(self.p_g5y, cy)
                          >= Hk ** 2 / (1 - self.kappa ** 2))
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
            self.p_m11.value, self.p_m12.value, self.p_m21.value = -kap * c_ * s_, kap * c_ ** 2, -kap * s_ ** 2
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
        try:
            with warnings.catch_warnings():
                # cvxpy warns "Solution may be inaccurate" for status optimal_inaccurate; that status is
                # checked below and the step rejected, so the warning carries no extra information
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.solve(**opts)
            status = self.problem.status
        except cp.error.SolverError as exc:  # reported as a non-optimal status, never raised to the user
            status = f"solver_error: {exc}"
        wall = time.perf_counter() - t0
        stats = self.problem.solver_stats if status == cp.OPTIMAL else None
        solve_s = float(stats.solve_time) if stats is not None and stats.solve_time is not None else 0.0
        comp = self.problem.compilation_time if self.problem.compilation_time is not None else wall - solve_s
        if status != cp.OPTIMAL:
            return StepResult(str(status), None, None, None, None, float(comp), solve_s)
        q = np.stack([self.x.value, self.y.value, self.z.value], axis=1) * KM
        v = np.asarray(self.nu.value, float) * self.scn.v_max_mps
        h = np.asarray(self.h.value, float)
        c_frozen = ph.beam_center(q, lin.heading_rad, self.scn.observation_angle_rad)
        new_d2 = ph.squared_distance(self.haps_m, c_frozen)
        sur = float(np.sum(rate_surrogate(self.scn, lin.power_w, self._d2, new_d2)))
        return StepResult(str(status), q, v, h, sur, float(comp), solve_s)
