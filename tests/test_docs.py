"""No result number is typed by hand: the prose that people read takes every result from the pipeline's files.

A *result number* here is a number followed by a unit results are quoted in (%, bit/s, Mbit/s, kbit/s, a
'×' factor, dB) or a count of claims ("14 of 19 claims"). The README and docs/ (benchmarks aside: each of
their numbers is a benchmark script's output with machine and date) must hold none outside code; the
report code and the templates that write REPRODUCTION.md and BEYOND.md may hold none in their literal text,
only in values they format from the tables. Parameter values live in the parameter table, not here.
docs/library.md's layer table lists every module of the package, and no other.
"""

import ast
import math
import re
from pathlib import Path

import pytest

from reproisar.core import atmosphere as atm
from reproisar.core import physics as ph
from reproisar.core.derived import quantities
from reproisar.core.scenario import Scenario

ROOT = Path(__file__).resolve().parents[1]
RESULT = re.compile(r"(?<![\w.^/-])[−-]?\d+(?:[.,·]\d+)?(?:\s?(?:%|Mbit/s|kbit/s|bit/s|×|dB\b)|\s+of\s+\d+\s+"
                    r"(?:claims|discriminating|structural))")
PROSE = [ROOT / "README.md", ROOT / "CONTRIBUTING.md",
         *sorted(p for p in (ROOT / "docs").glob("*.md") if p.name != "benchmarks.md")]
REPORT_CODE = sorted((ROOT / "src/reproisar/output/pages").glob("*.py")) + \
    sorted((ROOT / "src/reproisar/studies").glob("*/page.py")) + \
    [ROOT / "src/reproisar/output/maps_report.py"] + \
    [ROOT / "src/reproisar/study/kinds.py"]
#: definitions that look like results: the −3 dB (half-power) width of a PSF, an n × n grid
DEFINITIONS = re.compile(r"[−-]3 dB (?:width|range|azimuth|\[m\])|, [−-]3 dB|\b(\d+) × \1\b")
TEMPLATES = sorted((ROOT / "src/reproisar/output/templates").glob("*.j2")) + \
    sorted((ROOT / "src/reproisar/studies").glob("*/*.j2"))


def prose_lines(text: str):
    """Lines outside fenced code, with inline code removed."""
    fenced = False
    for i, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if not fenced:
            yield i, re.sub(r"`[^`]*`", "", line)


def literal_strings(path: Path):
    """The literal text of every string in a module: plain strings and the constant parts of f-strings."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            yield node.lineno, node.value


def test_the_detector_finds_what_it_should():
    for s in ("by about 0.1 %", "737.19 vs 736.42 Mbit/s", "a 62× larger gain", "14 of 19 claims", "≈ 37 dB SNR"):
        assert RESULT.search(s), s
    for s in ("Fig. 9(a)", "C9", "eq (25)", "N^1.3", "l. 1221", "log2(1 + r²/H²)", "T = T/δ"):
        assert not RESULT.search(s), s


def test_no_result_number_is_typed_into_the_prose():
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in PROSE for i, line in prose_lines(p.read_text())
           for m in RESULT.finditer(line)]
    assert not bad, "numbers without a source (take them from REPRODUCTION.md or a generated file):\n" + "\n".join(bad)


def test_no_result_number_is_typed_into_the_report_code():
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in REPORT_CODE for i, s in literal_strings(p)
           for m in RESULT.finditer(DEFINITIONS.sub("", s))]
    assert not bad, "literal result numbers in report code (format them from the tables):\n" + "\n".join(bad)


def test_no_result_number_is_typed_into_a_template():
    assert TEMPLATES, "no report template found"
    bad = [f"{p.relative_to(ROOT)}:{i}: {m.group(0)!r}" for p in TEMPLATES for i, line in prose_lines(p.read_text())
           for m in RESULT.finditer(DEFINITIONS.sub("", re.sub(r"{{[^}]*}}|{%[^%]*%}", "", line)))]
    assert not bad, "literal result numbers in a template (fill them from the tables):\n" + "\n".join(bad)


def test_the_layer_table_lists_every_module_of_the_package():
    """docs/library.md's table: per package, exactly the modules (and subpackages) under src/reproisar/."""
    table = {}
    for line in (ROOT / "docs" / "library.md").read_text().splitlines():
        m = re.match(r"\| `(\w+)` \| (.*?) \|", line)
        if m and m.group(1) in ("core", "solve", "study", "output", "jobs", "studies"):
            table[m.group(1)] = set(re.findall(r"`(\w+)`", m.group(2)))
    assert sorted(table) == ["core", "jobs", "output", "solve", "studies", "study"]
    for pkg, listed in table.items():
        d = ROOT / "src" / "reproisar" / pkg
        there = {p.stem for p in d.glob("*.py") if p.stem != "__init__"} | \
            {p.name for p in d.iterdir() if (p / "__init__.py").is_file()}  # the studies: each study's folder
        assert listed == there, f"{pkg}: missing {sorted(there - listed)}, gone {sorted(listed - there)}"


