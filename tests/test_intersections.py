"""Intersections against a second method: dense polylines of both curves
(segment–segment crossings by orientation tests, numpy-vectorised), each
crossing refined by Newton on x₁(s) − x₂(t) = 0; and curve–line against
the sign changes of the sampled signed distance. Random curves in every
regime; tangential contacts checked on the circle."""

from __future__ import annotations

import math
import pickle
import re
import warnings

import numpy as np
import pytest
from scipy.optimize import fsolve

import truespline as ts
from sizes import size


def random_curve(rng, scale=1.0):
    sigma = float(rng.choice([0.0, rng.uniform(0, 10), rng.uniform(-3, 0)]))
    c = ts.Elastica(sigma, rng.uniform(-3, 3), rng.uniform(-5, 5), 1.0)
    length = float(rng.uniform(0.5, 2.5) * (c.period if math.isfinite(c.period) and c.period < 10 else 4.0))
    return ts.Elastica(sigma, c.kappa0, c.dkappa0, length, *rng.uniform(-0.5, 0.5, 2), rng.uniform(-3, 3))


def crossings(p, q):
    """Index pairs (i, j) where polyline segment p[i]p[i+1] crosses q[j]q[j+1]."""
    a, b = p[:-1, None, :], p[1:, None, :]
    c, d = q[None, :-1, :], q[None, 1:, :]

    def orient(u, v, w):
        return (v[..., 0] - u[..., 0]) * (w[..., 1] - u[..., 1]) - (v[..., 1] - u[..., 1]) * (w[..., 0] - u[..., 0])

    hit = (orient(a, b, c) * orient(a, b, d) < 0) & (orient(c, d, a) * orient(c, d, b) < 0)
    return np.argwhere(hit)


def reference(c1, c2, n=1500):
    s = np.linspace(0, c1.length, n)
    t = np.linspace(0, c2.length, n)
    p, q = c1.point(s), c2.point(t)
    out = []
    for i, j in crossings(p, q):
        f = lambda v: c1.point(v[0]) - c2.point(v[1])  # noqa: E731
        with warnings.catch_warnings():
            # fsolve reports slow progress once it is at the rounding level.
            warnings.simplefilter("ignore", RuntimeWarning)
            v = fsolve(f, [0.5 * (s[i] + s[i + 1]), 0.5 * (t[j] + t[j + 1])], xtol=1e-14)
        out.append(v)
    return sorted(out, key=lambda v: v[0])


@pytest.mark.campaign
def test_curve_curve_against_dense_polylines():
    rng = np.random.default_rng(8)
    total = 0
    for _ in range(size(50, 150)):
        c1, c2 = random_curve(rng), random_curve(rng)
        got = c1.intersections(c2)
        want = reference(c1, c2)
        assert len(got) == len(want), (c1, c2, got, want)
        for (s, t, pt), (s_ref, t_ref) in zip(got, want):
            assert abs(s - s_ref) < 1e-8 and abs(t - t_ref) < 1e-8
            assert np.allclose(c1.point(s), pt, atol=1e-9) and np.allclose(c2.point(t), pt, atol=1e-9)
        total += len(got)
        # Repeated queries read the curves' kept states: the same answer,
        # bit for bit, as on fresh copies of the curves.
        assert (
            c1.intersections(c2) == got == pickle.loads(pickle.dumps(c1)).intersections(pickle.loads(pickle.dumps(c2)))
        )
    assert total > size(15, 50)  # the random pairs do cross


def test_curve_line_against_sampled_sign_changes():
    rng = np.random.default_rng(9)
    for _ in range(300):
        c = random_curve(rng)
        q = rng.uniform(-1, 1, 2)
        ang = rng.uniform(0, math.pi)
        u = np.array([math.cos(ang), math.sin(ang)])
        s = np.linspace(0, c.length, 20001)
        xy = c.point(s)
        f = (xy[:, 0] - q[0]) * u[1] - (xy[:, 1] - q[1]) * u[0]
        changes = np.count_nonzero(np.sign(f[1:]) * np.sign(f[:-1]) < 0)
        got = c.intersect_line(tuple(q), tuple(u))
        assert len(got) == changes, (c, q, u)
        for _, ti, pt in got:
            d = np.array(pt) - q
            assert abs(d[0] * u[1] - d[1] * u[0]) < 1e-10
            assert np.allclose(q + ti * u, pt, atol=1e-9)


def test_tangency_and_self_intersection():
    circle = ts.Elastica(1.0, 1.0, 0.0, 2 * math.pi)  # centre (0, 1)
    (hit,) = circle.intersect_line((5.0, 2.0), (1.0, 0.0))  # the tangent at the top
    assert abs(hit[0] - math.pi) < 1e-4 and abs(hit[2][1] - 2.0) < 1e-12
    assert circle.intersect_line((0.0, 2.1), (1.0, 0.0)) == []
    # Love's figure eight over one period: it crosses itself once (and its
    # ends meet at the start point).
    k2, r = 0.8261147659849703, 2.0
    km = math.sqrt(2 * r * k2)
    e = ts.Elastica(km * km - r, km, 0.0, 1.0)
    e = ts.Elastica(km * km - r, km, 0.0, e.period)
    hits = e.self_intersections()
    inner = [h for h in hits if h[0] > 1e-6 and h[1] < e.length - 1e-6]
    assert len(inner) == 1
    s, t, pt = inner[0]
    assert np.allclose(e.point(s), e.point(t), atol=1e-9) and t - s > 1.0
    # A closed spline does not meet itself at its start point.
    sq = ts.spline([(1, 0), (0, 1), (-1, 0), (0, -1)], closed=True, energy="scale_invariant")
    assert sq.self_intersections() == []


@pytest.mark.parametrize("bad", [((0.0, 0.0), (0.0, 0.0)), ((math.nan, 0.0), (1.0, 0.0))])
def test_bad_line(bad):
    with pytest.raises(ts.TruesplineError):
        ts.Elastica(1.0, 0.5, 0.1, 2.0).intersect_line(*bad)
    with pytest.raises(TypeError):
        ts.Elastica(1.0, 0.5, 0.1, 2.0).intersections("circle")


@pytest.mark.parametrize(
    "name",
    ["spline and its reversal", "segment with itself", "circle of several turns"],
)
def test_overlaps_are_refused_at_once_with_where(name):
    """Curves that coincide along an arc have infinitely many common points:
    refused as soon as the search meets the overlap (it used to fill the
    2e6-cell budget, 0.6-1.6 s), naming a point of it that is on both."""
    import time

    sp = ts.spline([(0, 0), (1, 1), (2, 0), (3, 1)])
    seg = ts.Elastica(0.0, 0.0, 1.0, 40.0)
    circle = ts.Elastica(1.0, 1.0, 0.0, 30.0)
    a, b, call = {
        "spline and its reversal": (sp, sp.reversed(), lambda: sp.intersections(sp.reversed())),
        "segment with itself": (seg, seg, lambda: seg.intersections(seg)),
        "circle of several turns": (circle, circle, lambda: circle.self_intersections()),
    }[name]
    t0 = time.perf_counter()
    with pytest.raises(ts.OutOfRangeError, match="the curves coincide along an arc through s = ") as err:
        call()
    assert time.perf_counter() - t0 < 0.5
    s, t = (float(v) for v in re.findall(r"[st] = ([-0-9.e]+)", str(err.value))[:2])
    assert np.hypot(*(a.point(s) - b.point(t))) < 1e-7
