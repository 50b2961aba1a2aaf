"""How far from optimal the AO can be: at every sweep point of Figs. 5–6 of each scenario set, the AO with
linearized headings beside the paper's, the closed-form and the convex-relaxation upper bounds, and the certified
gap (the default target; report/certificates.md, and REPRODUCTION.md's headline).

* :mod:`.compute` — the certified points and each one's certificate.
* :mod:`.page` (template ``certificates.md.j2``) — report/certificates.md.
* :mod:`.job` — the workflow's entry point (``rules.smk``, ``scripts/``).

Tests: tests/test_relaxation.py (the bounds and the certificate).
"""

from ...study.study_folders import register_study

register_study("certificates")