def test_the_generated_reports_say_who_wrote_them():
    for name in ("REPRODUCTION.md", "BEYOND.md"):
        head = (ROOT / name).read_text(encoding="utf-8")[:600]
        assert "Written by" in head and "snakemake -c2" in head, name


#: each derived quantity's printed formula (core.derived.quantities, printed in report/parameters.md), with the
#: value the formula gives as it reads, computed here from the scenario's own parameters independently of the code
def _printed_formulas(s):
    k_b = 1.380649e-23
    geo = (s.g_t * s.g_r * s.wavelength_m ** 3 * s.rcs_m2 * s.processing_gain
           / ((4 * math.pi) ** 3 * k_b * s.receiver_temperature_k * s.noise_figure * s.receiver_bandwidth_hz
              * s.system_loss))
    theta_3db = math.radians(math.sqrt(41253.0 / s.g_t))  # θ_3dB² = 41253 deg² / G_t
    user = math.atan2(s.haps_altitude_m, s.haps_radius_m)
    return {
        "n_slots": ("T / δ", s.duration_s / s.slot_s),
        "sar_noise_power_w": ("Boltzmann · T_b · F_n · B_r · L_s", k_b * s.receiver_temperature_k * s.noise_figure
                              * s.receiver_bandwidth_hz * s.system_loss),
        "sar_link_constant_m4pw": ("G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s)", geo),
        "zeta_m4pw": ("G_t G_r λ³ σ0 A_p / ((4π)³ SNR_min K T_b F_n B_r L_s)", geo / s.snr_min),
        "comm_gain_constant_m2pw": ("G_t G_r^c ρ0 10^(−(L_atm+L_add+M_f)/10) / σ̃0²", s.g_t * s.g_r_c * s.rho0
                                    * 10 ** (-(s.extra_loss_db + s.fade_margin_db) / 10) / s.noise_power_w),
        "range_cos_beta_min": ("c / (B d_min^r) − sin α  (C5: cos β_n ≥ κ)",
                               299_792_458.0 / (s.signal_bandwidth_hz * s.range_resolution_min_m)
                               - math.sin(s.observation_angle_rad)),
        "azimuth_min_speed_per_altitude_1ps": ("C6: V_n ≥ this · z_n", s.wavelength_m / (
            s.azimuth_resolution_min_m * s.cpi_s * math.cos(s.observation_angle_rad))),
        "hover_power_w": ("eq (4) at V = 0", float(ph.propulsion_power(
            0.0, s.p0_w, s.p1_w, s.u_tip_mps, s.v0_mps, s.fuselage_drag_ratio, s.air_density_kgpm3, s.rotor_solidity,
            s.rotor_disc_area_m2))),
        "free_space_rho0_db": ("free-space gain at 1 m (l. 383–385)", 20 * math.log10(s.wavelength_m / (4 * math.pi))),
        "thermal_noise_dbm": ("Boltzmann · 290 K · B (the floor of σ̃0²)",
                              10 * math.log10(k_b * 290.0 * s.comm_bandwidth_hz * 1e3)),
        "beam_footprint_radius_m": ("H tan(θ_3dB / 2), θ_3dB² = 41253 deg² / G_t",
                                    s.haps_altitude_m * math.tan(theta_3db / 2)),
        "attenuation_budget_db": ("P.618 rain at 0.01 % + gases/clouds + L_add (polarization, pointing, "
                                  "implementation), at the elevation atan(H/r) of the user at the beam centre, the "
                                  "orbit's centre",
                                  float(atm.attenuation_budget_db(s.wavelength_m, user, s.haps_altitude_m))),
    }


@pytest.mark.parametrize("overrides", [{}, {"haps_radius_m": 5000.0, "haps_altitude_m": 18000.0},
                                        {"fade_margin_db": 3.0, "extra_loss_db": 5.0, "snr_min_db": 20.0,
                                         "wavelength_m": 0.0857}])
def test_every_printed_formula_of_a_derived_quantity_is_what_the_code_computes(overrides):
    """The formula beside each derived quantity in report/parameters.md, computed from the parameters as it
    reads, equals the value printed beside it (the budget's elevation, the fade margin in the user's gain: a
    formula that drifts from the code fails here). Every quantity with a formula is checked, the budget's parts
    aside (each a term of its sum, checked by tests/test_atmosphere.py)."""
    s = Scenario(**overrides)
    got = {k: d for k, d in quantities(s).items() if not k.startswith("budget_")}
    assert set(got) == set(_printed_formulas(s)), "a derived quantity without its printed formula checked here"
    for name, (text, value) in _printed_formulas(s).items():
        assert got[name]["formula"] == text, f"{name}: the printed formula changed; check it here too"
        assert got[name]["value"] == pytest.approx(value, rel=1e-9), name
