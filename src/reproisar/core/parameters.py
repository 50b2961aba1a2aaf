"""The parameter table: every symbol of the paper with its unit, documented range, default and provenance.

Each parameter carries a :class:`Provenance` saying where its value comes from:

* ``paper``   -- the paper gives it (``source`` names where: "Table II", ...);
* ``assumed`` -- the paper uses the symbol without a value (``source`` gives the reason and what
  inspired the value);
* ``derived`` -- computed from other parameters (see :meth:`reproisar.core.scenario.Scenario.derived`).

and a :class:`Range`: the physical range it may take, with the reason.
"""

from __future__ import annotations

import math
import numbers
import sys
from dataclasses import dataclass
from typing import Any, Literal, Mapping

from . import atmosphere as atm
from .errors import ScenarioError, short_repr

ProvenanceKind = Literal["paper", "assumed", "derived"]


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


def _derived(formula: str) -> Provenance:
    return Provenance("derived", formula)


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
              Range(0.0, 3600.0, "o]", "an aperture up to one hour; N = T/δ is further capped by the memory the "
                    "trajectory step needs"), 30.0,
              _paper("Sec. IV text: 'total sensing duration is set to 30 s'")),
    ParamSpec("slot_s", "δ", "s", "slot length (azimuth sampling interval)",
              Range(0.001, 10.0, "[]", "azimuth sampling from 1 ms (a PRF-scale slot) to 10 s"), 0.5,
              _paper("Sec. IV text: 'sampling interval of 0.5 s'")),
    ParamSpec("haps_altitude_m", "H", "m", "HAPs altitude",
              Range(1000.0, 50000.0, "[]", "aerial platforms from 1 km to the top of the stratosphere (50 km)"),
              10_000.0,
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
              Range(0.0, 20000.0, "o]", "a flying altitude; also inside [z_min_m, z_max_m] (checked across "
                    "parameters)"), 100.0,
              _assumed("not given; a low altitude inside [z_min, z_max] = [10, 500] m")),
    ParamSpec("comm_user_x_m", "u_x", "m", "communication-only user position x",
              Range(-100000.0, 100000.0, "[]", "see uav_x0_m"), 0.0,
              _derived("the HAPs beam centre (l. 1052: 'the ground user is always located at the beam center of "
                       "the HAPs transmission'): the ground point a station-keeping HAPs steers its beam to, the "
                       "orbit centre (0, 0); setting it needs allow_unphysical")),
    ParamSpec("comm_user_y_m", "u_y", "m", "communication-only user position y",
              Range(-100000.0, 100000.0, "[]", "see uav_x0_m"), 0.0,
              _derived("see comm_user_x_m")),
    # --- SAR link (eq 9, Table I/II) -----------------------------------------
    ParamSpec("g_t_dbi", "G_t", "dBi", "HAPs transmit antenna gain",
              Range(-10.0, 60.0, "[]", "antenna gains of real apertures, from a lossy whip to a large dish"), 20.0,
              _paper(_T2)),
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
              Range(0.001, 100.0, "[]", "1 ms to 100 s of coherent integration, at most the flight (duration_s)"), 1.0,
              _paper(_T2)),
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
              Range(-200.0, 0.0, "[]", "a channel gain at 1 m is a loss; below -200 dB no link exists"),
              -52.441772186048684,
              _derived("free space (λ/4π)², the paper's model (l. 383–385) at wavelength_m; a departure from free "
                       "space goes in extra_loss_db; setting ρ0 needs allow_unphysical")),
    ParamSpec("extra_loss_db", "L_atm + L_add", "dB", "extra attenuation of the HAPs–user link (Sec. II Remark)",
              Range(0.0, 100.0, "[]", "a loss; 100 dB is far beyond any rain or atmospheric attenuation"), 0.0,
              _assumed("the Remark of Sec. II generalizes eq (10) by 10^(−(L_atm + L_add)/10) (atmospheric or rain "
                       "attenuation and other deterministic losses, constant over the aperture here, no small-scale "
                       "fading); 0 dB is the free-space model the paper simulates. At most the attenuation budget "
                       "of reproisar.core.atmosphere (ITU-R P.618 rain at 100 mm/h below a 5.5 km rain height, "
                       "plus gases, clouds and the Remark's deterministic losses) on the HAPs–user path: the user "
                       "at the beam centre sees the HAPs at atan(H / r) all along the orbit (checked across "
                       "parameters)")),
    ParamSpec("fade_margin_db", "M_f", "dB", "fade margin the design keeps on the HAPs–user channel gain",
              Range(0.0, 60.0, "[]", "a design margin: 0 dB is the paper's design; 60 dB is beyond the 0.01 % fade "
                    "of Rayleigh fading (40 dB)"), 0.0,
              _assumed("not in the paper: (P1) solved for the channel gain divided by 10^(M_f/10), so that the rate "
                       "it optimizes is one the design delivers whenever the fade is no deeper than M_f "
                       "(reproisar.studies.channel.fade_margin_compute); a design choice, not a loss of the channel, "
                       "so not bounded by "
                       "the attenuation budget; 0 dB is the paper's (P1)")),
    ParamSpec("user_rx_gain_dbi", "G_r^c", "dBi", "ground user receive gain",
              Range(-30.0, 60.0, "[]", "from a shielded handset to a large dish"), 0.0,
              _assumed("not given; omnidirectional user terminal")),
    ParamSpec("user_noise_figure_db", "F_u", "dB", "ground user receiver noise figure",
              Range(0.0, 20.0, "[]", "a noise figure: 0 dB is an ideal receiver at T0 = 290 K (below it the "
                    "noise would be sub-thermal); 20 dB is a poor receiver"), 4.0,
              _assumed("not given; the Table II noise figure F_n = 4 dB of the SAR receiver, taken for the user")),
    ParamSpec("noise_power_dbm", "σ̃0²", "dBm", "user receiver noise power",
              Range(-200.0, 0.0, "[]", "thermal noise over 1 Hz is -174 dBm; 0 dBm would be 1 mW of noise"),
              -88.21427460367131,
              _derived("k T0 B F_u over the communication bandwidth B (T0 = 290 K): thermal noise, never below it; "
                       "setting it needs allow_unphysical")),
    ParamSpec("comm_bandwidth_hz", "B", "Hz", "communication bandwidth in the rate B log2(1+ψ)",
              Range(1000.0, 10000000000.0, "[]", "1 kHz to 10 GHz"),
              150e6,
              _derived("= signal_bandwidth_hz: the paper writes one symbol B for the bandwidth of the HAPs signal "
                       "(l. 372) and of the communication link (l. 427), one ISARAC waveform; setting it apart "
                       "needs allow_unphysical. Rates are in bit/s with log base 2 (the paper's N has log e)")),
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


