"""The worst case of each public call that campaigns found slow: the time
to its answer or its refusal, one run each, with the outcome (the status,
or the error class and the start of its message). Goal: every refusal
within 2 s, every answer within seconds.

Run: .venv/bin/python bench/bench_worst.py
"""

from __future__ import annotations

import math
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

import truespline as ts

TMP = Path(tempfile.mkdtemp(prefix="truespline-worst-"))


def walk(n: int, seed: int) -> np.ndarray:
    """A random walk of ``n`` knots with unit steps."""
    a = np.random.default_rng(seed).uniform(0, 2 * math.pi, n)
    return np.cumsum(np.c_[np.cos(a), np.sin(a)], axis=0)


def polygon(p: np.ndarray) -> float:
    """The length of the polygon through ``p``."""
    return float(np.hypot(*np.diff(p, axis=0).T).sum())


def many_period_segment() -> ts.Elastica:
    return ts.Elastica(0.0, 0.0, 1.0, 400.0)


CASES: list[tuple[str, Callable[[], object]]] = [
    (
        "Elastica(σ=1e12, κ0'=1e6, L=1000).to_dxf(polyline=True)",
        lambda: ts.Elastica(1e12, 0.0, 1e6, 1000.0).to_dxf(str(TMP / "a.dxf"), polyline=True),
    ),
    (
        "Elastica(1, 0.5, 0.8, 4).to_dxf(tol=1e-12, polyline=True)",
        lambda: ts.Elastica(1.0, 0.5, 0.8, 4.0).to_dxf(str(TMP / "b.dxf"), tol=1e-12, polyline=True),
    ),
    (
        "spline.intersections(spline.reversed()) (overlap)",
        lambda: (lambda s: s.intersections(s.reversed()))(ts.spline(walk(8, 1))),
    ),
    (
        "many-period segment .intersections(itself) (overlap)",
        lambda: (lambda c: c.intersections(c))(many_period_segment()),
    ),
    (
        "many-period segment .self_intersections()",
        lambda: many_period_segment().self_intersections(),
    ),
    (
        "spline(10,000-knot random walk, corners every 100)",
        lambda: ts.spline(walk(10_000, 2), corners=list(range(100, 10_000, 100))).status,
    ),
    (
        "spline(30,000-knot random walk)",
        lambda: ts.spline(walk(30_000, 3)).status,
    ),
    (
        "spline(1,000-knot random walk, total length 1.5 times the polygon)",
        lambda: (lambda p: ts.spline(p, energy="length", total_length=1.5 * polygon(p)).status)(walk(1000, 4)),
    ),
    (
        "trajectory(100001, 0.3, -0.2, cost='length', total_length=1.5)",
        lambda: ts.trajectory(100_001, 0.3, -0.2, cost="length", total_length=1.5).status,
    ),
    (
        "solve_length((0,0,0), (1,0,1e12), 1.5, periods=64)",
        lambda: ts.solve_length((0, 0, 0), (1, 0, 1e12), 1.5, periods=64).status,
    ),
    (
        "solve_tension((0,0,1), (1,0,-1), σ=1e4, periods=64)",
        lambda: ts.solve_tension((0, 0, 1), (1, 0, -1), 1e4, periods=64).status,
    ),
    (
        "Elastica(0, 0, 1, 40).offset(d=1e6)",
        lambda: len(ts.Elastica(0.0, 0.0, 1.0, 40.0).offset(1e6)[0]),
    ),
]


def outcome(fn: Callable[[], object]) -> tuple[float, str]:
    t = time.perf_counter()
    try:
        r = fn()
        what = "answer" if r is None else f"answer: {r}"
    except (ts.TruesplineError, TypeError) as e:
        what = f"{type(e).__name__}: {str(e)[:60]}…"
    return time.perf_counter() - t, what


def main() -> None:
    print(f"{'call':<72} {'s':>6}  outcome")
    for name, fn in CASES:
        secs, what = outcome(fn)
        print(f"{name:<72} {secs:>6.2f}  {what}")


if __name__ == "__main__":
    main()
