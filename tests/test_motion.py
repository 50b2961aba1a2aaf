"""Positioning errors on the image (the paper's l. 434 and l. 1236): the error model (reproisar.core.motion), and the
bistatic imaging simulator (reproisar.core.imaging) checked against the closed forms of a phase error on a uniform
aperture: echoes follow the true receiver, the image is formed with the believed one.

The references are computed here, independently of the simulator, as the 1-D Fourier transform of a uniform
aperture with the same phase error, measured with the same cut metrics (so PSLR means the same on both sides); the
radar literature's values (Richards, Scheer & Holm, Principles of Modern Radar Vol. 2 §6.7; Brown, IEEE TAES 1988)
are checked against that reference where their definitions agree."""

import functools
import math

import numpy as np
import pytest

from reproisar.core import imaging as im
from reproisar.core import motion as mo

LAM, B = 0.03, 150e6  # X band, the default bandwidth
CPI_S = 2.0


@functools.lru_cache(maxsize=1)
def _geometry():
    """A bistatic CPI: a HAPs 10 km up and 2 km off, a UAV 150 m up flying at 20 m/s past a target at the origin
    800 m away: its pulses, echoes' window and the azimuth direction (perpendicular to the range gradient)."""
    tx0 = np.array([-2000.0, 0.0, 10000.0])

    def tx_of(t):
        t = np.atleast_1d(t)
        return tx0 + np.outer(t, [0.0, 30.0, 0.0])

    def rx_of(t):
        t = np.atleast_1d(t)
        return np.column_stack([np.full(len(t), 800.0), 20.0 * t, np.full(len(t), 150.0)])

    g = np.linspace(-1, 1, 9)
    scene = np.array([[a * 20, b * 20, 0.0] for a in g for b in g])
    smp = im.choose_sampling(scene, tx_of, rx_of, -CPI_S / 2, CPI_S, LAM, B, 300 / B)
    tx, rx = tx_of(smp.pulse_times_s), rx_of(smp.pulse_times_s)
    start, n, keep = im.fast_time_window(scene, tx, rx, smp, scene_spacing_m=5.0)
    grad = im.unit_vector(-tx_of(0.0)[0]) + im.unit_vector(-rx_of(0.0)[0])
    u_r = np.array([grad[0], grad[1], 0.0]) / math.hypot(grad[0], grad[1])
    return smp, tx, rx, start, n, keep, np.array([-u_r[1], u_r[0], 0.0])


def _x():
    """Each pulse's place in the aperture, −1 at its start and +1 at its end."""
    t = _geometry()[0].pulse_times_s
    return (t - t.mean()) / (CPI_S / 2)


def _azimuth_cut(range_error_m):
    """The azimuth cut through the target of the image formed with the believed receiver when the true one is
    ``range_error_m`` farther from the target at each pulse; (its metrics, its peak amplitude)."""
    smp, tx, rx, start, n, keep, u_a = _geometry()
    target = np.zeros(3)
    rx_true = rx + np.asarray(range_error_m)[:, None] * im.unit_vector(rx - target)  # r_rx grows by the error
    data = im.range_compress(im.simulate_echoes(target, tx, rx_true, smp, start, n), smp, keep)
    spacing, k = 0.02, np.arange(-1500, 1501)
    vals = im.backproject(data, smp, start, tx, rx, target + (k * spacing)[:, None] * u_a)
    return im.cut_metrics(vals, spacing), float(np.abs(vals).max())


def _phase_to_range_m(phase_rad):
    """The one-way range error that gives ``phase_rad`` (2π δR / λ)."""
    return np.asarray(phase_rad) * LAM / (2 * math.pi)


def _uniform_aperture_reference(edge_phase_rad, samples=4096, pad=64):
    """The 1-D reference: |FT| of a uniform aperture with the phase φ_e x² (x in [−1, 1]), sampled finely."""
    x = np.linspace(-1.0, 1.0, samples)
    spec = np.fft.fftshift(np.fft.fft(np.exp(1j * edge_phase_rad * x ** 2), samples * pad))
    mid = len(spec) // 2
    return im.cut_metrics(spec[mid - 40 * pad:mid + 40 * pad + 1], 1.0)


@pytest.mark.parametrize("edge_phase, lit_pslr_db, lit_broadening", [
    (math.pi / 4, -12.0, None), (math.pi / 2, -9.0, 1.07), (math.pi, None, 2.9)])
