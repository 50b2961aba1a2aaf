"""REPRODUCTION.md, written by the pipeline from the claims, the errata runs and the scenario.

The prose that does not depend on results lives here; every number comes
from the tables the pipeline wrote in the same run.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..core.scenario import SPECS, Scenario
from ..study.claims import REGISTRY
from ..study.criteria import AUDITS, QUOTED_LINES, SECTION_IV_LINES, STRENGTH
from ..study.errata import ERRATA
from ..study.thresholds import user_snr_at_pmax_db
from . import io
from .figures import FIGURES, figures_of
from .imaging_report import imaging_markdown
from .markdown import fmt_rate, md_table
from .thresholds_report import thresholds_markdown
from .verdicts import headline, kinds_markdown, single_haps_markdown


def dependencies(scn: Scenario) -> list[tuple[str, str]]:
    """Which results depend on which assumed values, with the numbers computed from ``scn``."""
    import math

    from ..core.constants import SPEED_OF_LIGHT_MPS

    user_snr_db = user_snr_at_pmax_db(scn)
    b_c5 = SPEED_OF_LIGHT_MPS / (scn.range_resolution_min_m * math.sin(scn.observation_angle_rad))
    return [
        ("wavelength_m (λ), processing_gain (A_p), snr_min_db", "SAR SNR and floors: Fig. 9 (both panels), C4 in "
         "every run; λ also sets C6"),
        ("extra_loss_db, user_noise_figure_db, user_rx_gain_dbi, signal_bandwidth_hz (B), wavelength_m",
         "the absolute sum rate of every figure (a_n ∝ G_r^c ρ0 / (k T0 B F_u) with ρ0 = (λ/4π)², derived); here "
         f"the user SNR at P_max from the first HAPs position is {user_snr_db:.1f} dB, the regime that decides "
         "Fig. 5's saturation and Fig. 7's power variation"),
        ("haps_radius_m (r)", "the ISARAC − communication-only gap of Figs. 5-6 (the user at the HAPs beam "
         "centre, derived, against a scene the UAV can bring under the HAPs: ≤ 10 log10(1 + r²/H²) dB of user "
         "SNR) and the single-HAPs floor (d_H⁴)"),
        ("uav_x0_m, uav_y0_m, uav_z0_m, haps_theta0_rad, haps_speed_mps", "the trajectories of Fig. 4 and the "
         "early dash and later plateau of the speed in Fig. 8"),
        (f"p_max_w (here {scn.p_max_w:g} W)", "Figs. 3, 4, 5, 9: with P_max T ≤ E^s "
         f"(E^s/T = {scn.isarac_energy_j / scn.duration_s:g} W here) the power sits at the cap"),
        ("signal_bandwidth_hz", f"C5: inactive while κ < 0, that is above c/(d_min^r sin α) = {b_c5 / 1e6:.1f} MHz "
         f"(here {scn.signal_bandwidth_hz / 1e6:g} MHz); the same B sets the rate and the user's noise"),
        ("sweep grids (config/config.yaml)", "where Figs. 5, 6, 9 are sampled; the Fig. 9 range decides whether the "
         "single-HAPs floor crosses 1 inside it"),
    ]


def reproduction_markdown(claims: pd.DataFrame, errata: pd.DataFrame, scn: Scenario,
                          tables: dict | None = None) -> str:
    from ..study.demonstrations import DEMO_SCENARIOS

    out = [
        "# Reproduction report",
        "",
        "Written by the pipeline (`snakemake -c2`, rule `reproduction`) from `results/claims.csv`, "
        "`results/errata/errata_effects.csv`, the tables and the default scenario; do not edit by hand (the prose "
        "is in `src/reproisar/output/report.py` and `src/reproisar/output/verdicts.py`). Each claim of Section IV "
        "is judged by a criterion written down in `src/reproisar/study/claims/` and tested both ways in "
        "`tests/test_claims.py`; its kind (below) says whether the model could have got it wrong. A claim that does "
        "not reproduce is a finding about the paper under our documented assumptions, not a failure of the run.",
        "",
        "**Verdicts (link-budget set):** " + headline(claims),
        "",
        "## Figure by figure",
        "",
    ]
    labels = list(dict.fromkeys(f.label for f in FIGURES.values()))
    for fig in labels:
        specs = figures_of(fig)
        out.append(f"### {fig}")
        out.append("")
        out.append(f"*The paper:* {'; '.join(dict.fromkeys(f.paper_says for f in specs))}.")
        out.append("")
        for f in specs:
            out.append(f"![{fig}](figures/link_budget/{f.stem}.png)")
        out.append("")
        sub = claims[claims.figure == fig]
        if sub.empty:
            out.append("No quantitative claim (a drawing of the geometry).")
        for _, c in sub.iterrows():
            kind = f" ({c.kind})" if "kind" in c else ""
            out.append(f"- **{c.verdict}**{kind} — {c.claim}. Evidence: {c.evidence}. Criterion: {c.criterion}.")
        out.append("")
    out += ["## All claims", "", md_table(claims.drop(columns=["quote"], errors="ignore")), ""]
    out += kinds_markdown(claims, DEMO_SCENARIOS)
    if tables:
        out += single_haps_markdown(tables.get("single_haps_drop"), tables.get("fig9_by_set"))
    out += criteria_audit_markdown(claims)

    out += ["## The paper's errata", "",
            "Each is implemented in its corrected form by default; the printed form is selectable where it "
            "can run, and the pipeline runs it (`results/errata/`) to measure what it changes. Runs marked "
            "'no safeguard' accept candidates without the feasibility check (`AOOptions(enforce_feasibility="
            "False)`, diagnostics only), so the violations the printed form produces become visible. Differences "
            "below the AO's stopping tolerance ξ (config `ao.tol`) times the sum rate are noise: the runs stop at "
            "slightly different points of the same plateau (compare `tol_paper`).", ""]
    rows = []
    for where, wrong, does, variant in ((e.where, e.problem, e.fix, e.variant) for e in ERRATA):
        if variant is not None and variant in set(errata.variant):
            e = errata[errata.variant == variant].iloc[0]
            delta = "-" if pd.isna(e.delta_vs_corrected_bps) else f"{e.delta_vs_corrected_bps:+.1f} bit/s"
            effect = (f"{e.status}; sum rate {fmt_rate(e.sum_rate_bps)} Mbit/s ({delta} vs corrected); "
                      f"{e.iterations} iterations; rejected candidates: {e.rejected_infeasible_candidates} "
                      f"infeasible, {e.rejected_worse_candidates} worse; final violations: {e.final_violations}")
            test = e.test
        else:
            effect, test = "-", "-"
        rows.append({"where": where, "what is wrong": wrong, "what the code does": does,
                     "test": test, "measured effect of the printed form": effect})
    out += [md_table(pd.DataFrame(rows)), "",
            "The errata runs in full:", "",
            md_table(pd.DataFrame({
                "variant": errata.variant, "what": errata.what, "status": errata.status,
                "sum rate [Mbit/s]": errata.sum_rate_bps.map(fmt_rate),
                "Δ vs corrected [bit/s]": errata.delta_vs_corrected_bps.map(
                    lambda x: "-" if pd.isna(x) else f"{x:+.1f}"),
                "iterations": errata.iterations, "P8 solves": errata.p8_solves,
                "rejected (infeasible / worse)": [f"{a} / {b}" for a, b in zip(
                    errata.rejected_infeasible_candidates, errata.rejected_worse_candidates)],
                "accepted infeasible steps": errata.accepted_infeasible_steps,
                "final violations (normalized)": errata.final_violations})),
            ""]

    rows = []
    for name, d in scn.to_dict().items():
        rows.append({"parameter": name, "symbol": d["symbol"], "value": f"{d['value']:.6g}", "unit": d["unit"],
                     "provenance": d["provenance"], "source / reason": d["source"]})
    for name, d in scn.derived().items():
        rows.append({"parameter": name, "symbol": d["symbol"], "value": f"{d['value']:.6g}", "unit": d["unit"],
                     "provenance": "derived", "source / reason": d["formula"]})
    out += ["## Parameters and their provenance", "",
            f"{sum(1 for n in SPECS if scn.provenance[n].kind == 'paper')} values come from the paper, "
            f"{sum(1 for n in SPECS if scn.provenance[n].kind == 'assumed')} are assumed (with the reason), "
            "the rest are derived.", "", md_table(pd.DataFrame(rows)), ""]
    out += ["## Which results depend on which assumed values", "",
            "Structural dependence read off the model; the measured one-at-a-time sensitivity of every verdict is "
            "in BEYOND.md (section 4):", "",
            md_table(pd.DataFrame(dependencies(scn), columns=["assumed values", "results that depend on them"])), ""]
    out += ["## Beyond the paper", "",
            "How far the AO's answer is from optimal (upper bound, multi-start, a second solver), how the AO "
            "scales, and how each verdict above depends on the assumed values: [BEYOND.md](BEYOND.md), written "
            "by `snakemake -c2 beyond`.", ""]
    import math

    h = scn.haps_altitude_m
    nadir_db = {r: 10 * math.log10(1 + (r / h) ** 2) for r in (scn.haps_radius_m, 5 * scn.haps_radius_m)}
    out += ["## Other modelling notes", "",
            "- C1 is an inequality in (P1), so the speed variable V_n may exceed the ground speed "
            "‖q_n − q_{n−1}‖/δ: below the minimum-power speed the UAV can 'loiter' at lower power. `slots.csv` "
            "reports both (`speed_mps`, `ground_speed_mps`); Fig. 8 plots V_n as the paper does.",
            "- The objective depends on q_n only through the beam centre, so with C4 and C6 slack the altitude "
            "is not unique; the altitude profile of Fig. 4 is the one the solver lands on.",
            "- The communication-only user stands at the HAPs beam centre (l. 1052), derived: the orbit centre, "
            "where the station-keeping HAPs aims its beam (Fig. 2). Were the beam instead nadir-pointing, the "
            "user would be at distance H, not √(H² + r²): at most 10 log10(1 + r²/H²) dB of user SNR apart ("
            + ", ".join(f"{v:.2f} dB at r = {r:g} m" for r, v in nadir_db.items())
            + "). The single-HAPs benchmark of Fig. 9 is solved on the bistatic run's beam centres (same scene).",
            ""]
    return "\n".join(out)


def write_reproduction(claims_csv, errata_csv, scn: Scenario, out_md, scenarios: dict | None = None,
                       sections: list | None = None, certificates: dict | None = None,
                       tables: dict | None = None) -> str:
    """REPRODUCTION.md from the claims of every scenario set; the body is the link-budget set's, and a
    section sets every other set beside it (``scenarios``: set -> its Scenario; ``sections``: Markdown files
    rendered by their studies' own rules, appended after it; ``certificates``: set -> its certificates.csv, see
    :mod:`reproisar.study.certify`)."""
    claims = io.read_table(claims_csv)
    if "scenario_set" in claims:
        link = claims[claims.scenario_set == "link_budget"].drop(columns=["scenario_set"])
    else:
        link = claims
    text = reproduction_markdown(link, io.read_table(errata_csv), scn, tables)
    if scenarios and len(scenarios) > 1 and "scenario_set" in claims:
        text += "\n".join(scenario_sets_markdown(claims, scenarios)) + "\n"
    for section in sections or []:
        text += Path(section).read_text().rstrip() + "\n\n"
    if tables and tables.get("consistency_by_set"):
        text += "\n".join(consistency_markdown(tables["consistency_by_set"])) + "\n"
    if tables and tables.get("imaging_by_set"):
        text += "\n".join(imaging_markdown(tables["imaging_by_set"])) + "\n"
    if tables and tables.get("thresholds_by_set"):
        text += "\n".join(thresholds_markdown(tables["thresholds_by_set"])) + "\n"
    if certificates:
        from .certificates import certificates_markdown, read_certificates

        text += "\n".join(certificates_markdown({s: read_certificates(p) for s, p in certificates.items()})) + "\n"
    Path(out_md).write_text(text)
    return text


def scenario_sets_markdown(claims: pd.DataFrame, scenarios: dict) -> list[str]:
    """The scenario sets side by side: verdicts per claim, and the parameters in which the sets differ."""
    sets = list(scenarios)
    wide = claims.pivot(index="claim_id", columns="scenario_set", values="verdict").reindex(
        columns=sets).reindex(claims.claim_id.drop_duplicates())
    out = ["## The scenario sets side by side", "",
           "Per set: " + " ".join(f"*{s}*: {headline(claims[claims.scenario_set == s])}" for s in sets), "",
           "The same figures under the link-budget assumptions and under each other set (see `config/config.yaml`, "
           "`scenario_sets`; `physical`, and `free_space` when built, are points chosen from the claim map, see "
           "its section below; each set's figures are in `figures/<set>/`). Every set is physical: noise at or "
           "above thermal, no gain beyond free space, any extra loss inside the attenuation budget, the "
           "communication-only user at the HAPs beam centre (the consistency section checks every run). The "
           "certified optimality gaps are in the last section.", "",
           md_table(wide.reset_index()), "", "### Where the sets differ", ""]
    base = scenarios[sets[0]]
    rows = []
    for s in sets[1:]:
        other = scenarios[s]
        for name, spec in SPECS.items():
            a, b = getattr(base, name), getattr(other, name)
            if a != b:
                rows.append({"set": s, "parameter": name, "unit": spec.unit, "link_budget": f"{a:.6g}",
                             s if len(sets) == 2 else "value": f"{b:.6g}",
                             "physical reading of its range": spec.valid.reason,
                             "source": other.provenance[name].source})
    out += [md_table(pd.DataFrame(rows)) if rows else "The sets use the same scenario parameters.", ""]
    return out


def _span(x: pd.Series) -> str:
    return f"{x.min():.2f}..{x.max():.2f}"


def consistency_markdown(by_set: dict) -> list[str]:
    """Every run's physical-consistency report (:mod:`reproisar.study.consistency`), counted per set."""
    rows = []
    for s, df in by_set.items():
        solved = df[df.n_slots.notna()] if "n_slots" in df else df.iloc[0:0]
        outside = solved[solved.scene_in_haps_footprint_slots < solved.n_slots] if len(solved) else solved
        rows.append({
            "set": s, "runs": len(df), "physical scenario": f"{int(df.physical.sum())} of {len(df)}",
            "noise above thermal [dB]": _span(df.noise_above_thermal_db),
            "loss beyond free space [dB]": _span(df.loss_beyond_free_space_db),
            "attenuation budget [dB]": _span(df.attenuation_budget_db),
            "user at beam centre": f"{int(df.comm_user_at_beam_centre.sum())} of {len(df)}",
            "scene inside the HAPs footprint at every slot": f"{len(solved) - len(outside)} of {len(solved)} solved",
            "largest off-boresight of the scene [deg]": (f"{solved.scene_max_off_boresight_deg.max():.1f} (half "
                                                          f"beamwidth {solved.haps_half_beamwidth_deg.max():.1f})"
                                                          if len(solved) else "-"),
            "C9 binds / C3 binds": (f"{int(solved.c9_binds.sum())} / {int(solved.c3_binds.sum())} runs"
                                    if len(solved) else "-"),
        })
    return ["## Physical consistency of every run", "",
            "Each run's `summary.json` carries a `consistency` report and each set's `consistency.csv` collects "
            "them: is the scenario physical (noise at or above k T0 B, the loss beyond free space inside "
            "[0, the attenuation budget of `reproisar.core.atmosphere`], the communication-only user at the HAPs "
            "beam centre), does the UAV's scene stay inside the HAPs half-power footprint (l. 1061), and which "
            "constraints bind.", "", md_table(pd.DataFrame(rows)), ""]


