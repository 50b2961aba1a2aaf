"""What each claim a scenario set does not reproduce needs, in the one quantity that decides it: each claim whose
verdict one effective coordinate decides (:mod:`reproisar.study.coordinates`; the registrations' ``decided_by``)
bisected along a path through the box that moves that coordinate and nothing else the claim reads.

* :mod:`.compute` — the paths, the bisection and the scan, the table (its resolution and scan points).
* :mod:`.page` (template ``thresholds.md.j2``) — ``report/thresholds.md``.
* :mod:`.job` — the workflow's entry point (``rules.smk``, ``scripts/``): one job per set, each (scenario, table)
  solved once.

Tests: tests/test_thresholds.py.
"""

from ...study.study_folders import register_study

register_study("thresholds")
