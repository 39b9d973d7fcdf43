"""truespline — exact minimal-energy plane curves.

The core object is :class:`Elastica`, one segment of an elastic curve with
tension σ, i.e. a curve whose curvature satisfies

    κ'' + κ³/2 − σκ/2 = 0          (Brunnett & Wendt 1994, eq. 3),

evaluated in closed form (Jacobi elliptic functions). Everything numeric is
computed by the Rust core in ``truespline._core``.

>>> import truespline as ts
>>> c = ts.Elastica(sigma=0.0, kappa0=0.0, dkappa0=1.0, length=2.0)
>>> c.regime
'inflectional'
"""

from truespline._core import (
    DEFAULTS,
    LIMITS,
    MODELS,
    ArgumentError,
    Curve,
    Elastica,
    NonFiniteError,
    OutOfRangeError,
    Samples,
    Solution,
    SpecialFunctionError,
    TruesplineError,
    complete_integrals,
    horn_comparisons,
    jacobi,
    kappa_m_bound,
)
from truespline.compare import CompareRow, compare, compare_json
from truespline.fitting import FitPen, fit, fit_all
from truespline.solve import (
    Problem,
    SolveResult,
    solve,
    solve_free,
    solve_length,
    solve_many,
    solve_scale_invariant,
    solve_tension,
    solve_tension_many,
)
from truespline.spline import Spline, spline
from truespline.trajectory import TrajectoryResult, trajectory, trajectory_many

__all__ = [
    "Curve",
    "Elastica",
    "Spline",
    "spline",
    "fit",
    "fit_all",
    "FitPen",
    "Samples",
    "jacobi",
    "complete_integrals",
    "kappa_m_bound",
    "horn_comparisons",
    "Solution",
    "Problem",
    "solve",
    "SolveResult",
    "MODELS",
    "LIMITS",
    "DEFAULTS",
    "solve_tension",
    "solve_tension_many",
    "solve_scale_invariant",
    "solve_free",
    "solve_length",
    "solve_many",
    "trajectory",
    "trajectory_many",
    "compare",
    "CompareRow",
    "compare_json",
    "TrajectoryResult",
    "TruesplineError",
    "NonFiniteError",
    "ArgumentError",
    "OutOfRangeError",
    "SpecialFunctionError",
]
__version__ = "0.1.0"
