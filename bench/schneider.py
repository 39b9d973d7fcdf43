"""Schneider's cubic Bézier fit (Graphics Gems, 1990: "An algorithm for
automatically fitting digitized curves"), the baseline of the fit
benchmark, written here from the paper (no maintained Python package
provides it): chord-length parameters, least squares for the two handle
lengths along fixed end tangents, up to four Newton reparameterisations,
and a split at the point of largest error, recursively, until every point
is within ``tol`` of its parameter's point on the cubic."""

from __future__ import annotations

import numpy as np

MAX_REPARAMETERISE = 4


def _unit(v: np.ndarray) -> np.ndarray:
    n = np.hypot(*v)
    return v / n if n > 0 else v


def _bezier(c: np.ndarray, u: np.ndarray) -> np.ndarray:
    v = 1 - u
    return (
        (v**3)[:, None] * c[0]
        + (3 * u * v * v)[:, None] * c[1]
        + (3 * u * u * v)[:, None] * c[2]
        + (u**3)[:, None] * c[3]
    )


def _fit_one(d: np.ndarray, u: np.ndarray, t1: np.ndarray, t2: np.ndarray) -> np.ndarray:
    """The cubic with ends d[0], d[-1], handles along t1, t2, least squares in u."""
    v = 1 - u
    a1, a2 = (3 * u * v * v)[:, None] * t1, (3 * u * u * v)[:, None] * t2
    rhs = d - ((v**3 + 3 * u * v * v)[:, None] * d[0] + (3 * u * u * v + u**3)[:, None] * d[-1])
    m = np.array([[np.sum(a1 * a1), np.sum(a1 * a2)], [np.sum(a1 * a2), np.sum(a2 * a2)]])
    b = np.array([np.sum(a1 * rhs), np.sum(a2 * rhs)])
    seg = np.hypot(*(d[-1] - d[0]))
    try:
        al1, al2 = np.linalg.solve(m, b)
    except np.linalg.LinAlgError:
        al1 = al2 = seg / 3
    if al1 < 1e-6 * seg or al2 < 1e-6 * seg:
        al1 = al2 = seg / 3
    return np.array([d[0], d[0] + al1 * t1, d[-1] + al2 * t2, d[-1]])


def _newton(c: np.ndarray, d: np.ndarray, u: np.ndarray) -> np.ndarray:
    """One Newton step of each u toward the nearest point of the cubic."""
    d1 = 3 * np.diff(c, axis=0)
    d2 = 2 * np.diff(d1, axis=0)
    v = 1 - u
    q = _bezier(c, u) - d
    q1 = (v * v)[:, None] * d1[0] + (2 * u * v)[:, None] * d1[1] + (u * u)[:, None] * d1[2]
    q2 = v[:, None] * d2[0] + u[:, None] * d2[1]
    num = np.sum(q * q1, axis=1)
    den = np.sum(q1 * q1, axis=1) + np.sum(q * q2, axis=1)
    step = np.where(den != 0, num / np.where(den != 0, den, 1), 0)
    return np.clip(u - step, 0, 1)


def fit(d: np.ndarray, tol: float) -> list[np.ndarray]:
    """Cubics (each (4, 2)) within ``tol`` of the points ``d`` (an open run)."""
    d = np.asarray(d, float)
    out: list[np.ndarray] = []
    stack = [(0, len(d) - 1, _unit(d[1] - d[0]), _unit(d[-2] - d[-1]))]
    while stack:
        first, last, t1, t2 = stack.pop()
        pts = d[first : last + 1]
        if len(pts) == 2:
            seg = np.hypot(*(pts[1] - pts[0])) / 3
            out.append(np.array([pts[0], pts[0] + seg * t1, pts[1] + seg * t2, pts[1]]))
            continue
        chord = np.r_[0, np.cumsum(np.hypot(*np.diff(pts, axis=0).T))]
        u = chord / chord[-1]
        c = _fit_one(pts, u, t1, t2)
        err = np.hypot(*(_bezier(c, u) - pts).T)
        for _ in range(MAX_REPARAMETERISE):
            if err.max() <= tol or err.max() > 4 * tol:
                break
            u = _newton(c, pts, u)
            c = _fit_one(pts, u, t1, t2)
            err = np.hypot(*(_bezier(c, u) - pts).T)
        if err.max() <= tol:
            out.append(c)
            continue
        split = int(np.clip(np.argmax(err[1:-1]) + 1, 1, len(pts) - 2)) + first
        centre = _unit(d[split - 1] - d[split + 1])
        # Right half first on the stack so the left comes out first.
        stack.append((split, last, -centre, t2))
        stack.append((first, split, t1, centre))
    return out
