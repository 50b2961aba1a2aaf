import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from reproisar.solve.power import (
    PowerCase,
    ReferenceSolverError,
    capped_water_filling,
    capped_water_filling_bisection,
    capped_water_filling_cvxpy,
    kkt_certificate,
    water_level_sum,
)


def objective(a, P):
    return float(np.sum(np.log1p(a * P)))


@st.composite
def instances(draw, cases=("active", "cap", "infeasible")):
    n = draw(st.integers(1, 40))
    log_a = draw(st.lists(st.floats(-2, 2), min_size=n, max_size=n))
    a = 10.0 ** np.array(log_a)
    p_max = draw(st.floats(1.0, 100.0))
    frac = np.array(draw(st.lists(st.floats(0, 1), min_size=n, max_size=n)))
    sparsity = draw(st.sampled_from([0.0, 0.5, 1.0]))  # how many floors are zero
    floors = frac * p_max * draw(st.floats(0, 1)) * (frac > sparsity * 0.5)
    slot = draw(st.sampled_from([0.1, 0.5, 1.0]))
    case = draw(st.sampled_from(cases))
    lo_e, hi_e = floors.sum() * slot, n * p_max * slot
    if case == "active":
        assume(hi_e - lo_e > 1e-6 * hi_e)
        budget = lo_e + draw(st.floats(1e-3, 0.999)) * (hi_e - lo_e)
    elif case == "cap":
        budget = hi_e * draw(st.floats(1.0, 3.0))
    else:
        if draw(st.booleans()) and lo_e > 0:
            budget = lo_e * draw(st.floats(0.01, 0.999))
        else:
            floors = floors.copy()
            floors[draw(st.integers(0, n - 1))] = p_max * draw(st.floats(1.001, 3.0))
            budget = floors.sum() * slot * 2
    return a, floors, p_max, budget, slot, case


@given(instances())
def test_allocation_is_feasible_and_satisfies_kkt(inst):
    a, L, pmax, E, d, case = inst
    r = capped_water_filling(a, L, pmax, E, d)
    if case == "infeasible":
        assert r.case is PowerCase.INFEASIBLE and r.power_w is None
        return
    assert r.case is (PowerCase.ENERGY_ACTIVE if case == "active" else PowerCase.ALL_AT_PMAX)
    P = r.power_w
    assert np.all(np.isfinite(P))
    assert np.all(P >= L - 1e-12 * pmax) and np.all(P <= pmax * (1 + 1e-12))
    assert P.sum() * d <= E * (1 + 1e-12)
    if case == "active":
        assert P.sum() * d == pytest.approx(E, rel=1e-9)  # energy constraint active
    assert r.kkt.holds(1e-9), r.kkt


@given(instances(cases=("active", "cap")), st.integers(0, 2**32 - 1))
def test_no_random_feasible_point_does_better(inst, seed):
    a, L, pmax, E, d, _ = inst
    P = capped_water_filling(a, L, pmax, E, d).power_w
    best = objective(a, P)
    rng = np.random.default_rng(seed)
    for _ in range(20):
        Q = L + rng.uniform(0, 1, L.size) * (pmax - L)
        free = E / d - L.sum()
        if (Q - L).sum() > free > 0:
            Q = L + (Q - L) * free / (Q - L).sum()
        assert objective(a, Q) <= best + 1e-9 * max(1.0, abs(best))
        for t in (1e-3, 1e-1):  # small feasible moves from the optimum
            assert objective(a, P + t * (Q - P)) <= best + 1e-12 * max(1.0, abs(best))


#: the cvxpy comparison must have checked at least this share of the drawn instances; the rest are
#: instances on which Clarabel itself raised or reported a status other than 'optimal' (counted, printed)
MIN_CHECKED_SHARE = 0.8


