"""REPRODUCTION.md's two pages (the summary and the figure-by-figure section) and the study pages on the claims
themselves (their kinds, criteria and errata, the parameters, the sets side by side), each a template of
``output/templates`` filled by a context builder here from the pipeline's tables.

A builder formats numbers and tables; it holds no prose (the templates do). The ``reproduction`` rule
concatenates the summary and the figures into REPRODUCTION.md (:func:`reproisar.jobs.reproduction.concatenate`).
"""

from __future__ import annotations

import math
from typing import Any, Mapping

import pandas as pd

from ...core.constants import SPEED_OF_LIGHT_MPS
from ...core.parameters import SPECS
from ...core.scenario import Scenario
from ...study.claims import FUTURE_WORK, NOT_REPRODUCED, NOT_TESTABLE, REGISTRY, REPRODUCED
from ...study.coordinates import user_snr_at_pmax_db
from ...study.criteria import AUDITS, QUOTED_LINES, SECTION_IV_LINES, STRENGTH
from ...study.errata import ERRATA
from ...study.kinds import DISCRIMINATING, STRUCTURAL, UNCLASSIFIED, UNREACHABLE
from ...study.start_settings import CLASSES
from .. import io
from ..figures import FIGURES, figures_of
from ..markdown import fmt_rate, md_table
from . import page, pages

#: the verdict marks of the figure pages
MARKS = {REPRODUCED: "✓", NOT_REPRODUCED: "✗", NOT_TESTABLE: "–", "error": "!"}
#: the summary table's marks of a claim's class over the start ensemble (report/start_ensemble.md)
CLASS_MARKS = dict(zip(CLASSES, ("✓", "✗", "†", "≈", "–")))
#: the summary table's evidence: its first clause, at most this many words
EVIDENCE_WORDS = 12


def _claims(path, scenario_set: str | None = None) -> pd.DataFrame:
    """results/claims.csv, all sets or one (without its scenario_set column)."""
    claims = io.read_table(path)
    if scenario_set is None or "scenario_set" not in claims:
        return claims
    return claims[claims.scenario_set == scenario_set].drop(columns=["scenario_set"]).reset_index(drop=True)


def _short(evidence: str) -> str:
    first = str(evidence).split("; ")[0]
    words = first.split()
    return " ".join(words[:EVIDENCE_WORDS]) + (" …" if len(words) > EVIDENCE_WORDS else "")


def _margin(c) -> str:
    """A claim's margin in the summary: the best solution's, or for a claim about Algorithm 1's path (judged per
    start, no best solution) the documented start's."""
    m = c.best_margin if pd.notna(c.best_margin) else c.margin
    return "" if pd.isna(m) else f"{m:.3g}"


def counts(claims: pd.DataFrame) -> dict[str, Any]:
    """How many claims of each kind are testable and how many reproduced (the headline; its prose is the
    ``headline`` macro of ``templates/macros.md.j2``)."""
    ok = claims.verdict == "reproduced"
    testable = claims.verdict != "not testable"
    kind = claims.kind if "kind" in claims else pd.Series(UNCLASSIFIED, index=claims.index)
    n = {k: int((testable & (kind == k)).sum()) for k in (DISCRIMINATING, STRUCTURAL, UNREACHABLE, UNCLASSIFIED)}
    r = {k: int((ok & (kind == k)).sum()) for k in n}
    return {"n": n, "reproduced": r, "not_testable": int((~testable).sum()), "total": len(claims)}


# ------------------------------------------------------------------------------------------ REPRODUCTION.md
@page("summary", "Summary", 0, reads={"claims": "results/claims.csv"}, study=False)
def summary_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """The first screen: each set's classes over the AO's start ensemble (holds and fails counted, the claims that
    rest on the start or lie within resolution named), one row per claim with its class in each set, and the study
    pages."""
    claims = _claims(inputs["claims"])
    sets = list(params["sets"])
    by_set = {s: claims[claims.scenario_set == s].set_index("claim_id") for s in sets}
    main = by_set[sets[0]]
    rows = []
    for cid, r in REGISTRY.items():
        c = main.loc[cid]
        rows.append({"figure": r.figure, "claim": f"`{cid}`", "kind": r.kind,
                     **{s: CLASS_MARKS.get(by_set[s]["class"].get(cid, "error"), "!") for s in sets},
                     "margin": _margin(c),
                     "evidence": _short(c.evidence)})
    classes = {s: {k: [f"`{c}`" for c in by_set[s].index[by_set[s]["class"] == k]] for k in CLASS_MARKS}
               for s in sets}
    return {"sets": sets, "classes": classes, "starts": int(main.starts.iloc[0]), "marks": CLASS_MARKS,
            "table": md_table(pd.DataFrame(rows)), "pages": [(p, pages()[p].title) for p in params["pages"]]}


