"""The calibration search on a tiny configuration: seeded, every candidate kept, the best written as a
scenario set that loads, and the compatibility of the claims read off the candidates."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from reproisar.core.scenario import Scenario
from reproisar.jobs.calibration import write_calibrated
from reproisar.study import calibration as K
from reproisar.study import config as C
from reproisar.study.claims import CHECKS

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def cfg():
    full = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    tiny = yaml.safe_load((REPO / "tests" / "data" / "tiny_config.yaml").read_text())
    keep = ("rho0_db", "haps_radius_m", "processing_gain", "fig9_snr_max_db")
    cal = {**full["calibration"], "sobol_log2": 1, "refine": 1, "refine_centres": 1,
           "parameters": {k: full["calibration"]["parameters"][k] for k in keep}}
    return C.validate_config({**full, **tiny, "calibration": cal})


@pytest.fixture(scope="module")
def candidates(cfg):
    return K.search(cfg)


def test_every_candidate_is_kept_with_every_verdict_and_margin(candidates, cfg):
    assert list(candidates.stage) == ["sobol"] * 3 + ["refine"]
    assert candidates.candidate.tolist() == [0, 1, 2, 3]
    for cid in CHECKS:
        assert candidates[f"verdict_{cid}"].isin(["reproduced", "not reproduced", "not testable"]).all()
        assert f"margin_{cid}" in candidates
    assert (candidates.error == "").all()
    assert candidates.departure.iloc[0] == 0.0  # candidate 0 is the link-budget set itself
    gaps = candidates.max_gap_to_bound_rel.dropna()
    assert len(gaps) and (gaps >= -1e-9).all()  # the bound is valid: the AO never beats it
    counts = pd.DataFrame({c: candidates[f"verdict_{c}"] == "reproduced" for c in CHECKS}).sum(axis=1)
    assert (counts == candidates.reproduced).all()


def test_the_design_is_seeded(cfg):
    from scipy.stats import qmc

    dims = K.dimensions(cfg)
    a = qmc.Sobol(len(dims), scramble=True, seed=cfg["calibration"]["seed"]).random_base2(1)
    b = qmc.Sobol(len(dims), scramble=True, seed=cfg["calibration"]["seed"]).random_base2(1)
    assert np.array_equal(a, b)


def test_units_round_trip_and_grids_follow_their_end(cfg):
    for d in K.dimensions(cfg):
        for u in (0.0, 0.3, 1.0):
            assert d.unit(d.value(u)) == pytest.approx(u, abs=1e-12)
    dims = K.dimensions(cfg)
    c = K.candidate_config(cfg, dims, np.full(len(dims), 1.0))
    assert max(c["figures"]["fig9_snr_min_db"]) == pytest.approx(40.0) and len(c["figures"]["fig9_snr_min_db"]) == 11


def test_best_is_written_as_a_scenario_set_that_loads(candidates, cfg, tmp_path):
    best = K.rank(candidates).iloc[0]
    assert best.reproduced == candidates.reproduced.max()
    out = write_calibrated(cfg, best, tmp_path / "calibrated.yaml")
    s = Scenario.from_dict(out["scenario"])
    assert s.provenance["rho0_db"].kind == "assumed" and "calibration candidate" in s.provenance["rho0_db"].source
    assert yaml.safe_load((tmp_path / "calibrated.yaml").read_text())["figures"]["fig9_snr_min_db"]


def test_compatibility_counts_pairs(candidates):
    most, both, never = K.compatibility(candidates)
    assert most == candidates.reproduced.max()
    assert both.shape == (len(CHECKS), len(CHECKS))
    assert np.allclose(both.to_numpy(), both.to_numpy().T)
    for a, b in never:
        assert both.loc[a, b] == 0.0


def test_calibration_report_names_the_best_and_the_pairs_that_never_hold(candidates, cfg):
    from reproisar.output.report import calibration_markdown

    most, both, never = K.compatibility(candidates)
    dims = K.dimensions(cfg)
    text = calibration_markdown(candidates, both.reset_index(names="claim"), dims, K.influence(candidates, dims),
                                list(CHECKS))
    assert f"The most claims any candidate reproduced at once: {most}." in text
    assert all(f"- {a} and {b}" in text for a, b in never)
