"""The bistatic SAR simulator (reproisar.core.imaging) against textbook cases, and its use on a run
(reproisar.studies.imaging.compute)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reproisar.core import imaging as im
from reproisar.core.constants import SPEED_OF_LIGHT_MPS as C_MPS
from reproisar.studies.imaging.settings import ImagingSettings

LAM = 0.03


def _monostatic(bandwidth_hz=150e6, cpi_s=1.0, speed_mps=100.0, slant_m=5000.0, altitude_m=3000.0, tb=300.0):
    """A monostatic radar flying a straight line along x, a target at broadside in the middle of the CPI;
    returns the target, the slant-range and along-track unit vectors, the data and what back-projects."""
    target = np.array([0.0, math.sqrt(slant_m**2 - altitude_m**2), 0.0])

    def track(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.c_[speed_mps * (t - cpi_s / 2), np.zeros_like(t), np.full_like(t, altitude_m)]

    u_r = target - track(cpi_s / 2)[0]
    u_r /= np.linalg.norm(u_r)
    u_a = np.array([1.0, 0.0, 0.0])
    dr, da = C_MPS / (2 * bandwidth_hz), LAM * slant_m / (2 * speed_mps * cpi_s)
    scene = np.array([target + a * 20 * dr * u_r + b * 20 * da * u_a for a in (-1, 1) for b in (-1, 1)])
    smp = im.choose_sampling(scene, track, track, 0.0, cpi_s, LAM, bandwidth_hz, tb / bandwidth_hz)
    p = track(smp.pulse_times_s)
    start, n, keep = im.fast_time_window(scene, p, p, smp)
    data = im.range_compress(im.simulate_echoes(target, p, p, smp, start, n), smp, keep)

    def image(points):
        return im.backproject(data, smp, start, p, p, points)

    return target, u_r, u_a, dr, da, image


def _cut(image, target, direction, cell, frac=1 / 16, half=12):
    k = np.arange(-int(half / frac), int(half / frac) + 1)
    return im.cut_metrics(image(target + (k * frac * cell)[:, None] * direction), frac * cell)


def test_monostatic_resolutions_are_the_textbook_ones():
    target, u_r, u_a, dr, da, image = _monostatic()
    r, a = _cut(image, target, u_r, dr), _cut(image, target, u_a, da)
    # peak to first null: c/(2B) and λR/(2L); the −3 dB width of an unweighted response is 0.886 of it
    assert r.rayleigh_m == pytest.approx(dr, rel=0.05)
    assert a.rayleigh_m == pytest.approx(da, rel=0.05)
    assert r.width_3db_m == pytest.approx(im.SINC_3DB_OVER_RAYLEIGH * dr, rel=0.05)
    assert a.width_3db_m == pytest.approx(im.SINC_3DB_OVER_RAYLEIGH * da, rel=0.05)


def test_unweighted_lfm_range_cut_has_the_sinc_sidelobes():
    target, u_r, _, dr, _, image = _monostatic()
    r = _cut(image, target, u_r, dr)
    assert r.pslr_db == pytest.approx(-13.26, abs=0.4)
    assert r.islr_db == pytest.approx(-9.9, abs=0.6)  # −9.7 dB over all sidelobes; the cut holds ±12 cells


def test_psf_peak_lands_on_the_target_within_one_pixel():
    target, u_r, u_a, dr, da, image = _monostatic()
    g = np.arange(64) - 32
    frac = 0.25
    pix = target + (g[:, None, None] * frac * dr * u_r + g[None, :, None] * frac * da * u_a).reshape(-1, 3)
    power = np.abs(image(pix)).reshape(64, 64) ** 2
    i, j = np.unravel_index(int(np.argmax(power)), power.shape)
    assert abs(g[i]) <= 1 and abs(g[j]) <= 1
    assert power.max() == pytest.approx(1.0, rel=0.05)  # unit peak: every pulse adds in phase


@settings(max_examples=4)
@given(st.floats(50e6, 300e6))
def test_range_resolution_scales_as_one_over_b(bandwidth_hz):
    target, u_r, _, dr, _, image = _monostatic(bandwidth_hz=bandwidth_hz)
    r = _cut(image, target, u_r, dr)
    assert r.rayleigh_m * bandwidth_hz == pytest.approx(C_MPS / 2, rel=0.05)


@settings(max_examples=4)
@given(st.floats(0.5, 2.0))
def test_azimuth_resolution_scales_as_one_over_the_cpi(cpi_s):
    target, _, u_a, _, da, image = _monostatic(cpi_s=cpi_s)
    a = _cut(image, target, u_a, da)
    assert a.rayleigh_m * cpi_s == pytest.approx(LAM * 5000.0 / (2 * 100.0), rel=0.05)


def test_cut_metrics_of_an_analytic_sinc():
    x = np.linspace(-12, 12, 2401)
    m = im.cut_metrics(np.sinc(x), x[1] - x[0])
    assert m.rayleigh_m == pytest.approx(1.0, rel=1e-3)
    assert m.width_3db_m == pytest.approx(im.SINC_3DB_OVER_RAYLEIGH, rel=1e-3)
    assert m.pslr_db == pytest.approx(-13.26, abs=0.02)
    assert abs(m.peak_offset_m) < 1e-9
    with pytest.raises(ValueError, match="main lobe reaches the end"):
        im.cut_metrics(np.sinc(np.linspace(-0.5, 0.5, 11)), 0.1)
    with pytest.raises(ValueError, match="no energy"):
        im.cut_metrics(np.zeros(11), 0.1)


def test_lfm_pulse_sweeps_its_band_inside_its_length():
    t = np.arange(-10, 310) / 100e6
    s = im.lfm_pulse(t, 100e6, 300 / 100e6 * 1.0 - 1e-12)
    assert np.all(s[t < 0] == 0) and np.all(s[t >= 3e-6] == 0)
    f = np.diff(np.unwrap(np.angle(s[(t >= 0) & (t < 3e-6)]))) * 100e6 / (2 * np.pi)
    assert f.min() == pytest.approx(-50e6, rel=0.02) and f.max() == pytest.approx(50e6, rel=0.02)


def test_too_many_pulses_is_refused_with_the_numbers():
    def track(t):
        t = np.atleast_1d(np.asarray(t, dtype=float))
        return np.c_[100 * t, np.zeros_like(t), np.full_like(t, 100.0)]

    scene = np.array([[a, 200 + b, 0.0] for a in (-500, 500) for b in (-5, 5)])
    with pytest.raises(ValueError, match="more than max_pulses = 100"):
        im.choose_sampling(scene, track, track, 0.0, 1.0, LAM, 1e8, 3e-6, max_pulses=100)


def test_settings_are_checked_with_the_key_value_and_range():
    assert ImagingSettings.from_mapping({"pixels": 64}).pixels == 64
    with pytest.raises(ValueError, match=r"imaging\.pixel_fraction = 0\.9: must be a number in \[0\.05, 0\.5\]"):
        ImagingSettings.from_mapping({"pixel_fraction": 0.9})
    with pytest.raises(ValueError, match="unknown key"):
        ImagingSettings.from_mapping({"pixel": 64})
    with pytest.raises(ValueError, match="integer"):
        ImagingSettings.from_mapping({"pixels": 64.5})
    with pytest.raises(ValueError, match="must be a number"):
        ImagingSettings.from_mapping({"pixels": True})


@settings(max_examples=25, deadline=None)
@given(st.floats(-3000, 3000), st.floats(-3000, 3000), st.floats(0.0, 2 * math.pi), st.floats(20.0, 80.0))
def test_doppler_gradient_direction_is_the_numerical_gradient_of_the_range_rate(x_m, y_m, heading_rad, speed_mps):
    # a HAPs on a straight line at 20 km and a UAV at 300 m flying at `heading_rad`: the direction is the
    # ground gradient of dR_b/dt (up to sign, since f_D = −(1/λ) dR_b/dt), by central differences in x
    def tx_of(t):
        return np.stack([-5000.0 + 30.0 * t, 2000.0 + 0 * t, 20000.0 + 0 * t], axis=-1)

    def rx_of(t):
        return np.stack([speed_mps * np.cos(heading_rad) * t, speed_mps * np.sin(heading_rad) * t,
                         300.0 + 0 * t], axis=-1)

    def rate(x, t=0.5, dt=1e-3):
        r = lambda tt: sum(np.linalg.norm(x - f(np.array([tt]))[0]) for f in (tx_of, rx_of))  # noqa: E731
        return (r(t + dt) - r(t - dt)) / (2 * dt)

    x = np.array([x_m, y_m, 0.0])
    h = 0.5
    g = np.array([(rate(x + h * e) - rate(x - h * e)) / (2 * h) for e in np.eye(3)[:2]] + [0.0])
    u = im.doppler_gradient_direction(tx_of, rx_of, x, 0.5)
    assert abs(np.linalg.norm(u) - 1.0) < 1e-12
    assert abs(abs(float(np.dot(u, g / np.linalg.norm(g)))) - 1.0) < 1e-4


def test_the_imaging_figure_carries_no_timestamp(tmp_path):
    # the same table and images must give the same bytes (as the other figures): no CreationDate in the PDF
    import pandas as pd

    from reproisar.studies.imaging.compute import CPIS
    from reproisar.studies.imaging.figure import imaging_figure

    axis = np.linspace(-3.0, 3.0, 13)
    db = -3.0 * (axis[:, None] ** 2 + axis[None, :] ** 2)
    images = {"default": {w: {"azimuth_axis_m": axis, "range_axis_m": axis, "image_db": db} for w in CPIS}}
    table = pd.DataFrame([{"run_id": "default", "cpi": w, "target": "centre", "slot": i, "range_res_paper_m": 1.0,
                           "azimuth_res_paper_m": 1.0, "range_ratio": 1.0, "azimuth_ratio": 1.0}
                          for i, w in enumerate(CPIS)])
    imaging_figure(table, images, tmp_path / "imaging.png")
    pdf = (tmp_path / "imaging.pdf").read_bytes()
    assert pdf[:5] == b"%PDF-"
    assert b"CreationDate" not in pdf


@pytest.fixture(scope="module")
def psf_past_the_scene():
    """A solved 5 s run whose predicted azimuth cell is made 50× too small: the formed PSF then reaches past the
    imaged scene (24 predicted cells each side), as it does where the paper's formula fails by that much."""
    import pandas as pd

    from reproisar.core.scenario import Scenario
    from reproisar.solve.ao import run_ao
    from reproisar.solve.options import AOOptions
    from reproisar.studies.imaging import compute as si
    from reproisar.study.run_extras import slots_frame

    scn = Scenario(duration_s=5.0)
    slots = slots_frame(run_ao(scn, AOOptions()))
    slots["azimuth_res_m"] /= 50.0
    img = si.image_cpi(scn, slots, "first")
    return img, pd.DataFrame([{"run_id": "default", **r} for r in img.rows], columns=list(si.COLUMNS))


