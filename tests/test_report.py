import re

import pandas as pd
import pytest

from reproisar.jobs.judging import merge_claims, verdicts_html
from reproisar.jobs.report import write_page
from reproisar.jobs.reproduction import concatenate
from reproisar.output import io
from reproisar.output.figures import FIGURES
from reproisar.output.pages import pages
from reproisar.study.claims import CLAIM_TABLES, REGISTRY, evaluate
from reproisar.study.start_ensemble import classify

SETS = {"link_budget": {}, "other": {"p_max_w": 55.0}}
PAGES = pages()
FIRST = next(iter(REGISTRY))  # a claim about Algorithm 1's path (fig3_monotone)
PARAMS = {"sets": SETS, "pages": [p for p, s in PAGES.items() if s.study], "scenario": {}}


def classified(moved: str | None = None) -> pd.DataFrame:
    """A set's start-ensemble table: every claim reproduced (margin 1) at the best solutions and from both starts,
    except ``moved``, not reproduced from the second start."""
    base = evaluate({}).assign(verdict="reproduced", margin=1.0)
    other = base.copy()
    if moved is not None:
        other.loc[other.claim_id == moved, ["verdict", "margin"]] = ["not reproduced", -0.5]
    starts = {"heading_0": base, "heading_120": other}
    return classify(base, starts, {s: {t: True for t in CLAIM_TABLES} for s in starts})


@pytest.fixture
def claims_csv(tmp_path):
    """results/claims.csv of two sets: every claim not testable at the documented start, and over the ensemble every
    claim holding, except in the second set the first claim (about Algorithm 1's path), which fails from one of the
    two starts: it rests on the start there."""
    sets, ensembles = [], []
    for i, s in enumerate(SETS):
        io.write_table(evaluate({}).assign(scenario_set=s), tmp_path / f"claims_{s}.csv")
        io.write_table(classified(FIRST if i else None), tmp_path / f"ensemble_{s}.csv")
        sets.append(tmp_path / f"claims_{s}.csv")
        ensembles.append(tmp_path / f"ensemble_{s}.csv")
    merge_claims(sets, ensembles, tmp_path / "claims.csv")
    return tmp_path / "claims.csv"


def test_the_summary_counts_holds_and_fails_and_names_the_claims_that_rest_on_the_start(claims_csv, tmp_path):
    md = write_page("summary", {"claims": claims_csv}, PARAMS, tmp_path / "summary.md")
    n = len(REGISTRY)
    assert f"**link_budget**: **{n} hold and 0 fail**" in md and f"**other**: **{n - 1} hold and 0 fail**" in md
    assert f"rest on the start: `{FIRST}`" in md and "rest on the start: none" in md
    rows = [line for line in md.splitlines() if line.startswith("| Fig.")]
    assert len(rows) == n and all(line.count("✓") >= 1 for line in rows)
    assert [line.count("†") for line in rows] == [1] + [0] * (n - 1)  # the second set's first claim only
    assert f"`{FIRST}` | " in rows[0] and "| ✓ | † |" in rows[0]
    for p in PARAMS["pages"]:
        assert f"(report/{p}.md)" in md


def test_merging_refuses_an_ensemble_of_other_claims(tmp_path):
    io.write_table(evaluate({}).assign(scenario_set="x"), tmp_path / "c.csv")
    io.write_table(classified().iloc[1:], tmp_path / "e.csv")
    with pytest.raises(SystemExit, match="its claims differ"):
        merge_claims([tmp_path / "c.csv"], [tmp_path / "e.csv"], tmp_path / "out.csv")


def test_the_figure_page_names_each_claim_once_with_its_quote_and_figure(claims_csv, tmp_path):
    md = write_page("figures", {"claims": claims_csv}, PARAMS, tmp_path / "figures.md")
    for f in FIGURES.values():
        assert f"### {f.label}" in md and f"figures/link_budget/{f.stem}.png" in md
    for cid, r in REGISTRY.items():
        assert md.count(f"`{cid}`") == 1 and r.quotes[0][1] in md, cid


