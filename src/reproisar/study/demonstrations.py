"""Judge claims on one scenario, in this process: the runs of their tables only, no files.

A discriminating claim (:mod:`reproisar.study.kinds`) has two saved demonstration scenarios, one where it
holds and one where it fails (its registration's ``demonstrations``, names of
:data:`DEMO_SCENARIOS`). Every one is inside the box: accepted by ``Scenario``
without ``allow_unphysical``, every value inside the documented ranges of the config's ``box``, the
grids, T and E^s fixed. :data:`BOX_SAMPLE` spans the box, corners included, for the structural claims.
"""

from __future__ import annotations

from typing import Any, Mapping

from .config import base_scenario, validate_config, without_sensitivity

#: the weak-link corner with κ = P_max T / E^s = 1.2 and a far start (d_H,n spread about 10 %), its processing gain
#: set by a bisection on the single-HAPs feasibility edge so that the grid's last feasible SNR_min (−15 dB) lies
#: within the window where the single-HAPs rate has dropped by more than 1 %
KAPPA_12_FAR_WEAK = {
    "extra_loss_db": 17.1, "user_noise_figure_db": 10.0, "user_rx_gain_dbi": -3.0, "signal_bandwidth_hz": 3.0e8,
    "p_max_w": 60.0, "uav_x0_m": -3000.0, "uav_y0_m": -3000.0, "haps_radius_m": 5000.0, "haps_theta0_rad": 1.57,
    "haps_speed_mps": 60.0, "processing_gain": 3.48e6,
}

#: a strong link, a far start and P_max = 60 W: with the default floor scale C4 makes every sweep point of Fig. 6
#: below E^s/T infeasible (and the default run at 60 W), so only the energy-bound points remain
STRONG_FAR_60W = {
    "extra_loss_db": 0.0, "user_noise_figure_db": 0.0, "user_rx_gain_dbi": 10.0, "signal_bandwidth_hz": 1.5e8,
    "p_max_w": 60.0, "uav_x0_m": 3000.0, "uav_y0_m": -3000.0, "uav_z0_m": 480.0, "haps_radius_m": 500.0,
    "haps_speed_mps": 15.0, "haps_theta0_rad": 0.0,
}

