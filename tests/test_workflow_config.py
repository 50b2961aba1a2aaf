"""The config check before Snakemake reads a --configfile (reproisar.jobs.workflow_config)."""

import os
from pathlib import Path

import pytest

from reproisar.jobs import workflow_config as W

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def in_checkout(monkeypatch):
    monkeypatch.chdir(REPO)


def test_a_valid_config_passes_and_names_its_sets(in_checkout, capsys):
    assert W.main([str(REPO / "tests" / "data" / "tiny_config.yaml")]) == 0
    assert capsys.readouterr().out.startswith("config ok: scenario sets link_budget")


@pytest.mark.parametrize("kind", ["device", "folder", "fifo", "latin1", "bad_key", "not_a_mapping"])
def test_what_snakemake_would_hang_or_crash_on_is_one_line_and_exit_2(in_checkout, tmp_path, capsys, kind):
    """/dev/zero or a FIFO would hang ``snakemake --configfile``, a folder give its traceback: the command names
    the file (or the key) in one line first."""
    path = {"device": Path("/dev/zero"), "folder": tmp_path, "fifo": tmp_path / "fifo"}.get(kind, tmp_path / "c.yaml")
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "latin1":
        path.write_bytes("ao:\n  dpp: 'é'\n".encode("latin-1"))
    elif kind == "bad_key":
        path.write_text("ao:\n  dpp: sometimes\n")
    elif kind == "not_a_mapping":
        path.write_text("- 1\n- 2\n")
    assert W.main([str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: bad config:")
    assert ("ao.dpp" in err[0]) if kind == "bad_key" else (str(path) in err[0])