def test_a_psf_past_the_scene_is_a_finding_not_a_failure(psf_past_the_scene):
    from reproisar.studies.imaging.compute import MEASURED
    from reproisar.studies.imaging.files import check_table

    img, df = psf_past_the_scene
    assert img.image_db.shape == (ImagingSettings().pixels,) * 2  # the image is still formed
    assert (df.psf_beyond_scene == "azimuth").all() and not df.meets_d_min.any()
    assert df[list(MEASURED)].isna().all().all()
    assert np.isfinite(df[["prf_hz", "n_pulses", "skew_deg", "range_res_paper_m"]].to_numpy(float)).all()
    check_table(df, "tampered", 9)


def test_the_imaging_table_refuses_a_nan_a_measured_row_cannot_have(psf_past_the_scene):
    from reproisar.studies.imaging.files import ImagingOutputError, check_table

    _, df = psf_past_the_scene
    for bad in (df.assign(psf_beyond_scene="no"),  # NaN widths on a row said to be measured
                df.assign(prf_hz=np.nan),  # NaN outside the measured columns
                df.assign(psf_beyond_scene="sideways"),
                df.assign(meets_d_min=True)):
        with pytest.raises(ImagingOutputError):
            check_table(bad, "edited", 9)


def test_the_report_counts_the_targets_past_the_scene(psf_past_the_scene):
    from reproisar.studies.imaging.page import _findings

    _, df = psf_past_the_scene
    f = _findings(df)
    assert f["beyond"] == {"n": 9, "total": 9, "axes": ["azimuth"]}
    assert f["meets"] == "0 of 9" and f["azimuth_centre"] == f["margin"] == "not measured"