def test_a_quadratic_phase_error_degrades_the_image_as_on_a_uniform_aperture(edge_phase, lit_pslr_db, lit_broadening):
    """Edge QPE of π/4, π/2, π: the simulator's PSLR within 0.3 dB and its −3 dB broadening within 5 % of the
    uniform aperture's; the literature's π/4 and π/2 PSLRs (−12.0, −9.0 dB) and broadenings (7 % at π/2, 2.9× at π)
    within the same tolerances of that reference. (At π the literature's −2.2 dB PSLR counts the main lobe's
    shoulders as sidelobes; the cut metrics keep a shoulder above −3 dB in the main lobe, so the two differ by
    definition and only the broadening is compared there.)"""
    clean, _ = _azimuth_cut(np.zeros(len(_x())))
    got, _ = _azimuth_cut(_phase_to_range_m(edge_phase * _x() ** 2))
    ref0, ref = _uniform_aperture_reference(0.0), _uniform_aperture_reference(edge_phase)
    assert got.pslr_db == pytest.approx(ref.pslr_db, abs=0.3)
    assert got.width_3db_m / clean.width_3db_m == pytest.approx(ref.width_3db_m / ref0.width_3db_m, rel=0.05)
    if lit_pslr_db is not None:
        assert ref.pslr_db == pytest.approx(lit_pslr_db, abs=0.3)
    if lit_broadening is not None:
        assert ref.width_3db_m / ref0.width_3db_m == pytest.approx(lit_broadening, rel=0.05)


def test_the_clean_image_is_the_unweighted_sinc():
    clean, peak = _azimuth_cut(np.zeros(len(_x())))
    assert clean.pslr_db == pytest.approx(-13.26, abs=0.1) and peak == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("sigma_rad", [0.3, 0.6, 1.0])
def test_a_white_phase_error_lowers_the_peak_by_exp_minus_sigma_squared(sigma_rad):
    """A white Gaussian phase error of rms σ_φ: the mean peak power over 12 seeded draws within 10 % of
    exp(−σ_φ²), the Monte Carlo error (the draws' standard error) well inside that."""
    rng = np.random.default_rng(20261224)
    _, clean = _azimuth_cut(np.zeros(len(_x())))
    peaks = np.array([(_azimuth_cut(_phase_to_range_m(sigma_rad * rng.standard_normal(len(_x()))))[1] / clean) ** 2
                      for _ in range(12)])
    expected = math.exp(-sigma_rad ** 2)
    assert peaks.mean() == pytest.approx(expected, rel=0.10)
    assert peaks.std(ddof=1) / math.sqrt(len(peaks)) < 0.05 * expected


def test_a_constant_or_linear_error_moves_only_the_peak():
    """A constant range error is a phase; a linear one shifts the peak: neither changes the PSLR or the width."""
    clean, _ = _azimuth_cut(np.zeros(len(_x())))
    const, _ = _azimuth_cut(np.full(len(_x()), 0.37 * LAM))
    lin, _ = _azimuth_cut(_phase_to_range_m(3.0 * _x()))
    for m in (const, lin):
        assert m.pslr_db == pytest.approx(clean.pslr_db, abs=0.05)
        assert m.width_3db_m == pytest.approx(clean.width_3db_m, rel=0.01)
    assert abs(const.peak_offset_m) < 0.02 and abs(lin.peak_offset_m) > 5 * clean.width_3db_m / 100


def test_lambda_over_eight_is_the_pi_over_four_edge_phase():
    """A one-way quadratic range residual of λ/8 at the aperture's edges is π/4 (λ/16 two-way)."""
    x = np.linspace(-1, 1, 501)
    assert mo.quadratic_edge_phase_rad(LAM / 8 * x ** 2, LAM) == pytest.approx(math.pi / 4, rel=1e-9)
    assert mo.quadratic_edge_phase_rad(LAM / 16 * x ** 2, LAM, one_way=False) == pytest.approx(math.pi / 4, rel=1e-9)


def test_the_constant_and_linear_parts_are_removed_exactly():
    t = np.linspace(0, 2, 200)
    quad = 0.01 * (t - 1) ** 2
    res = mo.residual_after_linear_m(t, 0.3 + 2.0 * t + quad)
    assert np.allclose(res, mo.residual_after_linear_m(t, quad), atol=1e-12)
    assert abs(res.mean()) < 1e-12 and abs(np.polyfit(t, res, 1)[0]) < 1e-12


