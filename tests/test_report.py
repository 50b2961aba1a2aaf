import pandas as pd

from reproisar import jobs as pipeline
from reproisar.study.claims import CHECKS, evaluate
from reproisar.output.report import FIGURE_TEXT, reproduction_markdown
from reproisar.core.scenario import Scenario


def test_reproduction_markdown_holds_claims_errata_and_parameters():
    claims = evaluate({}, 1500.0)
    errata = pd.DataFrame([{"variant": "eq25_paper", "erratum": "eq (25)", "what": "w", "status": "converged",
                            "sum_rate_bps": 1.0e9, "delta_vs_corrected_bps": 12.5, "iterations": 5, "p8_solves": 6,
                            "rejected_infeasible_candidates": 1, "rejected_worse_candidates": 2,
                            "accepted_infeasible_steps": 0, "final_violations": "none", "test": "tests/x.py::t"}])
    md = reproduction_markdown(claims, errata, Scenario())
    assert f"of {len(CHECKS)} claims" in md
    for fig in FIGURE_TEXT:
        assert f"### {fig}" in md
    assert "+12.5 bit/s" in md and "tests/x.py::t" in md
    assert "isarac_energy_j" in md and "1.5 kJ" in md and "assumed" in md and "derived" in md


def test_figure_labels_match_claims_and_captions():
    labels = {lab for lab, _ in pipeline.FIGURE_CAPTIONS.values()}
    assert set(FIGURE_TEXT) == labels
    assert set(pipeline.FIGURE_CAPTIONS) == set(pipeline.FIGURES)
    assert {label for _, label, _ in CHECKS.values()} <= labels
    assert set(evaluate({}, 1500.0).figure) <= labels


def test_verdicts_html_lists_only_that_figure(tmp_path):
    claims = pd.DataFrame([
        {"claim_id": "a", "figure": "Fig. 9(a)", "claim": "x", "evidence": "e", "criterion": "c",
         "verdict": "reproduced"},
        {"claim_id": "b", "figure": "Fig. 9(b)", "claim": "y", "evidence": "e", "criterion": "c",
         "verdict": "not reproduced"}])
    claims.to_csv(tmp_path / "c.csv", index=False)
    html = pipeline.write_verdicts_html(tmp_path / "c.csv", "fig9a_sum_rate_vs_snrmin", tmp_path / "v.html")
    assert ">x<" in html and ">y<" not in html
