"""The rain study (reproisar.studies.channel.rain_compute, snakemake -c2 channel): its settings' bad input, the
mission arithmetic on
series whose answer is known in closed form, and (slow, with the optional extra itu) the P.1853 series against
P.618's exceedance curve and the study on a solved design."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from reproisar.core.physics import achievable_rate
from reproisar.core.scenario import Scenario
from reproisar.studies.channel import rain_compute as RAIN
from reproisar.studies.channel.rain_settings import DEFAULT_SITES, RainSettings, rain_settings
from reproisar.study.record import RunRecord

SITE = DEFAULT_SITES[1]


@pytest.mark.parametrize("bad,match", [
    ({"days": 0.5}, r"rain.days = 0.5: must be a length in \[1, 3660\] days"),
    ({"sites": {"Atlantis": None}}, r"rain.sites.Atlantis: unknown site"),
    ({"sites": {"X": {"latitude_deg": 0, "longitude_deg": 400, "climate": "a"}}}, r"longitude_deg = 400"),
    ({"exceedance_percent": [0.01, 100.0]}, r"exceedance_percent = \[0.01, 100.0\]: must be increasing"),
    ({"exceedance_percent": [1.0, 0.1]}, r"must be increasing probabilities"),
    ({"required_snr_db": [float("nan")]}, r"required_snr_db"),
    ({"sample_s": 0.0}, r"sample_s = 0.0"),
    ({"seed": -1}, r"seed = -1"),
    ({"oops": 1}, r"unknown key\(s\) \['oops'\]"),
])
def test_bad_rain_settings_are_one_line_errors_naming_key_value_and_range(bad, match):
    with pytest.raises(ValueError, match=match) as e:
        RainSettings.from_mapping(bad)
    assert "\n" not in str(e.value)


def test_a_known_site_by_its_name_alone_and_the_config_defaults():
    s = RainSettings.from_mapping({"sites": {"Munich": None, "Quito": {"latitude_deg": -0.18, "longitude_deg": -78.47,
                                                                       "climate": "equatorial highland"}}})
    assert s.sites[0] == SITE and s.site("Quito").climate == "equatorial highland"
    assert rain_settings({}) == RainSettings()
    with pytest.raises(ValueError, match="no site named 'Oslo'"):
        s.site("Oslo")
    with pytest.raises(ValueError, match="must be longer than the mission"):
        RainSettings(days=1.0, sample_s=1.0).check_mission(86400.0)


def _record(n_slots: int = 8, slot_s: float = 0.5, extra_loss_db: float = 0.0) -> RunRecord:
    """A solved design of ``n_slots`` slots with known rates (SNR 1, 2, 4, ...) on the documented scenario."""
    scn = Scenario(duration_s=n_slots * slot_s, slot_s=slot_s, extra_loss_db=extra_loss_db)
    psi = 2.0 ** np.arange(n_slots)
    b = scn.signal_bandwidth_hz
    slots = pd.DataFrame({"slot": np.arange(1, n_slots + 1), "t_s": slot_s * np.arange(1, n_slots + 1),
                          "rate_bps": achievable_rate(psi, b)})
    return RunRecord("default", scn, {"status": "optimal", "run_id": "default"}, slots, pd.DataFrame())


def test_a_dry_series_delivers_the_clear_sky_rate_in_every_mission():
    rec = _record()
    st = RainSettings(days=1.0, sample_s=1.0, required_snr_db=(0.0, 3.0))
    row = RAIN.design_rain(rec, "t", SITE, np.zeros(st.samples()), st)
    g = 10 ** (-RAIN.clear_sky_loss_db(rec.scenario) / 10)
    psi = 2.0 ** np.arange(8)
    clear = float(achievable_rate(psi * g, rec.scenario.signal_bandwidth_hz).sum())
    assert row["clear_sum_rate_bps"] == pytest.approx(clear, rel=1e-12)
    assert row["mean_sum_rate_bps"] == row["q1pct_sum_rate_bps"] == pytest.approx(clear, rel=1e-12)
    assert row["rainy_mission_share"] == 0.0 and row["missions"] == 86400 // 4
    assert row[RAIN.outage_column(3.0)] == pytest.approx(np.mean(psi * g < 10 ** 0.3))
    assert row[RAIN.outage_column(0.0, "design_share")] == pytest.approx(np.mean(psi < 1.0))


def test_rain_in_a_known_share_of_missions_gives_the_closed_form_mean_and_quantile():
    """A constant 6 dB in the first 2 % of the series' missions: the mean is the weighted sum of the two mission
    rates, the 1 % quantile the rainy rate (2 % > 1 %), the worst the rainy rate."""
    rec = _record()
    st = RainSettings(days=1.0, sample_s=1.0)
    series = np.zeros(st.samples())
    m = st.samples() // 4  # 4 s missions of 1 s samples
    wet = int(0.02 * m)
    series[: wet * 4] = 6.0
    row = RAIN.design_rain(rec, "t", SITE, series, st)
    g = 10 ** (-RAIN.clear_sky_loss_db(rec.scenario) / 10)
    psi, b = 2.0 ** np.arange(8), rec.scenario.signal_bandwidth_hz
    clear, rainy = (float(achievable_rate(psi * g * 10 ** (-a / 10), b).sum()) for a in (0.0, 6.0))
    assert row["rainy_mission_share"] == pytest.approx(wet / m)
    assert row["mean_sum_rate_bps"] == pytest.approx(((m - wet) * clear + wet * rainy) / m, rel=1e-12)
    assert row["q1pct_sum_rate_bps"] == pytest.approx(rainy, rel=1e-12)
    assert row["worst_share"] == pytest.approx(rainy / row["design_sum_rate_bps"], rel=1e-12)
    # the design's own assumed loss is given back: a design that assumed 6 dB delivers its rate in that rain
    rec6 = _record(extra_loss_db=6.0 + RAIN.clear_sky_loss_db(_record().scenario))
    row6 = RAIN.design_rain(rec6, "t", SITE, series, st)
    assert row6["q1pct_share"] == pytest.approx(1.0, rel=1e-9)


def test_a_slot_reads_the_sample_at_its_mid_time():
    """Rain only in the second sample of each mission: with 0.5 s slots, slots 3 and 4 (mid-times 1.25, 1.75 s)
    see it, the others not."""
    rec = _record()
    st = RainSettings(days=1.0, sample_s=1.0, required_snr_db=(40.0,))
    series = np.zeros(st.samples())
    series[1::4] = 30.0
    row = RAIN.design_rain(rec, "t", SITE, series, st)
    g = 10 ** (-RAIN.clear_sky_loss_db(rec.scenario) / 10)
    psi, b = 2.0 ** np.arange(8), rec.scenario.signal_bandwidth_hz
    att = np.ones(8)
    att[2:4] = 10 ** -3.0
    assert row["mean_sum_rate_bps"] == pytest.approx(float(achievable_rate(psi * g * att, b).sum()), rel=1e-12)


def test_a_design_without_a_solution_keeps_its_status_and_no_rate():
    rec = _record()
    bad = RunRecord("default", rec.scenario, {"status": "infeasible"}, rec.slots.iloc[0:0], pd.DataFrame())
    row = RAIN.design_rain(bad, "t", SITE, np.zeros(86400), RainSettings(days=1.0))
    assert row["status"] == "infeasible" and "mean_share" not in row


# ------------------------------------------------------------------------------------------- with ITU-Rpy
def _itur():
    try:
        import itur  # noqa: F401
    except ImportError as exc:
        pytest.fail(f"ITU-Rpy is missing ({exc}): install the optional extra, pip install -e '.[itu]'")


#: how far below p the series' share of time above P.618's A(p) may fall [1]: a factor of 2 (a year holds a few rain
#: events at 0.01 %) at the mid-latitude sites, where P.1853-1's dynamics were validated; at the tropical site a
#: factor of 3. Measured there before this bound was set: over one year 2.4 times below p at p = 0.1 %, over three
#: years (three seeds) 1.5 to 1.8 times: a bias, not sampling, as published for P.1853-1 (its synthesizer does not
#: reproduce the CDF it is given, Lacoste et al., "A rain attenuation time-series synthesizer based on a Dirac and
#: lognormal distribution"): the study's tropical rain is milder than P.618's by that much (CHANNEL.md shows both)
FACTOR = {"arid": 2.0, "temperate": 2.0, "tropical": 3.0}


@pytest.mark.slow
@pytest.mark.parametrize("site", DEFAULT_SITES, ids=lambda s: s.name)
def test_the_p1853_series_reproduces_p618_within_a_year_s_sampling_error(site):
    """P.1853-1 synthesizes a series with P.618's statistics: over a year, the share of time above P.618's A(p) is
    within FACTOR of p wherever p is below half the site's probability of rain (above it P.618 extrapolates a curve
    the series cannot reach), never above 2 p, and the series is the same on every call (seeded)."""
    _itur()
    st = RainSettings(days=365.0)
    scn = Scenario()
    f, el = RAIN.frequency_ghz(scn), scn.budget_elevation_rad
    series = RAIN.synthesize_db(st, site, f, el)
    assert np.array_equal(series[:1000], RAIN.synthesize_db(RainSettings(days=365.0), site, f, el)[:1000])
    rain_pct = RAIN.site_climate(site)["rain_probability_percent"]
    ps = [p for p in (0.01, 0.03, 0.1, 0.3, 1.0) if p < rain_pct / 2]
    assert ps, site
    for p, a in zip(ps, RAIN.exceedance_db(site, f, el, ps)):
        share = float(np.mean(series > a)) * 100.0
        assert p / FACTOR[site.climate] <= share <= 2 * p, (site.name, p, a, share)


@pytest.mark.slow
def test_the_rain_study_of_a_solved_design_and_its_page(tmp_path):
    """The study on one solved default run (the documented scenario), a short series: every site a row, the page
    rendered from the tables."""
    _itur()
    from reproisar.output.markdown import render
    from reproisar.solve.ao import run_ao
    from reproisar.studies.channel.channel_page import channel_context
    from reproisar.study.run_extras import record_of

    rec = record_of(run_ao(Scenario()), "default", extras=False)
    st = RainSettings(days=20.0)
    rows, sites, cdf = RAIN.rain_tables({"default": rec}, {"default": "default"}, "default", st)
    assert list(rows.site) == [s.name for s in st.sites] and rows.mean_share.notna().all()
    assert (rows.worst_share <= rows.q1pct_share + 1e-12).all() and (rows.q1pct_share <= rows.clear_share + 1e-12).all()
    assert (rows.mean_share <= rows.clear_share + 1e-12).all()  # rain only lowers a mission's rate
    assert set(sites.site) == {s.name for s in st.sites} and len(cdf)
    from reproisar.solve.options import AOOptions
    from reproisar.studies.channel import rain_margin_compute as RM

    margin = RM.rain_margin_table(rec, AOOptions(), RainSettings(days=20.0, sites=(DEFAULT_SITES[2],)),
                                    percents=(0.01,))
    m = margin.iloc[0]
    assert m.margin_db == pytest.approx(RM.rain_margin_db(rec.scenario, m.rain_db)) and m.margin_db > 0
    assert bool(m.verified) and m.certified_gap_rel >= -1e-9 and m.resolution_rel >= m.certified_gap_rel
    text = render("channel.md.j2", **channel_context({"link_budget": rows}, {"link_budget": sites}, st,
                                                     {"link_budget": margin}))
    assert "## `link_budget`" in text and "Munich" in text and "What a margin costs" in text
    assert math.isfinite(float(rows.rain_mean_share.min()))
    Path(tmp_path / "CHANNEL.md").write_text(text)


def test_the_rain_margin_job_records_every_solved_design_beside_the_nominal_one(tmp_path):
    """Every optimized trajectory goes to a recording: the rain-margin job's designs (one site here, both of its
    exceedances), beside the nominal design, read back."""
    from reproisar.output import io
    from reproisar.output.recording import _entities
    from reproisar.solve.ao import run_ao
    from reproisar.studies.channel.rain_margin_job import make_rain_margin
    from reproisar.study.run_extras import record_of

    io.write_run(record_of(run_ao(Scenario(duration_s=10.0)), "default", extras=False), tmp_path / "run")
    cfg = {"ao": {}, "rain": {"days": 20.0, "sites": {"Singapore": {"latitude_deg": 1.35, "longitude_deg": 103.82,
                                                                    "climate": "tropical"}}}}
    table = make_rain_margin(cfg, tmp_path / "run", tmp_path / "m.csv", tmp_path / "m.rrd", tmp_path / "log.txt")
    solved = [f"rain_margin_Singapore_{p:g}" for p, s, m in zip(table.margin_percent, table.status, table.margin_db)
              if s in ("converged", "iteration_cap") and m > 0]
    assert solved, table[["margin_percent", "status", "margin_db"]]
    assert {"/designs/rain_margin/nominal", "/designs/rain_margin/best",
            *(f"/designs/rain_margin/{r}" for r in solved)} <= _entities(tmp_path / "m.rrd")


def test_the_rain_tables_figure_and_page_rerun_no_solve_and_its_margin_job_does():
    """The rain study's tables, figure and page read runs and ITU-Rpy's numbers: an AO edit reruns none of them; its
    margin's job solves (it is the one that may)."""
    from reproisar.jobs.files import script_files

    pkg = Path(__file__).resolve().parents[1] / "src" / "reproisar"

    def closure(script):
        return {str(Path(p).relative_to(pkg)) for p in script_files(pkg / "studies" / "channel" / "scripts" / script)}

    for script in ("rain.py", "channel_report.py", "channel_figure.py"):
        assert not {m for m in closure(script) if m.startswith("solve/")}, script
    margin = "studies/channel/rain_margin_compute.py"
    assert "solve/ao.py" in closure("rain_margin.py") and margin in closure("rain_margin.py")
    assert margin not in closure("rain.py")
