"""The sentences in which the paper names what it leaves to future work, as claims the project's studies can test.

The paper's model is nominal: "The proposed formulation assumes nominal platform positions and channel states"
(l. 433). Its footnote and its closing paragraph then say what the nominal model leaves out (positioning errors on
the image, l. 434 and l. 1236; fading and rain on the rate, l. 435 and l. 1235) and the Conclusion of Fig. 7 names
the robustness a design should have (l. 1123). Each sentence is judged here on the tables of the study that
measures it, per scenario set: the positioning-error study (``motion_tolerances``,
:mod:`reproisar.studies.motion_errors.compute`), the fading study and its fade margin (``fading``, ``fade_margin``,
:mod:`reproisar.studies.channel.fading_compute`, :mod:`reproisar.studies.channel.fade_margin_compute`) and the rain
study (``rain``,
:mod:`reproisar.studies.channel.rain_compute`, through the optional extra). They are registered in
:data:`reproisar.study.claims.base.FUTURE_WORK`, not with the claims of Section IV: those are judged on the runs'
tables at every map point and from every start, these on studies that run on each set's designs only.

A discriminating claim here names, as its two demonstrations, two designs of the pipeline's scenario sets
(``<set>``: its default run), where it holds and where it fails; a test judges both on the committed tables.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ...core.motion import POSITIONING_PRESETS
from ...core.status import NO_SOLUTION
from .base import FUTURE_WORK, STRUCTURAL, UNCLASSIFIED, Outcome, _feasible, claim, judged, untestable

#: the studies' tables built only by `snakemake -c2 channel`, through the optional extra (ITU-Rpy): the claims judged
#: on them are judged there, the others by the default pipeline
OPTIONAL_TABLES = ("rain",)
#: the error rms a standalone GNSS receiver's drift has at least, per axis [m] (its horizontal rms,
#: :data:`reproisar.core.motion.POSITIONING_PRESETS`): the error the claim of l. 434 is judged at
GNSS_SIGMA_M = float(min(POSITIONING_PRESETS["standalone_gnss"].drift_sigma_m))
#: the least rise of σ* that counts as raising it [octaves]: half the default grid's step (an octave, 0.97 at its
#: one uneven step), so that a rise is at least one step of the grid
RAISE_OCTAVES = 0.5
#: the outage probability at which the fade-margin design of l. 1123 is judged [%] (the study's first, the 1 % fade)
ROBUST_OUTAGE_PERCENT = 1.0

_FOOTNOTE = ("In practice, UAV positioning errors and HAPs trajectory drift may cause bistatic range-history mismatch "
             "and motion-induced phase errors in SAR imaging, which can be partly mitigated by motion compensation, "
             "calibration, and autofocus processing.")
_IMAGE_QUALITY = ("practical image quality further depends on the point spread function, peak sidelobe ratio, "
                  "integrated sidelobe ratio, and motion-induced phase errors caused by UAV positioning and trajectory "
                  "uncertainties")
_CHANNEL = ("The LoS-dominated free-space communication channel may also be affected by atmospheric attenuation, "
            "rain attenuation, shadowing, and small-scale fading, which can reduce the effective channel gain and "
            "achievable rate.")
_UNCERTAINTY = ("Time-varying channel uncertainties mainly affect the effective communication channel gain and "
                "achievable rate")


def _sigma_eff(rows: pd.DataFrame) -> np.ndarray:
    """σ* of each tolerance row [m]; beyond the grid (no σ of it fails), twice the grid's largest σ, a value above
    every σ measured (so that a ratio or a bound reads it as 'larger than the grid')."""
    s = rows.sigma_star_m.to_numpy(dtype=float)
    return np.where(rows.beyond_grid.astype(bool).to_numpy(), 2.0 * rows.sigma_below_m.to_numpy(dtype=float), s)


def _length(x_m: float) -> str:
    """A σ [m] as text: '8 mm', '0.125 m', '2 m'."""
    return f"{x_m * 1e3:.3g} mm" if x_m < 0.1 else f"{x_m:.3g} m"


def _span_mm(values) -> str:
    """The range of some σ [m] ('8 mm', '4–16 mm')."""
    lo, hi = _length(float(np.min(values))), _length(float(np.max(values)))
    return lo if lo == hi else f"{lo}–{hi}"


def _pslr_rows(t: pd.DataFrame, autofocus: str) -> pd.DataFrame:
    return t[(t.criterion == "loses_pslr") & (t.autofocus == autofocus)]


@claim(
    "Future work: positioning errors", "motion_tolerances",
    claim="positioning errors cause phase errors that degrade the image's peak sidelobe ratio",
    criterion=(f"without autofocus, a white error of the UAV and one of the HAPs, each no larger than "
               f"{GNSS_SIGMA_M:g} m rms per axis (a standalone GNSS receiver's), make more than half the draws of "
               "every imaged run lose 1 dB of azimuth PSLR (σ* of the positioning-error study at or below it)"),
    quotes=((434, _FOOTNOTE), (1236, _IMAGE_QUALITY)),
    kind=STRUCTURAL,
    reason=("a white error of rms σ per axis, isotropic, puts a range error of rms σ on every line of sight "
            "(the projection of an isotropic Gaussian on a unit vector), so a one-way phase error of rms "
            "σ_φ = 2π σ / λ; after its constant and linear parts over N ≥ 8 pulses each pulse's residual phase is "
            "Gaussian with variance σ_φ² (1 − h_n), h_n ≤ 1/2 the linear fit's leverage. At any σ of 0.5 m or more "
            "(the default grid has 0.5 m and 1 m below 1.5 m) and the box's wavelength (not a dimension of the box: "
            "the paper's 3 cm), that rms is at least 74 rad: each pulse's phasor is uniform on the circle (its mean, "
            "exp(−σ_φ²/2), is below 1e-1000), "
            "so the target's cell sums the pulses incoherently like every other cell and its peak no longer stands "
            "above the sidelobes by the error-free 13 dB: the loss exceeds 1 dB at every scenario of the box"),
    registry=FUTURE_WORK,
)
def motion_errors_degrade_image(t: pd.DataFrame) -> Outcome:
    rows = _pslr_rows(t, "none")
    white = rows[rows.kind == "white"]
    if white.empty or set(white.platform) != {"uav", "haps"}:
        return untestable("no white-error tolerance of both platforms without autofocus")
    eff = _sigma_eff(white)
    worst = float(np.max(eff))
    drift = rows[rows.kind == "drift"]
    ev = (f"σ* (1 dB of PSLR lost, no autofocus) {_span_mm(eff)} for the white error "
          + (f"and {_span_mm(_sigma_eff(drift))} for the drift " if len(drift) else "")
          + f"over {white.run_id.nunique()} imaged run(s), against {GNSS_SIGMA_M:g} m (λ/8 = "
          f"{float(white.lambda_over_8_m.iloc[0]) * 1e3:.3g} mm)")
    return judged(ev, bool(worst <= GNSS_SIGMA_M and not white.beyond_grid.astype(bool).any()),
                  math.log10(GNSS_SIGMA_M / worst))


@claim(
    "Future work: autofocus", "motion_tolerances",
    claim="autofocus processing partly mitigates the positioning errors' phase errors",
    criterion=("the point autofocus estimated on the centre target and carried to a target a grid spacing away "
               f"raises σ* (more than half the draws losing 1 dB of azimuth PSLR) by at least {RAISE_OCTAVES:g} octave "
               "(a step of the grid) above its value without autofocus for the HAPs' white error and its trajectory "
               "drift in every imaged run; 'partly': the UAV's error, whose phase varies across the scene, is "
               "reported beside it, not asked"),
    quotes=((434, _FOOTNOTE),),
    kind=STRUCTURAL,
    reason=("three steps, each on the whole box (the wavelength, 3 cm, the HAPs' altitude, 10 km, the CPI, 1 s, and "
            "d_min, 20 m, are no dimensions of it). (1) Without autofocus σ* is at most 5 cm: a white error leaves a "
            "residual phase of rms ≥ 7 rad there (incoherent pulses), and the Gauss–Markov drift of τ = 10 s, "
            "detrended over the CPI, a residual of rms √(2 L / 15 τ) σ ≈ 0.12 σ, 1.2 rad of mostly quadratic phase "
            "(an edge error past π/2, PSLR near −9 dB). (2) The correction is the reference's phase, exact while "
            "its range error stays inside a range cell: at 2σ* ≤ 10 cm, three rms is 0.3 m, below the narrowest "
            "cell c / 2B = 0.5 m. (3) Carried a grid spacing Δ ≤ 8√2 d_min = 226 m away, the correction misses "
            "the HAPs' error by e·(u₂ − u₁), |u₂ − u₁| ≤ Δ / H ≤ 0.023: at 2σ* the residual is that of an "
            "uncorrected error of 0.05 σ*, below the half of σ* the image tolerated; so σ* rises by at least an "
            "octave. The UAV's lines of sight are no such bound (it flies 10–500 m above the scene)"),
    reading=("the autofocus is the project's point autofocus (reproisar.core.autofocus), judged on the nearest grid "
             "target, not on the reference scatterer it was estimated on (the best case, a calibration reflector)",
             "a correction estimated on one scatterer does not carry across the scene even for the HAPs, 10 km "
             "away"),
    registry=FUTURE_WORK,
)
def autofocus_mitigates(t: pd.DataFrame) -> Outcome:
    keys = ["run_id", "kind", "platform"]
    none, moved = _pslr_rows(t, "none"), _pslr_rows(t, "transferred")
    if none.empty or moved.empty:
        return untestable("no tolerance with and without the carried autofocus")
    both = none.assign(eff=_sigma_eff(none)).merge(moved.assign(eff=_sigma_eff(moved)), on=keys,
                                                   suffixes=("_none", "_af"))
    haps = both[both.platform == "haps"]
    if len(both) != len(none) or set(haps.kind) != {"white", "drift"}:
        return untestable("the HAPs' white and drift tolerances, with and without the carried autofocus, are not "
                          "all there")
    octaves = np.log2(haps.eff_af.to_numpy() / haps.eff_none.to_numpy())
    uav = both[both.platform == "uav"]
    uav_oct = np.log2(uav.eff_af.to_numpy() / uav.eff_none.to_numpy())

    def _to(r) -> str:
        return "beyond the grid" if bool(r.beyond_grid_af) else _length(r.eff_af)

    ev = ("HAPs: " + "; ".join(f"{r.kind} {_length(r.eff_none)} → {_to(r)}" for r in haps.itertuples())
          + (f" (σ* raised by at least {np.min(octaves):.3g} octaves); the UAV, not asked: "
             + "; ".join(f"{r.kind} {_length(r.eff_none)} → {_to(r)}" for r in uav.itertuples())
             + f" ({np.min(uav_oct):+.3g} to {np.max(uav_oct):+.3g} octaves)" if len(uav) else ")"))
    return judged(ev, bool(np.all(octaves >= RAISE_OCTAVES)), float(np.min(octaves)) - RAISE_OCTAVES)


@claim(
    "Future work: fading", "fading",
    claim="small-scale fading reduces the achievable rate",
    criterion=("every solved design's ergodic sum rate and 1 %-outage sum rate under Rician fading (K from the "
               "elevation model) lie below its LoS sum rate"),
    quotes=((1235, _CHANNEL), (435, _UNCERTAINTY)),
    kind=STRUCTURAL,
    reason=("with E|h|² = 1 and K finite, |h|² is not a constant, and log2(1 + γx) is strictly concave: Jensen gives "
            "E log2(1 + γ|h|²) < log2(1 + γ) for every SNR γ > 0, slot by slot; and the Rician power's median lies "
            "below its mean (a noncentral χ² of two degrees of freedom is right-skewed), so P(|h|² < 1) > 1/2 > 1 % "
            "and the 1 %-outage rate log2(1 + γ F⁻¹(0.01)) < log2(1 + γ). Both hold at every K of the elevation model "
            "and every SNR of the box"),
    registry=FUTURE_WORK,
)
def fading_reduces_rate(t: pd.DataFrame) -> Outcome:
    f = _feasible(t, "status")
    if f.empty:
        return untestable("no solved design")
    erg, out = f.ergodic_share.to_numpy(dtype=float), f.outage_1pct_share.to_numpy(dtype=float)
    ev = (f"ergodic rate {np.min(erg):.2%}–{np.max(erg):.2%} and 1 %-outage rate {np.min(out):.2%}–{np.max(out):.2%} "
          f"of the LoS rate over {len(f)} designs (K {f.k_min_db.min():.3g}–{f.k_max_db.max():.3g} dB)")
    return judged(ev, bool(np.all(erg < 1) and np.all(out < 1)), 1.0 - float(max(np.max(erg), np.max(out))))


@claim(
    "Future work: rain", "rain",
    claim="rain attenuation reduces the achievable rate over a mission",
    criterion=("at every site, every solved design's mean sum rate over the rain-attenuation series lies below its "
               "clear-sky rate and its 1 % quantile not above it"),
    quotes=((1235, _CHANNEL),),
    kind=STRUCTURAL,
    reason=("the rain attenuation A(t) ≥ 0 divides the channel gain by 10^(A/10) ≥ 1 and the rate increases with the "
            "gain, so no mission is above its clear-sky rate; every site's series rains in some missions (P.837's "
            "probability of rain is positive at every site named, so P.1853 synthesizes some rain), so the mean is "
            "strictly below"),
    registry=FUTURE_WORK,
)
def rain_reduces_rate(t: pd.DataFrame) -> Outcome:
    f = _feasible(t, "status")
    if f.empty:
        return untestable("no solved design")
    mean, q1 = f.rain_mean_share.to_numpy(dtype=float), f.rain_q1pct_share.to_numpy(dtype=float)
    per_site = f.groupby("site", sort=False).agg(top=("rain_mean_share", "max"), low=("rain_q1pct_share", "min"),
                                                 hours=("outage_0db_hours_per_year", "max"))
    ev = "; ".join(f"{s}: mean ≤ {r.top:.4%}, 1 % quantile ≥ {r.low:.2%} of the clear-sky rate, SNR below 0 dB "
                   f"≤ {r.hours:.3g} h a year" for s, r in per_site.iterrows())
    rains = bool(np.all(f.rainy_mission_share.to_numpy(dtype=float) > 0))
    ok = bool(np.all(mean < 1) and np.all(q1 <= 1) and rains)
    margin = 1.0 - float(np.max(mean)) if ok else min(1.0 - float(np.max(mean)), 1.0 - float(np.max(q1)),
                                                      0.0 if rains else -1.0)
    return judged(ev, ok, margin)


@claim(
    "Conclusion of Figs. 7–8", "fade_margin",
    claim="a design that weighs the short-term link against the long-term energy budget makes the mission robust",
    criterion=(f"the fade-margin design (the same AO with the {ROBUST_OUTAGE_PERCENT:g} %-fade depth as a margin on "
               "the user's channel gain), solved and verified, raises the sum rate at that fade above the nominal "
               "design's by more than the AO resolves between the two"),
    quotes=((1123, ("This highlights that in system design, both short-term performance and long-term energy "
                    "endurance must be considered simultaneously in order to achieve robust and efficient HAPs "
                    "mission operations.")),),
    kind=UNCLASSIFIED,
    reason=("no derivation on the whole box. The margin design maximizes the rate at the fade itself, so it is "
            "not below the nominal design there beyond the AO's resolution; what it can win comes from weighting the "
            "slots otherwise. Where κ ≤ 1, C9 cannot bind and the power sits at P_max in every slot whatever the "
            "gain's scale, so only the trajectory can move (the served user is the scene, so the HAPs-to-scene "
            "distance sets each slot's gain), and the scale changes the slots' log-rate weights by a second-order "
            "amount; where C9 binds the water level moves too. No derivation bounds that gain below the resolution "
            "on the whole box, and no scenario of the project shows it above"),
    reading=("robustness is read as the rate kept at the user's 1 % fade, efficiency as the nominal rate; "
             "'considered simultaneously' as the margin design, which weighs the fade against C8–C9 in one problem",
             "the nominal design is already as robust as a margin in (P1) can make it: there is no trade-off "
             "between the short-term link and the energy budget for the design to strike"),
    registry=FUTURE_WORK,
)
def conclusion_robust_mission(t: pd.DataFrame) -> Outcome:
    r = t[t.outage_percent == ROBUST_OUTAGE_PERCENT]
    if r.empty:
        return untestable(f"no fade-margin design at the {ROBUST_OUTAGE_PERCENT:g} % fade")
    r = r.iloc[0]
    if r.status in NO_SOLUTION or not bool(r.verified):
        return untestable(f"the fade-margin design is {r.status} (verified: {r.verified})")
    gain, res = float(r.outage_gain_share), float(r.resolution_rel)
    ev = (f"margin {float(r.margin_db):.3g} dB: the {ROBUST_OUTAGE_PERCENT:g} %-fade rate up by {gain:.2e} of the "
          f"nominal design's, at a price of {float(r.price_share):.2e} of its LoS rate (resolution {res:.2e})")
    return judged(ev, gain > res, gain - res, res)
