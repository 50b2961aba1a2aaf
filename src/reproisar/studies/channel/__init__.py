"""The channel the paper leaves out (its future work, l. 435 and l. 1235): what small-scale fading and rain do to
the rate each design delivers, and what a margin against them costs.

* Fading (the default target; ``report/fading.md``, ``figures/<set>/fading.png``): :mod:`.fading_settings`
  (``fading:`` in config/config.yaml), :mod:`.fading_compute` (each design's ergodic and outage rates under
  Rician fading, exact slot by slot, with a seeded Monte Carlo check), :mod:`.fade_margin_compute` (the default
  scenario solved again with a fade margin), :mod:`.fading_figure`, :mod:`.fading_page` (``fading.md.j2``) and
  their jobs (:mod:`.fading_job`, :mod:`.fade_margin_job`, :mod:`.fading_figure_job`).
* Rain (``snakemake -c2 channel``, through the optional extra ITU-Rpy; CHANNEL.md, ``figures/channel/``):
  :mod:`.rain_settings` (``rain:``), :mod:`.rain_compute` (each design under each site's P.1853 rain series),
  :mod:`.rain_margin_compute` (a margin that keeps the rate in each site's P.618 rain), :mod:`.rain_figure`,
  :mod:`.channel_page` (``channel.md.j2``) and their jobs (:mod:`.rain_job`, :mod:`.rain_margin_job`,
  :mod:`.channel_page_job`).
* ``rules.smk``, ``scripts/``, ``fading_caption.rst``: the workflow's part.

Tests: tests/test_fading.py, tests/test_rain.py.
"""

from ...study.study_folders import register_study

#: the rain figure, drawn from every set's rain tables (committed, with their checksums)
RAIN_FIGURES = ("figures/channel/rain.png", "figures/channel/rain.pdf")

register_study("channel", config={"fading": "fading_settings:check_section", "rain": "rain_settings:check_section"},
               set_figures=("fading",), outputs=("CHANNEL.md", *RAIN_FIGURES),
               targets=("channel", "channel_report", "channel_figure", "CHANNEL.md", "figures/channel/"))
