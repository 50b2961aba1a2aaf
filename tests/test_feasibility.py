"""(P1)'s constraints as numbers (reproisar.core.feasibility.residuals): the check takes their worst, and the
smooth forms the SLSQP cross-check uses agree with the check's forms on which side of each constraint a point is."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from reproisar.core.feasibility import TOTALS, check_solution, residuals
from reproisar.core.scenario import Scenario

SCN = Scenario(duration_s=5.0)


def _point(seed):
    rng = np.random.default_rng(seed)
    n = SCN.n_slots
    q = np.column_stack([rng.normal(0, 80, n).cumsum(), rng.normal(0, 80, n).cumsum(),
                         rng.uniform(SCN.z_min_m - 20, SCN.z_max_m + 20, n)])
    return q, rng.uniform(0.1, 1.2 * SCN.v_max_mps, n), rng.uniform(-1, 1.2 * SCN.p_max_w, n)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 2 ** 32 - 1))
def test_the_smooth_forms_are_on_the_same_side_of_each_constraint(seed):
    q, v, p = _point(seed)
    plain, smooth = residuals(SCN, q, v, p), residuals(SCN, q, v, p, smooth=True)
    assert plain.keys() == smooth.keys() == {f"C{i}" for i in range(1, 10)}
    for name in plain:
        if name in ("C4", "C6"):
            assert np.array_equal(plain[name] <= 0, smooth[name] <= 0), name
        else:
            assert np.array_equal(plain[name], smooth[name]), name


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2 ** 32 - 1))
def test_the_check_reports_each_constraint_s_worst_residual_and_its_slot(seed):
    q, v, p = _point(seed)
    rep = check_solution(SCN, q, v, p)
    for name, r in residuals(SCN, q, v, p).items():
        assert rep.violation[name] == float(np.max(r)), name
        assert rep.worst_slot[name] == (None if name in TOTALS else int(np.argmax(r))), name
