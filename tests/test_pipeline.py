import json

import pandas as pd
import pytest

from reproisar.__main__ import main
from reproisar.study import config as pipeline
from reproisar.study.config import ConfigError

TINY = {"scenario": {"duration_s": 3.0}, "ao": {"max_iter": 2},
        "figures": {"fig4_durations_s": [2, 3], "fig5_durations_s": [2, 3], "fig6_p_max_w": [40, 50],
                    "fig7_p_max_w": [45, 50], "fig9_snr_min_db": [-30, 10]}}


def test_run_ids_are_canonical_and_round_trip():
    cfg = pipeline.validate_config(TINY)
    assert pipeline.run_id(cfg, "duration_s", 3) == "default"  # equals the configured base
    assert pipeline.run_id(cfg, "snr_min_db", -30) == "snr_min_db=-30"
    assert pipeline.parse_run_id("snr_min_db=-30") == {"snr_min_db": -30.0}
    assert pipeline.all_run_ids(cfg) == ["default", "duration_s=2", "p_max_w=40", "p_max_w=45", "snr_min_db=-30"]
    s = pipeline.scenario_for(cfg, "p_max_w=40")
    assert s.p_max_w == 40 and s.duration_s == 3.0
    assert s.provenance["p_max_w"].kind == "assumed" and "p_max_w=40" in s.provenance["p_max_w"].source


@pytest.mark.parametrize("mutate,needle", [
    (lambda c: c.update(extra=1), "unknown key"),
    (lambda c: c["ao"].update(max_iters=3), "max_iters"),
    (lambda c: c["ao"].update(tol=-1.0), "tol"),
    (lambda c: c["scenario"].update(p_max=3), "p_max"),
    (lambda c: c["figures"].update(fig6_p_max_w=[-5]), "p_max_w"),
    (lambda c: c["figures"].update(fig5_durations_s=[2.7]), "integer multiple"),
    (lambda c: c["figures"].pop("fig9_snr_min_db"), "missing"),
    (lambda c: c["figures"].update(fig4_durations_s=[]), "non-empty"),
])
def test_bad_config_values_are_rejected(mutate, needle):
    import copy

    cfg = copy.deepcopy(TINY)
    mutate(cfg)
    with pytest.raises(ConfigError, match=needle):
        pipeline.validate_config(cfg)


def test_parse_run_id_rejects_garbage():
    for bad in ("nonsense", "p_max=3", "p_max_w=abc"):
        with pytest.raises(ConfigError):
            pipeline.parse_run_id(bad)


def test_cli_runs_one_scenario_and_writes_the_contract(tmp_path, capsys):
    rc = main(["--set", "duration_s=3", "--run-id", "cli", "--out", str(tmp_path / "runs"),
               "--recordings", str(tmp_path / "rec")])
    out = capsys.readouterr().out
    assert rc == 0
    assert "provenance" in out and "iter   1.1" in out and "converged" in out
    run = tmp_path / "runs" / "cli"
    assert len(pd.read_csv(run / "slots.csv")) == 6
    s = json.loads((run / "summary.json").read_text())
    assert s["status"] == "converged" and s["library_version"]
    assert (tmp_path / "rec" / "cli.rrd").stat().st_size > 0


def test_cli_reports_bad_input_and_infeasibility(tmp_path, capsys):
    assert main(["--set", "p_max_w=-3"]) == 2
    assert "p_max_w" in capsys.readouterr().err
    assert main(["--set", "uav_energy_j=500", "--out", str(tmp_path), "--no-recording"]) == 1
    assert "C3" in capsys.readouterr().out
    s = json.loads((tmp_path / "default" / "summary.json").read_text())
    assert s["status"] == "infeasible" and "C3" in s["infeasible_constraint"] and s["sum_rate_bps"] is None