def test_the_drift_has_its_variance_and_correlation():
    """The Gauss–Markov drift's sample variance and lag correlation against σ² and exp(−Δ/τ), within four times
    the Monte Carlo error (seeded; 400 draws of 50 samples, a stationary start)."""
    rng = np.random.default_rng(7)
    t = np.linspace(0, 5, 50)
    d = np.stack([mo.gauss_markov_m(rng, t, 2.0, 1.5) for _ in range(400)])
    var = d.var(axis=0).mean()
    assert var == pytest.approx(4.0, abs=4 * 4.0 * math.sqrt(2 / 400))
    lag = 10
    rho = np.mean(d[:, :-lag] * d[:, lag:]) / 4.0
    assert rho == pytest.approx(math.exp(-(t[lag] - t[0]) / 1.5), abs=4 / math.sqrt(400))


def test_the_presets_and_the_error_at_each_pulse():
    rng = np.random.default_rng(1)
    t = np.linspace(0, 10, 2000)
    for name, model in mo.POSITIONING_PRESETS.items():
        e = mo.position_error_m(rng, t, model)
        assert e.shape == (2000, 3) and np.all(np.isfinite(e)), name
        assert model.reason
    rtk = mo.position_error_m(np.random.default_rng(2), t, mo.POSITIONING_PRESETS["rtk"])
    # even RTK is several times λ/8 = 3.75 mm at X band (the image needs autofocus or it defocuses)
    assert np.sqrt((rtk ** 2).mean(axis=0)).max() > 2 * LAM / 8


@pytest.mark.parametrize("kw, name", [({"drift_tau_s": 0.0}, "drift_tau_s"), ({"drift_tau_s": -1.0}, "drift_tau_s"),
                                      ({"white_sigma_m": (-1.0, 0.0, 0.0)}, "white_sigma_m"),
                                      ({"drift_sigma_m": (0.1, 0.1)}, "drift_sigma_m"),
                                      ({"drift_sigma_m": (math.nan, 0.0, 0.0)}, "drift_sigma_m")])
def test_a_bad_error_model_is_refused_naming_the_parameter(kw, name):
    base = {"white_sigma_m": (0.0, 0.0, 0.0), "drift_sigma_m": (0.0, 0.0, 0.0), "drift_tau_s": 1.0}
    with pytest.raises(ValueError, match=f"PositioningError.{name}"):
        mo.PositioningError(**{**base, **kw})


# ------------------------------------------------------------------ the study (reproisar.studies.motion_errors)
def _closure(script: str) -> set[str]:
    """The import closure of the study's workflow script ``script`` (its scripts/ folder), package-relative."""
    from pathlib import Path

    from reproisar.jobs.files import script_files

    pkg = Path(__file__).resolve().parents[1] / "src" / "reproisar"
    return {str(Path(p).relative_to(pkg)) for p in script_files(pkg / "studies" / "motion_errors" / "scripts" / script)}


def test_the_study_s_job_runs_the_imaging_and_never_a_solve():
    closure = _closure("motion_errors.py")
    assert {"studies/motion_errors/compute.py", "studies/imaging/compute.py", "core/imaging.py",
            "core/motion.py"} <= closure
    assert not {"solve/ao.py", "solve/trajectory.py", "study/claims/__init__.py"} & closure
    assert not {m for m in closure if m.startswith("output/pages/") or m.endswith(("page.py", "figure.py"))}


def test_the_figure_draws_from_the_table_and_reruns_no_imaging_or_solve():
    """Restyling the positioning-error figure reruns only the figure: no solver, no imaging, not the study's sweep."""
    closure = _closure("motion_figure.py")
    assert "studies/motion_errors/figure.py" in closure
    assert not {m for m in closure if m.startswith("solve/")}
    assert not {"studies/motion_errors/compute.py", "studies/imaging/compute.py", "core/imaging.py"} & closure


def test_wilson_interval_against_its_closed_form():
    from reproisar.study.intervals import wilson_interval

    lo, hi = wilson_interval(5, 10)
    assert lo == pytest.approx(0.2366, abs=1e-4) and hi == pytest.approx(0.7634, abs=1e-4)
    assert wilson_interval(0, 10)[0] == 0.0 and wilson_interval(10, 10)[1] == 1.0


