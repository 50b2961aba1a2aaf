"""The scenario: every symbol of the paper, with its value, unit and provenance.

A :class:`Scenario` is immutable. The parameter table (symbol, unit, documented range, default and
:class:`Provenance` of each) is :data:`reproisar.core.parameters.PARAMETERS`.

Values are stored in the units their names end with (``_m``, ``_s``, ``_w``,
``_j``, ``_hz``, ``_k``, ``_rad``, ``_mps``, ``_db``/``_dbi``/``_dbm``); the
linear/SI forms used by the physics are exposed as properties
(``scenario.g_t``, ``scenario.noise_power_w``, ...).

Every bad value raises :class:`ScenarioError` naming the parameter, the value
and what was expected. Nothing is clamped.
"""

from __future__ import annotations

import dataclasses
import json
import math
import numbers
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import yaml

from . import physics as ph
from .constants import SPEED_OF_LIGHT_MPS
from .errors import ScenarioError

# the parameter table and the YAML reader are part of this module's interface
from .parameters import (  # noqa: F401
    PAPER_VALUES,
    PARAMETERS,
    SPECS,
    ParamSpec,
    Provenance,
    Range,
    _assumed,
)
from .yamlfile import _read_text, load_yaml  # noqa: F401


def parse_assignment(text: str) -> tuple[str, float]:
    """``"NAME=VALUE"`` → (NAME, float(VALUE)) for a scenario parameter, or :class:`ScenarioError`."""
    if "=" not in text:
        raise ScenarioError(f"expected NAME=VALUE with NAME a scenario parameter; got {text!r}")
    name, value = text.split("=", 1)
    if name not in SPECS:
        raise ScenarioError(f"unknown scenario parameter {name!r} in {text!r}; expected names from: {sorted(SPECS)}")
    try:
        return name, float(value)
    except ValueError:
        raise ScenarioError(f"{name}: {value!r} is not a number") from None


def _db_to_linear(db: float) -> float:
    return 10.0 ** (db / 10.0)


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _check_value(spec: ParamSpec, value: Any) -> float:
    if isinstance(value, str) and _looks_numeric(value):
        raise ScenarioError(
            f"parameter {spec.name!r} ({spec.symbol}) must be a real number in {spec.unit}, not the string "
            f"{value!r} (YAML 1.1 reads 1.5e7, without a dot, as text: write {float(value)!r})"
        )
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise ScenarioError(
            f"parameter {spec.name!r} ({spec.symbol}) must be a real number in {spec.unit}; "
            f"got {value!r} of type {type(value).__name__}"
        )
    v = float(value)
    if not math.isfinite(v) or not spec.valid.contains(v):
        raise ScenarioError(
            f"parameter {spec.name!r} ({spec.symbol}) = {value!r} {spec.unit} is outside its allowed range "
            f"{spec.valid.text()} {spec.unit} ({spec.valid.reason})"
        )
    return v


def _fields() -> list[tuple[str, type, Any]]:
    return [(p.name, float, field(default=p.default)) for p in PARAMETERS]


def _default_provenance() -> dict[str, Provenance]:
    return {p.name: p.provenance for p in PARAMETERS}


@dataclass(frozen=True)
class _ScenarioBase:
    provenance: Mapping[str, Provenance] = field(default_factory=_default_provenance, compare=False)


_ScenarioFields = dataclasses.make_dataclass("_ScenarioFields", _fields(), bases=(_ScenarioBase,), frozen=True)


