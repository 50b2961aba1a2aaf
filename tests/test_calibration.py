"""The calibration search on a tiny configuration: differential evolution, seeded (the same search gives the
same candidates), every candidate kept and physical, the best written as a scenario set that loads, the best's
neighbourhood judged, and the compatibility of the claims read off the candidates."""

import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from reproisar.core.scenario import Scenario
from reproisar.jobs.calibration import write_set
from reproisar.study import calibration as K
from reproisar.study import config as C
from reproisar.study.claims import CHECKS

REPO = Path(__file__).resolve().parents[1]
#: the search solves every candidate: slow, and its fixture is computed once per session (one worker runs the module)
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("calibration")]


@pytest.fixture(scope="module")
def cfg():
    full = yaml.safe_load((REPO / "config" / "config.yaml").read_text())
    tiny = yaml.safe_load((REPO / "tests" / "data" / "tiny_config.yaml").read_text())
    keep = ("extra_loss_db", "haps_radius_m", "processing_gain")
    cal = {**full["calibration"], "popsize": 2, "generations": 1, "robustness": {"neighbours": 2, "radius": 0.02},
           "parameters": {k: full["calibration"]["parameters"][k] for k in keep}}
    return C.validate_config({**full, **tiny, "calibration": cal})


@pytest.fixture(scope="module")
def candidates(cfg):
    return K.search(cfg)


def test_every_candidate_is_kept_with_every_verdict_and_margin(candidates, cfg):
    per_generation = 2 * 3  # popsize x dimensions
    assert list(candidates.stage) == (["generation 0"] * per_generation + ["generation 1"] * per_generation
                                      + ["neighbourhood"] * 2)
    assert candidates.candidate.tolist() == list(range(2 * per_generation + 2))
    for cid in CHECKS:
        assert candidates[f"verdict_{cid}"].isin(["reproduced", "not reproduced", "not testable"]).all()
        assert f"margin_{cid}" in candidates
    assert (candidates.error == "").all()
    assert candidates.departure.iloc[0] == 0.0  # candidate 0 is the link-budget set itself
    gaps = candidates.max_gap_to_bound_rel.dropna()
    assert len(gaps) and (gaps >= -1e-9).all()  # the bound is valid: the AO never beats it
    counts = pd.DataFrame({c: candidates[f"verdict_{c}"] == "reproduced" for c in CHECKS}).sum(axis=1)
    assert (counts == candidates.reproduced).all()


def test_the_best_neighbourhood_lies_in_its_cube(candidates, cfg):
    best = K.rank(K.searched(candidates)).iloc[0]
    nb = candidates[candidates.stage == "neighbourhood"]
    u = [f"u_{d.name}" for d in K.dimensions(cfg)]
    assert len(nb) == 2 and (np.abs(nb[u].to_numpy() - best[u].to_numpy(float)) <= 0.02 + 1e-12).all()
    r = K.robustness(candidates)
    assert r["neighbours"] == 2 and 0 <= r["keep_every_verdict"] <= r["same_count"] <= 2


def test_the_search_is_seeded_and_replays_the_committed_first_generations():
    """The committed search (config/physical_candidates.csv, full config): the seed alone gives its generation 0,
    and its saved generation 0 gives its generation 1 (differential evolution replayed from the saved energies),
    point for point, without solving anything."""
    full = C.load_config(REPO / "config" / "config.yaml")
    committed = pd.read_csv(REPO / "config" / "physical_candidates.csv")
    u = [f"u_{d.name}" for d in K.dimensions(full)]
    (g0, n0), (g1, n1) = K.stages(full)[:2]
    first, second = committed[committed.stage == g0], committed[committed.stage == g1]
    assert len(first) == n0 and len(second) == n1
    np.testing.assert_array_equal(K.population(full, 0, committed.iloc[:0]), first[u].to_numpy())
    np.testing.assert_array_equal(K.population(full, 1, first), second[u].to_numpy())


def test_every_candidate_is_physical(candidates, cfg):
    dims = K.dimensions(cfg)
    for row in candidates.itertuples():
        scn = C.base_scenario(K.candidate_config(cfg, dims, np.array([getattr(row, f"u_{d.name}") for d in dims])))
        assert not scn.allow_unphysical and scn.extra_loss_db <= scn.attenuation_budget_db
        assert scn.noise_power_dbm >= scn.thermal_noise_dbm and scn.rho0_db == scn.free_space_rho0_db


def test_derived_parameters_cannot_be_searched(cfg):
    bad = {**cfg["calibration"], "parameters": {"rho0_db": {"range": [-70.0, -50.0], "reason": "x"}}}
    with pytest.raises(C.ConfigError, match="rho0_db.*derived"):
        C.validate_config({**cfg, "calibration": bad})


def test_units_round_trip(cfg):
    for d in K.dimensions(cfg):
        for u in (0.0, 0.3, 1.0):
            assert d.unit(d.value(u)) == pytest.approx(u, abs=1e-12)


