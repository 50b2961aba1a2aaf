"""The rain study of one scenario set as a workflow job (:mod:`reproisar.studies.channel.rain_compute`, which needs
the optional extra
``itu``): the set's default run and its Fig. 5–6 sweep runs in (verified), one row per design and site, each site's
exceedance curve and the default design's mission-rate distribution out."""

from __future__ import annotations

import time
from typing import Any, Mapping, Sequence

import pandas as pd

from ...output import io
from .fading_job import read_designs
from .rain_settings import RainSettings


def make_rain(run_dirs: Sequence, tables_of: Mapping[str, str], settings: Mapping[str, Any] | None, out_csv,
              sites_csv, cdf_csv, log_path) -> pd.DataFrame:
    """The rain tables of the runs in ``run_dirs`` (each verified; ``tables_of``: run id → its figure table),
    written to ``out_csv`` (one row per design and site), ``sites_csv`` (each site's exceedance curve) and
    ``cdf_csv`` (the default design's mission-rate distribution per site); the cost is a line of ``log_path``."""
    try:
        import itur  # noqa: F401 - the optional extra, named in one line when missing
    except ImportError:
        raise SystemExit("rain: ITU-Rpy is missing (the optional extra itu): pip install -c requirements/ci-lock.txt "
                         "-e '.[itu]'") from None
    from .rain_compute import rain_tables

    t = time.process_time()
    records = read_designs(run_dirs, "rain")
    rows, sites, cdf = rain_tables(records, tables_of, "default", RainSettings.from_mapping(settings))
    with open(log_path, "w") as log:
        print(f"{len(rows)} design-site rows, {sites.site.nunique()} sites in {time.process_time() - t:.1f} CPU-s",
              file=log)
    io.write_table(sites, sites_csv)
    io.write_table(cdf, cdf_csv)
    return io.write_table(rows, out_csv)

