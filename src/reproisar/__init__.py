"""reproisar: a reproduction of Huang & Alouini's HAPs-UAV bistatic ISARAC design.

The paper: Bang Huang and Mohamed-Slim Alouini, "Joint 3D Trajectory and Power Allocation for
HAPs–UAV Bistatic ISARAC in Low-Altitude Networks" (KAUST; LaTeX source, no arXiv identifier or DOI
in it). Equation numbers in docstrings are the paper's.

Layers, each importing only from the ones before it (``tests/test_layers.py`` checks it):

* :mod:`reproisar.core` -- constants, the parameter table and :class:`Scenario`, the physics (one
  function per equation), the system model of one trajectory, the check against C1–C9, run statuses;
* :mod:`reproisar.solve` -- the power step (Prop. 1), the trajectory step (P8), Algorithm 1, its
  options, start and infeasibility evidence, the benchmark systems and the upper bounds;
* :mod:`reproisar.study` -- the experiments: configuration and run ids, run records, figure tables,
  claims, errata variants, the beyond-the-paper studies;
* :mod:`reproisar.output` -- files: the run contract, rerun recordings, figures, reports;
* :mod:`reproisar.jobs` -- the workflow's entry points (one call per Snakemake script).

``core`` and ``solve`` know nothing of files, Snakemake or plots.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("reproisar")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"

from .core.scenario import Provenance, Scenario, ScenarioError  # noqa: E402

__all__ = ["Scenario", "ScenarioError", "Provenance", "__version__"]