# it links the figures (rule all builds them) and reads none of them
@page("figures", "Figure by figure", 1, reads={"claims": "results/claims.csv"}, study=False)
def figures_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Figure by figure: what the paper says, the figure, and each claim with its sentence, criterion, verdict."""
    sets = list(params["sets"])
    claims = _claims(inputs["claims"], sets[0]).set_index("claim_id")
    figures = []
    for label in dict.fromkeys(f.label for f in FIGURES.values()):
        specs = figures_of(label)
        figures.append({
            "label": label, "paper": "; ".join(dict.fromkeys(f.paper_says for f in specs)),
            "images": [f"figures/{sets[0]}/{f.stem}.png" for f in specs],
            "claims": [{"id": cid, "kind": r.kind, "claim": r.claim, "quote": r.quote, "criterion": r.criterion,
                        "verdict": claims.loc[cid, "verdict"], "evidence": claims.loc[cid, "evidence"]}
                       for cid, r in REGISTRY.items() if r.figure == label]})
    return {"set": sets[0], "figures": figures}


# ------------------------------------------------------------------------------------------------ study pages
@page("kinds", "What kind of evidence each claim is", 10, reads={"claims": "results/claims.csv"})
def kinds_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Every claim's kind with its derivation or its demonstration scenarios, and those scenarios."""
    from ...study.demonstrations import DEMO_SCENARIOS

    claims = _claims(inputs["claims"], next(iter(params["sets"]))).set_index("claim_id")
    rows = [{"claim": cid, "kind": r.kind, "verdict here": claims.loc[cid, "verdict"],
             "about": r.about if r.about == "optimum" else f"path (from {r.path_share:.0%} of the starts)",
             "over the starts": claims.loc[cid, "class"],
             "why (derivation, or what decides it)": r.reason,
             "demonstrations": f"holds in {r.demonstrations[0]}, fails in {r.demonstrations[1]}"
             if r.demonstrations else ""} for cid, r in REGISTRY.items()]
    scen = pd.DataFrame([{"scenario": n, **{k: f"{v:.4g}" for k, v in o.items()}}
                         for n, o in DEMO_SCENARIOS.items()]).fillna("default")
    future = [{"claim": cid, "kind": r.kind, "judged on": f"`results/<set>/{r.table}.csv`",
               "why (derivation, or what decides it)": r.reason,
               "demonstrations": f"holds in the {r.demonstrations[0]} set's design, fails in the "
                                 f"{r.demonstrations[1]} set's" if r.demonstrations else ""}
              for cid, r in FUTURE_WORK.items()]
    return {"kinds": md_table(pd.DataFrame(rows)), "scenarios": md_table(scen),
            "future_work": md_table(pd.DataFrame(future))}


@page("criteria", "The criteria and the sentences they encode", 20)
def criteria_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """The sentence each claim encodes, the strength words, and every audit's changes."""
    quotes = pd.DataFrame([{"claim": cid, "quote": r.quote, "criterion": r.criterion} for cid, r in REGISTRY.items()])
    audits = [{"heading": heading, "why": why,
               "table": md_table(pd.DataFrame([{"claim": cid, "before": b, "after": a,
                                                "the sentence that motivated it": w}
                                               for cid, r in REGISTRY.items() for n, b, a, w in r.changes
                                               if n == number]))}
              for number, heading, why in AUDITS]
    readings = pd.DataFrame([{"claim": cid, "reading": r.reading[0], "a failure means": r.reading[1]}
                             for cid, r in REGISTRY.items() if r.reading])
    return {"lines": SECTION_IV_LINES, "last_line": QUOTED_LINES[1],
            "strength": [(k, f"{v:g}", why) for k, (v, why) in STRENGTH.items()], "quotes": md_table(quotes),
            "readings": md_table(readings), "audits": audits}


