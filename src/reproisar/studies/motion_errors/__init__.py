"""What platform positioning errors do to the image an optimized trajectory forms (the paper's future work,
l. 434 and l. 1236): each set's default run imaged again with the echoes from the true positions (planned + error)
and the image formed from the planned ones, for every error rms, kind, platform and draw of the config's
``motion_errors:`` section, and the error each set tolerates.

* :mod:`.settings` — the sweep (``motion_errors:`` in config/config.yaml) and the study's fixed criteria.
* :mod:`.compute` — the degradation table and the tolerances σ*.
* :mod:`.figure`, :mod:`.page` (template ``motion_errors.md.j2``) — ``figures/<set>/motion_errors.png``,
  ``report/motion_errors.md``.
* :mod:`.job`, :mod:`.figure_job` — the workflow's entry points (``rules.smk``, ``scripts/``).

Requires the imaging study (:mod:`reproisar.studies.imaging`): its simulator forms every image.

Tests: tests/test_motion.py.
"""

from ...study.study_folders import register_study

register_study("motion_errors", config={"motion_errors": "settings:check_section"}, set_figures=("motion_errors",),
               requires=("imaging",))
