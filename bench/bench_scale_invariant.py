"""Continuous scale-invariant curves (Bruckstein–Netravali 2.8–2.12):
problems per second for truespline.solve_scale_invariant (every stationary
curve of at most one period), next to SciPy solve_bvp on the paper's
TPBVP (2.10) with (2.9) at L = 1 (one solution from the linear start), on
the same random problems, same run.

Run: .venv/bin/python bench/bench_scale_invariant.py
"""

import math
import time

import numpy as np
from scipy.integrate import solve_bvp

import truespline as ts
from bench_trajectory import rate, slsqp  # the same SLSQP baseline: (2.8) as the discrete C*_D


def bvp(p0, p1):
    # y = (Ψ, Ψ', Y), parameter λ: 2Ψ'' = λ cos Ψ, Y' = sin Ψ, Y(0) = Y(1) = 0.
    s = np.linspace(0, 1, 21)
    y = np.vstack([p0 + (p1 - p0) * s, np.full_like(s, p1 - p0), np.zeros_like(s)])
    return solve_bvp(
        lambda s, y, p: np.vstack([y[1], 0.5 * p[0] * np.cos(y[0]), np.sin(y[0])]),
        lambda ya, yb, p: np.array([ya[0] - p0, yb[0] - p1, ya[2], yb[2]]),
        s,
        y,
        p=[0.0],
        tol=1e-8,
    )


def main():
    rng = np.random.default_rng(4)
    angles = rng.uniform(-math.pi, math.pi, (10_000, 2))
    probs = [((0.0, 0.0, a), (1.0, 0.0, b)) for a, b in angles]
    t = time.perf_counter()
    n = sum(len(ts.solve_scale_invariant(s, e)) for s, e in probs)
    ours = len(probs) / (time.perf_counter() - t)
    ok = [0, 0]

    def scipy_one(s, e):
        ok[0] += 1
        ok[1] += bvp(s[2], e[2]).success

    sp = rate(scipy_one, probs, budget=5.0)
    sq = rate(lambda s, e: slsqp(100, s[2], e[2]), probs, budget=5.0)
    print(
        f"truespline solve_scale_invariant, 1 core  {ours:10.1f} problems/s  ({n} solutions, {n / len(probs):.2f} per problem)"
    )
    print(
        f"SciPy solve_bvp (2.10), linear start      {sp:10.1f} problems/s  (one solution; converged on {ok[1]} of {ok[0]})"
    )
    print(f"SciPy SLSQP, (2.8) on 100 links           {sq:10.1f} problems/s  (one discretised minimum)")


if __name__ == "__main__":
    main()
