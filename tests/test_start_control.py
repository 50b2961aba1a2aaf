"""Whether a set's verdicts rest on the AO's start (reproisar.study.start_control): the table against a judge that
moves one claim from one start, its page, and what editing which module reruns."""

from pathlib import Path

import pandas as pd
import pytest

from reproisar.jobs.files import script_files
from reproisar.output import io
from reproisar.output.pages import page_text
from reproisar.study import start_control
from reproisar.study.claims import REGISTRY
from reproisar.study.map_refine import START_OFFSETS_DEG

ROOT = Path(__file__).resolve().parents[1]
MOVED = next(iter(REGISTRY))  # the claim the fake judge moves from the second start


def claims_table(verdict="reproduced", margin=0.5):
    return pd.DataFrame({"claim_id": list(REGISTRY), "verdict": verdict, "margin": margin})


def fake_judge(seen):
    """Every claim as at the documented start, except MOVED from the last start of START_OFFSETS_DEG."""
    def judge(cfg):
        off = cfg["ao"]["start_heading_offset_deg"]
        seen.append(off)
        t = claims_table()
        if off == START_OFFSETS_DEG[-1]:
            t.loc[t.claim_id == MOVED, ["verdict", "margin"]] = ["not reproduced", -0.25]
        return t
    return judge


def test_a_verdict_that_moves_from_one_start_rests_on_the_start():
    seen = []
    cfg = {"scenario": {}, "ao": {"max_iterations": 3}}
    t = start_control.start_control(cfg, claims_table(), fake_judge(seen))
    assert seen == list(START_OFFSETS_DEG) and cfg["ao"] == {"max_iterations": 3}  # the set's config untouched
    assert list(t.columns) == list(start_control.COLUMNS) and list(t.claim_id) == list(REGISTRY)
    assert t.set_index("claim_id").rests_on_start.to_dict() == {c: c == MOVED for c in REGISTRY}
    last = f"verdict_start_{int(START_OFFSETS_DEG[-1])}deg"
    assert t.set_index("claim_id").loc[MOVED, last] == "not reproduced"
    assert start_control.at_start(cfg, 120)["ao"] == {"max_iterations": 3, "start_heading_offset_deg": 120.0}


def test_a_claims_table_without_every_claim_is_refused():
    with pytest.raises(ValueError, match="lacks"):
        start_control.start_control({}, claims_table().iloc[1:], fake_judge([]))


def test_the_page_counts_the_verdicts_that_rest_on_the_start(tmp_path):
    paths = []
    for name in ("one", "two"):
        judge = fake_judge([]) if name == "one" else (lambda cfg: claims_table())
        io.write_table(start_control.start_control({}, claims_table(), judge), tmp_path / f"{name}.csv")
        paths.append(tmp_path / f"{name}.csv")
    text = page_text("start_control", {"start": paths}, {"sets": ["one", "two"]})
    assert f"**1 of {len(REGISTRY)} verdicts differ from another start**" in text
    assert f"**0 of {len(REGISTRY)} verdicts differ from another start**" in text
    assert f"`{MOVED}`" in text and "No verdict of this set differs" in text


def test_the_start_control_job_reruns_with_the_solver_and_the_claims_never_with_the_report():
    closure = {str(Path(p).relative_to(ROOT / "src" / "reproisar"))
               for p in script_files(ROOT / "workflow" / "scripts" / "start_control.py")}
    assert {"study/start_control.py", "study/judge.py", "solve/ao.py", "study/claims/fig9.py"} <= closure
    assert not {m for m in closure if m.startswith("output/pages/") or m == "output/plotting.py"}