def test_the_imaging_page_says_where_a_psf_reaches_past_the_scene(psf_past_the_scene, tmp_path):
    from reproisar.output import io
    from reproisar.output.pages import page_text

    _, df = psf_past_the_scene
    io.write_table(df, tmp_path / "a.csv")
    io.write_table(df.assign(run_id="other"), tmp_path / "b.csv")
    text = page_text("imaging", {"imaging": [tmp_path / "a.csv", tmp_path / "b.csv"]}, {"sets": ["one", "two"]})
    assert text.count("On 9 of 9 targets the formed PSF's main lobe reaches past the imaged scene") == 2
    assert "\n- *two*:" in text  # each set's finding is its own bullet
    assert "nan" not in text.lower().replace("nanometre", "")


def test_a_target_that_was_not_imaged_is_an_error_not_a_finding(monkeypatch):
    """Only a main lobe reaching past the scene is recorded as a finding; a cut without energy (the target was not
    imaged: a simulation fault) still fails the job."""
    from reproisar.core.scenario import Scenario
    from reproisar.solve.ao import run_ao
    from reproisar.solve.options import AOOptions
    from reproisar.studies.imaging import compute as si
    from reproisar.study.run_extras import slots_frame

    scn = Scenario(duration_s=5.0)
    slots = slots_frame(run_ao(scn, AOOptions()))

    def no_energy(values, spacing_m):
        raise ValueError("the cut holds no energy: the target was not imaged")

    monkeypatch.setattr(si.im, "cut_metrics", no_energy)
    with pytest.raises(ValueError, match="first CPI, slot .*: the cut holds no energy") as err:
        si.image_cpi(scn, slots, "first", ImagingSettings(pixels=16))
    assert not isinstance(err.value, si.PsfBeyondScene)


