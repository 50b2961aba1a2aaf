"""Small-scale fading on the rate (reproisar.core.fading, reproisar.studies.channel): the Rician model against closed
forms and independent integration (K = 0 is Rayleigh's known ergodic rate, K → ∞ the LoS rate, Monte Carlo within its
stated error of the integral), the settings' one-line errors, a design's rows, the page and the scripts' closures."""

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate, special

from reproisar.core import fading
from reproisar.core.scenario import Scenario
from reproisar.jobs.files import script_files
from reproisar.output import io
from reproisar.output.pages import page_text
from reproisar.solve.ao import AOOptions, run_ao
from reproisar.studies.channel import fading_compute as study
from reproisar.studies.channel.fading_settings import FadingSettings
from reproisar.study.run_extras import record_of

ROOT = Path(__file__).resolve().parents[1]
#: the channel study's workflow scripts (reproisar.studies.channel)
SCRIPTS = ROOT / "src" / "reproisar" / "studies" / "channel" / "scripts"


@settings(max_examples=25)  # each example an adaptive quadrature
@given(st.floats(2e-3, 1e4))
def test_k_zero_is_rayleigh_s_closed_form(snr):
    """E[log2(1 + ψ X)] with X exponential of unit mean is e^(1/ψ) E1(1/ψ) / ln 2."""
    closed = math.exp(1 / snr) * special.exp1(1 / snr) / math.log(2)
    assert float(fading.ergodic_rate_bps(snr, 0.0, 1.0)) == pytest.approx(closed, rel=1e-8)
    assert float(fading.rayleigh_ergodic_rate_bps(snr, 1.0)) == pytest.approx(closed, rel=1e-12)


def test_rayleigh_s_closed_form_stays_finite_where_its_exponential_overflows():
    """Below ψ = 1/700 the closed form's e^(1/ψ) overflows; Tricomi's U(1, 1, 1/ψ) is the same function."""
    for snr in (1e-3, 1e-4, 1e-6):
        ref = special.hyperu(1.0, 1.0, 1 / snr) / math.log(2)
        assert float(fading.rayleigh_ergodic_rate_bps(snr, 1.0)) == pytest.approx(ref, rel=1e-9)
        assert float(fading.ergodic_rate_bps(snr, 0.0, 1.0)) == pytest.approx(ref, rel=1e-7)


@settings(max_examples=25)  # each example two adaptive quadratures
@given(st.floats(1e-2, 1e4), st.floats(-20.0, 30.0))
def test_the_ergodic_rate_is_below_the_los_rate_and_rises_with_k(snr, k_db):
    """Jensen: E[log(1 + ψ|h|²)] ≤ log(1 + ψ E|h|²) = the LoS rate; more LoS power, less loss."""
    k = 10 ** (k_db / 10)
    r = float(fading.ergodic_rate_bps(snr, k, 1.0))
    assert r <= math.log2(1 + snr) * (1 + 1e-9)
    assert r <= float(fading.ergodic_rate_bps(snr, 2 * k, 1.0)) * (1 + 1e-9)


def test_a_large_k_gives_the_los_rate_and_the_integral_matches_direct_integration():
    snr = np.array([0.1, 1.0, 10.0, 300.0])
    assert fading.ergodic_rate_bps(snr, 1e8, 1.0) == pytest.approx(np.log2(1 + snr), rel=1e-6)
    # the same expectation integrated directly over the density of |h|² (Rice, K = 5)
    k = 5.0
    for s in snr:
        def pdf(x):
            y = 2 * (k + 1) * x
            return 2 * (k + 1) * 0.5 * math.exp(-(y + 2 * k) / 2) * special.i0(math.sqrt(2 * k * y))

        direct, _ = integrate.quad(lambda x: math.log2(1 + s * x) * pdf(x), 0, 40, limit=400, epsabs=0,
                                   epsrel=1e-11)
        assert float(fading.ergodic_rate_bps(s, k, 1.0)) == pytest.approx(direct, rel=1e-8)


@given(st.floats(1e-4, 0.999), st.floats(0.0, 100.0))
def test_the_quantile_inverts_the_cdf(p, k):
    x = fading.rician_power_quantile(p, k)
    assert float(fading.rician_power_cdf(x, k)) == pytest.approx(p, rel=1e-7, abs=1e-12)
    assert float(fading.rician_power_sf(x, k)) == pytest.approx(1 - p, rel=1e-6, abs=1e-12)


