"""The paper's future-work sentences as claims (reproisar.study.claims.future_work): every check gives both verdicts
on synthetic tables with a margin that agrees, each is registered once with a verbatim quote and a kind, each
structural derivation's premises hold at the box's corners, and each discriminating claim holds in one set's
committed tables and fails in the other's."""

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from reproisar.core import fading
from reproisar.core.motion import residual_after_linear_m
from reproisar.studies.channel.fading_settings import K_RANGE_DB
from reproisar.studies.motion_errors.settings import MotionSettings
from reproisar.study import claims as CL
from reproisar.study import config as C
from reproisar.study.claims.future_work import GNSS_SIGMA_M, OPTIONAL_TABLES, ROBUST_OUTAGE_PERCENT
from reproisar.study.kinds import DISCRIMINATING, KIND_NAMES, UNCLASSIFIED

REPO = Path(__file__).resolve().parents[1]
FW = CL.FUTURE_WORK


def tolerances(none_m, transferred_m, kinds=("white", "drift"), platforms=("uav", "haps")) -> pd.DataFrame:
    """A motion_tolerances table: σ* of the 1 dB PSLR criterion per (kind, platform) without autofocus and with the
    carried one (NaN: beyond the grid)."""
    rows = []
    for mode, values in (("none", none_m), ("transferred", transferred_m)):
        for (kind, plat), s in zip([(k, p) for k in kinds for p in platforms], values):
            beyond = s is None or math.isnan(s)
            rows.append({"run_id": "default", "kind": kind, "platform": plat, "autofocus": mode,
                         "criterion": "loses_pslr", "sigma_star_m": math.nan if beyond else s,
                         "sigma_below_m": 2.0 if beyond else s / 2, "beyond_grid": beyond, "draws": 10,
                         "lambda_over_8_m": 0.00375})
    return pd.DataFrame(rows)


def fading_table(ergodic, outage) -> pd.DataFrame:
    return pd.DataFrame({"run_id": [f"r{i}" for i in range(len(ergodic))], "status": "converged",
                         "ergodic_share": ergodic, "outage_1pct_share": outage, "k_min_db": 14.0, "k_max_db": 15.0})


def rain_table(mean, q1, rainy=0.01) -> pd.DataFrame:
    return pd.DataFrame({"site": ["A", "B"][:len(mean)], "status": "converged", "rain_mean_share": mean,
                         "rain_q1pct_share": q1, "rainy_mission_share": rainy, "outage_0db_hours_per_year": 0.1})


def margin_table(gain, resolution=1e-4, status="converged", verified=True) -> pd.DataFrame:
    return pd.DataFrame({"outage_percent": [ROBUST_OUTAGE_PERCENT, 10.0], "margin_db": [3.3, 1.7],
                         "status": status, "verified": verified, "outage_gain_share": [gain, gain],
                         "price_share": [1e-9, 1e-9], "resolution_rel": [resolution, resolution]})


CASES = [
    (CL.motion_errors_degrade_image, tolerances([0.004, 0.008, 0.008, 0.016], [0.1] * 4), True),
    (CL.motion_errors_degrade_image, tolerances([0.004, float("nan"), 0.008, 0.016], [0.1] * 4), False),
    (CL.motion_errors_degrade_image, tolerances([0.004, 2.0, 0.008, 0.016], [0.1] * 4), False),
    # the order of the σ: white UAV, white HAPs, drift UAV, drift HAPs
    (CL.autofocus_mitigates, tolerances([0.004, 0.004, 0.008, 0.008], [0.125, 1.0, 0.125, float("nan")]), True),
    (CL.autofocus_mitigates, tolerances([0.004, 0.004, 0.016, 0.008], [0.032, 1.0, 0.016, 2.0]), True),
    (CL.autofocus_mitigates, tolerances([0.004, 0.004, 0.016, 0.008], [0.032, 1.0, 0.016, 0.008]), False),
    (CL.autofocus_mitigates, tolerances([0.004, 0.004, 0.016, 0.008], [0.032, 0.004, 0.016, 2.0]), False),
    (CL.fading_reduces_rate, fading_table([0.99, 0.993], [0.55, 0.6]), True),
    (CL.fading_reduces_rate, fading_table([0.99, 1.0], [0.55, 0.6]), False),
    (CL.rain_reduces_rate, rain_table([0.9999, 0.998], [1.0, 0.95]), True),
    (CL.rain_reduces_rate, rain_table([0.9999, 1.0], [1.0, 0.95]), False),
    (CL.rain_reduces_rate, rain_table([0.9999, 0.998], [1.0, 1.01]), False),
    (CL.conclusion_robust_mission, margin_table(2e-4), True),
    (CL.conclusion_robust_mission, margin_table(2e-9), False),
]


