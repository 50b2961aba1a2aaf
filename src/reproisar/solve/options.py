"""Settings of Algorithm 1 and of the trajectory step, checked on construction, and the size check.

Nothing here imports cvxpy, so a configuration can be validated without loading the solver.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, field
from typing import Literal

from ..core.docstrings import fill
from ..core.errors import short_repr
from ..core.feasibility import DEFAULT_TOL
from ..core.scenario import Scenario

#: up to this many slots (P8) is compiled once as a DPP problem by default (``dpp='auto'``)
DPP_MAX_SLOTS = 200


@dataclass(frozen=True)
class Errata:
    """Which form of each erratum to build (``"corrected"`` by default, ``"paper"`` as printed)."""

    c4_form: Literal["corrected", "paper"] = "corrected"  # eq (25): 2·g5·g6 vs g5·g6
    c5_form: Literal["corrected", "paper"] = "corrected"  # slacks t, u of C̃5a-c
    g5_gradient: Literal["corrected", "paper"] = "corrected"  # eq (28): factor 2

    def __post_init__(self) -> None:
        for name in ("c4_form", "c5_form", "g5_gradient"):
            v = getattr(self, name)
            if v not in ("corrected", "paper"):
                raise ValueError(f"Errata.{name} must be 'corrected' or 'paper'; got {v!r}")


#: peak-memory model of one AO run, phase I included [bytes], fitted to peak RSS measured on 2026-12-13 (Python
#: 3.11, cvxpy 1.9.3, Clarabel 0.11.1): 150 MiB of interpreter and libraries, 0.047 MiB per slot when (P8) is
#: re-canonicalized per solve (N = 240..2400: 151..251 MiB), and 0.0024 MiB per slot² for the one-time DPP
#: compile (N = 200: 236 MiB; N = 1200: 3.6 GB). Phase I solves a problem of (P8)'s size
#: (:mod:`reproisar.solve.infeasibility`); with DPP the process keeps its compile beside (P8)'s, so the DPP term
#: counts twice, and without DPP one problem is built at a time. Measured on 2026-12-18 (runs that went through
#: phase I): N = 200 (DPP) 250 MiB, N = 2400 245 MiB. The estimate adds a 50 % margin.
_MEM_BASE_B, _MEM_PER_SLOT_B, _MEM_DPP_PER_SLOT2_B, _MEM_MARGIN = 150 * 2 ** 20, 0.047 * 2 ** 20, 0.0024 * 2 ** 20, 1.5


def memory_estimate_bytes(n_slots: int, use_dpp: bool) -> float:
    """Estimated peak memory of an AO run with ``n_slots`` slots [bytes] (see the model above).

    Parameters
    ----------
    n_slots : int
        N [1].
    use_dpp : bool
        Whether (P8) is built with DPP [-].

    Returns
    -------
    float
        The estimate [bytes].
    """
    n = float(n_slots)
    per = _MEM_PER_SLOT_B * n + (COMPILED_CACHE_SIZE * _MEM_DPP_PER_SLOT2_B * n * n if use_dpp else 0.0)
    return _MEM_MARGIN * (_MEM_BASE_B + per)


#: how many compiled problems a process keeps (reproisar.solve.compiled): (P8) and phase I's form of it; only
#: DPP problems (N ≤ DPP_MAX_SLOTS) are kept
COMPILED_CACHE_SIZE = 2


def cache_memory_bytes() -> float:
    """The most the compiled problems kept from earlier runs of a process can hold beside the current run's
    [bytes]: the cache's COMPILED_CACHE_SIZE problems, each at most the DPP compile of :data:`DPP_MAX_SLOTS`
    slots (the model above, with its margin).

    Returns
    -------
    float
        The bound [bytes].
    """
    return COMPILED_CACHE_SIZE * _MEM_MARGIN * _MEM_DPP_PER_SLOT2_B * DPP_MAX_SLOTS ** 2


def max_slots(limit_bytes: float, use_dpp: bool) -> int:
    """The largest N whose :func:`memory_estimate_bytes` fits in ``limit_bytes``.

    Parameters
    ----------
    limit_bytes : float
        The memory limit [bytes].
    use_dpp : bool
        Whether (P8) is built with DPP [-].

    Returns
    -------
    int
        The largest N [1].
    """
    budget = limit_bytes / _MEM_MARGIN - _MEM_BASE_B
    if budget <= 0:
        return 0
    if use_dpp:
        a, b = COMPILED_CACHE_SIZE * _MEM_DPP_PER_SLOT2_B, _MEM_PER_SLOT_B
        return int((-b + math.sqrt(b * b + 4 * a * budget)) / (2 * a))
    return int(budget / _MEM_PER_SLOT_B)


#: the start heuristic's altitude profiles (:func:`reproisar.solve.start.initial_trajectory`)
START_PROFILES = ("auto", "level", "descend", "climb")


@dataclass(frozen=True)
class AOOptions:
    """Settings of Algorithm 1 (not physics: those live in the Scenario)."""

    tol: float = 1e-6
    max_iter: int = 50
    trust_region_m: float = 200.0
    trust_region_min_m: float = 0.05
    trust_region_max_m: float = 5000.0
    trust_region_grow: float = 2.0  # factor after an accepted step
    trust_region_shrink: float = 4.0  # divisor after a rejected step
    errata: Errata = Errata()
    heading_rad: float | None = None  # fixed heading γ for every slot; None: flight direction
    #: the start heuristic's flight direction rotated by this angle from the direction to the HAPs [deg]
    #: (:func:`reproisar.solve.start.initial_trajectory`); 0 is the documented start. Another value is a
    #: different feasible start of the same scenario: a verdict that moves with it is the AO's local optimum
    start_heading_offset_deg: float = 0.0
    #: the start heuristic's altitude profile: 'auto' (the documented start: level, else descending if C4 fails
    #: at z_0), 'level', 'descend' or 'climb' (:func:`reproisar.solve.start.initial_trajectory`)
    start_profile: str = "auto"
    #: the start heuristic's speed, as a multiple of the minimum-power speed (raised to what C6 needs) [1]
    start_speed_factor: float = 1.0
    solver_options: dict = field(default_factory=dict)
    dpp: str = "auto"  # 'auto' | 'always' | 'never': see TrajectoryProblem.solve
    #: 'frozen' (the paper's reading: γ_n fixed inside a step) or 'linearized' (an extension: the beam
    #: centre's first-order dependence on the heading, so a fixed point is stationary for (P3))
    heading_model: str = "frozen"
    feasibility_tol: float = DEFAULT_TOL
    keep_iterates: bool = True  # keep every accepted trajectory (for the iteration timeline)
    #: False only for diagnostics (measuring what a paper-literal surrogate would return): candidates are
    #: then accepted on the objective alone and a final violation gives status 'violates_constraints'
    #: (with the report) instead of an error. Never the default.
    enforce_feasibility: bool = True
    #: True (the default): a step whose true sum rate is lower than the current one is rejected, so the
    #: objective history is nondecreasing by construction. False: Algorithm 1 as printed, which accepts
    #: every feasible optimal step (Fig. 3's monotonicity is then something the run can get wrong).
    monotone_safeguard: bool = True

    #: the memory the trajectory step may use [GiB]; a larger problem is refused before it is built
    memory_limit_gib: float = 4.0
    #: work bound of the AO: at most this many (P8) solves over all iterations and trust-region attempts (a
    #: shrink factor near 1 with a small tol could otherwise try thousands per iteration); reached, the run
    #: stops with status iteration_cap and says so
    max_solves: int = 2000
    #: work bound of phase I: solves of each of its 3 refinements (a problem of (P8)'s size each), a count
    #: rather than seconds so that the same scenario gives the same evidence on every machine; spent, the best
    #: violation reached is the evidence (no_feasible_start, "may still be feasible")
    phase_one_max_iter: int = 100

    def __post_init__(self) -> None:
        def real(name, lo, hi, lo_open=True):
            v = getattr(self, name)
            ok = isinstance(v, numbers.Real) and not isinstance(v, bool)
            try:
                ok = ok and math.isfinite(v) and (v > lo if lo_open else v >= lo) and v <= hi
            except OverflowError:  # an integer beyond any float
                ok = False
            if not ok:
                raise ValueError(f"AOOptions.{name} = {short_repr(v)} is outside its allowed range "
                                 f"{'(' if lo_open else '['}{lo:g}, {hi:g}]")
            object.__setattr__(self, name, float(v))

        def integer(name, lo, hi):
            v = getattr(self, name)
            if not (isinstance(v, numbers.Integral) and not isinstance(v, bool) and lo <= v <= hi):
                raise ValueError(f"AOOptions.{name} = {short_repr(v)} must be an integer in [{lo}, {hi}]")
            object.__setattr__(self, name, int(v))

        real("tol", 0.0, 0.1)
        integer("max_iter", 1, 10000)
        for name in ("trust_region_m", "trust_region_min_m", "trust_region_max_m"):
            real(name, 0.0, 1e6)
        real("trust_region_grow", 1.0, 100.0, lo_open=False)
        real("trust_region_shrink", 1.0, 100.0)
        real("feasibility_tol", 0.0, 1e-2)
        real("memory_limit_gib", 0.0, 1e4)
        integer("max_solves", 1, 1000000)
        integer("phase_one_max_iter", 1, 100000)
        if self.heading_rad is not None:
            real("heading_rad", -4 * math.pi, 4 * math.pi, lo_open=False)
        real("start_heading_offset_deg", -360.0, 360.0, lo_open=False)
        real("start_speed_factor", 0.0, 10.0)
        if self.start_profile not in START_PROFILES:
            raise ValueError(f"AOOptions.start_profile = {self.start_profile!r} must be one of {START_PROFILES}")
        if self.heading_model not in ("frozen", "linearized"):
            raise ValueError(f"AOOptions.heading_model = {self.heading_model!r} must be 'frozen' or 'linearized'")
        if self.dpp not in ("auto", "always", "never"):
            raise ValueError(f"AOOptions.dpp = {self.dpp!r} must be 'auto', 'always' or 'never'")
        if not isinstance(self.errata, Errata):
            raise ValueError(f"AOOptions.errata must be an Errata; got {self.errata!r}")
        if not isinstance(self.solver_options, dict):
            raise ValueError(f"AOOptions.solver_options must be a dict; got {self.solver_options!r}")
        for key, value in self.solver_options.items():
            bad = _clarabel_setting_problem(key, value)
            if bad:
                raise ValueError(f"AOOptions.solver_options: {bad}")
        for name in ("keep_iterates", "enforce_feasibility", "monotone_safeguard"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"AOOptions.{name} must be true or false; got {getattr(self, name)!r}")
        if not self.trust_region_min_m <= self.trust_region_m <= self.trust_region_max_m:
            raise ValueError("AOOptions trust regions must satisfy 0 < trust_region_min_m <= trust_region_m <= "
                             f"trust_region_max_m; got {self.trust_region_min_m}, {self.trust_region_m}, "
                             f"{self.trust_region_max_m}")


#: Clarabel's settings this project never lets a caller set: the solve's own output, and the fixed-size array
_FIXED_SETTINGS = ("verbose", "pardiso_iparm")


def _clarabel_setting_problem(key, value) -> str | None:
    """Why ``key = value`` is not a setting Clarabel takes (None if it is): ``key`` must be a field of
    ``clarabel.DefaultSettings`` (cvxpy passes every key on, and would take a key such as ``solver`` as its own),
    ``value`` of that field's type (an integer where Clarabel keeps an integer, ``true``/``false`` for a switch),
    a number finite and non-negative (``time_limit`` may be infinite), and the whole accepted by Clarabel's own
    settings check (it names a bad choice such as ``direct_solve_method``), tried on a one-variable problem."""
    import clarabel
    import numpy as np
    import scipy.sparse as sp

    defaults = clarabel.DefaultSettings()
    names = sorted(a for a in dir(defaults) if not a.startswith("_") and a != "default" and a not in _FIXED_SETTINGS)
    if not isinstance(key, str) or key not in names:
        return f"{short_repr(key)} is not a Clarabel setting this project passes on; allowed: {', '.join(names)}"
    default = getattr(defaults, key)
    kind = type(default)
    if kind is bool:
        ok = isinstance(value, bool)
    elif kind is int:
        ok = isinstance(value, int) and not isinstance(value, bool) and 0 <= value < 2**32
    elif kind is float:
        ok = (isinstance(value, numbers.Real) and not isinstance(value, bool) and value >= 0
              and (math.isfinite(value) or key == "time_limit") and not math.isnan(value))
    else:
        ok = isinstance(value, kind)
    if not ok:
        rng = {bool: "true or false", int: "an integer in [0, 2**32)", float: "a finite number >= 0"}.get(kind,
                                                                                                   kind.__name__)
        return f"{key} = {short_repr(value)}: Clarabel's {key} is {rng} (default {default!r})"
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    try:
        setattr(settings, key, float(value) if kind is float else value)
        clarabel.DefaultSolver(sp.csc_matrix((1, 1)), np.ones(1), sp.csc_matrix(-np.ones((1, 1))), np.zeros(1),
                               [clarabel.NonnegativeConeT(1)], settings)
    except Exception as exc:  # noqa: BLE001 - Clarabel's settings check raises a bare Exception
        return f"{key} = {short_repr(value)}: refused by Clarabel ({' '.join(str(exc).split())})"
    return None


class ProblemTooLarge(ValueError):
    """The trajectory step of this scenario would not fit in the memory limit (bad input, not a crash)."""


@fill()
def check_problem_size(scn: Scenario, options: "AOOptions") -> int:
    """Refuse, before anything is built, a scenario whose trajectory step exceeds the memory limit.

    %(scenario)s
    options : AOOptions
        The AO's options (its memory limit in GiB) [-].

    Returns
    -------
    int
        The estimated peak memory [bytes].
    """
    use_dpp = options.dpp == "always" or (options.dpp == "auto" and scn.n_slots <= DPP_MAX_SLOTS)
    need = memory_estimate_bytes(scn.n_slots, use_dpp)
    limit = options.memory_limit_gib * 2 ** 30
    if need > limit:
        n_max = max_slots(limit, use_dpp)
        raise ProblemTooLarge(
            f"N = duration_s / slot_s = {scn.duration_s:g} / {scn.slot_s:g} = {scn.n_slots} slots needs about "
            f"{need / 2 ** 30:.3g} GiB in the trajectory step (dpp={'on' if use_dpp else 'off'}), above the "
            f"memory limit of {options.memory_limit_gib:g} GiB (AOOptions.memory_limit_gib); allowed: N <= {n_max}")
    return int(need)