def test_rayleigh_s_quantile_and_the_orientation_numbers():
    """At K = 0 the fade of probability p is −ln(1 − p). The issue's orientation (K = 10 dB, SNR 10 dB: the ergodic
    rate about 3 % below the LoS rate, the 1 %-outage rate about 49 % below it, a −6.2 dB fade), checked, not
    trusted."""
    assert float(fading.rician_power_quantile(0.01, 0.0)) == pytest.approx(-math.log(0.99), rel=1e-12)
    los = math.log2(11)
    assert 1 - float(fading.ergodic_rate_bps(10.0, 10.0, 1.0)) / los == pytest.approx(0.03, abs=0.005)
    assert 1 - float(fading.outage_rate_bps(10.0, 10.0, 0.01, 1.0)) / los == pytest.approx(0.49, abs=0.01)
    assert 10 * math.log10(float(fading.rician_power_quantile(0.01, 10.0))) == pytest.approx(-6.2, abs=0.05)


def test_monte_carlo_is_within_its_stated_error_of_the_integral():
    rng = np.random.default_rng(7)
    h2 = fading.rician_power_samples(3.0, (200_000,), rng)
    assert h2.mean() == pytest.approx(1.0, abs=5 / math.sqrt(200_000) * h2.std())  # unit mean
    psi = np.array([0.5, 5.0, 50.0])
    mc = study.monte_carlo(psi, 3.0, 1.0, 20_000, (1, 2), (1.0,))
    exact = float(fading.ergodic_rate_bps(psi, 3.0, 1.0).sum())
    assert abs(mc["mc_mean_bps"] - exact) <= 4 * mc["mc_se_bps"]
    assert mc["mission_q1pct_low_bps"] <= mc["mission_q1pct_bps"] <= mc["mission_q1pct_high_bps"] < exact


def test_the_elevation_model_runs_from_its_horizon_to_its_zenith_value():
    k = fading.rician_k_factor(np.array([0.0, math.pi / 4, math.pi / 2]), 0.0, 15.0)
    assert 10 * np.log10(k) == pytest.approx([0.0, 7.5, 15.0])
    with pytest.raises(ValueError, match="elevation_rad"):
        fading.rician_k_factor(-0.1, 0.0, 15.0)
    with pytest.raises(ValueError, match="K must be"):
        fading.ergodic_rate_bps(1.0, -1.0, 1.0)
    with pytest.raises(ValueError, match="probability p"):
        fading.rician_power_quantile(1.0, 1.0)


@pytest.mark.parametrize("values, needle", [
    ({"k_zenith_db": 50.0}, "k_zenith_db = 50.0"),
    ({"k_horizon_db": float("nan")}, "k_horizon_db = nan"),
    ({"k_sweep_db": [10.0, 5.0]}, "k_sweep_db = [10.0, 5.0]"),
    ({"outage_percent": [0.0]}, "outage_percent = [0.0]"),
    ({"outage_percent": [100.0]}, "outage_percent = [100.0]"),
    ({"mc_draws": 10}, "mc_draws = 10"),
    ({"seed": -1}, "seed = -1"),
    ({"k": 1}, "unknown key(s) ['k']"),
])
def test_bad_settings_are_refused_in_one_line_naming_the_key(values, needle):
    with pytest.raises(ValueError, match="fading") as err:
        FadingSettings.from_mapping(values)
    assert needle in str(err.value) and "\n" not in str(err.value)


@pytest.fixture(scope="module")
def short_design():
    return record_of(run_ao(Scenario(duration_s=10.0), AOOptions()), "default", extras=False)


def test_a_design_s_rows_are_shares_of_its_los_rate(short_design):
    s = FadingSettings(k_sweep_db=(0.0, 30.0), mc_draws=400)
    row = study.design_rates(short_design, "default", s)
    assert row["los_sum_rate_bps"] == pytest.approx(short_design.summary["sum_rate_bps"], rel=1e-12)
    assert 0 < row["outage_1pct_share"] < row["outage_10pct_share"] < row["ergodic_share"] < 1
    snr = study.slot_snr(short_design)
    assert snr == pytest.approx(np.expm1(short_design.slots.rate_bps * math.log(2)
                                         / short_design.scenario.signal_bandwidth_hz))
    sweep = study.k_sweep(short_design, s)
    assert list(sweep.k_db) == [0.0, 30.0] and sweep.ergodic_share.is_monotonic_increasing
    assert (sweep.mc_z.abs() < 4).all()
    none = type(short_design)("x", short_design.scenario, {"status": "infeasible"}, short_design.slots.iloc[0:0],
                              short_design.history)
    assert study.design_rates(none, "t", s) == {"run_id": "x", "table": "t", "status": "infeasible"}


