"""Discrete trajectories (Bruckstein–Netravali): solves per second for 10,
100 and 1000 links (all stationary trajectories: KKT Newton from 7 starts,
plus the paper's shooting sweep up to 201 links), next to SciPy SLSQP
(one local minimum from the linear start) on the same problems, same run;
"fast" is trajectory(..., fast=True): Newton from the linear start only;
"batch" is trajectory_many (the fast path over 20,000 problems, all cores).

Run: .venv/bin/python bench/bench_trajectory.py
"""

import time

import numpy as np
from scipy.optimize import minimize

import truespline as ts


def slsqp(links, a, b):
    n = links - 1
    full = lambda x: np.concatenate([[a], x, [b]])
    return minimize(
        lambda x: float(np.sum(np.diff(full(x)) ** 2)),
        np.linspace(a, b, n + 1)[1:-1],
        method="SLSQP",
        constraints=[{"type": "eq", "fun": lambda x: np.sum(np.sin(full(x)))}],
        options={"maxiter": 500},
    )


def rate(fn, problems, budget=3.0):
    t, k = time.perf_counter(), 0
    while k < len(problems) and time.perf_counter() - t < budget:
        fn(*problems[k])
        k += 1
    return k / (time.perf_counter() - t)


def main():
    rng = np.random.default_rng(3)
    print(
        f"{'links':>6} {'truespline (all) /s':>20} {'fast (one) /s':>14} {'batch /s':>10} {'us/solve batch':>15} {'SciPy SLSQP (one) /s':>22}"
    )
    for links in (10, 100, 1000):
        probs = [(links, *rng.uniform(-1.2, 1.2, 2)) for _ in range(2000)]
        ours = rate(lambda n, a, b: ts.trajectory(n, a, b), probs)
        fast = rate(lambda n, a, b: ts.trajectory(n, a, b, fast=True), probs)
        a, z = rng.uniform(-1.2, 1.2, (2, 20000 if links < 1000 else 2000))
        t = time.perf_counter()
        ts.trajectory_many(links, a, z)
        batch = len(a) / (time.perf_counter() - t)
        sp = rate(slsqp, probs, budget=3.0 if links < 1000 else 10.0)
        print(f"{links:>6} {ours:20.1f} {fast:14.1f} {batch:10.1f} {1e6 / batch:15.1f} {sp:22.2f}")


if __name__ == "__main__":
    main()