def test_best_is_written_as_a_scenario_set_that_loads(candidates, cfg, tmp_path):
    best = K.rank(K.searched(candidates)).iloc[0]
    assert best.reproduced == K.searched(candidates).reproduced.max()
    out = write_set(cfg, best, tmp_path / "physical.yaml")
    s = Scenario.from_dict(out["scenario"])
    assert s.provenance["haps_radius_m"].kind == "assumed"
    assert "calibration candidate" in s.provenance["haps_radius_m"].source
    assert "figures" not in yaml.safe_load((tmp_path / "physical.yaml").read_text())  # the grids are fixed


def test_compatibility_counts_pairs(candidates):
    most, both, never = K.compatibility(candidates)
    assert most == candidates.reproduced.max()
    assert both.shape == (len(CHECKS), len(CHECKS))
    assert np.allclose(both.to_numpy(), both.to_numpy().T)
    for a, b in never:
        assert both.loc[a, b] == 0.0


def test_calibration_report_names_the_best_and_the_pairs_that_never_hold(candidates, cfg):
    from reproisar.output.search_report import calibration_markdown

    most, both, never = K.compatibility(candidates)
    dims = K.dimensions(cfg)
    text = calibration_markdown(candidates, both.reset_index(names="claim"), dims, K.influence(candidates, dims),
                                list(CHECKS))
    assert f"The most claims any candidate reproduced at once: {most}." in text
    assert all(f"- {a} and {b}" in text for a, b in never)


def test_the_chain_of_stage_jobs_gives_the_search_of_one_process(cfg, candidates, tmp_path):
    """The workflow's chain (a population job per stage from the saved batches before it, batch jobs, a gather)
    asks for the same points and keeps the same candidates as :func:`K.search` in one process; a batch file
    whose points were edited stops the next stage with a one-line reason."""
    from reproisar.jobs import calibration as J
    from reproisar.output import io

    cfg = {**cfg, "calibration": {**cfg["calibration"], "batch_size": 4}}
    batches = J.stage_batches(cfg, tmp_path)
    assert [len(b) for b in batches] == [2, 2, 1]  # 6, 6 and 2 candidates in batches of at most 4
    u = [f"u_{d.name}" for d in K.dimensions(cfg)]
    first = 0
    for k, files in enumerate(batches):
        pop = J.write_population(cfg, k, [p for b in batches[:k] for p in b], tmp_path / f"pop_{k}.csv")
        n = K.stages(cfg)[k][1]
        np.testing.assert_array_equal(pop[u].to_numpy(), candidates[u].iloc[first:first + n].to_numpy())
        for b, path in enumerate(files):  # the saved batches, as the batch jobs write them
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            io.write_table(candidates.iloc[first + 4 * b: first + min(4 * (b + 1), n)], path)
        first += n
    one = J.run_batch(cfg, tmp_path / "pop_2.csv", 0, tmp_path / "again.csv", tmp_path / "again.log")
    verdicts = [f"verdict_{c}" for c in CHECKS]
    assert (one[verdicts].to_numpy() == candidates[verdicts].tail(2).to_numpy()).all()
    out = J.gather(cfg, [p for b in batches for p in b], tmp_path / "c.csv", tmp_path / "m.csv", tmp_path / "s.yaml")
    cols = [c for c in candidates if c != "wall_s"]
    pd.testing.assert_frame_equal(out[cols], candidates[cols], check_dtype=False)
    edited = io.read_table(batches[0][0])
    edited.loc[0, u[0]] = 0.5
    io.write_table(edited, batches[0][0])
    with pytest.raises(ValueError, match="generation 0 are not the points"):
        J.write_population(cfg, 1, batches[0], tmp_path / "pop.csv")


def test_departures_that_change_no_verdict_are_reset(cfg, candidates, tmp_path):
    """The best's departures are reset to the link-budget value one at a time (smallest first); a reset is kept
    exactly when no verdict changed, and the set written departs only in the dimensions left."""
    best = K.rank(K.searched(candidates)).iloc[0]
    kept, steps = K.prune(cfg, best)
    dims = K.dimensions(cfg)
    origin = K.link_budget_point(cfg, dims)
    dep = {d.name: abs(float(best[f"u_{d.name}"]) - o) for d, o in zip(dims, origin)}
    assert list(steps.dimension) == sorted(dep, key=lambda n: (dep[n], [d.name for d in dims].index(n)))
    assert (steps.reset == (steps.verdicts_changed == "")).all()
    assert set(kept) == set(steps.dimension[~steps.reset])
    out = write_set(cfg, best, tmp_path / "set.yaml", kept=kept)
    assert set(out["scenario"]) == set(kept)
    Scenario(**{k: v["value"] for k, v in out["scenario"].items()})


def _blas_threads(_):
    return os.environ.get("OPENBLAS_NUM_THREADS")


def test_the_replay_workers_run_with_one_blas_thread_as_the_batch_jobs(monkeypatch):
    # the AO's numbers depend on the BLAS thread count, and Snakemake gives the replay job 2 threads
    import multiprocessing

    from reproisar.jobs.calibration import one_blas_thread

    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    with one_blas_thread(), multiprocessing.get_context("spawn").Pool(1) as pool:
        assert pool.map(_blas_threads, [0]) == ["1"]
    assert os.environ["OPENBLAS_NUM_THREADS"] == "2"