class Scenario(_ScenarioFields):  # type: ignore[misc, valid-type]
    """Immutable, validated set of the paper's parameters (see :data:`PARAMETERS`).

    Build one with ``Scenario()`` (the documented defaults), ``Scenario(snr_min_db=5.0)``,
    :meth:`from_dict`, :meth:`from_yaml` or :meth:`replace`. Values passed to the
    constructor without an explicit provenance are marked ``assumed`` with the
    reason "set by the caller"; use :meth:`from_dict` with ``{value, provenance,
    source}`` entries to record your own reason.
    """

    def __init__(self, provenance: Mapping[str, Provenance] | None = None, **values: Any) -> None:
        unknown = sorted(set(values) - set(SPECS))
        if unknown:
            raise ScenarioError(
                f"unknown scenario parameter(s) {unknown}; expected names from: {sorted(SPECS)}"
            )
        prov = _default_provenance()
        for name in values:
            prov[name] = _assumed("set by the caller")
        if provenance:
            bad = sorted(set(provenance) - set(SPECS))
            if bad:
                raise ScenarioError(f"provenance given for unknown parameter(s) {bad}")
            for name, p in provenance.items():
                if not isinstance(p, Provenance):
                    raise ScenarioError(f"provenance of {name!r} must be a Provenance; got {p!r}")
                prov[name] = p
        checked = {name: _check_value(SPECS[name], v) for name, v in values.items()}
        super().__init__(provenance=prov, **checked)
        for name in SPECS:
            if name not in checked:
                _check_value(SPECS[name], getattr(self, name))
        self._check_cross()

    # -- validation across parameters -------------------------------------------------
    def _check_cross(self) -> None:
        if not self.z_min_m < self.z_max_m:
            raise ScenarioError(
                f"z_min_m must be < z_max_m; got z_min_m={self.z_min_m!r} and z_max_m={self.z_max_m!r}"
            )
        if not self.z_min_m <= self.uav_z0_m <= self.z_max_m:
            raise ScenarioError(
                f"uav_z0_m must lie in [z_min_m, z_max_m] = [{self.z_min_m}, {self.z_max_m}] m; "
                f"got {self.uav_z0_m!r}"
            )
        ratio = self.duration_s / self.slot_s
        n = round(ratio)
        if n < 1 or abs(ratio - n) > 1e-9 * max(1.0, ratio):
            raise ScenarioError(
                f"duration_s must be a positive integer multiple of slot_s; got duration_s="
                f"{self.duration_s!r}, slot_s={self.slot_s!r} (ratio {ratio!r})"
            )
        if self.haps_altitude_m <= self.z_max_m:
            raise ScenarioError(
                f"haps_altitude_m must exceed z_max_m = {self.z_max_m} m; got {self.haps_altitude_m!r}"
            )

    # -- construction helpers ----------------------------------------------------------
    def replace(self, **changes: Any) -> "Scenario":
        """A new scenario with ``changes`` applied (marked ``assumed: set by the caller``)."""
        values = self.values()
        prov = dict(self.provenance)
        for k in changes:
            if k in SPECS:
                prov[k] = _assumed("set by the caller")
        values.update(changes)
        return Scenario(provenance=prov, **values)

    def values(self) -> dict[str, float]:
        """Plain ``{name: value}`` of every parameter, in the units of the names."""
        return {name: getattr(self, name) for name in SPECS}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], origin: str = "user configuration") -> "Scenario":
        """Build from ``{name: value}`` or ``{name: {value, provenance, source}}`` entries.

        A plain value overrides the default and is marked ``assumed`` with the
        source ``"set in <origin>"``. The ``unit`` key, if present, must match.
        """
        if not isinstance(data, Mapping):
            raise ScenarioError(f"a scenario must be a mapping of parameter names; got {type(data).__name__}")
        values: dict[str, Any] = {}
        prov: dict[str, Provenance] = {}
        for name, entry in data.items():
            if name not in SPECS:
                raise ScenarioError(
                    f"unknown scenario parameter {name!r} in {origin}; expected names from: {sorted(SPECS)}"
                )
            if isinstance(entry, Mapping):
                extra = sorted(set(entry) - {"value", "unit", "provenance", "source", "symbol", "description"})
                if extra:
                    raise ScenarioError(f"unknown key(s) {extra} in the entry of {name!r} in {origin}")
                if "value" not in entry:
                    raise ScenarioError(f"entry of {name!r} in {origin} has no 'value'")
                unit = entry.get("unit", SPECS[name].unit)
                if unit != SPECS[name].unit:
                    raise ScenarioError(
                        f"parameter {name!r} is in {SPECS[name].unit!r}; {origin} gives unit {unit!r}"
                    )
                values[name] = entry["value"]
                if "provenance" in entry:
                    prov[name] = Provenance(entry["provenance"], entry.get("source", ""))
                else:
                    prov[name] = _assumed(f"set in {origin}")
            else:
                values[name] = entry
                prov[name] = _assumed(f"set in {origin}")
        return cls(provenance=prov, **values)

    def to_dict(self) -> dict[str, dict[str, Any]]:
        """``{name: {value, unit, symbol, provenance, source}}`` for every parameter."""
        return {
            name: {
                "value": getattr(self, name),
                "unit": spec.unit,
                "symbol": spec.symbol,
                "provenance": self.provenance[name].kind,
                "source": self.provenance[name].source,
            }
            for name, spec in SPECS.items()
        }

    def to_full_dict(self) -> dict[str, Any]:
        """:meth:`to_dict` plus the derived quantities (for ``scenario.json``)."""
        return {"parameters": self.to_dict(), "derived": self.derived()}

    @classmethod
    def from_yaml(cls, path: str | Path) -> "Scenario":
        path = Path(path)
        data = load_yaml(path)
        if data is None:
            data = {}
        if isinstance(data, Mapping) and set(data) == {"scenario"}:
            data = data["scenario"] or {}
        return cls.from_dict(data, origin=str(path))

    def to_yaml(self, path: str | Path | None = None) -> str:
        text = yaml.safe_dump(self.to_dict(), sort_keys=False, allow_unicode=True)
        if path is not None:
            Path(path).write_text(text)
        return text

    @classmethod
    def from_json(cls, path: str | Path) -> "Scenario":
        path = Path(path)
        try:
            data = json.loads(_read_text(path))
        except ValueError as exc:
            raise ScenarioError(f"{path}: not valid JSON ({exc})") from None
        if isinstance(data, Mapping) and "parameters" in data:
            data = data["parameters"]
        return cls.from_dict(data, origin=str(path))

    def to_json(self, path: str | Path | None = None) -> str:
        text = json.dumps(self.to_full_dict(), indent=2, ensure_ascii=False)
        if path is not None:
            Path(path).write_text(text)
        return text

    # -- linear / SI forms -------------------------------------------------------------
    @property
    def n_slots(self) -> int:
        """N = T / δ."""
        return int(round(self.duration_s / self.slot_s))

    @property
    def g_t(self) -> float:
        return _db_to_linear(self.g_t_dbi)

    @property
    def g_r(self) -> float:
        return _db_to_linear(self.g_r_dbi)

    @property
    def g_r_c(self) -> float:
        return _db_to_linear(self.user_rx_gain_dbi)

    @property
    def system_loss(self) -> float:
        return _db_to_linear(self.system_loss_db)

    @property
    def noise_figure(self) -> float:
        return _db_to_linear(self.noise_figure_db)

    @property
    def snr_min(self) -> float:
        return _db_to_linear(self.snr_min_db)

    @property
    def rho0(self) -> float:
        return _db_to_linear(self.rho0_db)

    @property
    def noise_power_w(self) -> float:
        return _db_to_linear(self.noise_power_dbm) * 1e-3

    @property
    def sar_noise_power_w(self) -> float:
        """K T_b F_n B_r L_s [W], the noise-and-loss term of eq (9)."""
        return ph.sar_noise_power(self.receiver_temperature_k, self.noise_figure, self.receiver_bandwidth_hz,
                                  self.system_loss)

    @property
    def sar_link_constant(self) -> float:
        """G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s) [m⁴/W]: SNR = P·this / (d_p² d_q²) (eq 9)."""
        return ph.sar_link_constant(self.g_t, self.g_r, self.wavelength_m, self.rcs_m2, self.processing_gain,
                                    self.receiver_temperature_k, self.noise_figure, self.receiver_bandwidth_hz,
                                    self.system_loss)

    @property
    def zeta(self) -> float:
        """ζ = sar_link_constant / SNR_min [m⁴/W] (text after eq 22)."""
        return self.sar_link_constant / self.snr_min

    @property
    def comm_gain_constant(self) -> float:
        """G_t G_r^c ρ0 10^(−(L_atm + L_add)/10) / σ̃0² [m²/W]: a_n = this / ‖p_n − q_c^n‖² (Prop. 1, with the
        Remark's generalized channel of Sec. II)."""
        return ph.user_snr(1.0, ph.channel_gain(1.0, self.rho0, self.extra_loss_db), self.g_t, self.g_r_c,
                           self.noise_power_w)

    @property
    def range_cos_beta_min(self) -> float:
        """κ = c / (B d_min^r) − sin α: C5 reads cos β_n ≥ κ (vacuous when κ ≤ 0)."""
        return SPEED_OF_LIGHT_MPS / (self.signal_bandwidth_hz * self.range_resolution_min_m) - math.sin(
            self.observation_angle_rad
        )

    @property
    def min_speed_for_azimuth_per_m(self) -> float:
        """λ / (d_min^a T_w cos α) [1/s]: C6 reads V_n ≥ this · z_n."""
        return self.wavelength_m / (
            self.azimuth_resolution_min_m * self.cpi_s * math.cos(self.observation_angle_rad)
        )

    def derived(self) -> dict[str, dict[str, Any]]:
        """Quantities derived from the parameters, with formula and unit."""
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
                                        "formula": "G_t G_r^c ρ0 10^(−(L_atm+L_add)/10) / σ̃0²"},
            "range_cos_beta_min": {"value": self.range_cos_beta_min, "unit": "1", "symbol": "κ",
                                   "formula": "c / (B d_min^r) − sin α  (C5: cos β_n ≥ κ)"},
            "azimuth_min_speed_per_altitude_1ps": {"value": self.min_speed_for_azimuth_per_m, "unit": "1/s",
                                                   "symbol": "λ/(d_min^a T_w cos α)",
                                                   "formula": "C6: V_n ≥ this · z_n"},
            "hover_power_w": {"value": self.p0_w + self.p1_w, "unit": "W", "symbol": "P_0 + P_1",
                              "formula": "eq (4) at V = 0"},
        }

    # -- display -----------------------------------------------------------------------
    def table(self) -> str:
        """The parameter table with provenance, as fixed-width text."""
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

    def __repr__(self) -> str:  # compact: only values that differ from the defaults
        diff = {k: v for k, v in self.values().items() if v != SPECS[k].default}
        return f"Scenario({', '.join(f'{k}={v!r}' for k, v in diff.items())})"