def _db_to_linear(db: float) -> float:
    return 10.0 ** (db / 10.0)


def _looks_numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _check_value(spec: ParamSpec, value: Any) -> float:
    if isinstance(value, str) and _looks_numeric(value) and math.isinf(float(value)) and "inf" not in value.lower():
        raise ScenarioError(
            f"parameter {spec.name!r} ({spec.symbol}) = {value!r} {spec.unit} is beyond a float's range (at most "
            f"{sys.float_info.max:.4g}) and outside its allowed range {spec.valid.text()} {spec.unit} "
            f"({spec.valid.reason})"
        )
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
    try:
        v = float(value)
    except OverflowError:  # an integer beyond any float: outside every range
        v = math.inf
    if not math.isfinite(v) or not spec.valid.contains(v):
        raise ScenarioError(
            f"parameter {spec.name!r} ({spec.symbol}) = {short_repr(value)} {spec.unit} is outside its allowed range "
            f"{spec.valid.text()} {spec.unit} ({spec.valid.reason})"
        )
    return v


def _derive(name: str, v: Mapping[str, float]) -> float:
    """The physically tied value of derived parameter ``name`` from the other values ``v``."""
    if name == "comm_bandwidth_hz":
        return v["signal_bandwidth_hz"]
    if name == "noise_power_dbm":
        noise_w = atm.thermal_noise_power_w(v["comm_bandwidth_hz"], _db_to_linear(v["user_noise_figure_db"]))
        return float(10.0 * math.log10(noise_w * 1e3))
    if name == "rho0_db":
        return float(10.0 * math.log10(atm.free_space_gain_at_1m(v["wavelength_m"])))
    return 0.0  # comm_user_x_m, comm_user_y_m: the HAPs beam centre, the orbit centre


#: the parameters physics ties to others, in the order they are derived (see the module docstring)
DERIVED = ("comm_bandwidth_hz", "noise_power_dbm", "rho0_db", "comm_user_x_m", "comm_user_y_m")
