"""The bistatic SAR images the optimized trajectories form: each set's default run and Fig. 4's runs imaged at
their first, middle and last CPI (echoes simulated from the HAPs' and the UAV's tracks, a back-projected image,
its point-spread function measured against C5–C6's d_min and against the paper's resolution formulas).

* :mod:`.settings` — how the images are simulated and measured (``imaging:`` in config/config.yaml);
  :mod:`.checks` — the section's check, and the CPI each imaged run of a set must hold.
* :mod:`.compute` — one CPI imaged and measured, a run's three, the table's rows.
* :mod:`.files` — the image files and the imaging recording (written whole, read back).
* :mod:`.figure`, :mod:`.page` (template ``imaging.md.j2``) — ``figures/<set>/imaging.png``, ``report/imaging.md``.
* :mod:`.job`, :mod:`.figure_job` — the workflow's entry points (``rules.smk``, ``scripts/``); :mod:`.guard` — the
  guard's check of every imaged run's files.

Tests: tests/test_imaging.py.
"""

from ...study.study_folders import register_study

register_study("imaging", config={"imaging": "checks:check_section"}, check_set="checks:check_set",
               set_figures=("imaging",), guard="guard:guard_plans")