@pytest.mark.parametrize("check, table, holds", CASES, ids=[f"{c.claim_id}-{h}" for c, _, h in CASES])
def test_each_check_gives_both_verdicts_with_a_margin_that_agrees(check, table, holds):
    got = check(table)
    assert got.verdict == (CL.REPRODUCED if holds else CL.NOT_REPRODUCED), got.evidence
    assert (got.margin > 0) == holds, (got.margin, got.evidence)


def test_a_missing_or_unsolved_table_is_not_testable():
    assert CL.conclusion_robust_mission(margin_table(1.0, status="infeasible")).verdict == CL.NOT_TESTABLE
    assert CL.conclusion_robust_mission(margin_table(1.0, verified=False)).verdict == CL.NOT_TESTABLE
    assert CL.autofocus_mitigates(tolerances([0.004] * 4, [0.1] * 4).query("autofocus == 'none'")).verdict \
        == CL.NOT_TESTABLE
    df = CL.evaluate_future_work({})
    assert list(df.claim_id) == list(FW) and set(df.verdict) == {CL.NOT_TESTABLE}
    with pytest.raises(ValueError, match="unknown id"):
        CL.evaluate_future_work({}, ["fig3_monotone"])


def test_the_two_registries_are_apart_and_each_claim_is_written_once():
    """No id in both; the map, the start ensemble and claims.csv never see a future-work claim (their tables are the
    runs'); each id appears in one module under src/ (its registration), the workflow's rules read the registry."""
    assert not set(FW) & set(CL.REGISTRY)
    assert not set(CL.FUTURE_WORK_TABLES) & set(CL.CLAIM_TABLES)
    assert set(CL.evaluate({}).claim_id) == set(CL.REGISTRY)
    src = REPO / "src" / "reproisar"
    texts = {p: p.read_text(encoding="utf-8") for p in src.rglob("*") if p.suffix in (".py", ".j2", ".md", ".yaml")}
    for cid, r in FW.items():
        where = [p.name for p, s in texts.items() if re.search(rf"\b{cid}\b", s)]
        assert where == ["future_work.py"] and "claims" in str(Path(r.check.__wrapped__.__code__.co_filename)), \
            (cid, where)
        assert r.kind in KIND_NAMES and r.reason.strip() and r.quotes
        assert r.kind != UNCLASSIFIED or "no derivation" in r.reason
        assert (r.kind == DISCRIMINATING) == (r.demonstrations is not None)
    assert set(OPTIONAL_TABLES) <= set(CL.FUTURE_WORK_TABLES)


# ------------------------------------------------------------------------------------ the structural derivations
def test_fading_lowers_the_ergodic_and_the_outage_rate_at_the_corners():
    """Jensen and the Rician power's median below its mean, at both ends of the allowed K range and beyond, and at
    SNRs from far below to far above any the box reaches."""
    k = 10.0 ** (np.array([K_RANGE_DB[0], 0.0, 10.0, 20.0, K_RANGE_DB[1]]) / 10.0)
    snr = 10.0 ** (np.array([-40.0, -10.0, 0.0, 20.0, 50.0]) / 10.0)
    kk, ss = np.meshgrid(k, snr)
    los = np.log2(1.0 + ss)
    assert np.all(fading.ergodic_rate_bps(ss, kk, 1.0) < los)
    assert np.all(fading.outage_rate_bps(ss, kk, 0.01, 1.0) < los)
    assert np.all(fading.rician_power_cdf(1.0, k) > 0.5)


def test_a_white_error_of_half_a_metre_defocuses_at_the_longest_wavelength():
    """The premise of motion_errors_degrade_image: the box's wavelength (fixed: not a dimension of the box), σ = 0.5 m
    isotropic on a random line of sight, its constant and linear parts removed: every draw's point response has no
    peak 12.26 dB above the rest (the error-free aperture's is 13.26 dB), and the projected rms is σ. The derivation
    holds at any wavelength up to 10 cm (3.3 times the paper's); the test takes 10 cm, the harder case."""
    from reproisar.core.scenario import Scenario

    box = C.load_config(REPO / "config" / "config.yaml")["box"]
    assert "wavelength_m" not in box and Scenario().wavelength_m == pytest.approx(0.03)
    wavelength = 0.1
    sigma = 0.5
    assert sigma <= GNSS_SIGMA_M and sigma in MotionSettings().sigmas_m
    rng = np.random.default_rng(20261224)
    n, pad = 512, 8
    t = np.linspace(0.0, 1.0, n)
    proj = []
    for _ in range(20):
        u = rng.normal(size=3)
        u /= np.linalg.norm(u)
        e = rng.normal(scale=sigma, size=(n, 3))
        dr = e @ u
        proj.append(np.std(dr))
        phase = 2 * np.pi * residual_after_linear_m(t, dr) / wavelength
        resp = np.abs(np.fft.fft(np.exp(1j * phase), pad * n))
        target = resp[0]
        sidelobes = resp[pad + 1:-pad]  # outside the error-free main lobe (its first nulls at ±pad bins)
        assert 20 * np.log10(sidelobes.max() / target) > -13.26 + 1.0
    assert np.mean(proj) == pytest.approx(sigma, rel=0.05)


