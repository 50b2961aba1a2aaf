import numpy as np
import pytest

from reproisar.core.scenario import Scenario
from reproisar.solve.baselines import communication_only, single_haps_isarac


def test_communication_only_by_hand():
    s = Scenario()
    r = communication_only(s)
    assert r.status == "optimal" and r.feasibility.feasible
    # the user sits at the orbit centre: every slot has the same gain, so the power is flat
    d2 = s.haps_radius_m ** 2 + s.haps_altitude_m ** 2
    # G_t G_r^c (λ/4π)² / (k T0 B F_u d²): the free-space gain and the thermal noise the scenario derives
    noise_w = 1.380649e-23 * 290.0 * 150e6 * 10 ** 0.4
    a = 100 * 1 * (0.03 / (4 * np.pi)) ** 2 / (d2 * noise_w)
    p = min(s.p_max_w, s.isarac_energy_j / s.duration_s)
    assert np.allclose(r.power_w, p)
    assert r.sum_rate_bps == pytest.approx(s.n_slots * 150e6 * np.log2(1 + a * p), rel=1e-12)
    assert r.floor_energy_ratio == 0.0


def test_communication_only_energy_bound_at_high_pmax():
    s = Scenario(p_max_w=60.0)
    r = communication_only(s)
    assert r.allocation.case.value == "energy_active"
    assert np.sum(r.power_w) * s.slot_s == pytest.approx(s.isarac_energy_j)


def test_single_haps_floor_by_hand():
    s = Scenario(snr_min_db=-30.0)
    r = single_haps_isarac(s)
    d = np.sqrt(s.haps_radius_m ** 2 + s.haps_altitude_m ** 2)
    floor = s.snr_min * d ** 4 / s.sar_link_constant
    assert r.floor_energy_ratio == pytest.approx(s.n_slots * floor * s.slot_s / s.isarac_energy_j, rel=1e-12)
    assert r.status == "optimal"
    assert np.all(r.power_w >= floor * (1 - 1e-12))


def test_single_haps_becomes_infeasible_and_says_why():
    s = Scenario(snr_min_db=10.0)
    r = single_haps_isarac(s)
    assert r.status == "infeasible" and r.power_w is None and r.sum_rate_bps is None
    assert r.floor_energy_ratio > 1
    assert "C9" in r.reason or "C8" in r.reason
    assert "J" in r.reason


def test_default_scenario_lets_fig9_energy_floor_cross_one_inside_the_sweep():
    # The Fig. 9 sweep of the workflow config spans -30..20 dB; the default scenario must put the
    # single-HAPs floor below 1 at its start and above 1 at its end (the claim is then testable).
    lo, hi = single_haps_isarac(Scenario(snr_min_db=-30.0)), single_haps_isarac(Scenario(snr_min_db=20.0))
    assert lo.floor_energy_ratio < 1 < hi.floor_energy_ratio


def test_single_haps_on_given_scene():
    s = Scenario(snr_min_db=-30.0)
    p = s.haps_m
    scene = p[:, :2] * 0.5
    r = single_haps_isarac(s, scene)
    d2 = np.sum((p - np.c_[scene, np.zeros(len(scene))]) ** 2, axis=1)
    assert np.allclose(r.allocation.power_w, r.power_w)
    assert r.rate_bps == pytest.approx(s.comm_bandwidth_hz * np.log2(1 + s.comm_gain_constant / d2 * r.power_w))
    with pytest.raises(ValueError, match="N = 60 rows"):
        single_haps_isarac(s, scene[:5])
