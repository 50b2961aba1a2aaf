"""The scenario: every symbol of the paper, with its value, unit and provenance.

A :class:`Scenario` is immutable. Each parameter carries a :class:`Provenance`
saying where its value comes from:

* ``paper``   -- the paper gives it (``source`` names where: "Table II", ...);
* ``assumed`` -- the paper uses the symbol without a value (``source`` gives
  the reason and what inspired the value);
* ``derived`` -- computed from other parameters (``source`` is the formula;
  see :meth:`Scenario.derived`).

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
from typing import Any, Literal, Mapping

import yaml

from .constants import BOLTZMANN_JPK, FOUR_PI_CUBED, SPEED_OF_LIGHT_MPS

ProvenanceKind = Literal["paper", "assumed", "derived"]


class ScenarioError(ValueError):
    """A scenario value is invalid; the message names parameter, value and expectation."""


@dataclass(frozen=True)
class Provenance:
    """Where a parameter value comes from."""

    kind: ProvenanceKind
    source: str

    def __post_init__(self) -> None:
        if self.kind not in ("paper", "assumed", "derived"):
            raise ScenarioError(
                f"provenance kind {self.kind!r} is unknown; expected 'paper', 'assumed' or 'derived'"
            )
        if not isinstance(self.source, str) or not self.source.strip():
            raise ScenarioError("provenance source must be a non-empty string (where / why / formula)")


def _paper(where: str) -> Provenance:
    return Provenance("paper", where)


def _assumed(reason: str) -> Provenance:
    return Provenance("assumed", reason)


@dataclass(frozen=True)
class Range:
    """The documented physical range of one parameter: ``lo``..``hi`` with its bracket kinds and reason.

    ``brackets`` is two characters: ``[`` or ``o`` (open) for the lower end, ``]`` or ``)`` for the
    upper end (``"o]"`` reads (lo, hi]). Every value of a range keeps the linear forms and the
    derived quantities finite and nonzero in double precision, which is what the solver needs.
    """

    lo: float
    hi: float
    brackets: str
    reason: str

    def contains(self, v: float) -> bool:
        lo_ok = v > self.lo if self.brackets[0] in "o(" else v >= self.lo
        hi_ok = v < self.hi if self.brackets[1] == ")" else v <= self.hi
        return lo_ok and hi_ok

    def text(self) -> str:
        left = "(" if self.brackets[0] in "o(" else "["
        return f"{left}{self.lo:g}, {self.hi:g}{self.brackets[1]}"


@dataclass(frozen=True)
class ParamSpec:
    """Static description of one scenario parameter."""

    name: str
    symbol: str
    unit: str
    description: str
    valid: Range
    default: float
    provenance: Provenance


# ---------------------------------------------------------------------------
# The parameter table. Order = order of printing.
# ---------------------------------------------------------------------------
_T2 = "Table II"
PARAMETERS: tuple[ParamSpec, ...] = (
    # --- timing and geometry -------------------------------------------------
    ParamSpec("duration_s", "T", "s", "synthetic aperture (sensing) duration",
              Range(0.0, 3600.0, "o]", "an aperture up to one hour; N = T/δ is further capped by the memory the trajectory step needs"), 30.0,
              _paper("Sec. IV text: 'total sensing duration is set to 30 s'")),
    ParamSpec("slot_s", "δ", "s", "slot length (azimuth sampling interval)",
              Range(0.001, 10.0, "[]", "azimuth sampling from 1 ms (a PRF-scale slot) to 10 s"), 0.5,
              _paper("Sec. IV text: 'sampling interval of 0.5 s'")),
    ParamSpec("haps_altitude_m", "H", "m", "HAPs altitude",
              Range(1000.0, 50000.0, "[]", "aerial platforms from 1 km to the top of the stratosphere (50 km)"), 10_000.0,
              _paper("Sec. IV text: 'HAPs operates at an altitude of 10 km'")),
    ParamSpec("haps_radius_m", "r", "m", "HAPs circular-orbit radius",
              Range(1.0, 100000.0, "[]", "station-keeping circles from 1 m to 100 km"), 1_000.0,
              _assumed("not given; a HAPS station-keeping circle of a few km diameter "
                       "(neighbouring HAPS-trajectory work); at 30 m/s: period 209 s, bank angle ~5 deg")),
    ParamSpec("haps_speed_mps", "V_h", "m/s", "HAPs ground speed along its orbit",
              Range(0.1, 300.0, "[]", "from a near-hovering airship to a jet-speed platform"), 30.0,
              _assumed("not given; typical cruise speed of solar HAPS (~30 m/s)")),
    ParamSpec("haps_theta0_rad", "θ0", "rad", "HAPs initial orbit angle",
              Range(-4 * math.pi, 4 * math.pi, "[]", "an orbit phase (periodic); two turns either way"), 0.0,
              _assumed("not given; the origin of the orbit angle is arbitrary (rotates the scene)")),
    ParamSpec("uav_x0_m", "x0", "m", "UAV start position x (q0)",
              Range(-100000.0, 100000.0, "[]", "within 100 km of the orbit centre, the reach of one HAPs beam"), 0.0,
              _assumed("not given; the UAV starts above the orbit centre, where the HAPs beam "
                       "points and the communication-only user stands, so both systems start alike")),
    ParamSpec("uav_y0_m", "y0", "m", "UAV start position y (q0)",
              Range(-100000.0, 100000.0, "[]", "see uav_x0_m"), 0.0,
              _assumed("not given; see uav_x0_m")),
    ParamSpec("uav_z0_m", "z0", "m", "UAV start altitude (q0)",
              Range(0.0, 20000.0, "o]", "a flying altitude; also inside [z_min_m, z_max_m] (checked across parameters)"), 100.0,
              _assumed("not given; a low altitude inside [z_min, z_max] = [10, 500] m")),
    ParamSpec("comm_user_x_m", "u_x", "m", "communication-only user position x",
              Range(-100000.0, 100000.0, "[]", "see uav_x0_m"), 0.0,
              _assumed("'beam center of the HAPs' (Sec. IV, P9) is not located; we read it as the "
                       "ground point the HAPs beam is steered to while station-keeping: the orbit centre")),
    ParamSpec("comm_user_y_m", "u_y", "m", "communication-only user position y",
              Range(-100000.0, 100000.0, "[]", "see uav_x0_m"), 0.0,
              _assumed("see comm_user_x_m")),
    # --- SAR link (eq 9, Table I/II) -----------------------------------------
    ParamSpec("g_t_dbi", "G_t", "dBi", "HAPs transmit antenna gain",
              Range(-10.0, 60.0, "[]", "antenna gains of real apertures, from a lossy whip to a large dish"), 20.0, _paper(_T2)),
    ParamSpec("g_r_dbi", "G_r", "dBi", "UAV (and single-HAPs) SAR receive gain",
              Range(-10.0, 60.0, "[]", "see g_t_dbi"), 20.0,
              _paper(_T2 + "; Sec. IV-B sets G_H^r = G_r")),
    ParamSpec("rcs_m2", "σ0", "m^2", "radar cross section of the ground target",
              Range(1e-06, 1000000.0, "[]", "from an insect to a large ship"), 0.1,
              _paper(_T2 + " (value 0.1, unit not stated; read as m^2)")),
    ParamSpec("system_loss_db", "L_s", "dB", "system loss factor",
              Range(0.0, 30.0, "[]", "a loss budget, not a gain"), 3.0, _paper(_T2)),
    ParamSpec("receiver_temperature_k", "T_b", "K", "receiver temperature",
              Range(1.0, 10000.0, "[]", "cryogenic to very hot receivers"), 290.0, _paper(_T2)),
    ParamSpec("noise_figure_db", "F_n", "dB", "receiver noise figure",
              Range(0.0, 30.0, "[]", "a noise figure, not a gain"), 4.0, _paper(_T2)),
    ParamSpec("receiver_bandwidth_hz", "B_r", "Hz", "SAR receiver bandwidth",
              Range(1000.0, 10000000000.0, "[]", "1 kHz to 10 GHz"), 150e6, _paper(_T2)),
    ParamSpec("wavelength_m", "λ", "m", "carrier wavelength",
              Range(0.001, 10.0, "[]", "radio carriers from 300 GHz to 30 MHz"), 0.03,
              _assumed("not given; X band (10 GHz), where 150 MHz SAR bandwidth is usual")),
    ParamSpec("processing_gain", "A_p", "1", "SAR processing gain (pulse compression x coherent pulses)",
              Range(1.0, 1000000000000.0, "[]", "no integration up to 10^12 integrated samples"), 1.5e6,
              _assumed("not given; time-bandwidth product 10 us x 150 MHz = 1500 times 1000 pulses "
                       "(1 kHz PRF over T_w = 1 s)")),
    ParamSpec("snr_min_db", "SNR_min", "dB", "minimum SAR echo SNR (C4)",
              Range(-60.0, 60.0, "[]", "any image-quality threshold in use lies well inside"), 10.0,
              _assumed("not given; 10 dB is a common image-quality threshold; Fig. 9 sweeps it")),
    ParamSpec("cpi_s", "T_w", "s", "coherent processing interval",
              Range(0.001, 100.0, "[]", "1 ms to 100 s of coherent integration"), 1.0, _paper(_T2)),
    ParamSpec("signal_bandwidth_hz", "B", "Hz", "ISARAC waveform bandwidth in the range resolution",
              Range(1000.0, 10000000000.0, "[]", "1 kHz to 10 GHz"), 150e6,
              _assumed("the paper writes B for both the range-resolution bandwidth and the rate; for the "
                       "range resolution we take the waveform bandwidth equal to the matched receiver B_r")),
    ParamSpec("range_resolution_min_m", "d_min^r", "m", "required range resolution (C5)",
              Range(0.001, 10000.0, "[]", "1 mm to 10 km"), 20.0,
              _paper(_T2)),
    ParamSpec("azimuth_resolution_min_m", "d_min^a", "m", "required azimuth resolution (C6)",
              Range(0.001, 10000.0, "[]", "1 mm to 10 km"),
              20.0, _paper(_T2)),
    ParamSpec("observation_angle_rad", "α", "rad", "SAR observation (squint/look) angle",
              Range(0.0, math.pi / 2, "()", "a look angle strictly between nadir and the horizon"),
              math.pi / 4, _paper(_T2)),
    # --- communication link ---------------------------------------------------
    ParamSpec("rho0_db", "ρ0", "dB", "channel power gain at 1 m",
              Range(-200.0, 0.0, "[]", "a channel gain at 1 m is a loss; below -200 dB no link exists"), -60.0,
              _assumed("not given; -60 dB as in UAV-communication papers (e.g. Zeng et al.); free space "
                       "(λ/4π)^2 at 10 GHz is -52.4 dB, the rest covers atmospheric/implementation loss")),
    ParamSpec("user_rx_gain_dbi", "G_r^c", "dBi", "ground user receive gain",
              Range(-30.0, 60.0, "[]", "from a shielded handset to a large dish"), 0.0,
              _assumed("not given; omnidirectional user terminal")),
    ParamSpec("noise_power_dbm", "σ̃0²", "dBm", "user receiver noise power",
              Range(-200.0, 0.0, "[]", "thermal noise over 1 Hz is -174 dBm; 0 dBm would be 1 mW of noise"), -110.0,
              _assumed("not given; kT0 B + F_n = -174 dBm/Hz + 60 dB (1 MHz) + 4 dB = -110 dBm, also the "
                       "usual value in UAV-communication papers")),
    ParamSpec("comm_bandwidth_hz", "B", "Hz", "communication bandwidth in the rate B log2(1+ψ)",
              Range(1000.0, 10000000000.0, "[]", "1 kHz to 10 GHz"),
              1e6,
              _assumed("not given (B is overloaded in the paper); 1 MHz, consistent with the -110 dBm noise "
                       "power; rates are in bit/s with log base 2 (the paper's N has log e)")),
    ParamSpec("p_max_w", "P_max", "W", "HAPs peak transmit power (C8)",
              Range(0.001, 1000000.0, "[]", "1 mW to 1 MW"), 50.0,
              _assumed("default not given; Figs. 6-8 use 45-60 W; 50 W is the middle and equals E^s/T")),
    ParamSpec("isarac_energy_j", "E^s", "J", "HAPs energy available for ISARAC transmission (C9)",
              Range(1e-06, 1000000000.0, "[]", "1 uJ to 1 GJ"), 1_500.0,
              _paper(_T2 + " gives '1.5 kW'; an energy bound on Σ P δ, read as 1.5 kJ "
                     "(then E^s/T = 50 W, the P_max where the paper sees saturation)")),
    # --- UAV -----------------------------------------------------------------
    ParamSpec("uav_energy_j", "E", "J", "UAV propulsion energy budget (C3)",
              Range(1.0, 1000000000.0, "[]", "1 J to 1 GJ"), 10_000.0,
              _paper(_T2 + " gives '10 kW'; an energy bound on Σ P_n δ, read as 10 kJ "
                     "(333 W average over 30 s against 121.4 W hover)")),
    ParamSpec("z_min_m", "z_min", "m", "minimum UAV altitude (C7)",
              Range(0.0, 20000.0, "o]", "a flying altitude above ground"), 10.0, _paper(_T2)),
    ParamSpec("z_max_m", "z_max", "m", "maximum UAV altitude (C7)",
              Range(0.0, 20000.0, "o]", "a flying altitude above ground"), 500.0, _paper(_T2)),
    ParamSpec("v_max_mps", "V", "m/s", "maximum UAV speed (C2)",
              Range(0.1, 300.0, "[]", "a rotary-wing speed limit"), 100.0, _paper(_T2)),
    ParamSpec("p0_w", "P_0", "W", "blade profile power in hover",
              Range(0.001, 100000.0, "[]", "rotor powers from a micro drone to a helicopter"), 3.4, _paper(_T2)),
    ParamSpec("u_tip_mps", "u_tip", "m/s", "rotor blade tip speed",
              Range(1.0, 400.0, "[]", "subsonic blade tips"), 60.0, _paper(_T2)),
    ParamSpec("p1_w", "P_1", "W", "induced power in hover",
              Range(0.001, 100000.0, "[]", "see p0_w"), 118.0, _paper(_T2)),
    ParamSpec("v0_mps", "v_0", "m/s", "mean rotor induced velocity in hover",
              Range(0.1, 100.0, "[]", "hover induced velocities of real rotors"), 5.4, _paper(_T2)),
    ParamSpec("rotor_solidity", "s", "1", "rotor solidity",
              Range(0.001, 1.0, "[]", "a fraction of the disc"), 0.02, _paper(_T2)),
    ParamSpec("rotor_disc_area_m2", "A", "m^2", "rotor disc area",
              Range(0.001, 1000.0, "[]", "micro drone to helicopter"), 0.5, _paper(_T2)),
    ParamSpec("air_density_kgpm3", "ϱ", "kg/m^3", "air density",
              Range(0.01, 2.0, "[]", "from 30 km altitude to sea level in the cold"), 1.225, _paper(_T2)),
    ParamSpec("fuselage_drag_ratio", "d_0", "1", "fuselage drag ratio",
              Range(0.001, 10.0, "[]", "a drag ratio of real airframes"), 0.3, _paper(_T2)),
)

SPECS: Mapping[str, ParamSpec] = {p.name: p for p in PARAMETERS}

#: The paper's sweep grids that the text gives (the workflow config holds the full grids).
PAPER_VALUES = {
    "trajectory_durations_s": ((20.0, 30.0, 40.0), _paper("Fig. 4 caption")),
    "traced_p_max_w": ((45.0, 50.0, 55.0, 60.0), _paper("Figs. 7-8 text")),
}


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


class _UniqueKeyLoader(yaml.SafeLoader):
    """YAML's safe loader, refusing a key given twice in one mapping (YAML keeps the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r} (line {key_node.start_mark.line + 1})", key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise ScenarioError(f"{path}: is a folder, not a file") from None
    except PermissionError:
        raise ScenarioError(f"{path}: not readable (permission denied)") from None
    except UnicodeDecodeError as exc:
        raise ScenarioError(f"{path}: not UTF-8 text (byte {exc.start}: {exc.reason})") from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read ({exc.strerror})") from None


