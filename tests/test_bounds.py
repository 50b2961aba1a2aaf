import numpy as np
from hypothesis import given, settings
from test_ao import scenarios

from reproisar.core import model
from reproisar.core.scenario import Scenario
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.solve.bounds import (
    _lower_convex_envelope,
    beam_reach_m,
    max_mean_speed,
    sum_rate_upper_bound,
)


def test_envelope_is_below_and_convex():
    s = Scenario()
    v = np.linspace(0, 100, 801)
    p = model.propulsion_power(s, v)
    hv, hp = _lower_convex_envelope(v, p)
    env = np.interp(v, hv, hp)
    assert np.all(env <= p + 1e-9)
    assert np.all(np.diff(np.diff(hp) / np.diff(hv)) >= -1e-9)  # slopes nondecreasing


def test_beam_reach_against_brute_force():
    for L in (10.0, 50.0, 400.0, 2000.0):
        dz = np.linspace(0, min(L, 400.0), 200001)
        brute = np.max(np.sqrt(L ** 2 - dz ** 2) + (100.0 + dz) * 1.0)
        got = beam_reach_m(L, 100.0, 500.0, 1.0)[0]
        assert brute <= got <= brute + 2 * min(L, 400.0) / 2000 + 1e-9


def test_mean_speed_bound_respects_energy():
    s = Scenario()
    assert max_mean_speed(s, 1) == s.v_max_mps  # one fast slot is affordable
    v_all = max_mean_speed(s, s.n_slots)
    # flying all N slots at v_all exhausts at most E (the envelope is below P, so P(v_all) may exceed it
    # only where P is not convex, i.e. below the minimum-power speed)
    assert s.n_slots * s.slot_s * float(model.propulsion_power(s, v_all)) <= s.uav_energy_j * (1 + 1e-6)


@settings(max_examples=15)
@given(scenarios)
def test_ao_never_exceeds_the_upper_bounds(kw):
    s = Scenario(**kw)
    reach, nadir = sum_rate_upper_bound(s, "reachable"), sum_rate_upper_bound(s, "nadir")
    assert reach.sum_rate_bps <= nadir.sum_rate_bps * (1 + 1e-12)
    r = run_ao(s, AOOptions(max_iter=8))
    if r.sum_rate_bps is not None:
        assert r.sum_rate_bps <= reach.sum_rate_bps * (1 + 1e-12)