# ------------------------------------------------------------------ the study's closures (reproisar.studies.imaging)
def _closure(script: str) -> set[str]:
    """The import closure of the imaging study's workflow script ``script`` (its scripts/ folder), package-relative."""
    from pathlib import Path

    from reproisar.jobs.files import script_files

    pkg = Path(__file__).resolve().parents[1] / "src" / "reproisar"
    return {str(Path(p).relative_to(pkg)) for p in script_files(pkg / "studies" / "imaging" / "scripts" / script)}


def test_the_imaging_jobs_run_the_simulator_and_never_a_solve():
    """The run's imaging and the set's table read run outputs only (no solver module), and run the simulator; a
    figure or page edit reruns neither."""
    for s in ("imaging_run.py", "imaging_table.py"):
        closure = _closure(s)
        assert not {m for m in closure if m.startswith("solve/")}, s
        assert not {"studies/imaging/figure.py", "studies/imaging/page.py", "output/plotting.py"} & closure, s
    assert {"core/imaging.py", "studies/imaging/compute.py"} <= _closure("imaging_run.py")


def test_the_imaging_figure_reruns_only_the_figure():
    """Restyling the imaging figure reruns the figure job only: its module is in no imaging run's or table's closure."""
    assert "studies/imaging/figure.py" in _closure("imaging_figure.py")
    assert not {m for m in _closure("imaging_figure.py") if m.startswith("solve/")}
