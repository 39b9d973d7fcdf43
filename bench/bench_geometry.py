"""Geometry queries: the nearest point per query and the intersections per
pair, on elastic segments, next to the same queries on pyclothoids'
clothoid (`ClosestPoint`, `IntersectionArcLengths`; Clothoids' C++ through
its Python binding) on curves of the same size, in the same run, one
Python call per query on one core; and `Elastica.distance` on an array.
Repeated queries on the same curve objects (both libraries keep per-curve
state: ours the states of the subdivision, Clothoids its bounding-box
tree), and the first query on fresh curves, construction included.

Run: .venv/bin/python bench/bench_geometry.py  (pip install pyclothoids)
"""

from __future__ import annotations

import time

import numpy as np

import truespline as ts


def best(f, reps=3):
    out = []
    for _ in range(reps):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return min(out)


def main():
    from pyclothoids import Clothoid

    rng = np.random.default_rng(0)
    curves = [
        ts.Elastica(1.0, rng.uniform(-1, 1), rng.uniform(-1, 1), 2.0, 0.0, 0.0, rng.uniform(-0.5, 0.5))
        for _ in range(50)
    ]
    clothoids = [Clothoid.G1Hermite(*c.start, *c.end) for c in curves]
    pts = rng.uniform(-1, 3, (200, 2))
    n = len(curves) * len(pts)
    t_ours = best(lambda: [c.nearest((p[0], p[1])) for c in curves for p in pts]) / n
    t_cl = best(lambda: [k.ClosestPoint(p[0], p[1]) for k in clothoids for p in pts]) / n
    t_vec = best(lambda: [c.distance(pts) for c in curves]) / n
    pairs = [(curves[i], curves[(i + 7) % 50].translated(0.3, -0.2)) for i in range(50)]
    kpairs = [(Clothoid.G1Hermite(*a.start, *a.end), Clothoid.G1Hermite(*b.start, *b.end)) for a, b in pairs]
    t_int = best(lambda: [a.intersections(b) for a, b in pairs for _ in range(10)]) / (10 * len(pairs))
    t_kint = best(lambda: [a.IntersectionArcLengths(b) for a, b in kpairs for _ in range(10)]) / (10 * len(kpairs))
    args = [
        (a.sigma, a.kappa0, a.dkappa0, a.length, *a.start, b.sigma, b.kappa0, b.dkappa0, b.length, *b.start)
        for a, b in pairs
    ]
    poses = [(*a.start, *a.end, *b.start, *b.end) for a, b in pairs]
    t_fresh = best(lambda: [ts.Elastica(*q[:7]).intersections(ts.Elastica(*q[7:])) for q in args]) / len(args)
    t_kfresh = best(
        lambda: [Clothoid.G1Hermite(*q[:6]).IntersectionArcLengths(Clothoid.G1Hermite(*q[6:])) for q in poses]
    ) / len(poses)
    print("| query | truespline (exact elastica, global) | pyclothoids (clothoid) | ratio |")
    print("|---|---|---|---|")
    print(f"| nearest point, per query | {t_ours * 1e6:.1f} µs | {t_cl * 1e6:.1f} µs | {t_ours / t_cl:.2f} |")
    print(f"| distance(points), per point, all cores | {t_vec * 1e6:.1f} µs | — | — |")
    print(f"| intersections, per pair | {t_int * 1e6:.1f} µs | {t_kint * 1e6:.1f} µs | {t_int / t_kint:.2f} |")
    print(
        f"| intersections, fresh curves (construction included), per pair | {t_fresh * 1e6:.1f} µs "
        f"| {t_kfresh * 1e6:.1f} µs | {t_fresh / t_kfresh:.2f} |"
    )


if __name__ == "__main__":
    main()
