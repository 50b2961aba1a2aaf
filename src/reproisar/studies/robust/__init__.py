"""A trajectory robust to the UAV's positioning error (the paper's future work, l. 1239): each set's default
scenario solved again with C4–C6 holding for every UAV position within a ball of radius ε around the planned one,
for each radius of the config's ``robust:`` section.

* :mod:`.model` — the worst case of C4–C6 over a ball in closed form, the tightened scenario that implies them,
  the ball's range (:func:`~reproisar.studies.robust.model.ball_limit_m`).
* :mod:`.settings` — the sweep (``robust:`` in config/config.yaml).
* :mod:`.compute` — the sweep solved, every design checked on the exact worst case and at sampled positions,
  certified, and the most robust one imaged.
* :mod:`.figure`, :mod:`.page` (template ``robust.md.j2``) — ``figures/<set>/robust.png``, ``report/robust.md``.
* :mod:`.job`, :mod:`.figure_job` — the workflow's entry points (``rules.smk``, ``scripts/``).

Requires the imaging and positioning-error studies (:mod:`reproisar.studies.imaging`,
:mod:`reproisar.studies.motion_errors`): the designs are imaged under its errors and judged by its tolerances.

Tests: tests/test_robust.py.
"""

from ...study.study_folders import register_study

register_study("robust", config={"robust": "settings:check_section"}, check_set="settings:check_set",
               set_figures=("robust",), requires=("imaging", "motion_errors"))
