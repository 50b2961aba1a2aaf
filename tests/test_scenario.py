import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from reproisar.core.parameters import PARAMETERS, SPECS, Provenance
from reproisar.core.scenario import Scenario, ScenarioError


def test_defaults_are_valid_and_every_parameter_has_provenance():
    s = Scenario()
    assert s.n_slots == 60
    for name in SPECS:
        p = s.provenance[name]
        assert p.kind in ("paper", "assumed", "derived")
        assert p.source.strip()
    # the paper's given values carry 'paper', the omitted ones 'assumed'
    assert s.provenance["g_t_dbi"].kind == "paper"
    assert s.provenance["wavelength_m"].kind == "assumed"
    assert "kJ" in s.provenance["isarac_energy_j"].source


def test_table_lists_every_parameter_and_derived_quantity():
    text = Scenario().table()
    for name in SPECS:
        assert name in text
    for word in ("paper", "assumed", "derived", "zeta_m4pw", "T / δ"):
        assert word in text


_overrides = st.fixed_dictionaries({}, optional={
    "snr_min_db": st.floats(-40, 40),
    "haps_radius_m": st.floats(1, 1e5),
    "wavelength_m": st.floats(1e-3, 1.0),
    "p_max_w": st.floats(1e-3, 1e3),
    "uav_x0_m": st.floats(-1e4, 1e4),
    "haps_theta0_rad": st.floats(-10, 10),
})


@given(_overrides)
def test_yaml_and_json_round_trip_unchanged(tmp_path_factory, overrides):
    s = Scenario().replace(**overrides)
    d = tmp_path_factory.mktemp("rt")
    s.to_yaml(d / "s.yaml")
    s.to_json(d / "s.json")
    for back in (Scenario.from_yaml(d / "s.yaml"), Scenario.from_json(d / "s.json")):
        assert back == s
        assert back.values() == s.values()
        assert dict(back.provenance) == dict(s.provenance)


def test_plain_yaml_override_is_marked_assumed(tmp_path):
    f = tmp_path / "my.yaml"
    f.write_text("scenario:\n  snr_min_db: 5\n  haps_radius_m: {value: 3000, provenance: assumed, source: sweep}\n")
    s = Scenario.from_yaml(f)
    assert s.snr_min_db == 5.0 and s.haps_radius_m == 3000.0
    assert s.provenance["snr_min_db"] == Provenance("assumed", f"set in {f}")
    assert s.provenance["haps_radius_m"] == Provenance("assumed", "sweep")


def test_scenario_is_immutable():
    s = Scenario()
    with pytest.raises(Exception):
        s.p_max_w = 3.0


#: every bad-value class: signs, zeros, non-finite values, and magnitudes whose linear form or whose
#: downstream products overflow or underflow (each rejected against the parameter's documented range)
BAD_VALUES = [
    ("receiver_bandwidth_hz", 0.0), ("comm_bandwidth_hz", -1e6), ("signal_bandwidth_hz", 0.0),
    ("receiver_temperature_k", 0.0), ("receiver_temperature_k", -3.0), ("receiver_temperature_k", 1e-300),
    ("isarac_energy_j", 0.0), ("uav_energy_j", -5.0), ("processing_gain", 0.0), ("processing_gain", 1e300),
    ("rcs_m2", -0.1), ("p_max_w", -1.0), ("p0_w", -3.4), ("p1_w", 0.0), ("system_loss_db", -1.0),
    ("observation_angle_rad", 0.0), ("observation_angle_rad", math.pi / 2), ("observation_angle_rad", 2.0),
    ("wavelength_m", float("nan")), ("haps_radius_m", float("inf")),
    ("rho0_db", 1e4), ("snr_min_db", 1e4), ("snr_min_db", -1e4), ("g_t_dbi", 1e4), ("noise_power_dbm", -1e4),
    ("user_rx_gain_dbi", -1e4), ("wavelength_m", 1e300), ("haps_radius_m", 1e300), ("uav_x0_m", 1e300),
    ("comm_bandwidth_hz", 1e308), ("duration_s", 1e12),
]


@pytest.mark.parametrize("name,value", BAD_VALUES)
def test_bad_values_are_rejected_naming_parameter_value_and_range(name, value):
    with pytest.raises(ScenarioError) as e:
        Scenario(**{name: value})
    msg = str(e.value)
    assert "\n" not in msg
    assert name in msg and f"{float(value)!r}" in msg
    assert f"allowed range {SPECS[name].valid.text()}" in msg


