"""The public face of reproisar: what a variant of one's own needs, in one import.

Everything named here is kept stable and documented in the API reference (``docs/api``, built by Sphinx from
these objects' numpydoc docstrings); every other module of the package is internal by convention and may change
between versions (scipy's habit: a public module over private ones). The examples in ``examples/`` use only
these names:

* ``examples/own_scenario.py``: a scenario of one's own (:class:`Scenario`), solved by Algorithm 1
  (:func:`run_ao`) and checked on the original constraints C1–C9 (:func:`check_solution`);
* ``examples/own_sweep.py``: a sweep of one's own, every point checked, and its figure;
* ``examples/own_claim.py``: a claim of one's own, registered (:func:`claim`) and judged on the sweep's table.

Layers: this module imports from every layer below it (``core``, ``solve``, ``study``, ``output``) and nothing
in the package imports it.
"""

from __future__ import annotations

from .core import feasibility as _feasibility
from .core import parameters as _parameters
from .core.feasibility import FeasibilityError, FeasibilityReport, check_solution
from .core.scenario import Provenance, Scenario, ScenarioError
from .output.recording import write_recording
from .solve.ao import AOResult, IterationRecord, run_ao
from .solve.options import AOOptions, Errata
from .study.claims import base as _claims
from .study.claims.base import Claim, Outcome, claim, judged, untestable

#: Every scenario parameter (a ``ParamSpec`` each): name, the paper's symbol, unit, documented range with its
#: reason, default and provenance (``python -m reproisar --show-defaults`` prints them as a table).
PARAMETERS = _parameters.PARAMETERS
#: The original constraints of (P1), C1–C9, by label: what each bounds (the keys of a
#: :class:`FeasibilityReport`).
CONSTRAINT_NAMES = _feasibility.CONSTRAINT_NAMES
#: A claim's verdict when its criterion holds on the tables.
REPRODUCED = _claims.REPRODUCED
#: A claim's verdict when its criterion fails on the tables.
NOT_REPRODUCED = _claims.NOT_REPRODUCED
#: A claim's verdict when the tables do not allow judging it (the evidence says why).
NOT_TESTABLE = _claims.NOT_TESTABLE

__all__ = [
    # the scenario and its parameters
    "Scenario", "ScenarioError", "Provenance", "PARAMETERS",
    # Algorithm 1 and its options
    "run_ao", "AOOptions", "Errata", "AOResult", "IterationRecord",
    # the check of a solution against (P1)'s C1–C9
    "check_solution", "FeasibilityReport", "FeasibilityError", "CONSTRAINT_NAMES",
    # a claim of one's own
    "claim", "judged", "untestable", "Claim", "Outcome", "REPRODUCED", "NOT_REPRODUCED", "NOT_TESTABLE",
    # a trajectory to look inside
    "write_recording",
]
