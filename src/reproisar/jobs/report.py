"""REPRODUCTION.md and BEYOND.md as workflow jobs (their own module, so that editing the report reruns only the
reports, never a solve or a beyond-the-paper point)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping

from ..output import io
from ..output.report import beyond_markdown
from ..output.report import write_reproduction as _write
from ..study import config as C


def write_reproduction(cfg: Mapping[str, Any], claims_csv, errata_csv, out_md,
                       set_scenarios: Mapping[str, Mapping] | None = None, sections=None,
                       certificates: Mapping[str, str] | None = None,
                       table_dirs: Mapping[str, str] | None = None, single_haps_drop_csv=None,
                       thresholds: Mapping[str, str] | None = None) -> str:
    """REPRODUCTION.md (``table_dirs``: scenario set -> its tables folder, and ``single_haps_drop_csv``, for the
    single-HAPs derivation); ``set_scenarios``: scenario set -> its scenario overrides (for the side-by-side part);
    ``sections``: Markdown files rendered by their studies' rules (the claim map's); ``certificates``: scenario set ->
    its certificates.csv; ``thresholds``: scenario set -> its thresholds.csv."""
    scenarios = {s: C.base_scenario({"scenario": sc}) for s, sc in (set_scenarios or {}).items()}
    tables = None
    if table_dirs:
        tables = {"single_haps_drop": io.read_table(single_haps_drop_csv) if single_haps_drop_csv else None,
                  "fig9_by_set": {s: io.read_table(Path(d) / "fig9_single_haps.csv") for s, d in table_dirs.items()},
                  "consistency_by_set": {s: io.read_table(Path(d) / "consistency.csv") for s, d in table_dirs.items()},
                  "imaging_by_set": {s: io.read_table(Path(d) / "imaging.csv") for s, d in table_dirs.items()},
                  "thresholds_by_set": {s: io.read_table(p) for s, p in (thresholds or {}).items()}}
    return _write(claims_csv, errata_csv, C.base_scenario(cfg), out_md, scenarios, list(sections or []),
                  dict(certificates) if certificates else None, tables)


def write_beyond(bounds_csv, multistart_csv, crosscheck_csv, long_csv, sensitivity_csv, out_md) -> str:
    """BEYOND.md from the beyond-the-paper tables."""
    text = beyond_markdown(io.read_table(bounds_csv), io.read_table(multistart_csv), io.read_table(crosscheck_csv),
                           io.read_table(long_csv), io.read_table(sensitivity_csv))
    Path(out_md).write_text(text)
    return text