def test_matches_cvxpy_clarabel():
    """The closed form against Clarabel, on the instances where Clarabel reports 'optimal'.

    The closed form is judged on every instance by its KKT certificate and by random feasible points
    (the two tests above); this one only compares with the third-party solver, so an instance on which
    Clarabel fails is skipped and counted, never retried, and the test fails if too few were checked.
    """
    counts = {"checked": 0, "skipped": 0}
    skipped_status = []

    @given(instances(cases=("active", "cap")))
    def compare(inst):
        a, L, pmax, E, d, case = inst
        ours = capped_water_filling(a, L, pmax, E, d)
        try:
            ref = capped_water_filling_cvxpy(a, L, pmax, E, d)
        except ReferenceSolverError as exc:
            counts["skipped"] += 1
            skipped_status.append(exc.status)
            return
        counts["checked"] += 1
        # the reference may end slightly outside C9 (Clarabel's feasibility tolerance), so it can beat
        # the exact optimum by that much: objectives agree to 1e-6 relative, ours is lower by < eps
        o, r = objective(a, ours.power_w), objective(a, ref.power_w)
        eps = 1e-8 * max(1.0, abs(r))
        assert o == pytest.approx(r, rel=1e-6, abs=1e-9)
        assert o >= r - eps
        # allocation: Σ log1p(a_i P_i) is strongly concave with modulus m_i = a_i²/(1 + a_i P_max)² in
        # P_i, so at the optimum P*, f(P*) − f(P) ≥ ½ Σ m_i (P_i − P*_i)² for every feasible P. An
        # interior-point answer is only as close as that allows along flat directions (seen: 1.2e-4 P_max
        # between two slots of equal small a), so its distance is judged by this bound, not a fixed one.
        m = a ** 2 / (1 + a * pmax) ** 2
        assert 0.5 * np.sum(m * (ours.power_w - ref.power_w) ** 2) <= max(o - r, 0.0) + eps

    compare()
    total = counts["checked"] + counts["skipped"]
    print(f"cvxpy comparison: {counts['checked']} of {total} instances checked; skipped (Clarabel not "
          f"'optimal'): {counts['skipped']} {sorted(set(skipped_status))}")
    assert total > 0 and counts["checked"] >= MIN_CHECKED_SHARE * total, (counts, skipped_status)


@given(instances(cases=("active",)))
def test_bisection_agrees_with_exact(inst):
    a, L, pmax, E, d, _ = inst
    ex = capped_water_filling(a, L, pmax, E, d)
    bi = capped_water_filling_bisection(a, L, pmax, E, d)
    assert np.max(np.abs(ex.power_w - bi.power_w)) <= 1e-9 * pmax + 1e-9 * np.max(1 / a)


@given(instances(), st.lists(st.floats(-200, 400), min_size=2, max_size=30))
def test_s_of_mu_is_nondecreasing(inst, mus):
    a, L, pmax, _, _, _ = inst
    L = np.minimum(L, pmax)
    mus = np.sort(np.array(mus))
    s = water_level_sum(mus, a, L, pmax)
    assert np.all(np.diff(s) >= -1e-9 * max(1.0, pmax * a.size))
    assert s[0] >= L.sum() - 1e-9 and s[-1] <= pmax * a.size + 1e-9


def test_infeasible_report_names_slots_and_shortfall():
    a = np.ones(4)
    L = np.array([1.0, 60.0, 2.0, 70.0])
    r = capped_water_filling(a, L, 50.0, 10.0, 0.5)
    assert r.case is PowerCase.INFEASIBLE and r.power_w is None and r.water_level_w is None
    assert r.infeasibility.slots_above_pmax == (1, 3)
    assert r.infeasibility.shortfall_j == pytest.approx(133.0 * 0.5 - 10.0)
    msg = r.infeasibility.message()
    assert "P_max in 2 slot(s)" in msg and "shortfall 56.5 J" in msg


