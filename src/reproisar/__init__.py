"""reproisar: a reproduction of Huang & Alouini's HAPs-UAV bistatic ISARAC design.

The library layer (this package) knows nothing of files, Snakemake or plots
beyond :mod:`reproisar.io`; see the README for the map of modules.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("reproisar")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"

from .core.scenario import Provenance, Scenario, ScenarioError  # noqa: E402

__all__ = ["Scenario", "ScenarioError", "Provenance", "__version__"]
