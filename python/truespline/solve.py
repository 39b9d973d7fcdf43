"""Boundary-value solvers: every elastic curve through given end poses.

``solve_tension`` implements Brunnett & Wendt 1994 (Hermite interpolation
by elastica with tension σ, all solutions of length ≤ n periods of κ);
``solve_scale_invariant`` Bruckstein & Netravali 1990, eqs. 2.8–2.12 (free
length, energy L·∫κ²). The numerics are in the Rust crate
``truespline-solvers``.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence

import numpy as np

from truespline import _core


def _pose(name: str, value) -> tuple[float, float, float]:
    try:
        x, y, t = (float(v) for v in value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be three numbers (x, y, theta in radians), got {value!r}") from None
    if not all(math.isfinite(v) for v in (x, y, t)):
        raise ValueError(f"{name} must be finite numbers (x, y, theta in radians), got {value!r}")
    return x, y, t


def _problem(a, b, model: str, **extra) -> dict:
    """The ``problem`` object of the JSON (radians)."""
    return {"start": {"x": a[0], "y": a[1], "theta": a[2]}, "end": {"x": b[0], "y": b[1], "theta": b[2]}, "model": model, **extra}


def _periods(periods) -> int:
    if isinstance(periods, bool) or not isinstance(periods, numbers.Integral):
        raise TypeError(f"periods must be an integer from 1 to {_MAX_PERIODS}, got {periods!r}")
    if not 1 <= periods <= _MAX_PERIODS:
        raise ValueError(f"periods must be from 1 to {_MAX_PERIODS}, got {periods}")
    return int(periods)


_MAX_PERIODS = 64


class SolveResult(Sequence):
    """The solutions of one problem, sorted by the model's energy (total
    energy ∫(κ² + σ) for tension, ∫κ² for free and fixed length, C* = L·∫κ² for
    scale-invariant; a sequence of :class:`truespline.Solution`), with the
    ``minimizer`` (``result[0]`` except for free and fixed length, where it
    is the stable solution of least energy), ``status`` (``"ok"``,
    ``"no_solution"`` or, for free and fixed length,
    ``"no_stable_minimizer"``), a
    ``message`` saying why, the ``problem`` as given and BW's ``case`` (1, 2
    or 3; None for models other than tension)."""

    def __init__(self, solutions, status, message, problem, case, minimizer_index=0):
        self.solutions = list(solutions)
        self.status = status
        self.message = message
        self.problem = problem
        self.case = case
        self.minimizer_index = minimizer_index if self.solutions else None

    def __len__(self):
        return len(self.solutions)

    def __getitem__(self, i):
        return self.solutions[i]

    @property
    def minimizer(self):
        """The minimiser: the solution of least energy (the model's; for
        free length the stable one of least energy), or None."""
        return None if self.minimizer_index is None else self.solutions[self.minimizer_index]

    def to_json(self) -> dict:
        """The JSON form shared by the CLI and the server (radians)."""
        return {
            "problem": self.problem,
            "status": self.status,
            "message": self.message,
            "case": self.case,
            "solutions": [
                {
                    "sigma": s.sigma,
                    "kappa0": s.kappa0,
                    "dkappa0": s.dkappa0,
                    "length": s.length,
                    "bending_energy": s.bending_energy,
                    "total_energy": s.total_energy,
                    "inflectional": s.inflectional,
                    "periods": s.periods,
                    "end_error": s.end_error,
                    "scale_invariant_energy": s.scale_invariant_energy,
                    "objective": s.objective,
                    "regime": s.curve.regime,
                    "minimizer": i == self.minimizer_index,
                    **({"stable": s.stable} if self.problem.get("model") in ("free", "length") else {}),
                }
                for i, s in enumerate(self.solutions)
            ],
        }

    def __repr__(self):
        return f"SolveResult(status={self.status!r}, solutions={len(self)})"


def solve_tension(start, end, sigma: float, periods: int = 1) -> SolveResult:
    """Every elastic curve with tension ``sigma ≥ 0`` (κ'' + κ³/2 − σκ/2 = 0)
    from ``start = (x, y, θ)`` to ``end = (x, y, θ)`` (angles in radians)
    with length at most ``periods`` periods of its curvature
    (Brunnett & Wendt 1994, section 4), sorted by total energy ∫(κ² + σ).

    Raises ValueError for NaN/inf, σ < 0, coincident points or periods out
    of 1..64; TypeError for arguments of the wrong kind.
    """
    a, b = _pose("start", start), _pose("end", end)
    if isinstance(sigma, bool) or not isinstance(sigma, numbers.Real):
        raise TypeError(f"sigma must be a number >= 0, got {sigma!r}")
    n = _periods(periods)
    sols, status, message, case = _core.solve_tension_raw(a, b, float(sigma), n)
    problem = _problem(a, b, "tension", sigma=float(sigma), periods=n)
    return SolveResult(sols, status, message, problem, case)


def solve_free(start, end, periods: int = 1) -> SolveResult:
    """Horn's free-length problem for any data: every curve from ``start``
    to ``end`` (radians) that is stationary for the bending energy ∫κ² ds
    with its length free (the σ = 0 elastica), of at most ``periods``
    periods of its curvature, sorted by energy, each with ``stable``: True
    for a strict local minimum with the ends clamped, False for a saddle,
    None where the second variation is degenerate (undecided; Horn's
    symmetric curve is such a case, see the report). ``result.minimizer``
    is the stable curve of least energy; where there is none the status is
    ``"no_stable_minimizer"`` (the energy can be lowered by growing the
    curve) and ``minimizer`` is None.

    Raises ValueError for NaN/inf, coincident points or periods out of
    1..64; TypeError for arguments of the wrong kind.
    """
    a, b = _pose("start", start), _pose("end", end)
    n = _periods(periods)
    sols, status, message, best = _core.solve_free_raw(a, b, n)
    problem = _problem(a, b, "free", periods=n)
    return SolveResult(sols, status, message, problem, None, best)


def solve_length(start, end, length: float, periods: int = 1) -> SolveResult:
    """Kallay's fixed-length problem (Bruckstein & Netravali eqs. 2.5–2.7):
    the curves from ``start`` to ``end`` (radians) of length ``length`` that
    are stationary for ∫κ² ds, of at most ``periods`` periods of their
    curvature, sorted by energy. Each is an elastic curve whose ``sigma`` is
    the Lagrange multiplier of the length (any sign; dE/dL = −σ), with
    ``stable`` as for :func:`solve_free`; ``result.minimizer`` is the stable
    one of least energy. A length equal to the chord gives the segment when
    the end tangents lie along it.

    Raises ValueError for NaN/inf, coincident points, a length shorter than
    the chord (or equal to it with other tangents) or periods out of 1..64;
    TypeError for arguments of the wrong kind.
    """
    a, b = _pose("start", start), _pose("end", end)
    if isinstance(length, bool) or not isinstance(length, numbers.Real):
        raise TypeError(f"length must be a number >= the chord, got {length!r}")
    n = _periods(periods)
    sols, status, message, best = _core.solve_length_raw(a, b, float(length), n)
    problem = _problem(a, b, "length", length=float(length), periods=n)
    return SolveResult(sols, status, message, problem, None, best)


def solve_scale_invariant(start, end, periods: int = 1) -> SolveResult:
    """Every curve from ``start = (x, y, θ)`` to ``end`` (radians), length
    free, that is stationary for Bruckstein & Netravali's scale-invariant
    energy C* = L·∫κ² ds (eq. 2.8), of at most ``periods`` periods of its
    curvature, sorted by C* (``result[0]`` is the minimiser). Each is an
    elastic curve with σ = ∫κ²/L whose end force is perpendicular to the
    chord (eq. 2.10); C* ≥ (Δψ)² (2.12), with equality for the circular arc
    of symmetric data.

    Raises ValueError for NaN/inf, coincident points or periods out of
    1..64; TypeError for arguments of the wrong kind.
    """
    a, b = _pose("start", start), _pose("end", end)
    n = _periods(periods)
    sols, status, message = _core.solve_scale_invariant_raw(a, b, n)
    problem = _problem(a, b, "scale_invariant", periods=n)
    return SolveResult(sols, status, message, problem, None)


def solve_tension_many(starts, ends, sigma, periods: int = 1) -> dict:
    """Batch :func:`solve_tension` over n problems, parallel on all cores
    with the GIL released. ``starts``, ``ends``: (n, 3) arrays (radians);
    ``sigma``: scalar or (n,) array. Returns flat arrays, one row per
    solution: ``problem`` (index of its problem), ``sigma, kappa0, dkappa0,
    length, bending_energy, total_energy, inflectional, periods,
    end_error``; and per problem ``count`` (solutions, −1 on error) and
    ``error`` (message, empty if none). Within a problem rows are sorted by
    total energy.
    """
    s = np.ascontiguousarray(np.asarray(starts, dtype=float))
    e = np.ascontiguousarray(np.asarray(ends, dtype=float))
    if s.ndim != 2 or s.shape[1:] != (3,) or e.shape != s.shape:
        raise ValueError(f"starts and ends must both have shape (n, 3); got {s.shape} and {e.shape}")
    g = np.broadcast_to(np.asarray(sigma, dtype=float), (s.shape[0],)).copy()
    return _core.solve_tension_many_raw(s, e, g, _periods(periods))


def solve_many(model: str, starts, ends, length=None, periods: int = 1) -> dict:
    """Batch :func:`solve_free` (``model="free"``), :func:`solve_length`
    (``"length"``, ``length`` a scalar or (n,) array) or
    :func:`solve_scale_invariant` (``"scale_invariant"``) over n problems,
    parallel on all cores with the GIL released. ``starts``, ``ends``: (n, 3)
    arrays (radians). Returns the flat arrays of :func:`solve_tension_many`
    plus ``stable`` per row (1 true, 0 false, −1 undecided or not asked);
    rows of one problem are sorted by the model's energy.
    """
    s = np.ascontiguousarray(np.asarray(starts, dtype=float))
    e = np.ascontiguousarray(np.asarray(ends, dtype=float))
    if s.ndim != 2 or s.shape[1:] != (3,) or e.shape != s.shape:
        raise ValueError(f"starts and ends must both have shape (n, 3); got {s.shape} and {e.shape}")
    if model not in ("free", "length", "scale_invariant"):
        raise ValueError(f"model must be 'free', 'length' or 'scale_invariant', got {model!r}")
    lengths = None
    if model == "length":
        if length is None:
            raise ValueError("model 'length' needs length (a scalar or one per problem)")
        lengths = np.broadcast_to(np.asarray(length, dtype=float), (s.shape[0],)).copy()
    elif length is not None:
        raise ValueError("length applies to model 'length' only")
    return _core.solve_many_raw(model, s, e, lengths, _periods(periods))
