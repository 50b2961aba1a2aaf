"""What a fade margin costs as a workflow job (:mod:`reproisar.studies.channel.fade_margin_compute`): one set's
default run in
(verified), its robust designs solved and compared, one row per outage probability out."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from ...output import io
from ...study.config import ao_options
from .fade_margin_compute import fade_margin_table
from .fading_settings import FadingSettings


def make_fade_margin(cfg: Mapping[str, Any], run_dir, out_csv, recording, log_path) -> pd.DataFrame:
    """The fade-margin table of the set ``cfg`` (its ao and fading sections) against its default run in ``run_dir``,
    written to ``out_csv``; every solved design's trajectory beside the nominal one in ``recording`` (the design of
    the deepest fade, the largest margin solved, on the slot timeline); one line per robust design in
    ``log_path``."""
    settings = FadingSettings.from_mapping(cfg["fading"])
    return margin_job(run_dir, "fade margin", lambda nominal, progress, designs: fade_margin_table(
        nominal, nominal.scenario, ao_options(cfg), settings, progress=progress, designs=designs),
        out_csv, recording, "outage probabilities", log_path)


def margin_job(run_dir, name: str, table, out_csv, recording, of: str, log_path) -> pd.DataFrame:
    """A margin study's job (the fade margin's, the rain margin's): the set's default run in ``run_dir`` read
    verified (one line naming ``name`` if not), ``table(nominal, progress, designs)`` (its table; it fills
    ``designs``, run id -> each design's run record) with one line per design in ``log_path``, every design in
    ``recording`` (:func:`record_margin_designs`; ``of`` says what the rows are) and the table in ``out_csv``."""
    try:
        nominal = io.read_run(run_dir)
    except io.RunOutputError as exc:
        raise SystemExit(f"{name}: {exc}") from None
    designs: dict = {}
    with open(log_path, "w") as log:
        df = table(nominal, lambda line: print(line, file=log, flush=True), designs)
    record_margin_designs(nominal, designs, recording, name.replace(" ", "_"), f"{len(df)} {of}")
    return io.write_table(df, out_csv)


def record_margin_designs(nominal, designs: Mapping[str, Any], recording, group: str, of: str) -> None:
    """Every solved design of ``designs`` (run id -> its run record: a margin study's, each the nominal scenario
    with a fade margin) beside the ``nominal`` one in ``recording`` (group ``group``), the design of the largest
    margin solved on the slot timeline; ``of`` says what the designs were solved for (the status line)."""
    from ...core.status import SOLVED
    from ...output.recording import write_trajectory_groups

    solved = {rid: d for rid, d in designs.items() if d.summary.get("status") in SOLVED and not d.slots.empty}
    xyz = ["x_m", "y_m", "z_m"]
    members = {"nominal": nominal.slots[xyz].to_numpy(float), **{r: d.slots[xyz].to_numpy(float)
                                                                for r, d in solved.items()}}
    deepest = max(solved, key=lambda r: solved[r].scenario.fade_margin_db, default=None)
    on_timeline = solved[deepest] if deepest is not None else nominal
    write_trajectory_groups({group: members}, {group: deepest or "nominal"}, on_timeline.slots, on_timeline.scenario,
                            recording, "designs",
                            f"{len(solved)} solved designs of {of}; on the timeline: "
                            + (f"{deepest} (margin {on_timeline.scenario.fade_margin_db:.3g} dB)"
                               if deepest is not None else "the nominal design"))
