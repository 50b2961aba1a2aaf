"""The scenario: every symbol of the paper, with its value, unit and provenance.

A :class:`Scenario` is immutable. The parameter table (symbol, unit, documented range, default and
:class:`Provenance` of each) is :data:`reproisar.core.parameters.PARAMETERS`.

Values are stored in the units their names end with (``_m``, ``_s``, ``_w``, ``_j``, ``_hz``, ``_k``, ``_rad``,
``_mps``, ``_db``/``_dbi``/``_dbm``); the linear/SI forms of the physics are properties (``scenario.g_t``, ...).
Every bad value raises :class:`ScenarioError` naming the parameter, the value and what was expected.

Physics ties some parameters to others, so they are derived, not set (:data:`DERIVED`): the gain at 1 m is
free space at the carrier, (λ/4π)²; the user's noise is k T0 B F_u; the communication bandwidth is the one
B of the paper; the communication-only user stands at the HAPs beam centre. Any loss beyond free space goes
in ``extra_loss_db``, at most the attenuation budget of :mod:`reproisar.core.atmosphere`. Setting a derived
parameter, or an extra loss beyond the budget, is refused unless ``allow_unphysical=True`` — an explicit,
recorded override for studies of what the model can do outside physics (the demonstrations of
:mod:`reproisar.study.demonstrations`); no scenario set of the pipeline uses it.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
import yaml

from . import atmosphere as atm
from . import coverage
from . import physics as ph
from .constants import SPEED_OF_LIGHT_MPS
from .errors import ScenarioError, short_repr
from .parameters import (
    DERIVED,
    PARAMETERS,
    SPECS,
    Provenance,
    _assumed,
    _check_value,
    _db_to_linear,
    _derive,
)
from .yamlfile import _read_text, load_yaml


def parse_assignment(text: str) -> tuple[str, float]:
    """``"NAME=VALUE"`` → (NAME, float(VALUE)) for a scenario parameter, or :class:`ScenarioError`.

    Parameters
    ----------
    text : str
        ``NAME=VALUE``, VALUE in the parameter's unit [its unit].

    Returns
    -------
    tuple of str and float
        (NAME, VALUE) [the parameter's unit].
    """
    if "=" not in text:
        raise ScenarioError(f"expected NAME=VALUE with NAME a scenario parameter; got {text!r}")
    name, value = text.split("=", 1)
    if name not in SPECS:
        raise ScenarioError(f"unknown scenario parameter {name!r} in {text!r}; expected names from: {sorted(SPECS)}")
    try:
        return name, float(value)
    except ValueError:
        raise ScenarioError(f"{name}: {value!r} is not a number") from None


def _fields() -> list[tuple[str, type, Any]]:
    return [(p.name, float, field(default=p.default)) for p in PARAMETERS]


def _default_provenance() -> dict[str, Provenance]:
    return {p.name: p.provenance for p in PARAMETERS}


@dataclass(frozen=True)
class _ScenarioBase:
    provenance: Mapping[str, Provenance] = field(default_factory=_default_provenance, compare=False)
    allow_unphysical: bool = False


_ScenarioFields = dataclasses.make_dataclass("_ScenarioFields", _fields(), bases=(_ScenarioBase,), frozen=True)


class Scenario(_ScenarioFields):  # type: ignore[misc, valid-type]
    """Immutable, validated set of the paper's parameters (see :data:`PARAMETERS`).

    Build one with ``Scenario()`` (the documented defaults), ``Scenario(snr_min_db=5.0)``,
    :meth:`from_dict`, :meth:`from_yaml` or :meth:`replace`. Values passed to the
    constructor without an explicit provenance are marked ``assumed`` with the
    reason "set by the caller"; use :meth:`from_dict` with ``{value, provenance,
    source}`` entries to record your own reason.
    """

    def __init__(self, provenance: Mapping[str, Provenance] | None = None, allow_unphysical: bool = False,
                 **values: Any) -> None:
        if not isinstance(allow_unphysical, bool):
            raise ScenarioError(f"allow_unphysical must be true or false; got {allow_unphysical!r}")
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
        # a derived parameter passed with provenance "derived" (a record read back) is derived again, and must
        # agree with its derivation (a value written by hand and labelled derived is refused, never dropped)
        relabelled = {k: v for k, v in values.items() if k in DERIVED and prov[k].kind == "derived"}
        values = {k: v for k, v in values.items() if k not in relabelled}
        checked = {name: _check_value(SPECS[name], v) for name, v in values.items()}
        set_apart = [n for n in DERIVED if n in checked]
        if set_apart and not allow_unphysical:
            full = {**{p.name: p.default for p in PARAMETERS}, **checked}
            n = set_apart[0]
            raise ScenarioError(
                f"parameter {n!r} = {checked[n]!r} {SPECS[n].unit} is derived, not set: {SPECS[n].provenance.source} "
                f"(here {_derive(n, full):.6g} {SPECS[n].unit}); set the parameters it derives from, or "
                "allow_unphysical: true for a study outside physics")
        full = {**{p.name: p.default for p in PARAMETERS}, **checked}
        for n in DERIVED:
            if n not in checked:
                full[n] = checked[n] = _check_value(SPECS[n], _derive(n, full))
                prov[n] = SPECS[n].provenance
        for n, v in relabelled.items():
            if not math.isclose(_check_value(SPECS[n], v), checked[n], rel_tol=1e-9, abs_tol=1e-12):
                raise ScenarioError(f"parameter {n!r} = {v!r} {SPECS[n].unit} is labelled derived, but physics derives "
                                    f"{checked[n]:.6g} {SPECS[n].unit} ({SPECS[n].provenance.source}); drop the "
                                    "entry, or set it without provenance and allow_unphysical: true")
        super().__init__(provenance=prov, allow_unphysical=allow_unphysical, **checked)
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
        if not self.allow_unphysical and self.cpi_s > self.duration_s:
            raise ScenarioError(
                f"cpi_s = {self.cpi_s!r} s exceeds duration_s = {self.duration_s!r} s: a coherent processing interval "
                "of the UAV's echoes cannot outlast the flight that forms it (C6's T_w); set cpi_s <= duration_s, "
                "or allow_unphysical: true"
            )
        if self.haps_altitude_m <= self.z_max_m:
            raise ScenarioError(
                f"haps_altitude_m must exceed z_max_m = {self.z_max_m} m; got {self.haps_altitude_m!r}"
            )
        if not self.allow_unphysical and self.extra_loss_db > self.attenuation_budget_db:
            raise ScenarioError(
                f"extra_loss_db = {self.extra_loss_db!r} dB exceeds the attenuation budget "
                f"{self.attenuation_budget_db:.2f} dB the atmosphere allows at wavelength_m = {self.wavelength_m} m "
                f"on the HAPs–user path ({math.degrees(self.budget_elevation_rad):.1f} deg of elevation; "
                "reproisar.core.atmosphere: ITU-R P.618 rain at 0.01 % of the year, gases, clouds and the Remark's "
                "deterministic losses); "
                "allowed range [0, budget], or allow_unphysical: true for a study outside physics")

    # -- construction helpers ----------------------------------------------------------
    def replace(self, **changes: Any) -> "Scenario":
        """A new scenario with ``changes`` applied (marked ``assumed: set by the caller``); derived parameters
        are derived again from the new values."""
        allow = changes.pop("allow_unphysical", self.allow_unphysical)
        values = {k: v for k, v in self.values().items() if self.provenance[k].kind != "derived" or k in changes}
        prov = {k: p for k, p in self.provenance.items() if k in values}
        for k in changes:
            if k in SPECS:
                prov[k] = _assumed("set by the caller")
        values.update(changes)
        return Scenario(provenance=prov, allow_unphysical=allow, **values)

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
        data = dict(data)
        allow = data.pop("allow_unphysical", False)
        if not isinstance(allow, bool):
            raise ScenarioError(f"allow_unphysical in {origin} must be true or false; got {allow!r}")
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
                    # a value labelled derived without a source is judged as derived (refused unless physics gives it)
                    default = f"labelled derived in {origin}" if entry["provenance"] == "derived" else ""
                    try:
                        prov[name] = Provenance(entry["provenance"], entry.get("source", default))
                    except ScenarioError as exc:
                        raise ScenarioError(f"the entry of {name!r} in {origin}: {exc}") from None
                else:
                    prov[name] = _assumed(f"set in {origin}")
            else:
                values[name] = entry
                prov[name] = _assumed(f"set in {origin}")
        return cls(provenance=prov, allow_unphysical=allow, **values)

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
        """:meth:`to_dict` plus the derived quantities and the override flag (for ``scenario.json``)."""
        return {"parameters": self.to_dict(), "derived": self.derived(), "allow_unphysical": self.allow_unphysical}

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
        except (RecursionError, MemoryError) as exc:
            raise ScenarioError(f"{path}: cannot be parsed ({type(exc).__name__}: nested too deeply or too "
                                "large)") from None
        if isinstance(data, Mapping) and "parameters" in data:
            allow = data.get("allow_unphysical", False)
            if not isinstance(allow, bool):  # bool("false") is True: a JSON boolean or nothing
                raise ScenarioError(f"{path}: allow_unphysical must be a JSON boolean (true or false); got "
                                    f"{short_repr(allow)}")
            data = {**data["parameters"], "allow_unphysical": allow}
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

    # -- the scenario's fixed points and its time grid (arrays) ----------------------
    @property
    def slot_indices(self) -> np.ndarray:
        """The slot indices n = 1..N [1], shape (N,)."""
        return np.arange(1, self.n_slots + 1)

    @property
    def slot_times_s(self) -> np.ndarray:
        """The slot end times t_n = n δ [s], shape (N,)."""
        return self.slot_indices * self.slot_s

    @property
    def haps_m(self) -> np.ndarray:
        """The HAPs positions p_1..p_N [m], shape (N, 3), on its circular orbit (eq 2):
        :func:`reproisar.core.physics.haps_position` at the slot indices."""
        return ph.haps_position(self.slot_indices, self.haps_radius_m, self.haps_speed_mps, self.haps_theta0_rad,
                                self.haps_altitude_m, self.slot_s)

    @property
    def uav_start_m(self) -> np.ndarray:
        """The UAV's start q_0 [m], shape (3,)."""
        return np.array([self.uav_x0_m, self.uav_y0_m, self.uav_z0_m])

    @property
    def haps_beam_centre_m(self) -> np.ndarray:
        """The HAPs beam centre on the ground [m], shape (3,): the orbit centre, where a station-keeping HAPs steers
        its beam (the centre of the coverage of Fig. 2)."""
        return np.zeros(3)

    @property
    def comm_user_m(self) -> np.ndarray:
        """The communication-only user's ground position [m], shape (3,): the HAPs beam centre (l. 1052), derived
        (:data:`reproisar.core.parameters.DERIVED`) unless a study outside physics moved it."""
        return np.array([self.comm_user_x_m, self.comm_user_y_m, 0.0])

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
        """G_t G_r^c ρ0 10^(−(L_atm + L_add + M_f)/10) / σ̃0² [m²/W]: a_n = this / ‖p_n − q_c^n‖² (Prop. 1, with the
        Remark's generalized channel of Sec. II, and the design's fade margin M_f, 0 dB in the paper)."""
        return ph.user_snr(1.0, ph.channel_gain(1.0, self.rho0, self.extra_loss_db + self.fade_margin_db), self.g_t,
                           self.g_r_c, self.noise_power_w)

    @property
    def free_space_rho0_db(self) -> float:
        """(λ/4π)² [dB]: the gain at 1 m of the paper's free-space model at this carrier."""
        return _derive("rho0_db", self.values())

    @property
    def thermal_noise_dbm(self) -> float:
        """k T0 B [dBm] over the communication bandwidth: the least noise a receiver can have."""
        return float(10.0 * math.log10(atm.thermal_noise_power_w(self.comm_bandwidth_hz, 1.0) * 1e3))

    @property
    def beam_footprint_radius_m(self) -> float:
        """Radius of the HAPs half-power footprint around the beam centre, H tan(θ_3dB/2) [m] (the beamwidth from
        G_t, :func:`reproisar.core.coverage.half_power_beamwidth_rad`); inf for a beam with no half-power cone
        narrower than a half-space (G_t ≤ 1.05 dBi)."""
        half = coverage.half_power_beamwidth_rad(self.g_t) / 2
        return math.inf if half >= math.pi / 2 else float(self.haps_altitude_m * math.tan(half))

    @property
    def budget_elevation_rad(self) -> float:
        """The elevation of the HAPs seen by its user, atan(H / r) [rad]: the communication-only user stands at the
        beam centre, the orbit's centre, so its path has this elevation all along the orbit (whatever the
        beam's width)."""
        return math.atan2(self.haps_altitude_m, self.haps_radius_m)

    @property
    def attenuation_budget_db(self) -> float:
        """The largest loss beyond free space the atmosphere allows here [dB] (cap of extra_loss_db)."""
        return float(atm.attenuation_budget_db(self.wavelength_m, self.budget_elevation_rad, self.haps_altitude_m))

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
        """Quantities derived from the parameters, with formula and unit (:func:`reproisar.core.derived.quantities`)."""
        from .derived import quantities

        return quantities(self)

    # -- display -----------------------------------------------------------------------
    def table(self) -> str:
        """The parameter table with provenance, as fixed-width text (:func:`reproisar.core.derived.table`)."""
        from .derived import table

        return table(self)

    def __repr__(self) -> str:  # compact: only values that differ from the defaults
        diff = {k: v for k, v in self.values().items() if v != SPECS[k].default}
        return f"Scenario({', '.join(f'{k}={v!r}' for k, v in diff.items())})"
