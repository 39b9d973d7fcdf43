"""Tension solver (Brunnett–Wendt, all solutions ≤ one period): problems per
second on one core and on all cores, next to a SciPy shooting solver
(solve_ivp + root from several starts) on the same problems, same run.

Run: .venv/bin/python bench/bench_tension.py
"""

import math
import os
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import root

import truespline as ts


def problems(n, seed=1):
    rng = np.random.default_rng(seed)
    phi = rng.uniform(0, 2 * np.pi, n)
    starts = np.column_stack([np.zeros(n), np.zeros(n), np.full(n, np.pi / 2)])
    ends = np.column_stack([np.cos(phi), np.sin(phi), rng.uniform(-np.pi, np.pi, n)])
    return starts, ends, rng.uniform(0, 100, n)


def scipy_shooting(end, sigma, starts=12):
    """The baseline a user would write: Newton (scipy.optimize.root, hybr) on
    (κ0, κ0', L) with DOP853 inside, from a few starting guesses."""

    def resid(u):
        k0, dk0, length = u
        if length <= 0:
            return [1e3, 1e3, 1e3]
        sol = solve_ivp(
            lambda s, y: [math.cos(y[2]), math.sin(y[2]), y[3], y[4], -0.5 * y[3] ** 3 + 0.5 * sigma * y[3]],
            (0, length),
            [0, 0, math.pi / 2, k0, dk0],
            method="DOP853",
            rtol=1e-9,
            atol=1e-11,
        )
        x, y, th = sol.y[0, -1], sol.y[1, -1], sol.y[2, -1]
        return [x - end[0], y - end[1], (th - end[2] + math.pi) % (2 * math.pi) - math.pi]

    found = []
    rng = np.random.default_rng(0)
    for _ in range(starts):
        r = root(resid, [rng.uniform(-8, 8), rng.uniform(-10, 10), rng.uniform(1, 4)], method="hybr")
        if r.success and max(abs(v) for v in r.fun) < 1e-8:
            found.append(r.x)
    return found


def main():
    n = 10_000
    starts, ends, sig = problems(n)
    t = time.perf_counter()
    for i in range(n):  # one call per problem, Python overhead included
        ts.solve_tension(starts[i], ends[i], sig[i])
    one = n / (time.perf_counter() - t)
    t = time.perf_counter()
    out = ts.solve_tension_many(starts, ends, sig)
    allc = n / (time.perf_counter() - t)
    m = 5
    t = time.perf_counter()
    for i in range(m):
        scipy_shooting(ends[i], sig[i])
    sp = m / (time.perf_counter() - t)
    print(f"truespline solve_tension, 1 core        {one:10.1f} problems/s  (all solutions)")
    print(
        f"truespline solve_tension_many, {os.cpu_count()} cores  {allc:10.1f} problems/s  "
        f"({out['count'].sum()} solutions, {out['count'].mean():.2f} per problem)"
    )
    print(f"SciPy shooting (12 starts, DOP853+hybr) {sp:10.2f} problems/s  (finds some solutions, no completeness)")


if __name__ == "__main__":
    main()
