import re

import pandas as pd
import pytest

from reproisar.jobs.judging import verdicts_html
from reproisar.jobs.report import write_page
from reproisar.jobs.reproduction import concatenate
from reproisar.output import io
from reproisar.output.figures import FIGURES
from reproisar.output.pages import pages
from reproisar.study.claims import REGISTRY, evaluate

SETS = {"link_budget": {}, "other": {"p_max_w": 55.0}}
PAGES = pages()
PARAMS = {"sets": SETS, "pages": [p for p, s in PAGES.items() if s.study], "scenario": {}}


@pytest.fixture
def claims_csv(tmp_path):
    c = evaluate({})
    path = tmp_path / "claims.csv"
    io.write_table(pd.concat([c.assign(scenario_set=s) for s in SETS], ignore_index=True), path)
    return path


@pytest.fixture
def start_csvs(tmp_path):
    """Each set's start-control table: in the second set, the first claim's verdict moves from one start."""
    from reproisar.study.start_control import start_control

    base = evaluate({})
    first = base.claim_id.iloc[0]
    paths = []
    for i, s in enumerate(SETS):
        moved = base.assign(verdict=[("reproduced" if c == first and i else v) for c, v in zip(base.claim_id,
                                                                                                base.verdict)])
        io.write_table(start_control({}, base, lambda cfg: moved), tmp_path / f"start_{s}.csv")
        paths.append(tmp_path / f"start_{s}.csv")
    return paths, first


def test_the_summary_has_one_row_per_claim_and_each_set_s_verdict(claims_csv, start_csvs, tmp_path):
    md = write_page("summary", {"claims": claims_csv, "start": start_csvs[0]}, PARAMS, tmp_path / "summary.md")
    assert f"({len(REGISTRY)} claims in all)" in md and "discriminating claims reproduced" in md
    rows = [line for line in md.splitlines() if line.startswith("| Fig.")]
    assert len(rows) == len(REGISTRY) and all(line.count("–") >= 2 for line in rows)  # not testable in both sets
    # the second set's first claim moves with the start: marked there only, and counted in its headline
    assert [line.count("†") for line in rows] == [1] + [0] * (len(rows) - 1)
    assert f"`{start_csvs[1]}` | " in rows[0] and "| –† |" in rows[0]
    assert "0 of its verdicts rest on the AO's start" in md and "1 of its verdicts rest on the AO's start" in md
    for p in PARAMS["pages"]:
        assert f"(report/{p}.md)" in md


def test_the_figure_page_names_each_claim_once_with_its_quote_and_figure(claims_csv, tmp_path):
    md = write_page("figures", {"claims": claims_csv}, PARAMS, tmp_path / "figures.md")
    for f in FIGURES.values():
        assert f"### {f.label}" in md and f"figures/link_budget/{f.stem}.png" in md
    for cid, r in REGISTRY.items():
        assert md.count(f"`{cid}`") == 1 and r.quotes[0][1] in md, cid


def test_reproduction_md_names_each_claim_at_most_twice(claims_csv, start_csvs, tmp_path):
    parts = [tmp_path / f"{p}.md" for p in ("summary", "figures")]
    for part in parts:
        write_page(part.stem, {"claims": claims_csv, "start": start_csvs[0]}, PARAMS, part)
    md = concatenate(parts, tmp_path / "REPRODUCTION.md")
    named = {cid: len(re.findall(rf"\b{cid}\b", md)) for cid in REGISTRY}
    assert max(named.values()) <= 2, {c: n for c, n in named.items() if n > 2}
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
    1 500 words, the whole within 8 000, and each claim named at most twice (its row and its figure's bullet)."""
    from pathlib import Path

    md = (Path(__file__).resolve().parents[1] / "REPRODUCTION.md").read_text(encoding="utf-8")
    assert len(md.split("\n## ")[0].split()) <= 1500 and len(md.split()) <= 8000
    named = {cid: len(re.findall(rf"\b{cid}\b", md)) for cid in REGISTRY}
    assert max(named.values()) <= 2, {c: n for c, n in named.items() if n > 2}