def beyond_markdown(bounds: pd.DataFrame, multistart: pd.DataFrame, crosscheck: pd.DataFrame,
                    long_apertures: pd.DataFrame, sensitivity: pd.DataFrame) -> str:
    import numpy as np

    n, w = long_apertures.n_slots.to_numpy(float), long_apertures.wall_s.to_numpy(float)
    k = float(np.polyfit(np.log(n), np.log(w), 1)[0])
    top = sensitivity.head(2).parameter.tolist()
    out = [
        "# Beyond the paper",
        "",
        "Written by `snakemake -c2 beyond` (rules in `workflow/rules/beyond.smk`); numbers from `results/beyond/`.",
        "",
        "## 1. How far from optimal: upper bound and gap",
        "",
        "The bound of `reproisar.solve.bounds` (user no closer than the HAPs nadir, and no closer than the UAV's beam "
        "can reach from its start with the propulsion budget; power by water-filling, sensing relaxed) is "
        "valid for every feasible point. Per sweep point of Fig. 5 (it is also drawn in Figs. 5 and 6):",
        "",
        md_table(pd.DataFrame({"T [s]": bounds.duration_s, "AO [Mbit/s]": bounds.isarac_sum_rate_bps.map(fmt_rate),
                                "upper bound [Mbit/s]": bounds.upper_bound_bps.map(fmt_rate),
                                "gap to bound": bounds.gap_to_bound_rel.map(lambda x: f"{x:.2e}")})),
        "",
        "## 2. Multi-start",
        "",
        f"The AO from {int(multistart.starts.iloc[0])} initial trajectories (headings × level/descend/climb × "
        "multiples of the minimum-power speed; `reproisar.study.beyond.start_family`):",
        "",
        md_table(pd.DataFrame({"T [s]": multistart.duration_s, "feasible starts": multistart.feasible_starts,
                                "min [Mbit/s]": multistart.min_bps.map(fmt_rate),
                                "max [Mbit/s]": multistart.max_bps.map(fmt_rate),
                                "spread": multistart.spread_rel.map(lambda x: f"{x:.2e}"),
                                "best start": multistart.best_start,
                                "best vs default start": multistart.best_gain_over_default_rel.map(
                                    lambda x: f"{x:+.2e}")})),
        "",
        "![multi-start](figures/beyond/multistart.png)",
        "",
        "## 3. A second solver on the trajectory subproblem",
        "",
        "(P3) with the true objective and the original constraints C1–C7 (headings = flight direction), at the "
        "AO's powers, solved by scipy's SLSQP (finite-difference gradients, `reproisar.study.beyond.crosscheck_p3`). "
        "Criterion: the AO's answer is stationary for (P3) if SLSQP started there cannot improve it by more "
        "than 1e-6 (relative) at a point feasible to 1e-6. The paper's AO freezes the headings inside a step, "
        "so its fixed point need not be stationary for (P3); `AOOptions(heading_model='linearized')` adds the "
        "first-order dependence of the beam centre on the heading (an extension of ours).",
        "",
        md_table(crosscheck[["n_slots", "ao_variant", "start", "ao_iterations", "slsqp_message",
                              "ao_sum_rate_bps", "slsqp_sum_rate_bps", "slsqp_minus_ao_rel",
                              "slsqp_worst_violation", "slsqp_violated"]]),
        "",
        "## 4. Sensitivity of each claim to the assumptions",
        "",
        "Every claim re-judged with one assumed parameter changed (all figure runs redone); a cell says whether "
        "the default verdict holds at every value tried, and where it flips. Sorted by the number of flips.",
        "",
        md_table(sensitivity),
        "",
        f"The two assumptions that matter most here: {', '.join(top)}.",
        "",
        "![sensitivity](figures/beyond/sensitivity.png)",
        "",
        "## 5. Long apertures",
        "",
        f"AO time vs N (T = 30 s, δ down to {long_apertures.slot_s.min():g} s): fitted ∝ N^{k:.2f}, against the "
        "N³ per solve of the paper's complexity analysis.",
        "",
        md_table(long_apertures),
        "",
        "![long apertures](figures/beyond/long_apertures.png)",
        "",
    ]
    return "\n".join(out)


def criteria_audit_markdown(claims: pd.DataFrame) -> list[str]:
    """The criteria audit: the sentence each claim encodes, the strength words, and what changed."""
    out = ["## The criteria and the sentences they encode", "",
           f"Each claim quotes the sentence(s) of Section IV (lines {SECTION_IV_LINES[0]}–{SECTION_IV_LINES[1]} of the "
           f"paper's LaTeX source) or of the Conclusion (up to line {QUOTED_LINES[1]}) it encodes, with their line; "
           "`tests/test_claims.py` checks every quote verbatim. The criteria were audited and committed before any "
           "claim map was drawn; a map never changes them. The paper's strength words map to one threshold "
           "each, everywhere:", ""]
    out += [f"- **{k}** = {v:g}: {why}" for k, (v, why) in STRENGTH.items()]
    out += ["", md_table(claims[["claim_id", "quote", "criterion"]]) if "quote" in claims else "", ""]
    for number, heading, why in AUDITS:
        changes = [{"claim": cid, "before": b, "after": a, "the sentence that motivated it": w}
                   for cid, r in REGISTRY.items() for n, b, a, w in r.changes if n == number]
        out += [f"### {heading}", "", *([why, ""] if why else []), md_table(pd.DataFrame(changes)), ""]
    return out
