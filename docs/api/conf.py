"""Sphinx configuration of the API reference: the public face ``reproisar.api``, from its numpydoc docstrings.

Build (CI runs exactly this, warnings as errors): ``sphinx-build -W --keep-going -b html docs/api results/api-html``
"""

import reproisar

project = "reproisar"
author = "the reproisar developers"
release = version = reproisar.__version__
extensions = ["sphinx.ext.autodoc", "numpydoc", "sphinx.ext.mathjax"]
# the signatures as written (a default AOOptions() is not expanded into its fields)
autodoc_preserve_defaults = True
autodoc_typehints = "none"
autodoc_member_order = "bysource"
# numpydoc: no autosummary tables of class members (each class documents its own attributes)
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
html_theme = "alabaster"
exclude_patterns = ["_build"]
