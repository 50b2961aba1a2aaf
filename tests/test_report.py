import pandas as pd

from reproisar.core.scenario import Scenario
from reproisar.jobs.judging import verdicts_html
from reproisar.output.figures import FIGURES
from reproisar.output.report import reproduction_markdown
from reproisar.study.claims import REGISTRY, evaluate


def test_reproduction_markdown_holds_claims_errata_and_parameters():
    claims = evaluate({})
    errata = pd.DataFrame([{"variant": "eq25_paper", "erratum": "eq (25)", "what": "w", "status": "converged",
                            "sum_rate_bps": 1.0e9, "delta_vs_corrected_bps": 12.5, "iterations": 5, "p8_solves": 6,
                            "rejected_infeasible_candidates": 1, "rejected_worse_candidates": 2,
                            "accepted_infeasible_steps": 0, "final_violations": "none", "test": "tests/x.py::t"}])
    md = reproduction_markdown(claims, errata, Scenario())
    assert f"({len(REGISTRY)} claims in all)" in md and "discriminating claims reproduced" in md
    for f in FIGURES.values():
        assert f"### {f.label}" in md and f"figures/link_budget/{f.stem}.png" in md
    assert "+12.5 bit/s" in md and "tests/x.py::t" in md
    assert "isarac_energy_j" in md and "1.5 kJ" in md and "assumed" in md and "derived" in md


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
