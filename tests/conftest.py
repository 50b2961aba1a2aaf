import importlib
import os
import pkgutil

from hypothesis import HealthCheck, settings

import reproisar

# Hypothesis draws, with a small probability, constants scraped from the *local* modules loaded at that
# moment (the package is installed editable, so src/reproisar counts as local). Which reproisar modules
# a test session has imported therefore changed the examples even with derandomize=True, and made the
# suite order-dependent. Importing every module of the package here, before any test runs, makes that
# pool the same for every selection and order of tests.
for _mod in pkgutil.walk_packages(reproisar.__path__, reproisar.__name__ + "."):
    if not _mod.name.endswith("__main__"):
        importlib.import_module(_mod.name)

# CI: derandomized (same examples every run), no deadline (solver calls vary in time).
settings.register_profile("ci", derandomize=True, deadline=None, max_examples=60,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", deadline=None, max_examples=100)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))
