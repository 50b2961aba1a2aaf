"""The claim map's page of the report (report/maps.md): the template ``templates/maps.md.j2`` filled from the
map's tables (every number comes from a table; the prose lives in the template). Its own rule (``map_page``)
renders it, so its builder lives here, beside the map's other output code, and out of the closure of the other
pages (it reads the map's findings, whose module imports the map's judge)."""

from __future__ import annotations

import math
from typing import Any, Mapping

import pandas as pd

from ..study import map_findings as F
from ..study import map_refine as R
from ..study.intervals import CONFIDENCE, wilson_interval
from ..study.map_dependence import ROUND_OFF, START
from ..study.maps import NAMES
from .markdown import md_table, render
from .pages.maps import PAGE


def _where(r: Mapping[str, Any]) -> str:
    return (f"user SNR at P_max {r['user_snr_at_pmax_db']:.1f} dB, κ = {r['kappa']:.3f}, floor scale "
            f"{r['floor_scale_db']:.1f} dB, start {r['start_distance_m']:.0f} m from the orbit centre at "
            f"{r['start_bearing_rad']:.2f} rad, r = {r['haps_radius_m']:.0f} m, SNR_min {r['snr_min_db']:.1f} dB")


def _pct(x: float) -> str:
    return f"{100 * x:.0f}"


