"""Beyond the paper (BEYOND.md, ``snakemake -c2 beyond``; not part of the default target): how good the AO's local
answer is (the AO from a family of starts, (P3) solved again by SLSQP), how its time grows with the number of
slots, and how each claim's verdict moves when one assumed parameter changes.

* :mod:`.settings` — the ``beyond:`` section of config/config.yaml, checked before any job.
* :mod:`.compute` — the multi-start family, the SLSQP cross-check, the long apertures, the sensitivity table.
* :mod:`.figure`, :mod:`.page` (template ``beyond.md.j2``) — ``figures/beyond/``, BEYOND.md.
* :mod:`.job`, :mod:`.page_job` — the workflow's entry points (``rules.smk``, ``scripts/``).

Tests: tests/test_beyond.py.
"""

from ...study.study_folders import register_study

#: the study's figures: name -> file (committed, with their checksums)
FIGURES = {k: f"figures/beyond/{k}.png" for k in ("multistart", "long_apertures", "sensitivity")}

register_study("beyond", config={"beyond": "settings:check_section"},
               outputs=("BEYOND.md", *FIGURES.values()),
               targets=("beyond", "beyond_report", "beyond_figures", "BEYOND.md", "figures/beyond/"))