def test_energy_shortfall_only():
    r = capped_water_filling(np.ones(3), np.array([10.0, 10.0, 10.0]), 50.0, 14.0, 1.0)
    assert r.case is PowerCase.INFEASIBLE
    assert r.infeasibility.slots_above_pmax == ()
    assert r.infeasibility.shortfall_j == pytest.approx(16.0)


def test_floor_exactly_at_budget_is_feasible():
    r = capped_water_filling(np.ones(3), np.array([10.0, 10.0, 10.0]), 50.0, 30.0, 1.0)
    assert r.case is PowerCase.ENERGY_ACTIVE
    assert np.allclose(r.power_w, 10.0)


def test_kkt_certificate_detects_a_wrong_water_level():
    a = np.array([1.0, 2.0, 4.0])
    L = np.zeros(3)
    r = capped_water_filling(a, L, 10.0, 6.0, 1.0)
    wrong = np.clip(r.water_level_w * 1.1 - 1 / a, 0, 10)
    cert = kkt_certificate(a, L, 10.0, 6.0, 1.0, wrong, 1 / (r.water_level_w * 1.1))
    assert not cert.holds(1e-6)


@pytest.mark.parametrize("bad", [dict(a=[1.0, -1.0]), dict(a=[1.0, np.nan]), dict(L=[-1.0, 0.0]),
                                 dict(p_max=-5.0), dict(E=0.0), dict(d=0.0)])
def test_bad_inputs_are_rejected(bad):
    args = dict(a=[1.0, 2.0], L=[0.0, 0.0], p_max=10.0, E=5.0, d=1.0)
    args.update(bad)
    with pytest.raises(ValueError):
        capped_water_filling(np.array(args["a"]), np.array(args["L"]), args["p_max"], args["E"], args["d"])


def _decimal_oracle(a, lower, p_max, energy_j, slot_s, digits=60):
    """Capped water-filling in 60-digit decimal arithmetic, by bisection on the water level μ: an oracle that
    shares no code with the library and has no cancellation in μ − 1/a_n."""
    from decimal import Decimal, getcontext

    getcontext().prec = digits
    inv = [1 / Decimal(float(x)) for x in a]
    lo_w = [Decimal(float(x)) for x in lower]
    pm, target = Decimal(float(p_max)), Decimal(float(energy_j)) / Decimal(float(slot_s))

    def powers(mu):
        return [min(max(mu - i, lo), pm) for i, lo in zip(inv, lo_w)]

    lo_mu, hi_mu = min(i + lo for i, lo in zip(inv, lo_w)), max(i + pm for i in inv)
    for _ in range(400):
        mid = (lo_mu + hi_mu) / 2
        if sum(powers(mid)) < target:
            lo_mu = mid
        else:
            hi_mu = mid
    return np.array([float(p) for p in powers((lo_mu + hi_mu) / 2)])


@settings(max_examples=40)
@given(st.lists(st.floats(-20.0, 6.0), min_size=2, max_size=12), st.floats(0.05, 0.95), st.floats(0.0, 0.3))
def test_water_filling_is_exact_against_a_decimal_oracle_for_a_from_1e_minus_20_to_1e6(log_a, fill, floor_frac):
    """a_n = 10^log_a spans the documented weak-link regime (1e-20 /W: 1/a_n = 1e20 W ≫ P_n) to strong links."""
    a = 10.0 ** np.asarray(log_a)
    n, slot_s, p_max = len(a), 0.5, 60.0
    lower = np.full(n, floor_frac * p_max)
    energy = (lower.sum() + fill * (n * p_max - lower.sum())) * slot_s  # strictly between the floors and N P_max
    res = capped_water_filling(a, lower, p_max, energy, slot_s)
    assert res.feasible and res.case is PowerCase.ENERGY_ACTIVE
    want = _decimal_oracle(a, lower, p_max, energy, slot_s)
    np.testing.assert_allclose(res.power_w, want, rtol=0, atol=1e-9 * p_max)
    assert abs(res.power_w.sum() * slot_s - energy) <= 1e-12 * energy
