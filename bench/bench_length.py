"""Fixed-length curves (Kallay): problems per second for
truespline.solve_length (the stationary curves of at most one period found
by continuation, each with its stability verdict) on random problems, next
to SciPy solve_bvp on the fixed-length BVP (σ a free parameter, one
solution from the circular-arc start) on the same problems, same run.

Run: .venv/bin/python bench/bench_length.py
"""

import time
import warnings

import numpy as np
from scipy.integrate import solve_bvp

import truespline as ts


def bvp(p0, p1, length):
    # y = (x, y, θ, κ, κ') in t ∈ [0, 1], s = L t; parameter σ.
    t = np.linspace(0, 1, 21)
    th = p0 + (p1 - p0) * t
    y = np.vstack([t, np.zeros_like(t), th, np.full_like(t, (p1 - p0) / length), np.zeros_like(t)])

    def f(t, y, p):
        return length * np.vstack([np.cos(y[2]), np.sin(y[2]), y[3], y[4], -0.5 * y[3] ** 3 + 0.5 * p[0] * y[3]])

    def bc(ya, yb, p):
        return np.array([ya[0], ya[1], ya[2] - p0, yb[0] - 1, yb[1], yb[2] - p1])

    return solve_bvp(f, bc, t, y, p=[0.0], tol=1e-8)


def rate(fn, probs, budget):
    t, k, ok = time.perf_counter(), 0, 0
    while k < len(probs) and time.perf_counter() - t < budget:
        ok += bool(fn(*probs[k]))
        k += 1
    return k / (time.perf_counter() - t), ok, k


def main():
    warnings.simplefilter("ignore", RuntimeWarning)  # SciPy's failing runs overflow
    rng = np.random.default_rng(6)
    probs = [
        (a, b, l)
        for a, b, l in zip(rng.uniform(-1.2, 1.2, 2000), rng.uniform(-1.2, 1.2, 2000), rng.uniform(1.1, 3.0, 2000))
    ]
    ours, ok1, n1 = rate(lambda a, b, l: ts.solve_length((0, 0, a), (1, 0, b), l).minimizer is not None, probs, 20)
    sp, ok2, n2 = rate(lambda a, b, l: bvp(a, b, l).success, probs, 10)
    print(f"truespline solve_length, 1 core    {ours:8.1f} problems/s  (a stable minimiser on {ok1} of {n1})")
    print(
        f"SciPy solve_bvp, linear start        {sp:8.1f} problems/s  (one stationary curve, no stability; converged on {ok2} of {n2})"
    )


if __name__ == "__main__":
    main()