def test_the_claims_job_runs_the_registry_and_no_study():
    """Rule future_work's script reaches the claims and the table reader, never a study's computation: editing a
    criterion reruns the judging only."""
    from reproisar.jobs.files import script_files

    closure = {Path(p).relative_to(REPO / "src" / "reproisar").as_posix()
               for p in script_files(REPO / "workflow" / "scripts" / "future_work.py")}
    assert {"study/claims/future_work.py", "jobs/future_work.py", "output/io.py"} <= closure
    assert not closure & {"studies/motion_errors/compute.py", "studies/channel/fading_compute.py",
                          "studies/channel/rain_compute.py", "solve/ao.py", "studies/imaging/compute.py"}


@pytest.mark.slow
def test_every_rain_site_has_rain():
    """The premise of rain_reduces_rate's strict half: P.837's probability of rain is positive at every configured
    site (ITU-Rpy, the optional extra)."""
    import itur

    from reproisar.studies.channel.rain_settings import RainSettings

    cfg = C.load_config(REPO / "config" / "config.yaml")
    for site in RainSettings.from_mapping(cfg.get("rain")).sites:
        p0 = float(itur.models.itu837.rainfall_probability(site.latitude_deg, site.longitude_deg).value)
        assert p0 > 0, site


def test_a_correction_carried_a_grid_spacing_misses_the_haps_error_by_little():
    """autofocus_mitigates, steps (2) and (3): the box fixes the HAPs' altitude and d_min; the carried target lies at
    most 8√2 d_min away, so the lines of sight from the HAPs to it and to the reference differ by at most 0.023, and
    at the box's widest bandwidth a range cell (0.5 m) holds three rms of twice the 5 cm bound."""
    from reproisar.core.constants import SPEED_OF_LIGHT_MPS
    from reproisar.core.scenario import Scenario
    from reproisar.studies.imaging.settings import ImagingSettings

    box = C.load_config(REPO / "config" / "config.yaml")["box"]
    assert not {"haps_altitude_m", "azimuth_resolution_min_m", "range_resolution_min_m", "cpi_s"} & set(box)
    scn = Scenario()
    d_min = max(scn.azimuth_resolution_min_m, scn.range_resolution_min_m)
    delta = ImagingSettings().grid_spacing_cells * math.sqrt(2) * d_min
    assert delta / scn.haps_altitude_m <= 0.023
    # the HAPs at its orbit's farthest (5 km radius) or right above: the exact angle between two lines of sight
    for radius in box["haps_radius_m"]["range"]:
        haps = np.array([radius, 0.0, scn.haps_altitude_m])
        u1 = haps / np.linalg.norm(haps)
        for far in ([delta, 0.0, 0.0], [-delta / 2 ** 0.5, delta / 2 ** 0.5, 0.0]):
            u2 = (haps - np.array(far)) / np.linalg.norm(haps - np.array(far))
            assert np.linalg.norm(u2 - u1) <= 0.023
    cell = SPEED_OF_LIGHT_MPS / (2 * box["signal_bandwidth_hz"]["range"][1])
    assert cell == pytest.approx(0.5, rel=1e-2) and 3 * 2 * 0.05 < cell  # (the range-sum cell c / B is twice it)


def test_the_drift_detrended_over_a_cpi_defocuses_by_five_centimetres():
    """autofocus_mitigates, step (1) for the drift: the study's Gauss–Markov drift (τ = 10 s) over the box's CPI
    (1 s), its constant and linear parts removed, keeps √(2L/15τ) ≈ 0.12 of its rms, and at σ = 5 cm more than half
    the draws carry an edge quadratic phase past π/2 (a uniform aperture's PSLR about −9 dB, tests/test_motion.py)."""
    from reproisar.core import motion
    from reproisar.core.scenario import Scenario

    tau, cpi, sigma = MotionSettings().drift_tau_s, Scenario().cpi_s, 0.05
    assert (tau, cpi) == (10.0, 1.0)
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, cpi, 400)
    resid, edge = [], []
    for _ in range(400):
        d = motion.gauss_markov_m(rng, t, sigma, tau)
        r = residual_after_linear_m(t, d)
        resid.append(np.sqrt(np.mean(r ** 2)))
        edge.append(abs(motion.quadratic_edge_phase_rad(r, 0.03)))
    factor = np.sqrt(np.mean(np.square(resid))) / sigma
    assert factor == pytest.approx(math.sqrt(2 * cpi / (15 * tau)), rel=0.1)
    assert np.median(edge) > math.pi / 2