def test_the_page_gives_each_set_s_shares_and_its_monte_carlo_check(short_design, tmp_path):
    s = FadingSettings(k_sweep_db=(10.0,), mc_draws=400)
    rows, sweep = study.fading_tables({"default": short_design}, {"default": "default"}, "default", s)
    from reproisar.studies.channel.fade_margin_compute import fade_margin_table

    io.write_table(rows, tmp_path / "d.csv")
    io.write_table(sweep, tmp_path / "s.csv")
    io.write_table(fade_margin_table(short_design, short_design.scenario, AOOptions(), s), tmp_path / "m.csv")
    text = page_text("fading", {"designs": [tmp_path / "d.csv"], "sweep": [tmp_path / "s.csv"],
                                "margin": [tmp_path / "m.csv"]}, {"sets": ["one"]})
    assert "| 1 % |" in text and "verified" in text and "of the\n4 differences are beyond it" in text
    share = f"{100 * rows.ergodic_share.iloc[0]:.1f} %"
    assert f"keeps\n**{share}**" in text or f"keeps **{share}**" in text
    assert "| `default` |" in text and "400 Monte Carlo draws per K" in text


def test_the_fading_jobs_rerun_with_the_study_never_with_the_solver():
    for script, must in (("fading.py", {"core/fading.py", "studies/channel/fading_compute.py"}),
                         ("fading_figure.py", {"studies/channel/fading_figure.py"})):
        closure = {str(Path(p).relative_to(ROOT / "src" / "reproisar")) for p in script_files(SCRIPTS / script)}
        assert must <= closure and "solve/ao.py" not in closure, script
        # the rain study's code never reruns a fading job
        assert not {m for m in closure if m.startswith("studies/channel/rain")}, script


# ------------------------------------------------------------------------------------------- the fade margin
def test_a_fade_margin_divides_the_user_s_channel_gain_and_nothing_else():
    base, kept = Scenario(), Scenario(fade_margin_db=3.0)
    assert kept.comm_gain_constant / base.comm_gain_constant == pytest.approx(10 ** -0.3, rel=1e-12)
    assert kept.sar_link_constant == base.sar_link_constant  # the radar link (C4) does not see it
    with pytest.raises(Exception, match="fade_margin_db"):
        Scenario(fade_margin_db=-1.0)


def test_the_robust_design_is_verified_certified_and_delivers_its_objective_at_its_fade(short_design):
    from reproisar.studies.channel import fade_margin_compute as fm

    s = FadingSettings(outage_percent=(1.0,))
    table = fm.fade_margin_table(short_design, short_design.scenario, AOOptions(), s)
    row = table.iloc[0]
    assert list(table.columns) == list(fm.COLUMNS) and row.status == "converged" and bool(row.verified)
    k_min_db, margin = fm.margin_db(short_design.slots, 1.0, s)
    assert row.margin_db == margin and margin == pytest.approx(
        -10 * math.log10(float(fading.rician_power_quantile(0.01, 10 ** (k_min_db / 10)))))
    assert 0 <= row.certified_gap_rel < 0.01 and row.upper_bound_bps >= row.objective_bps
    # seen in the channel without the margin, every slot's fade no deeper than the margin gives at least the objective
    robust = record_of(run_ao(short_design.scenario.replace(fade_margin_db=margin), AOOptions()), "r", extras=False)
    assert fm.outage_sum_bps(robust, 10 ** (margin / 10), 1.0, s) >= robust.summary["sum_rate_bps"] * (1 - 1e-9)
    assert fm.los_sum_bps(robust, 1.0) == pytest.approx(robust.summary["sum_rate_bps"], rel=1e-9)
    assert row.resolution_rel >= max(row.certified_gap_rel, 1e-6)
    assert bool(row.price_resolved) == (abs(row.price_share) > row.resolution_rel)


def test_the_fade_margin_job_reruns_with_the_solver():
    closure = {str(Path(p).relative_to(ROOT / "src" / "reproisar")) for p in script_files(SCRIPTS / "fade_margin.py")}
    assert {"solve/ao.py", "studies/channel/fade_margin_compute.py", "core/fading.py"} <= closure


def test_the_fade_margin_job_records_every_solved_design_beside_the_nominal_one(short_design, tmp_path):
    """Every optimized trajectory goes to a recording: the job's fade-margin designs, beside the nominal design, the
    one of the deepest fade (the largest margin solved) on the slot timeline; the recording is read back."""
    from reproisar.output.recording import _entities, read_series
    from reproisar.studies.channel.fade_margin_job import make_fade_margin

    io.write_run(short_design, tmp_path / "run")
    cfg = {"ao": {}, "fading": {"outage_percent": [1.0, 10.0]}}
    table = make_fade_margin(cfg, tmp_path / "run", tmp_path / "m.csv", tmp_path / "m.rrd", tmp_path / "log.txt")
    solved = [f"margin_{p:g}pct" for p, s in zip(table.outage_percent, table.status) if s in ("converged",
                                                                                           "iteration_cap")]
    assert solved, table.status.tolist()
    found = _entities(tmp_path / "m.rrd")
    assert {"/designs/fade_margin/nominal", "/designs/fade_margin/best",
            *(f"/designs/fade_margin/{r}" for r in solved)} <= found
    assert len(read_series(tmp_path / "m.rrd")["/series/power_w"]) == short_design.scenario.n_slots