@page("errata", "The paper's errata", 90, reads={"errata": "results/errata/errata_effects.csv"})
def errata_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Each erratum with the measured effect of its printed form, and every errata run."""
    errata = io.read_table(inputs["errata"])
    rows = []
    for e in ERRATA:
        effect, test = "-", "-"
        if e.variant is not None and e.variant in set(errata.variant):
            r = errata[errata.variant == e.variant].iloc[0]
            delta = "-" if pd.isna(r.delta_vs_corrected_bps) else f"{r.delta_vs_corrected_bps:+.1f} bit/s"
            effect = (f"{r.status}; sum rate {fmt_rate(r.sum_rate_bps)} Mbit/s ({delta} vs corrected); "
                      f"{r.iterations} iterations; rejected candidates: {r.rejected_infeasible_candidates} "
                      f"infeasible, {r.rejected_worse_candidates} worse; final violations: {r.final_violations}")
            test = r.test
        rows.append({"where": e.where, "what is wrong": e.problem, "what the code does": e.fix, "test": test,
                     "measured effect of the printed form": effect})
    runs = pd.DataFrame({
        "variant": errata.variant, "what": errata.what, "status": errata.status,
        "sum rate [Mbit/s]": errata.sum_rate_bps.map(fmt_rate),
        "Δ vs corrected [bit/s]": errata.delta_vs_corrected_bps.map(lambda x: "-" if pd.isna(x) else f"{x:+.1f}"),
        "iterations": errata.iterations, "P8 solves": errata.p8_solves,
        "rejected (infeasible / worse)": [f"{a} / {b}" for a, b in zip(errata.rejected_infeasible_candidates,
                                                                        errata.rejected_worse_candidates)],
        "accepted infeasible steps": errata.accepted_infeasible_steps,
        "final violations (normalized)": errata.final_violations})
    return {"errata": md_table(pd.DataFrame(rows)), "runs": md_table(runs)}


@page("parameters", "Parameters, their provenance, and which results depend on them", 100)
def parameters_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """Every parameter with its provenance, the numbers of the dependence notes, and the modelling notes'."""
    from ...study.config import base_scenario

    scn: Scenario = base_scenario({"scenario": dict(params["scenario"])})
    rows = [{"parameter": n, "symbol": d["symbol"], "value": f"{d['value']:.6g}", "unit": d["unit"],
             "provenance": d["provenance"], "source / reason": d["source"]} for n, d in scn.to_dict().items()]
    rows += [{"parameter": n, "symbol": d["symbol"], "value": f"{d['value']:.6g}", "unit": d["unit"],
              "provenance": "derived", "source / reason": d["formula"]} for n, d in scn.derived().items()]
    kinds = [scn.provenance[n].kind for n in SPECS]
    h = scn.haps_altitude_m
    b_c5 = SPEED_OF_LIGHT_MPS / (scn.range_resolution_min_m * math.sin(scn.observation_angle_rad))  # C5's edge [Hz]
    return {"table": md_table(pd.DataFrame(rows)), "n_paper": kinds.count("paper"),
            "n_assumed": kinds.count("assumed"), "user_snr_db": f"{user_snr_at_pmax_db(scn):.1f}",
            "p_max_w": f"{scn.p_max_w:g}", "knee_w": f"{scn.isarac_energy_j / scn.duration_s:g}",
            "b_c5_mhz": f"{b_c5 / 1e6:.1f}",
            "b_mhz": f"{scn.signal_bandwidth_hz / 1e6:g}",
            "nadir": [(f"{r:g}", f"{10 * math.log10(1 + (r / h) ** 2):.2f}")
                      for r in (scn.haps_radius_m, 5 * scn.haps_radius_m)]}


def _span(x: pd.Series) -> str:
    return f"{x.min():.2f}..{x.max():.2f}"


@page("sets", "The scenario sets side by side, and the physical consistency of every run", 30,
      reads={"claims": "results/claims.csv", "consistency": "{tables}/consistency.csv"})
def sets_context(inputs: Mapping[str, Any], params: Mapping[str, Any]) -> dict[str, Any]:
    """The scenario sets side by side (verdicts, the parameters in which they differ) and every run's physical
    consistency, per set."""
    from ...study.config import base_scenario

    claims = _claims(inputs["claims"])
    sets = list(params["sets"])
    scns = {s: base_scenario({"scenario": dict(o)}) for s, o in params["sets"].items()}
    wide = claims.pivot(index="claim_id", columns="scenario_set", values="verdict").reindex(
        columns=sets).reindex(list(REGISTRY))
    base, rows = scns[sets[0]], []
    for s in sets[1:]:
        for name, spec in SPECS.items():
            a, b = getattr(base, name), getattr(scns[s], name)
            if a != b:
                rows.append({"set": s, "parameter": name, "unit": spec.unit, sets[0]: f"{a:.6g}", "value": f"{b:.6g}",
                             "physical reading of its range": spec.valid.reason,
                             "source": scns[s].provenance[name].source})
    consistency = []
    for s, path in zip(sets, inputs["consistency"]):
        df = io.read_table(path)
        solved = df[df.n_slots.notna()] if "n_slots" in df else df.iloc[0:0]
        outside = solved[solved.scene_in_haps_footprint_slots < solved.n_slots] if len(solved) else solved
        consistency.append({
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
                                    if len(solved) else "-")})
    return {"headlines": {s: counts(claims[claims.scenario_set == s]) for s in sets},
            "verdicts": md_table(wide.reset_index()), "differ": md_table(pd.DataFrame(rows)) if rows else "",
            "consistency": md_table(pd.DataFrame(consistency))}