def test_sigma_star_is_the_first_sigma_where_more_than_half_fail():
    import pandas as pd

    from reproisar.studies.motion_errors.compute import tolerances

    rows = []
    for sigma, fails in ((0.001, [0, 0, 0, 0]), (0.01, [1, 1, 0, 0]), (0.1, [1, 1, 1, 0]), (1.0, [1, 1, 1, 1])):
        for d, f in enumerate(fails):
            rows.append({"run_id": "r", "kind": "white", "platform": "uav", "sigma_m": sigma, "draw": d,
                         "fails_d_min": False, "loses_pslr": bool(f), "wavelength_m": 0.03})
    tol = tolerances(pd.DataFrame(rows)).set_index("criterion")
    p = tol.loc["loses_pslr"]
    assert p.sigma_star_m == 0.1 and p.sigma_below_m == 0.01 and p.share_failing == 0.75 and not p.beyond_grid
    assert p.share_low < 0.75 < p.share_high and p.lambda_over_8_m == pytest.approx(0.00375)
    d = tol.loc["fails_d_min"]  # exactly half is not "more than half": no σ of the grid fails
    assert d.beyond_grid and math.isnan(d.sigma_star_m)


@pytest.mark.parametrize("values, name", [
    ({"sigmas_m": [-0.1, 1.0]}, "sigmas_m"), ({"sigmas_m": [1.0, 0.1]}, "sigmas_m"), ({"sigmas_m": []}, "sigmas_m"),
    ({"draws": 0}, "draws"), ({"draws": 1.5}, "draws"), ({"drift_tau_s": 0}, "drift_tau_s"), ({"seed": -1}, "seed"),
    ({"cpi": "centre"}, "cpi"), ({"sigma": 1}, "unknown")])
def test_bad_study_settings_are_one_line_naming_the_key(values, name):
    from reproisar.studies.motion_errors.settings import MotionSettings

    with pytest.raises(ValueError, match=name) as err:
        MotionSettings.from_mapping(values)
    assert "\n" not in str(err.value)


@functools.lru_cache(maxsize=1)
def _solved_default():
    from reproisar.api import AOOptions, Scenario, run_ao
    from reproisar.study.run_extras import record_of

    scn = Scenario(duration_s=10.0)
    return scn, record_of(run_ao(scn, AOOptions(max_iter=5)), "default", extras=False).slots


def test_the_degradation_sweep_is_seeded_and_grows_with_sigma(tmp_path):
    """Every (kind, platform, σ, draw) once, the same rows from the same seed, and the centre target's peak loss
    larger at 5 cm than at 0.5 mm for every kind and platform (and the error-free image itself unchanged)."""
    from reproisar.studies.motion_errors.compute import KINDS, PLATFORMS, degradation
    from reproisar.studies.motion_errors.settings import MotionSettings

    scn, slots = _solved_default()
    settings = MotionSettings(sigmas_m=(0.0005, 0.05), draws=1)
    from reproisar.studies.motion_errors.settings import AUTOFOCUS_MODES

    df = degradation(scn, slots, "default", settings)
    assert len(df) == len(KINDS) * len(PLATFORMS) * 2 * len(AUTOFOCUS_MODES)
    assert not df.duplicated(["seed", "autofocus"]).any() and set(df.autofocus) == set(AUTOFOCUS_MODES)
    again = degradation(scn, slots, "default", settings)
    __import__("pandas").testing.assert_frame_equal(df, again)
    plain = df[df.autofocus == "none"]
    mean = plain.groupby(["kind", "platform", "sigma_m"]).peak_loss_db.mean()
    for kind in KINDS:
        for plat in PLATFORMS:
            assert mean[(kind, plat, 0.05)] > mean[(kind, plat, 0.0005)] + 1.0, (kind, plat)
    assert (plain.clean_pslr_azimuth_db.round(9).nunique() == 1) and (plain[plain.sigma_m == 0.0005].peak_loss_db
                                                                      < 0.5).all()
    # the autofocus on the centre target gives back its focus at 5 cm, where the plain image lost more than 1 dB
    ref = df[(df.autofocus == "reference") & (df.sigma_m == 0.05)]
    assert (ref.peak_loss_db < 0.5).all() and not ref.loses_pslr.any(), ref[["kind", "platform", "peak_loss_db"]]
    from reproisar.studies.motion_errors.figure import motion_figure

    motion_figure(df, tmp_path / "motion.png")  # the study's figure draws from the table
    assert (tmp_path / "motion.png").stat().st_size > 0 and (tmp_path / "motion.pdf").stat().st_size > 0


