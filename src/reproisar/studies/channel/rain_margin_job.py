"""What a rain margin costs as a workflow job (:mod:`reproisar.studies.channel.rain_margin_compute`, which needs the
optional extra
``itu``): one set's default run in (verified), its rain-robust designs solved and compared, one row per site and
exceedance out. Its own module: the rain study's other job solves nothing, so an AO edit must not rerun it."""

from __future__ import annotations

from typing import Any, Mapping

import pandas as pd

from .rain_settings import RainSettings


def make_rain_margin(cfg: Mapping[str, Any], run_dir, out_csv, recording, log_path) -> pd.DataFrame:
    """The rain-margin table of the set ``cfg`` (its ao and rain sections) against its default run in ``run_dir``,
    written to ``out_csv``; every solved design's trajectory beside the nominal one in ``recording``
    (:func:`reproisar.studies.channel.fade_margin_job.margin_job`); one line per robust design in ``log_path``."""
    try:
        import itur  # noqa: F401 - the optional extra, named in one line when missing
    except ImportError:
        raise SystemExit("rain margin: ITU-Rpy is missing (the optional extra itu): pip install -c "
                         "requirements/ci-lock.txt -e '.[itu]'") from None
    from ...study.config import ao_options
    from .fade_margin_job import margin_job
    from .rain_margin_compute import rain_margin_table

    settings = RainSettings.from_mapping(cfg.get("rain"))
    return margin_job(run_dir, "rain margin", lambda nominal, progress, designs: rain_margin_table(
        nominal, ao_options(cfg), settings, progress=progress, designs=designs),
        out_csv, recording, "sites and exceedances", log_path)