def test_every_parameter_has_a_documented_range_holding_its_default():
    for p in PARAMETERS:
        assert p.valid.reason.strip() and p.valid.contains(p.default), p.name
        assert p.valid.lo < p.valid.hi


@given(st.data())
def test_every_value_inside_the_ranges_gives_finite_linear_forms(data):
    values = {}
    for p in PARAMETERS:
        lo = p.valid.lo if p.valid.brackets[0] == "[" else math.nextafter(p.valid.lo, math.inf)
        hi = p.valid.hi if p.valid.brackets[1] == "]" else math.nextafter(p.valid.hi, -math.inf)
        values[p.name] = data.draw(st.sampled_from([lo, hi, p.default]), label=p.name)
    try:  # the derived parameters too, so the study override is needed (and the extremes of the budget)
        s = Scenario(allow_unphysical=True, **values)
    except ScenarioError as exc:  # only the cross-parameter checks may refuse a combination of extremes
        assert any(w in str(exc) for w in ("z_min_m", "uav_z0_m", "integer multiple", "haps_altitude_m",
                                           "slots")), exc
        return
    for name in ("g_t", "g_r", "g_r_c", "system_loss", "noise_figure", "snr_min", "rho0", "noise_power_w",
                 "sar_noise_power_w", "sar_link_constant", "zeta", "comm_gain_constant"):
        v = getattr(s, name)
        assert math.isfinite(v) and v > 0, (name, v)


@pytest.mark.parametrize("value", [np.int64(50), np.float32(50.5), np.float64(45.0), np.int32(60)])
def test_numpy_scalars_are_numbers(value):
    assert Scenario(p_max_w=value).p_max_w == float(value)


@pytest.mark.parametrize("value", ["10", None, True, [1.0], {"a": 1}])
def test_wrong_types_are_rejected(value):
    with pytest.raises(ScenarioError, match="snr_min_db.*real number"):
        Scenario(snr_min_db=value)


def test_altitude_bounds_must_be_ordered():
    with pytest.raises(ScenarioError, match="z_min_m must be < z_max_m.*z_min_m=500.0.*z_max_m=500.0"):
        Scenario(z_min_m=500.0, z_max_m=500.0, uav_z0_m=500.0)
    with pytest.raises(ScenarioError, match="z_min_m must be < z_max_m"):
        Scenario(z_min_m=600.0)


def test_start_altitude_inside_bounds():
    with pytest.raises(ScenarioError, match="uav_z0_m must lie in"):
        Scenario(uav_z0_m=800.0)


@pytest.mark.parametrize("duration,slot", [(30.0, 0.7), (1.0, 2.0), (30.2, 0.5)])
def test_duration_must_be_integer_multiple_of_slot(duration, slot):
    with pytest.raises(ScenarioError, match="duration_s must be a positive integer multiple of slot_s"):
        Scenario(duration_s=duration, slot_s=slot)


def test_unknown_keys_are_rejected(tmp_path):
    with pytest.raises(ScenarioError, match="unknown scenario parameter.*'p_max'"):
        Scenario(p_max=40.0)
    f = tmp_path / "bad.yaml"
    f.write_text("snr_min: 3\n")
    with pytest.raises(ScenarioError, match=r"unknown scenario parameter 'snr_min' in .*bad.yaml"):
        Scenario.from_yaml(f)
    with pytest.raises(ScenarioError, match="unknown key"):
        Scenario.from_dict({"p_max_w": {"value": 40.0, "units": "W"}})


def test_unit_mismatch_is_rejected():
    with pytest.raises(ScenarioError, match="'p_max_w' is in 'W'.*'kW'"):
        Scenario.from_dict({"p_max_w": {"value": 0.05, "unit": "kW"}})


def test_bad_provenance_kind_is_rejected():
    with pytest.raises(ScenarioError, match="provenance kind 'guessed'"):
        Scenario.from_dict({"p_max_w": {"value": 40.0, "provenance": "guessed", "source": "x"}})


def test_json_holds_value_unit_provenance_and_derived():
    d = json.loads(Scenario().to_json())
    assert d["parameters"]["p_max_w"] == {"value": 50.0, "unit": "W", "symbol": "P_max",
                                          "provenance": "assumed", "source": SPECS["p_max_w"].provenance.source}
    assert d["derived"]["n_slots"]["value"] == 60


