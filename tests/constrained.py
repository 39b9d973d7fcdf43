"""Newton's method for min f(x) subject to c(x) = 0, for the tests' direct
minimisations. Written here rather than taken from SciPy because a
reference must not depend on a third-party optimiser's version finding
something: this one is deterministic, every loop is bounded, and it says
whether it reached a strict local minimum (reduced gradient at the rounding
level, reduced Hessian of the Lagrangian positive definite).

Each iterate is feasible (c restored by Gauss–Newton along ∇c); the step
is the Newton step on the constraint's tangent space with the reduced
Hessian's eigenvalues replaced by their absolute values (floored), so it
always descends; a halving line search keeps f decreasing.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

Constraint = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, list[np.ndarray]]]


@dataclass
class Minimum:
    x: np.ndarray
    fun: float
    strict: bool  # converged, and the reduced Hessian is positive definite
    multipliers: np.ndarray


def _restore(cons: Optional[Constraint], x: np.ndarray, scale: float) -> Optional[np.ndarray]:
    if cons is None:
        return x
    for _ in range(60):
        c, j, _ = cons(x)
        if np.max(np.abs(c)) <= 1e-14 * scale:
            return x
        x = x - j.T @ np.linalg.solve(j @ j.T, c)
    return None


def local_minimum(
    f: Callable[[np.ndarray], float],
    grad: Callable[[np.ndarray], np.ndarray],
    hess: Callable[[np.ndarray], np.ndarray],
    x0: np.ndarray,
    cons: Optional[Constraint] = None,
    scale: float = 1.0,
    inside: Callable[[np.ndarray], bool] = lambda x: True,
    max_iter: int = 200,
) -> Optional[Minimum]:
    """The local minimum reached from ``x0``, or None where the constraint
    cannot be met near it or the start is not ``inside``. ``cons(x)`` gives
    (c, ∇c as rows, [∇²c_i]); ``scale`` is the constraint's natural size
    (its feasibility test is |c| ≤ 1e-14·scale); ``inside`` is an open
    region the iterates never leave (a strict inequality constraint)."""
    x = _restore(cons, np.asarray(x0, dtype=float), scale)
    if x is None or not inside(x):
        return None
    lam = np.zeros(0)
    for _ in range(max_iter):
        g, h = grad(x), hess(x)
        if cons is None:
            z = np.eye(len(x))
        else:
            c, j, hc = cons(x)
            lam = np.linalg.lstsq(j.T, g, rcond=None)[0]
            h = h - sum(li * hi for li, hi in zip(lam, hc))
            z = np.linalg.svd(j)[2][len(c) :].T  # orthonormal basis of the tangent space
        gr, hr = z.T @ g, z.T @ h @ z
        w, v = np.linalg.eigh(hr)
        fx = f(x)
        # Converged: the reduced gradient is at the rounding level of f's gradient.
        if np.linalg.norm(gr) <= 1e-11 * max(np.linalg.norm(g), abs(fx), 1e-300):
            return Minimum(x, fx, bool(w[0] > 1e-9 * np.max(np.abs(w))), lam)
        floor = 1e-10 * max(np.max(np.abs(w)), 1e-300)
        p = z @ (v @ ((v.T @ gr) / np.maximum(np.abs(w), floor)))
        t, moved = 1.0, False
        for _ in range(60):
            y = _restore(cons, x - t * p, scale)
            if y is not None and inside(y):
                fy = f(y)
                # Armijo, or (at the rounding level of f) a smaller reduced gradient.
                if fy <= fx - 1e-4 * t * (gr @ (z.T @ p)) or (
                    fy <= fx + 1e-13 * abs(fx) and t == 1.0 and _reduced_norm(cons, grad, y) < 0.5 * np.linalg.norm(gr)
                ):
                    x, moved = y, True
                    break
            t *= 0.5
        if not moved:
            return Minimum(x, fx, False, lam)
    return Minimum(x, f(x), False, lam)


def _reduced_norm(cons: Optional[Constraint], grad: Callable[[np.ndarray], np.ndarray], x: np.ndarray) -> float:
    g = grad(x)
    if cons is None:
        return float(np.linalg.norm(g))
    _, j, _ = cons(x)
    return float(np.linalg.norm(g - j.T @ np.linalg.lstsq(j.T, g, rcond=None)[0]))
