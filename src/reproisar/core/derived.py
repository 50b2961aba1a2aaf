"""What a scenario derives, for display and for ``scenario.json``: the derived quantities with their formulas and
the parameter table (apart from :mod:`reproisar.core.scenario`, which holds the values and their checks)."""

from __future__ import annotations

from typing import Any

from . import atmosphere as atm
from .docstrings import fill
from .parameters import SPECS


@fill()
def quantities(self) -> dict[str, dict[str, Any]]:
    """Quantities derived from the scenario ``self``, with formula and unit.

    %(scenario_self)s

    Returns
    -------
    dict of str to dict
        Name -> value, unit, symbol and formula of each derived quantity [the quantity's unit].
    """
    return {
        "n_slots": {"value": self.n_slots, "unit": "1", "symbol": "N", "formula": "T / δ"},
        "sar_noise_power_w": {"value": self.sar_noise_power_w, "unit": "W", "symbol": "K T_b F_n B_r L_s",
                              "formula": "Boltzmann · T_b · F_n · B_r · L_s"},
        "sar_link_constant_m4pw": {"value": self.sar_link_constant, "unit": "m^4/W", "symbol": "ζ·SNR_min",
                                   "formula": "G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s)"},
        "zeta_m4pw": {"value": self.zeta, "unit": "m^4/W", "symbol": "ζ",
                      "formula": "G_t G_r λ³ σ0 A_p / ((4π)³ SNR_min K T_b F_n B_r L_s)"},
        "comm_gain_constant_m2pw": {"value": self.comm_gain_constant, "unit": "m^2/W",
                                    "symbol": "G_t G_r^c ρ0 / σ̃0²",
                                    "formula": "G_t G_r^c ρ0 10^(−(L_atm+L_add+M_f)/10) / σ̃0²"},
        "range_cos_beta_min": {"value": self.range_cos_beta_min, "unit": "1", "symbol": "κ",
                               "formula": "c / (B d_min^r) − sin α  (C5: cos β_n ≥ κ)"},
        "azimuth_min_speed_per_altitude_1ps": {"value": self.min_speed_for_azimuth_per_m, "unit": "1/s",
                                               "symbol": "λ/(d_min^a T_w cos α)",
                                               "formula": "C6: V_n ≥ this · z_n"},
        "hover_power_w": {"value": self.p0_w + self.p1_w, "unit": "W", "symbol": "P_0 + P_1",
                          "formula": "eq (4) at V = 0"},
        "free_space_rho0_db": {"value": self.free_space_rho0_db, "unit": "dB", "symbol": "(λ/4π)²",
                               "formula": "free-space gain at 1 m (l. 383–385)"},
        "thermal_noise_dbm": {"value": self.thermal_noise_dbm, "unit": "dBm", "symbol": "k T0 B",
                              "formula": "Boltzmann · 290 K · B (the floor of σ̃0²)"},
        "beam_footprint_radius_m": {"value": self.beam_footprint_radius_m, "unit": "m", "symbol": "R_fp",
                                    "formula": "H tan(θ_3dB / 2), θ_3dB² = 41253 deg² / G_t"},
        "attenuation_budget_db": {"value": self.attenuation_budget_db, "unit": "dB", "symbol": "L_max",
                                  "formula": "P.618 rain at 0.01 % + gases/clouds + L_add (polarization, "
                                             "pointing, implementation), at the elevation atan(H/r) of the user at the "
                                             "beam centre, the orbit's centre"},
        **{f"budget_{k}_db": {"value": v, "unit": "dB", "symbol": "L_max part",
                              "formula": "the P.838 full-path worst case, beside the budget (not in it)"
                              if k.startswith("worst") else "a part of the attenuation budget"}
           for k, v in atm.attenuation_budget_parts_db(self.wavelength_m, self.budget_elevation_rad,
                                                       self.haps_altitude_m).items() if k != "total"},
    }


@fill()
def table(self) -> str:
    """The parameter table of the scenario ``self`` with provenance, as fixed-width text.

    %(scenario_self)s

    Returns
    -------
    str
        One line per parameter with its value [its unit], provenance and source.
    """
    rows = [("parameter", "symbol", "value", "unit", "provenance", "source / reason / formula")]
    for name, spec in SPECS.items():
        p = self.provenance[name]
        rows.append((name, spec.symbol, f"{getattr(self, name):.6g}", spec.unit, p.kind, p.source))
    for name, d in self.derived().items():
        rows.append((name, d["symbol"], f"{d['value']:.6g}", d["unit"], "derived", d["formula"]))
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    lines = []
    for i, r in enumerate(rows):
        lines.append("  ".join(c.ljust(w) for c, w in zip(r[:5], widths)) + "  " + r[5])
        if i == 0:
            lines.append("  ".join("-" * w for w in widths) + "  " + "-" * 24)
    return "\n".join(lines)
