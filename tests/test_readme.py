"""The README's commands work as written: every `python -m reproisar` line of its code blocks runs in a scratch
folder and does what its comment says, and the test commands it shows are the ones .ci/run runs."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def commands() -> list[tuple[str, str]]:
    """(command, comment) of every line of the README's fenced code blocks."""
    out, fenced = [], False
    for line in (ROOT / "README.md").read_text().splitlines():
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced and line.strip():
            cmd, _, comment = line.partition("#")
            out.append((cmd.strip(), comment.strip()))
    return out


CLI = [(c, m) for c, m in commands() if c.startswith("python -m reproisar")]


def test_the_readme_shows_the_cli_and_the_test_tiers():
    assert len(CLI) >= 3
    ci = (ROOT / ".ci" / "run").read_text()
    tests = [c for c, _ in commands() if c.startswith("python -m pytest")]
    assert tests == ["python -m pytest -q -n 2 -m \"not slow and not workflow\"", "python -m pytest -q -n 2"]
    # CI runs both tiers as the README shows them, adding only its ordering flags (-p randomly, -p no:randomly)
    assert "python -m pytest -q -n 2 -p randomly" in ci
    assert 'python -m pytest -q -n 2 -p no:randomly -m "not slow and not workflow"' in ci


@pytest.mark.parametrize("cmd, comment", CLI, ids=[c for c, _ in CLI])
def test_each_cli_line_of_the_readme_runs(cmd, comment, tmp_path):
    args = cmd.split()[3:]
    for a in args:
        if a.endswith((".yaml", ".yml")):  # the file the comment shows, written where the command reads it
            body = re.search(r"\{.*\}", comment)
            assert body, f"the README names {a} without showing its content"
            (tmp_path / a).write_text(body.group(0) + "\n")
    out = subprocess.run([sys.executable, "-m", "reproisar", *[a.strip("'\"") for a in args]], cwd=tmp_path,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, (out.stdout + out.stderr)[-2000:]
    if "--run-id" in args:
        rid = args[args.index("--run-id") + 1]
        assert (tmp_path / "results" / "runs" / rid / "summary.json").is_file()
        assert (tmp_path / "recordings" / f"{rid}.rrd").stat().st_size > 0
    if "--show-defaults" in args:
        assert "provenance" in out.stdout or "paper" in out.stdout


def test_every_test_the_readme_names_for_what_is_refused_or_rebuilt_exists():
    """The README's table of what is refused and what is rebuilt names, per row, the test that checks it."""
    import ast

    text = (ROOT / "README.md").read_text()
    table = text[text.index("**What is refused and what is rebuilt.**"):]
    table = table[: table.index("\n\n", table.index("| what |"))]
    named = re.findall(r"`(test_\w+\.py)::(test_\w+)`", table)
    assert len(named) >= 10
    for module, name in named:
        tree = ast.parse((ROOT / "tests" / module).read_text())
        assert name in {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}, f"{module}::{name}"