def load_yaml(path: str | Path):
    """Parse a YAML file; every failure is a one-line :class:`ScenarioError` naming the file.

    Duplicate keys are refused. Note that YAML 1.1 reads ``1.5e7`` (no dot) as a string; the
    scenario and config checks then name the parameter and say so.
    """
    path = Path(path)
    text = _read_text(path)
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        what = getattr(exc, "problem", None) or str(exc)
        raise ScenarioError(f"{path}: not valid YAML{where}: {' '.join(str(what).split())}") from None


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
        return (BOLTZMANN_JPK * self.receiver_temperature_k * self.noise_figure
                * self.receiver_bandwidth_hz * self.system_loss)

    @property
    def sar_link_constant(self) -> float:
        """G_t G_r λ³ σ0 A_p / ((4π)³ K T_b F_n B_r L_s) [m⁴/W]: SNR = P·this / (d_p² d_q²)."""
        return (self.g_t * self.g_r * self.wavelength_m ** 3 * self.rcs_m2 * self.processing_gain
                / (FOUR_PI_CUBED * self.sar_noise_power_w))

    @property
    def zeta(self) -> float:
        """ζ = sar_link_constant / SNR_min [m⁴/W] (text after eq 22)."""
        return self.sar_link_constant / self.snr_min

    @property
    def comm_gain_constant(self) -> float:
        """G_t G_r^c ρ0 / σ̃0² [m²/W]: a_n = this / ‖p_n − q_c^n‖² (Prop. 1)."""
        return self.g_t * self.g_r_c * self.rho0 / self.noise_power_w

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
                                        "symbol": "G_t G_r^c ρ0 / σ̃0²", "formula": "G_t G_r^c ρ0 / σ̃0²"},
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