#: the demonstration scenarios: name (what the scenario is) -> overrides of the library defaults, each inside the
#: box (tested). ``documented_defaults`` is the defaults (the link_budget set's scenario). The six named after their
#: geometry and link (``far_start_small_orbit_weak_link_high_floor``, ...) were found by a differential-evolution
#: search since retired (its committed candidates file at 449610e: candidates 58, 139, 18, 403, 3 and 248 in the
#: order below, their 13 dimensions at full precision); the floor scale is SNR_min / A_p against the defaults'
#: −51.8 dB; ``defaults_toward_far_start_small_orbit_at_0.6`` is the point 0.6 of the way from the defaults to the
#: first of them (the box is a product of ranges, so the segment lies in it).
DEMO_SCENARIOS: dict[str, dict[str, Any]] = {
    "documented_defaults": {},
    "kappa_1.2_far_weak": KAPPA_12_FAR_WEAK,
    "strong_far_60W": STRONG_FAR_60W,
    "kappa_1.2_far_weak_high_floor": {**KAPPA_12_FAR_WEAK, "processing_gain": 1.5e6, "snr_min_db": 20.0},
    # the weak-link corner of the link parameters (loss at the box's top, the worst receiver), the rest defaults
    "weak_link": {"extra_loss_db": 17.1, "user_noise_figure_db": 10.0, "user_rx_gain_dbi": -3.0,
                  "signal_bandwidth_hz": 3.0e8},
    # a start 300 m from the orbit centre at 60 m altitude, a fast HAPs: the beam centre sweeps about half a circle
    "near_start_fast_haps": {"uav_x0_m": 300.0, "uav_y0_m": 0.0, "uav_z0_m": 60.0, "haps_speed_mps": 60.0},
    "far_start_small_orbit_weak_link_high_floor": {
        "extra_loss_db": 17.079757053174593, "user_noise_figure_db": 2.4212789477827883,
        "user_rx_gain_dbi": -2.466827461063958, "signal_bandwidth_hz": 188619334.22885725,
        "haps_radius_m": 675.1119188710114, "haps_speed_mps": 50.83973771269551,
        "haps_theta0_rad": 1.2914812720018003, "uav_x0_m": 2446.327618817526, "uav_y0_m": 2550.373548111562,
        "uav_z0_m": 200.9635365878735, "processing_gain": 441398.91634093324, "snr_min_db": 11.955226912313556,
        "p_max_w": 57.131701552486355},
    "wide_orbit_weak_link_low_floor": {
        "extra_loss_db": 16.71638275348952, "user_noise_figure_db": 9.142717177019223,
        "user_rx_gain_dbi": -0.35423765025675324, "signal_bandwidth_hz": 142636205.6773227,
        "haps_radius_m": 3633.2574004765224, "haps_speed_mps": 47.58304997438272,
        "haps_theta0_rad": 4.077442624297276, "uav_x0_m": -240.04392370450933, "uav_y0_m": 1786.0620359734703,
        "uav_z0_m": 328.1311227791253, "processing_gain": 8359774.8898621695, "snr_min_db": 7.467269178427992,
        "p_max_w": 58.853312943530646},
    "far_low_start_slow_haps_low_floor": {
        "extra_loss_db": 7.51654343776658, "user_noise_figure_db": 7.52243333048839,
        "user_rx_gain_dbi": 8.629321459822807, "signal_bandwidth_hz": 82528962.10091025,
        "haps_radius_m": 1618.6725702445497, "haps_speed_mps": 19.538804491818425,
        "haps_theta0_rad": 4.933338806389723, "uav_x0_m": 529.5921862373634, "uav_y0_m": -2498.5909174816657,
        "uav_z0_m": 76.2599147126945, "processing_gain": 30286537.58480742, "snr_min_db": 6.930474235274909,
        "p_max_w": 45.567512817804726},
    "near_start_slow_haps_low_floor": {
        "extra_loss_db": 10.992217798713565, "user_noise_figure_db": 6.793594463819557,
        "user_rx_gain_dbi": 3.371403751825298, "signal_bandwidth_hz": 78542394.11601625,
        "haps_radius_m": 853.73745916756, "haps_speed_mps": 22.482930492147712,
        "haps_theta0_rad": 2.6199116473242787, "uav_x0_m": 120.52761541343989, "uav_y0_m": 395.93444031971194,
        "uav_z0_m": 171.0391468983492, "processing_gain": 1493534.228146123, "snr_min_db": 1.8432250788064897,
        "p_max_w": 53.352226906722414},
    "far_start_narrow_band_high_floor": {
        "extra_loss_db": 6.096151404866275, "user_noise_figure_db": 6.880545871306603,
        "user_rx_gain_dbi": 4.83225831262259, "signal_bandwidth_hz": 20130817.490491208,
        "haps_radius_m": 2012.1174977926025, "haps_speed_mps": 50.09967222505518,
        "haps_theta0_rad": 3.854542196649181, "uav_x0_m": 2901.699739691506, "uav_y0_m": 1893.9759395796646,
        "uav_z0_m": 131.64153250746847, "processing_gain": 29294.74659469342, "snr_min_db": 19.025128231474106,
        "p_max_w": 41.34691172672425},
    "far_start_wide_orbit_slow_haps_low_floor": {
        "extra_loss_db": 15.278939762113932, "user_noise_figure_db": 7.108288813733279,
        "user_rx_gain_dbi": -0.3677289386487046, "signal_bandwidth_hz": 246544919.9597297,
        "haps_radius_m": 3095.319396735535, "haps_speed_mps": 16.924357466156675,
        "haps_theta0_rad": 3.568159462747775, "uav_x0_m": -2459.175768421434, "uav_y0_m": 472.5710830406856,
        "uav_z0_m": 183.26694204422773, "processing_gain": 32569370.73891397, "snr_min_db": 12.452916806595098,
        "p_max_w": 51.421187100591354},
    "defaults_toward_far_start_small_orbit_at_0.6": {
        "extra_loss_db": 10.247854231904755, "user_noise_figure_db": 3.052767368669673,
        "user_rx_gain_dbi": -1.4800964766383748, "signal_bandwidth_hz": 173171600.53731436,
        "haps_radius_m": 805.0671513226068, "haps_speed_mps": 42.5038426276173,
        "haps_theta0_rad": 0.7748887632010801, "uav_x0_m": 1467.7965712905154, "uav_y0_m": 1530.224128866937,
        "uav_z0_m": 160.5781219527241, "processing_gain": 864839.34980456, "snr_min_db": 11.173136147388133,
        "p_max_w": 54.279020931491814},
}

