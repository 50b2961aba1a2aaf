"""The verdicts counted by kind, the kinds with their derivations, and the single-HAPs derivation (markdown)."""

from __future__ import annotations

import pandas as pd

from ..core.status import NO_SOLUTION
from ..study.claims import REGISTRY
from ..study.criteria import CLEAR
from ..study.kinds import DISCRIMINATING, STRUCTURAL, UNCLASSIFIED, UNREACHABLE
from .markdown import md_table as _table


def headline(claims: pd.DataFrame) -> str:
    """"k of m discriminating claims reproduced ...; s of S structural claims hold ...; n not testable ..."."""
    ok = claims.verdict == "reproduced"
    testable = claims.verdict != "not testable"
    kind = claims.kind if "kind" in claims else pd.Series(UNCLASSIFIED, index=claims.index)
    n = {k: int((testable & (kind == k)).sum()) for k in (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)}
    r = {k: int((ok & (kind == k)).sum()) for k in n}
    parts = [f"**{r[DISCRIMINATING]} of {n[DISCRIMINATING]} discriminating claims reproduced** (each with a scenario "
             "inside the box where it holds and one where it fails)",
             f"{r[STRUCTURAL]} of {n[STRUCTURAL]} structural claims hold, as the model guarantees on the whole box"]
    if n[UNREACHABLE]:
        parts.append(f"{n[UNREACHABLE] - r[UNREACHABLE]} of {n[UNREACHABLE]} unreachable claims fail, as the model "
                     "as printed guarantees on the whole box")
    if n[UNCLASSIFIED]:
        parts.append(f"{r[UNCLASSIFIED]} of {n[UNCLASSIFIED]} unclassified claims reproduced")
    nt = int((~testable).sum())
    if nt:
        parts.append(f"{nt} not testable here, counted in neither direction ("
                     + ", ".join(claims.claim_id[~testable]) + ")")
    return "; ".join(parts) + f" ({len(claims)} claims in all)."


def kinds_markdown(claims: pd.DataFrame, scenarios: dict) -> list[str]:
    """Every claim's kind with its derivation, or its demonstration scenarios (``scenarios``: name ->
    overrides)."""
    rows = []
    for c in claims.itertuples():
        r = REGISTRY[c.claim_id]
        shown = "" if not r.demonstrations else f"holds in {r.demonstrations[0]}, fails in {r.demonstrations[1]}"
        rows.append({"claim": c.claim_id, "kind": r.kind, "verdict here": c.verdict,
                     "why (derivation, or what decides it)": r.reason, "demonstration scenarios (overrides)": shown})
    return ["## What kind of evidence each claim is", "",
            "A kind is a statement about the whole box: every scenario `Scenario` accepts without `allow_unphysical` "
            "inside the documented ranges of the config's `box` section (the grids, T and E^s fixed). A "
            "claim the model guarantees is not a reproduction. **structural**: the model (or the AO's safeguard) "
            "guarantees it on the whole box wherever the runs are feasible, with the derivation; **unreachable**: "
            "the model as printed guarantees it fails on the whole box; **discriminating**: the model gets it "
            "either way inside the box, shown by two saved scenarios of the box, one where it holds and one where "
            "it fails (`reproisar.study.demonstrations`). An explanation is judged only where the phenomenon it "
            "explains holds. `tests/test_kinds.py` judges the structural claims on scenarios that span the box, its "
            "corners included (`BOX_SAMPLE`), and judges every demonstration.", "",
            _table(pd.DataFrame(rows)), "",
            "The demonstration scenarios (overrides of the library defaults; `link_budget` is the defaults; every "
            "one accepted without `allow_unphysical`, every value inside its documented range; `candidate_<k>` are "
            "candidates of the retired differential-evolution search, at full precision):", "",
            _table(pd.DataFrame([{"scenario": n, **{k: f"{v:.4g}" for k, v in o.items()}}
                                 for n, o in scenarios.items()]).fillna("default")), ""]


