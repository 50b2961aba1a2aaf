"""The studies, one folder each: ``studies/<name>/`` holds a study's computation, its workflow job, its figure,
its report page and template, its rules and their scripts, and its figure caption; its tests are one test module
under ``tests/`` named after it (tests/test_robust.py). A study registers itself in its folder's ``__init__.py``
(:func:`reproisar.study.study_folders.register_study`), and the rest of the package finds it through that registry.

A study's files keep the library's layers by their names, and the layer test holds them to it (imports point
one way inside the folder too): ``model`` (the ground floor: equations, like :mod:`reproisar.core`), ``settings``
and ``compute`` (like :mod:`reproisar.study`), ``figure`` and ``page`` (like :mod:`reproisar.output`), ``job``
and ``figure_job`` (the workflow's entry points, like :mod:`reproisar.jobs`)
(:data:`reproisar.study.study_folders.ROLES`). So an edit reruns what it reruns elsewhere: a page edit only the
page, a computation edit the study's jobs and what reads them.

See CONTRIBUTING.md, "A study (its jobs and its report page): one folder".
"""
