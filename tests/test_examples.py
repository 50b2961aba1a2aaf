"""The runnable examples of examples/ (what a researcher building on the library starts from) run as written, and use
only the public face, reproisar.api."""

import ast
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from reproisar import api

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))


def _run(name, out):
    return subprocess.run([sys.executable, str(ROOT / "examples" / name), str(out)], capture_output=True, text=True,
                          timeout=600, cwd=out, env={"MPLBACKEND": "Agg", "PATH": "/usr/bin:/bin"})


def test_there_are_three_examples_and_each_imports_only_the_public_face():
    assert [p.name for p in EXAMPLES] == ["own_claim.py", "own_scenario.py", "own_sweep.py"]
    for path in EXAMPLES:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("reproisar"):
                assert node.module == "reproisar.api", f"{path.name} imports {node.module}"
                assert {a.name for a in node.names} <= set(api.__all__), path.name


def test_every_public_name_is_documented_and_in_the_api_reference():
    for name in api.__all__:
        obj = getattr(api, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"
    index = (ROOT / "docs" / "api" / "index.rst").read_text()
    assert ".. automodule:: reproisar.api" in index  # every name of api.__all__ (one list, one home)


@pytest.mark.slow
def test_own_scenario_is_solved_checked_and_recorded(tmp_path):
    out = _run("own_scenario.py", tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "refused as expected: parameter 'haps_radius_m'" in out.stdout
    assert "C1-C9: feasible" in out.stdout and "status converged" in out.stdout
    from reproisar.output.recording import verify_recording

    verify_recording(tmp_path / "own_scenario.rrd", 20)  # 10 s in slots of 0.5 s, read back


@pytest.mark.slow
def test_own_sweep_and_own_claim_run_in_turn(tmp_path):
    out = _run("own_sweep.py", tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr
    table = pd.read_csv(tmp_path / "own_sweep.csv")
    assert len(table) == 4 and table.feasible_c1_c9.all() and (tmp_path / "own_sweep.png").stat().st_size > 0
    out = _run("own_claim.py", tmp_path)
    assert out.returncode == 0, out.stdout + out.stderr
    rate = table.sort_values("haps_radius_m").sum_rate_mbps.to_numpy()
    verdict = "reproduced" if ((rate[:-1] - rate[1:]) / rate[:-1] > 1e-4).all() else "not reproduced"
    assert out.stdout.startswith(f"own_wider_orbit_lowers_the_rate: {verdict} (")