def test_reproduction_md_names_each_claim_at_most_twice_besides_the_lists_apart(claims_csv, tmp_path):
    parts = [tmp_path / f"{p}.md" for p in ("summary", "figures")]
    for part in parts:
        write_page(part.stem, {"claims": claims_csv}, PARAMS, part)
    md = concatenate(parts, tmp_path / "REPRODUCTION.md")
    named = {cid: len(re.findall(rf"\b{cid}\b", md)) for cid in REGISTRY}
    # the summary's row and the figure section; a claim that rests on the start or lies within resolution is also
    # named in its set's line of the headline
    limit = {cid: 2 + (cid == FIRST) for cid in REGISTRY}
    assert all(named[c] <= limit[c] for c in REGISTRY), {c: n for c, n in named.items() if n > limit[c]}
    first = md.split("\n## ")[0]
    assert len(first.split()) <= 1500 and len(md.split()) <= 8000


def test_errata_and_parameter_pages(tmp_path):
    errata = pd.DataFrame([{"variant": "eq25_paper", "erratum": "eq (25)", "what": "w", "status": "converged",
                            "sum_rate_bps": 1.0e9, "delta_vs_corrected_bps": 12.5, "iterations": 5, "p8_solves": 6,
                            "rejected_infeasible_candidates": 1, "rejected_worse_candidates": 2,
                            "accepted_infeasible_steps": 0, "final_violations": "none", "test": "tests/x.py::t"}])
    io.write_table(errata, tmp_path / "errata.csv")
    md = write_page("errata", {"errata": tmp_path / "errata.csv"}, PARAMS, tmp_path / "errata.md")
    assert "+12.5 bit/s" in md and "tests/x.py::t" in md
    md = write_page("parameters", {}, PARAMS, tmp_path / "parameters.md")
    assert "isarac_energy_j" in md and "assumed" in md and "derived" in md


def test_a_page_without_a_builder_or_an_empty_part_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no page 'maps' rendered here"):
        write_page("maps", {}, PARAMS, tmp_path / "x.md")
    (tmp_path / "empty.md").write_text("  \n")
    with pytest.raises(ValueError, match="empty report part"):
        concatenate([tmp_path / "empty.md"], tmp_path / "out.md")


def test_every_claim_belongs_to_a_figure():
    labels = {f.label for f in FIGURES.values()}
    assert {r.figure for r in REGISTRY.values()} <= labels


def test_verdicts_html_lists_only_that_figure(tmp_path):
    claims = pd.DataFrame([
        {"claim_id": "a", "figure": "Fig. 9(a)", "claim": "x", "evidence": "e", "criterion": "c",
         "verdict": "reproduced"},
        {"claim_id": "b", "figure": "Fig. 9(b)", "claim": "y", "evidence": "e", "criterion": "c",
         "verdict": "not reproduced"}])
    html = verdicts_html(claims, "fig9a_sum_rate_vs_snrmin")
    assert ">x<" in html and ">y<" not in html


def test_the_committed_reproduction_md_keeps_its_limits():
    """The REPRODUCTION.md the pipeline wrote: its first screen (to the first ## after the headline table) within
    1 500 words, the whole within 8 000, and each claim named at most twice (its row and its figure's bullet) besides
    the headline's lists apart (a set's claims that rest on the start or lie within resolution)."""
    from pathlib import Path

    md = (Path(__file__).resolve().parents[1] / "REPRODUCTION.md").read_text(encoding="utf-8")
    assert len(md.split("\n## ")[0].split()) <= 1500 and len(md.split()) <= 8000
    headline = md.split("\n| figure |")[0].split("start ensemble")[-1]  # the sets' lines above the table
    named = {cid: len(re.findall(rf"\b{cid}\b", md)) - len(re.findall(rf"\b{cid}\b", headline)) for cid in REGISTRY}
    assert max(named.values()) <= 2, {c: n for c, n in named.items() if n > 2}
