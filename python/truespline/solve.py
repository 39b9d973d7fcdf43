"""Boundary-value solvers: every elastic curve through given end poses.

One contract reaches every model: a :class:`Problem` goes into
:func:`solve`, a :class:`SolveResult` comes out. The per-model functions
below are its spellings: ``solve_tension`` (Brunnett & Wendt 1994, Hermite
interpolation by elastica with tension σ, all solutions of length ≤ n
periods of κ), ``solve_free`` (Horn 1983, free length), ``solve_length``
(Kallay 1986, fixed length) and ``solve_scale_invariant`` (Bruckstein &
Netravali 1990, eqs. 2.8–2.12). Validation, the numerics and the status
messages are in the Rust crate ``truespline-solvers``; bad input raises a
:class:`truespline.TruesplineError` subclass or ``TypeError``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from truespline import _core
from truespline._core import Problem, Solution, SolveResult, solve

Sequence.register(SolveResult)

__all__ = [
    "Problem",
    "SolveResult",
    "Solution",
    "solve",
    "solve_tension",
    "solve_free",
    "solve_length",
    "solve_scale_invariant",
    "solve_tension_many",
    "solve_many",
]


def solve_tension(start, end, sigma: float, periods: int = 1) -> SolveResult:
    """Every elastic curve with tension ``sigma ≥ 0`` (κ'' + κ³/2 − σκ/2 = 0)
    from ``start = (x, y, θ)`` to ``end = (x, y, θ)`` (angles in radians)
    with length at most ``periods`` periods of its curvature
    (Brunnett & Wendt 1994, section 4), sorted by total energy ∫(κ² + σ).

    Raises :class:`truespline.NonFiniteError` for NaN/inf,
    :class:`truespline.OutOfRangeError` for σ < 0, coincident points or
    periods out of range; ``TypeError`` for arguments of the wrong kind.
    """
    return solve(Problem(start, end, "tension", sigma=sigma, periods=periods))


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

    Raises :class:`truespline.TruesplineError` subclasses for NaN/inf,
    coincident points or periods out of range; ``TypeError`` for arguments
    of the wrong kind.
    """
    return solve(Problem(start, end, "free", periods=periods))


def solve_length(start, end, length: float, periods: int = 1) -> SolveResult:
    """Kallay's fixed-length problem (Bruckstein & Netravali eqs. 2.5–2.7):
    the curves from ``start`` to ``end`` (radians) of length ``length`` that
    are stationary for ∫κ² ds, of at most ``periods`` periods of their
    curvature, sorted by energy. Each is an elastic curve whose ``sigma`` is
    the Lagrange multiplier of the length (any sign; dE/dL = −σ), with
    ``stable`` as for :func:`solve_free`; ``result.minimizer`` is the stable
    one of least energy. A length equal to the chord gives the segment when
    the end tangents lie along it.

    Raises :class:`truespline.TruesplineError` subclasses for NaN/inf,
    coincident points, a length shorter than the chord (or equal to it with
    other tangents) or periods out of range; ``TypeError`` for arguments of
    the wrong kind.
    """
    return solve(Problem(start, end, "length", length=length, periods=periods))


def solve_scale_invariant(start, end, periods: int = 1) -> SolveResult:
    """Every curve from ``start = (x, y, θ)`` to ``end`` (radians), length
    free, that is stationary for Bruckstein & Netravali's scale-invariant
    energy C* = L·∫κ² ds (eq. 2.8), of at most ``periods`` periods of its
    curvature, sorted by C* (``result[0]`` is the minimiser). Each is an
    elastic curve with σ = ∫κ²/L whose end force is perpendicular to the
    chord (eq. 2.10); C* ≥ (Δψ)² (2.12), with equality for the circular arc
    of symmetric data.

    Raises :class:`truespline.TruesplineError` subclasses for NaN/inf,
    coincident points or periods out of range; ``TypeError`` for arguments
    of the wrong kind.
    """
    return solve(Problem(start, end, "scale_invariant", periods=periods))


def _floats(value, name: str, what: str) -> np.ndarray:
    """``value`` as a float array, or the package's error naming ``name``."""
    try:
        return np.ascontiguousarray(np.asarray(value, dtype=float))
    except OverflowError:
        raise _core.OutOfRangeError(
            f"{name} is out of range: expected {what} (a number too large for a float)"
        ) from None
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be {what}, got {value!r:.80}") from None


def _poses(starts, ends) -> tuple[np.ndarray, np.ndarray]:
    what = "an (n, 3) array of poses (x, y, theta in radians)"
    return _floats(starts, "starts", what), _floats(ends, "ends", what)


def _per_problem(value, n: int, name: str) -> np.ndarray:
    v = _floats(value, name, "a number or one per problem")
    try:
        return np.broadcast_to(v, (n,)).copy()
    except ValueError:
        raise _core.ArgumentError(f"{name} must be a number or {n} numbers (one per problem), got {v.size}") from None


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
    s, e = _poses(starts, ends)
    return _core.solve_many_raw("tension", s, e, sigma=_per_problem(sigma, len(s), "sigma"), periods=periods)


def solve_many(model: str, starts, ends, length=None, periods: int = 1) -> dict:
    """Batch :func:`solve_free` (``model="free"``), :func:`solve_length`
    (``"length"``, ``length`` a scalar or (n,) array) or
    :func:`solve_scale_invariant` (``"scale_invariant"``) over n problems,
    parallel on all cores with the GIL released. ``starts``, ``ends``: (n, 3)
    arrays (radians). Returns the flat arrays of :func:`solve_tension_many`
    plus ``stable`` per row (1 true, 0 false, −1 undecided or not asked);
    rows of one problem are sorted by the model's energy.
    """
    s, e = _poses(starts, ends)
    lengths = None if length is None else _per_problem(length, len(s), "length")
    return _core.solve_many_raw(model, s, e, length=lengths, periods=periods)
