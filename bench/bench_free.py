"""Free-length curves (Horn, any data): problems per second for
truespline.solve_free (every stationary σ = 0 elastica of at most one period,
each with its stability verdict) on 10,000 random problems, next to SciPy
solve_bvp on the free-length boundary-value problem (κ'' = −κ³/2 with the
length a free parameter, one solution from the straight start) on the same
problems, same run.

Run: .venv/bin/python bench/bench_free.py
"""

import math
import time

import numpy as np
from scipy.integrate import solve_bvp

import truespline as ts


def bvp(p0, p1):
    # y = (x, y, θ, κ, κ') in t ∈ [0, 1], s = L t; parameter L.
    t = np.linspace(0, 1, 21)
    th = p0 + (p1 - p0) * t
    y = np.vstack([t, np.zeros_like(t), th, np.full_like(t, p1 - p0), np.zeros_like(t)])

    def f(t, y, p):
        L = p[0]
        return L * np.vstack([np.cos(y[2]), np.sin(y[2]), y[3], y[4], -0.5 * y[3] ** 3])

    def bc(ya, yb, p):
        return np.array([ya[0], ya[1], ya[2] - p0, yb[0] - 1, yb[1], yb[2] - p1])

    return solve_bvp(f, bc, t, y, p=[1.0], tol=1e-8)


def main():
    rng = np.random.default_rng(5)
    angles = rng.uniform(-math.pi / 2, math.pi / 2, (10_000, 2))
    probs = [((0.0, 0.0, a), (1.0, 0.0, b)) for a, b in angles]
    t = time.perf_counter()
    n = stable = 0
    for s, e in probs:
        r = ts.solve_free(s, e)
        n += len(r)
        stable += r.minimizer is not None
    ours = len(probs) / (time.perf_counter() - t)
    t, k, ok = time.perf_counter(), 0, 0
    while k < len(probs) and time.perf_counter() - t < 10:
        ok += bvp(probs[k][0][2], probs[k][1][2]).success
        k += 1
    sp = k / (time.perf_counter() - t)
    print(
        f"truespline solve_free, 1 core   {ours:10.1f} problems/s  ({n} stationary curves, a stable minimiser on {stable} of {len(probs)})"
    )
    print(
        f"SciPy solve_bvp, straight start {sp:10.1f} problems/s  (one stationary curve, no stability; converged on {ok} of {k})"
    )


if __name__ == "__main__":
    main()