def single_haps_markdown(drop: pd.DataFrame | None, fig9_by_set: dict | None) -> list[str]:
    """The single-HAPs derivation (:mod:`reproisar.study.single_haps`) with the pipeline's numbers
    (``fig9_by_set``: scenario set -> its Fig. 9 table, for the bound that applies to each set)."""
    if drop is None or drop.empty:
        return []
    from ..study.single_haps import EDGE_SPAN_DB, EDGE_STEP_DB, OUTSIDE_THE_FAMILY, PROFILES, USER_SNR_DB, table_drop_at

    wide = drop.pivot(index="kappa", columns="spread", values="largest_drop")
    shown = pd.DataFrame({"κ = P_max T / E^s": [f"{k:g}" for k in wide.index],
                          **{f"spread {s:.0%}": [f"{v:.2%}" if v > 1e-9 else "0" for v in wide[s]]
                             for s in wide.columns}})
    need = []
    for k, row in wide.iterrows():
        ok = row[row >= CLEAR]
        need.append(f"κ = {k:g}: spread ≥ {ok.index.min():.0%}" if len(ok) else f"κ = {k:g}: never within the table")
    out = ["## The single-HAPs rate of Fig. 9(a): a cliff for κ ≤ 1, a narrow degradation for κ > 1", "",
           "Why the single-HAPs rate's clear degradation before infeasibility (l. 1221) cannot hold for κ ≤ 1 "
           "and holds only near the feasibility edge for κ > 1, which the box reaches (computed by `reproisar.study.single_haps`, table "
           "`results/single_haps_drop.csv`):", "",
           "1. **a_H,n = a_n.** The single-HAPs benchmark images the same scene as the bistatic run (l. 1216) and "
           "serves its user there, so the HAPs-to-user distance and the gain per watt of eq (10) are the bistatic "
           "ones; only the sensing floor differs, L^H_n = SNR_min d_H,n⁴/ζ (monostatic) against SNR_min d_H,n² "
           "d_U,n²/ζ (bistatic).",
           "2. **No loss while κ ≤ 1.** With P_max T ≤ E^s (κ ≤ 1; the default P_max equals E^s/T), Prop. 1 "
           "puts every slot at P_max whatever the floors, as long as they are feasible (L^H_n ≤ P_max). The "
           "single-HAPs rate then equals the bistatic rate at every feasible SNR_min and the curve ends in a cliff "
           "when the largest floor passes P_max.",
           "3. **A second-order loss when κ > 1.** C9 binds, and the floors (∝ d⁴) force power from the near slots "
           "(large a_n) to the far ones. The water-filling point is stationary, so the loss is second order in that "
           "displacement. It is largest at the feasibility edge and grows with κ and with the spread "
           "(max − min)/mean of d_H,n over the aperture.", "",
           f"Largest relative drop before infeasibility, on an SNR_min grid of {EDGE_STEP_DB:g} dB steps within "
           f"{EDGE_SPAN_DB:g} dB of the edge. It is the worst over the user SNR at E^s/T in "
           f"{min(USER_SNR_DB):g}..{max(USER_SNR_DB):g} dB and over the d_H,n profiles {', '.join(PROFILES)}. "
           "Where the "
           "drop is not zero, the worst sits at a user SNR of "
           + ", ".join(f"{v:g}" for v in sorted(drop[drop.largest_drop > 1e-9].at_user_snr_db.unique()))
           + " dB (the weak-link, linear regime, where the rate is ∝ Σ a_n P_n):", "",
           _table(shown), "",
           "For κ > 1 the table is the worst case over that family, not a bound over every profile: a profile "
           f"outside it ({len(OUTSIDE_THE_FAMILY['u'])} slots, one at the far end, user SNR "
           f"{OUTSIDE_THE_FAMILY['user_snr_db']:g} dB, κ = {OUTSIDE_THE_FAMILY['kappa']:g}, spread "
           f"{OUTSIDE_THE_FAMILY['spread']:.0%}) drops further than the table's entry (tested in "
           "tests/test_kinds.py). The κ ≤ 1 row is exact for every profile.", "",
           f"A drop of {CLEAR:.0%} or more (the 'clear' of l. 1221) needs: " + "; ".join(need) + ".", ""]
    out += ["What applies to each scenario set (its largest κ and spread of d_H,n over the Fig. 9 runs):", ""]
    for name, fig9 in (fig9_by_set or {}).items():
        if fig9 is None or fig9.empty or "kappa" not in fig9:
            continue
        f = fig9.dropna(subset=["haps_scene_spread"])
        if f.empty:
            continue
        k, s = float(f.kappa.max()), float(f.haps_scene_spread.max())
        b = table_drop_at(drop, k, s)
        ok = ~f.single_haps_status.isin(NO_SOLUTION)
        y = f.single_haps_sum_rate_bps[ok]
        seen = float((y.iloc[0] - y.iloc[-1]) / y.iloc[0]) if len(y) > 1 else float("nan")
        out += [f"- *{name}*: κ = {k:.3g} and d_H,n spreads by at most {s:.2%} over the aperture, so the largest "
                "drop is "
                + ("exactly 0 (κ ≤ 1)" if k <= 1 + 1e-12 else
                   (f"{b:.2%} in the table's family (at the next grid point at or above; not a bound)"
                    if b is not None else "beyond the table"))
                + f"; the sweep of Fig. 9(a) shows {seen:.2e}."]
    return out + [""]