def test_energies_are_read_as_kilojoules():
    s = Scenario()
    assert s.isarac_energy_j == 1500.0 and s.uav_energy_j == 10000.0
    # the reading that makes E^s / T equal the 50 W the paper calls the saturation point
    assert s.isarac_energy_j / s.duration_s == pytest.approx(50.0)


def test_parameter_names_carry_units():
    suffixes = ("_s", "_m", "_mps", "_rad", "_w", "_j", "_hz", "_k", "_db", "_dbi", "_dbm", "_m2", "_kgpm3")
    unitless = {"processing_gain", "rotor_solidity", "fuselage_drag_ratio"}
    for p in PARAMETERS:
        assert p.name in unitless or p.name.endswith(suffixes), p.name


def test_extra_loss_is_the_remarks_generalized_channel():
    # L_atm + L_add of Sec. II's Remark scales the user link exactly as a lower ρ0 would, and only it
    s, lossy = Scenario(), Scenario(extra_loss_db=12.5)
    low_rho = Scenario(rho0_db=s.rho0_db - 12.5, allow_unphysical=True)
    assert lossy.comm_gain_constant == pytest.approx(low_rho.comm_gain_constant, rel=1e-12)
    assert lossy.comm_gain_constant == pytest.approx(s.comm_gain_constant * 10 ** -1.25, rel=1e-12)
    assert lossy.sar_link_constant == s.sar_link_constant  # the SAR echo path is not the user's link
    assert SPECS["extra_loss_db"].default == 0.0 and SPECS["extra_loss_db"].provenance.kind == "assumed"
    with pytest.raises(ScenarioError, match="extra_loss_db"):
        Scenario(extra_loss_db=-1.0)


def test_physics_ties_rho0_noise_bandwidth_and_the_user_to_other_parameters(tmp_path):
    s = Scenario()
    assert s.rho0_db == pytest.approx(20 * math.log10(0.03 / (4 * math.pi)), abs=1e-12)  # (λ/4π)², free space
    assert s.comm_bandwidth_hz == s.signal_bandwidth_hz  # one B (l. 372, l. 427)
    kt0b_dbm = 10 * math.log10(1.380649e-23 * 290.0 * s.comm_bandwidth_hz * 1e3)
    assert s.noise_power_dbm == pytest.approx(kt0b_dbm + s.user_noise_figure_db, abs=1e-12)  # k T0 B F_u
    assert (s.comm_user_x_m, s.comm_user_y_m) == (0.0, 0.0)  # the HAPs beam centre
    t = s.replace(wavelength_m=0.06, signal_bandwidth_hz=20e6, user_noise_figure_db=7.0)
    assert t.rho0_db == pytest.approx(s.rho0_db + 20 * math.log10(2), abs=1e-12)  # derived again
    assert t.noise_power_dbm == pytest.approx(kt0b_dbm + 10 * math.log10(20 / 150) + 7.0, abs=1e-12)
    s.to_json(tmp_path / "s.json")
    assert Scenario.from_json(tmp_path / "s.json") == s  # a record read back derives the same values


@pytest.mark.parametrize("name,value", [("rho0_db", -40.0), ("noise_power_dbm", -120.0),
                                        ("comm_bandwidth_hz", 1e6), ("comm_user_x_m", 500.0)])
def test_a_derived_parameter_is_refused_unless_the_study_override_is_set(name, value):
    with pytest.raises(ScenarioError, match=f"'{name}'.*derived, not set.*allow_unphysical"):
        Scenario(**{name: value})
    assert getattr(Scenario(allow_unphysical=True, **{name: value}), name) == value


def test_noise_below_thermal_and_loss_beyond_the_budget_are_refused():
    with pytest.raises(ScenarioError, match="user_noise_figure_db.*outside its allowed range"):
        Scenario(user_noise_figure_db=-6.5)  # the calibrated set of 2026-12-13 implied this
    s = Scenario()
    assert 15.0 < s.attenuation_budget_db < 20.0  # P.618 at 10 GHz, 0.01 %: about 11 dB of rain, and L_add
    with pytest.raises(ScenarioError, match="extra_loss_db.*exceeds the attenuation budget"):
        Scenario(extra_loss_db=20.0)
    Scenario(extra_loss_db=s.attenuation_budget_db)  # at the budget: allowed