def map_section(t: Mapping[str, pd.DataFrame], map_cfg: Mapping[str, Any], points: pd.DataFrame,
                n_disc: int, near_k: int) -> str:
    """The section's Markdown from the map's tables ``t`` (coordinates, claims, boundaries, largest, robustness,
    pairs, chosen) and its points."""
    rob, chosen = t["robustness"].set_index("point"), dict(zip(t["chosen"].scenario_set, t["chosen"].point))
    at = points.set_index("point")

    counted = ({r.scenario_set: r.round_off_counted if isinstance(r.round_off_counted, str) else ""
                for r in t["chosen"].itertuples()} if "round_off_counted" in t["chosen"] else {})

    def about(p: int, name: str | None = None) -> dict[str, Any]:
        r, row = rob.loc[p], at.loc[p]
        return {"point": p, "holding": int(r.holding), "where": _where(row), "neighbours": int(r.neighbours),
                "radius_pct": f"{100 * r.radius:g}", "keep_pct": _pct(r.keep_every_verdict),
                "count_pct": _pct(r.keep_count), "loss": f"{r.extra_loss_db:.1f}",
                "every_start": int(r.holds_every_start), "region_pct": _pct(r.region_share),
                "region": bool(r.region), "fails": int(r.fails_every_start), "within": int(r.within_resolution),
                "rests": int(r.rests_on_start),
                "round_off": r.round_off_changed if isinstance(r.round_off_changed, str) and r.round_off_changed
                else "", "counted": counted.get(name, "") if name else "", "counted_known": name in counted,
                "claims": r.region_claims if isinstance(r.region_claims, str) else ""}

    edge = {r.scenario_set: {**about(int(r.knife_edge)), "same": int(r.knife_edge) == int(r.chosen)}
            for r in t["knife_edge"].itertuples()}
    def share_interval(p: int) -> str:
        """The Wilson interval of a point's region share, from its count of neighbours keeping the claims."""
        r = rob.loc[p]
        n = int(r.neighbours)
        lo, hi = wilson_interval(int(round(float(r.region_share) * n)), n) if n and pd.notna(r.region_share) \
            else (math.nan, math.nan)
        return f"{_pct(lo)}–{_pct(hi)} %"

    held = [{**about(int(r.point)), "against": r.against, "beats": bool(r.beats_chosen),
             "interval": share_interval(int(r.point)), "chosen_interval": share_interval(int(r.chosen)),
             "chosen_pct": _pct(rob.loc[int(r.chosen)].region_share), "larger_share": bool(r.larger_share),
             "same_count": int(r.holds_every_start) == int(r.chosen_holds_every_start),
             "more": int(r.holds_every_start) > int(r.chosen_holds_every_start), "share_p": f"{float(r.share_p):.2g}"}
            for r in t["hold_out"].itertuples()]
    cand = rob.reset_index()
    cand_table = cand.assign(
        share=[_pct(x) + " %" if pd.notna(x) else "—" for x in cand.region_share],
        every=[int(x) if x >= 0 else "—" for x in cand.holds_every_start],
        changed=[x if isinstance(x, str) and x else "none" for x in cand.round_off_changed])[
        ["point", "pool", "round", "holding", "every", "share", "region", "changed"]].rename(
        columns={"holding": "hold (documented start)", "every": "hold (every start)",
                 "share": "neighbours keeping them", "region": f"region (≥ {_pct(F.REGION_SHARE)} %)",
                 "changed": "changed by round-off"})

    coords = t["coordinates"].assign(lowest=lambda d: [f"{v:.4g}" for v in d["min"]],
                                     highest=lambda d: [f"{v:.4g}" for v in d["max"]])
    coords = coords[["label", "unit", "carried_by", "lowest", "highest"]].rename(
        columns={"label": "coordinate", "carried_by": "carried by"})
    b = t["boundaries"].sort_values(["claim_id", "distance"]).drop_duplicates("claim_id").set_index("claim_id")
    regions = []
    for r in t["claims"].itertuples():
        if not r.judged:
            continue
        bound = ""
        if r.claim_id in b.index:
            x = b.loc[r.claim_id]
            bound = (f"{x.distance:.3f} (from {x.first_distance:.3f}); SNR {x.user_snr_at_pmax_db_hold:.1f} / "
                     f"{x.user_snr_at_pmax_db_fail:.1f} dB")
        region = ("" if not r.holds else f"SNR {r.user_snr_at_pmax_db_min:.1f}..{r.user_snr_at_pmax_db_max:.1f} dB, "
                  f"κ {r.kappa_min:.3f}..{r.kappa_max:.3f}")
        regions.append({"claim": r.claim_id, "judged": r.judged, "holds": r.holds, "share": f"{r.share:.0%}",
                        "region": region, "boundary": bound})
    nowhere = ", ".join(f"`{r.claim_id}`" for r in t["claims"].itertuples() if r.judged and not r.holds)
    p = t["pairs"]
    never = p[(p.both_hold == 0) & (p.a_holds > 0) & (p.b_holds > 0)]
    never = never.assign(closest=[f"point {int(a)}, margin {m:.3g}" for a, m in
                                  zip(never.closest_miss_point, never.closest_miss_margin)])
    never = never[["claim_a", "claim_b", "a_holds", "b_holds", "near_both", "closest"]].rename(
        columns={"a_holds": "a holds at", "b_holds": "b holds at", "near_both": "near both", "closest": "closest miss"})
    dep = t["dependence"]
    control, start = (_control(dep, name) for name in (ROUND_OFF, START))
    shown = dep.assign(share=[f"{x:.0%}" if pd.notna(x) else "—" for x in dep.share_changed],
                       p=[f"{x:.2g}" if pd.notna(x) else "—" for x in dep.p_vs_controls],
                       beyond=[b if isinstance(b, str) and b else "—" for b in dep.beyond_controls])[
        ["parameter", "moves", "not_held", "changed", "share", "p", "beyond", "claims_changed"]].rename(
        columns={"not_held": "not held", "share": "share changed", "p": "p vs controls",
                 "beyond": "beyond the controls", "claims_changed": "claims changed (moves)"})
    raw = dep[~dep.parameter.isin(F.CONTROLS)]
    beyond = [r.parameter for r in raw.itertuples() if r.beyond_controls == "yes"]
    stages = points.stage.value_counts()
    return render("maps.md.j2", title=PAGE.title,

        n_points=len(points), design=int(stages.get("design", 0)), seed=map_cfg["seed"],
        rounds=int(map_cfg["refine"]["steps"]), n_pairs=int(t["boundaries"].shape[0]),
        n_robust=int(points.stage.str.startswith("robust").sum()), n_candidates=len(rob), n_disc=n_disc,
        robust_rounds=int(map_cfg["robustness"]["rounds"]),
        coordinates=md_table(coords), best=about(int(chosen["physical"]), "physical"),
        confidence=f"{100 * CONFIDENCE:g} %",
        free=about(int(chosen["free_space"]), "free_space") if "free_space" in chosen else None,
        edge=edge, held=held, hold_every=R.HOLD_OUT_EVERY, hold_level=F.HOLD_OUT_LEVEL, region_pct=_pct(F.REGION_SHARE),
        candidates=md_table(cand_table), n_coords=len(NAMES),
        pipeline=({r.scenario_set: (r.pipeline_differs if isinstance(r.pipeline_differs, str) else "")
                   for r in t["chosen"].itertuples()} if "pipeline_differs" in t["chosen"] else None),
        regions=md_table(pd.DataFrame(regions)), nowhere=nowhere, near_k=near_k,
        never=md_table(never) if len(never) else "",
        dep_points=int(map_cfg["dependence"]["points"]), round_off=ROUND_OFF, start_name=START,
        dependence=md_table(shown) if len(shown) else "No move was judged.", control=control, start=start,
        compared=len(raw) > 0 and (control is not None or start is not None),
        beyond=", ".join(f"`{b}`" for b in beyond), level=F.EXCEEDS_LEVEL)


def _control(dep: pd.DataFrame, name: str) -> dict[str, Any] | None:
    """A control's row of the dependence table as the page shows it (None if the map has no such move)."""
    if name not in set(dep.parameter):
        return None
    r = dep.set_index("parameter").loc[name]
    return {"pct": _pct(r.share_changed) if pd.notna(r.share_changed) else "—", "changed": int(r.changed),
            "judged": int(r.moves - r.not_held), "claims": r.claims_changed or "none"}
