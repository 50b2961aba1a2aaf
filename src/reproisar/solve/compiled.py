"""The compiled (P8)s of this process, one per structure (:func:`~reproisar.solve.trajectory.structure_key`):
every AO run takes its trajectory problem from here, so cvxpy's compile is paid once per process and
structure."""

from __future__ import annotations

from typing import Literal

from ..core.docstrings import fill
from ..core.scenario import Scenario
from .options import COMPILED_CACHE_SIZE, Errata
from .trajectory import TrajectoryProblem, structure_key

#: compiled (P8)s (and phase I forms) of this process, by structure (most recently used last); at most
#: COMPILED_CACHE_SIZE are kept
_CACHE: dict[tuple, TrajectoryProblem] = {}


def clear() -> None:
    """Forget every compiled (P8) of this process (the next run of each structure compiles again).

    Returns
    -------
    None
        The cache is emptied [-].
    """
    _CACHE.clear()


def cached() -> int:
    """How many compiled (P8)s this process keeps now (at most COMPILED_CACHE_SIZE).

    Returns
    -------
    int
        The number of compiled problems kept [1].
    """
    return len(_CACHE)


@fill()
def problem_for(scn: Scenario, errata: Errata = Errata(), solver_options: dict | None = None,
                dpp: Literal["auto", "always", "never"] = "auto",
                heading_model: Literal["frozen", "linearized"] = "frozen", phase_one: bool = False
                ) -> TrajectoryProblem:
    """(P8) for ``scn``: the process's compiled problem of the same structure with the scenario's constants
    filled in (:meth:`TrajectoryProblem.set_scenario`), or a new one.

    The compile (cvxpy's DPP canonicalization, tens of ms at N = 60 and growing as N²) is then paid once per
    process and structure rather than once per AO run: a sweep, a judge or a test solving many scenarios of
    the same N shares it. Only DPP problems are kept (without DPP every solve re-canonicalizes anyway).

    %(scenario)s
    errata : Errata, optional
        Which printed forms (P8) uses [-].
    solver_options : dict, optional
        Clarabel's options [-].
    dpp : {'auto', 'always', 'never'}, optional
        Whether to build (P8) with cvxpy Parameters (DPP) [-].
    heading_model : {'frozen', 'linearized'}, optional
        How the beam heading enters the step [-].
    phase_one : bool, optional
        Phase I's form of the problem (:class:`TrajectoryProblem`) [-].

    Returns
    -------
    TrajectoryProblem
        (P8), with the scenario's constants [-].
    """
    key = structure_key(scn, errata, solver_options, dpp, heading_model, phase_one)
    prob = _CACHE.pop(key, None)
    if prob is None:
        prob = TrajectoryProblem(scn, errata, solver_options, dpp, heading_model, phase_one)
    else:
        prob.set_scenario(scn)
    if prob.use_dpp:
        _CACHE[key] = prob
        while len(_CACHE) > COMPILED_CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
    return prob