#: scenarios spanning the box for the structural claims (tests/test_kinds.py): the demonstrations' extremes and
#: the corners: strong and weak links, near and far starts, P_max at both ends (κ from 0.8 to 1.2), the orbit radius
#: and the floor scale at both ends
BOX_SAMPLE: dict[str, dict[str, Any]] = {
    "documented_defaults": {},
    "kappa_1.2_far_weak": KAPPA_12_FAR_WEAK,
    "strong_near_low_floor_60W": {
        "extra_loss_db": 0.0, "user_noise_figure_db": 0.0, "user_rx_gain_dbi": 10.0, "signal_bandwidth_hz": 2.0e7,
        "p_max_w": 60.0, "uav_x0_m": 0.0, "uav_y0_m": 0.0, "uav_z0_m": 480.0, "processing_gain": 1.5e8,
        "snr_min_db": 20.0, "haps_radius_m": 500.0, "haps_speed_mps": 15.0, "haps_theta0_rad": 0.0},
    "weak_near_high_floor_40W": {
        "extra_loss_db": 17.1, "user_noise_figure_db": 10.0, "user_rx_gain_dbi": -3.0, "signal_bandwidth_hz": 3.0e8,
        "p_max_w": 40.0, "uav_x0_m": 0.0, "uav_y0_m": 0.0, "uav_z0_m": 20.0, "processing_gain": 1.5e4,
        "snr_min_db": 0.0, "haps_radius_m": 5000.0, "haps_speed_mps": 60.0, "haps_theta0_rad": 0.0},
    "strong_far_low_floor_60W": {**STRONG_FAR_60W, "processing_gain": 1.5e8, "snr_min_db": 0.0},
    "far_wide_orbit_40W": {
        "extra_loss_db": 10.0, "user_noise_figure_db": 5.0, "user_rx_gain_dbi": 0.0, "signal_bandwidth_hz": 3.0e8,
        "p_max_w": 40.0, "uav_x0_m": -3000.0, "uav_y0_m": 3000.0, "uav_z0_m": 20.0, "haps_radius_m": 5000.0,
        "haps_speed_mps": 60.0, "haps_theta0_rad": 3.141592653589793, "processing_gain": 1.5e8, "snr_min_db": 20.0},
    "far_start_small_orbit_weak_link_high_floor": DEMO_SCENARIOS["far_start_small_orbit_weak_link_high_floor"],
    "wide_orbit_weak_link_low_floor": DEMO_SCENARIOS["wide_orbit_weak_link_low_floor"],
}


def with_scenario(cfg: Mapping[str, Any], overrides: Mapping[str, float]) -> dict[str, Any]:
    """The config with its ``scenario`` section replaced by ``overrides`` (validated)."""
    return validate_config({**without_sensitivity(cfg), "scenario": dict(overrides)}, "demonstration")


def box_problems(cfg: Mapping[str, Any], overrides: Mapping[str, Any]) -> list[str]:
    """Why ``overrides`` is not a scenario of the box (empty if it is): a key that is not a dimension of the
    config's ``box``, a value outside its range, ``allow_unphysical``, or a scenario that the
    library refuses (the one-line reason)."""
    box = cfg["box"]
    out = [f"{k}: not a dimension of the box" for k in overrides if k not in box]
    for k, v in overrides.items():
        if k in box and not float(box[k]["range"][0]) <= float(v) <= float(box[k]["range"][1]):
            out.append(f"{k} = {v!r} outside {box[k]['range']}")
    try:
        scn = base_scenario(with_scenario(cfg, overrides))
        if scn.allow_unphysical:
            out.append("allow_unphysical")
    except ValueError as exc:
        out.append(str(exc))
    return out