# ----------------------------------------------------------------------------------------------- autofocus
def _focused_cut(range_error_m, iterations=4):
    """The azimuth cut through the target after the point autofocus at its planned position (the origin)."""
    from reproisar.core.autofocus import point_autofocus

    smp, tx, rx, start, n, keep, u_a = _geometry()
    target = np.zeros(3)
    rx_true = rx + np.asarray(range_error_m)[:, None] * im.unit_vector(rx - target)
    data = im.range_compress(im.simulate_echoes(target, tx, rx_true, smp, start, n), smp, keep)
    data, phase = point_autofocus(data, smp, start, tx, rx, target, iterations)
    spacing, k = 0.02, np.arange(-1500, 1501)
    vals = im.backproject(data, smp, start, tx, rx, target + (k * spacing)[:, None] * u_a)
    return im.cut_metrics(vals, spacing), float(np.abs(vals).max()), phase


@pytest.mark.parametrize("edge_phase", [math.pi / 2, math.pi, 3 * math.pi])
def test_the_autofocus_removes_a_known_quadratic_phase_error(edge_phase):
    """An injected edge QPE up to 3π: after the autofocus, PSLR within 0.1 dB of the clean image, the width within
    1 %, the peak within 1 %, and the phase it removed is the injected one up to its constant (0.01 rad rms)."""
    clean, clean_peak = _azimuth_cut(np.zeros_like(_x()))
    phase = edge_phase * _x() ** 2
    m, peak, removed = _focused_cut(_phase_to_range_m(phase))
    assert m.pslr_db == pytest.approx(clean.pslr_db, abs=0.1)
    assert m.width_3db_m == pytest.approx(clean.width_3db_m, rel=0.01) and peak == pytest.approx(clean_peak, rel=0.01)
    # the echo's phase is −2π δR/λ: the autofocus removes that (up to a constant, modulo 2π), the sign included
    r = np.exp(1j * (removed + phase))
    resid = np.angle(r * np.conj(r.sum()))
    assert np.sqrt(np.mean(resid ** 2)) < 0.01


def test_the_autofocus_removes_a_known_drift_and_a_white_error():
    """A seeded Gauss–Markov drift of 5 cm rms and a white error of 2 mm rms along the line of sight: after the
    autofocus, PSLR within 0.2 dB of the clean image and the peak within 2 % (the plain image loses both)."""
    t = _geometry()[0].pulse_times_s
    rng = np.random.default_rng(7)
    err = mo.gauss_markov_m(rng, t, 0.05, 10.0) + rng.normal(0.0, 0.002, len(t))
    clean, clean_peak = _azimuth_cut(np.zeros_like(t))
    plain, plain_peak = _azimuth_cut(err)
    m, peak, _ = _focused_cut(err)
    assert plain.pslr_db > clean.pslr_db + 1.0 or plain_peak < 0.9 * clean_peak  # the error does defocus
    assert m.pslr_db == pytest.approx(clean.pslr_db, abs=0.2) and peak == pytest.approx(clean_peak, rel=0.02)


def test_the_autofocus_cannot_fix_a_range_error_beyond_a_cell():
    """A constant-free quadratic range error reaching several range cells (c/B = 2 m, here 6 m at the edges): the
    autofocus is a phase correction and the peak stays lost (its stated limit)."""
    _, clean_peak = _azimuth_cut(np.zeros_like(_x()))
    _, peak, _ = _focused_cut(6.0 * _x() ** 2)
    assert peak < 0.8 * clean_peak


def test_the_autofocus_refuses_no_step():
    from reproisar.core.autofocus import point_autofocus

    smp, tx, rx, start, n, keep, _ = _geometry()
    with pytest.raises(ValueError, match="iterations = 0: must be at least 1"):
        point_autofocus(np.zeros((len(tx), 8), complex), smp, start, tx, rx, np.zeros(3), 0)
