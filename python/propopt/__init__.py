"""propopt: composite propeller ply-angle optimization with a faithful C++ port of NASA's CONMIN.

``propopt.conmin`` runs CONMIN from Python: ``minimize`` (the shape of scipy.optimize.minimize,
scipy's sign convention c(x) >= 0 for constraints) and ``Solver`` (reverse communication, CONMIN's
sign convention g(x) <= 0). ``propopt.analyze`` and ``propopt.sweep`` run the coupled
aeroelastic analysis of the composite blade (``propopt analyze`` / ``propopt sweep``).
"""

from . import _core, conmin
from .analysis import (Analysis, AnalysisError, Case, DivergenceError, NonConvergenceError,
                       analyze, load_case, ply_angles, sweep)

#: The project's version (CMakeLists.txt, project(propopt VERSION ...)), the same as ``propopt --version``.
__version__ = _core.__version__

__all__ = ["__version__", "conmin", "analyze", "sweep", "load_case", "ply_angles", "Case", "Analysis",
           "AnalysisError", "DivergenceError", "NonConvergenceError"]
