"""Points per second for 1e6 arc-length samples through Python, next to
SciPy's ellipj (the per-element cost of the Jacobi functions alone, which a
user building elastica on SciPy would pay at least once per point).

Run: .venv/bin/python bench/bench_eval.py   (or `make bench`)
"""

import os
import time

import numpy as np
from scipy.special import ellipj

import truespline as ts

N = 1_000_000


def best_of(f, repeat=5):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def main():
    cores = os.cpu_count()
    c = ts.Elastica(5.0, 1.0, 3.0, 10.0)
    s = np.linspace(0, c.length, N)
    u = np.linspace(0, 20, N)
    rows = [
        (f"truespline Elastica.sample(n)  ({cores} cores)", best_of(lambda: c.sample(N))),
        (f"truespline Elastica.point(s)   ({cores} cores)", best_of(lambda: c.point(s))),
        (f"truespline Elastica.evaluate(s) ({cores} cores)", best_of(lambda: c.evaluate(s))),
        ("truespline jacobi(u, m)        (sn, cn, dn, am, D)", best_of(lambda: ts.jacobi(u, 0.7))),
        ("scipy.special.ellipj(u, m)     (sn, cn, dn, ph only)", best_of(lambda: ellipj(u, 0.7))),
    ]
    print(f"{'what':58s} {'points/s':>12s}")
    for name, t in rows:
        print(f"{name:58s} {N / t:12.3e}")


if __name__ == "__main__":
    main()
