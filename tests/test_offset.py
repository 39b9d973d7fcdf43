"""Offsets: the Bézier pieces lie within the tolerance of the true
parallel curve o(s) = x(s) + d·n(s) (each sample's distance to o by dense
sampling of o and a bounded local minimisation), and the cusps are where
the radius of curvature equals d (κ(s) = 1/d, the closed form)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar
from scipy.spatial import cKDTree

import cubics
import truespline as ts


def bezier_pieces(pieces, n=25):
    return np.concatenate([cubics.points(p, n) for p in pieces])


def true_offset(c, d, s):
    e = c.evaluate(np.atleast_1d(s))
    return np.c_[e[:, 0] - d * np.sin(e[:, 2]), e[:, 1] + d * np.cos(e[:, 2])]


def distance_to_offset(c, d, pts, near=4):
    # Refined around each of the `near` nearest samples: next to a
    # self-crossing of the offset the nearest sample can be on the other branch.
    s = np.linspace(0, c.length, 20001)
    tree = cKDTree(true_offset(c, d, s))
    _, idx = tree.query(pts, k=near)
    h = s[1]
    out = []
    for p, nearest in zip(pts, idx):
        f = lambda v: float(np.hypot(*(true_offset(c, d, v)[0] - p)))  # noqa: E731
        best = math.inf
        for i in nearest:
            r = minimize_scalar(
                f, bounds=(max(s[i] - h, 0), min(s[i] + h, c.length)), method="bounded", options={"xatol": 1e-13}
            )
            best = min(best, r.fun, f(s[i]))
        out.append(best)
    return np.array(out)


@pytest.mark.parametrize("d", [0.3, -0.5, 1.0, 2.0])
def test_offset_within_tol_and_cusps_at_the_radius(d):
    c = ts.Elastica(1.0, 0.5, 0.8, 4.0)
    tol = 1e-5
    pieces, cusps = c.offset(d, tol)
    k = c.kappa(np.linspace(0, c.length, 100001))
    crossings = np.count_nonzero(np.sign(1 - d * k[1:]) * np.sign(1 - d * k[:-1]) < 0) + int(abs(1 - d * k[0]) < 1e-12)
    assert len(cusps) == crossings
    assert len(pieces) == len([s for s, _ in cusps if 0 < s < c.length]) + 1
    for s, pt in cusps:
        assert abs(1 - d * c.kappa(s)) < 1e-9
        assert np.allclose(true_offset(c, d, s)[0], pt, atol=1e-12)
    pts = bezier_pieces(pieces)
    # Bézier samples: within tol of the true offset (the reference's own
    # error is that of the bounded minimisation, ~1e-12).
    assert np.max(distance_to_offset(c, d, pts[::3])) <= tol * (1 + 1e-6)
    # Without cusps the offset is also at distance |d| from the curve.
    if not cusps:
        assert np.max(np.abs(c.distance(pts) - abs(d))) <= tol


def test_spline_offset_and_errors():
    sp = ts.spline([(0, 0), (1, 1), (2, 0), (3, 1)], sigma=0.5)
    pieces, cusps = sp.offset(0.05, 1e-6)
    assert not cusps and np.max(np.abs(sp.distance(bezier_pieces(pieces)) - 0.05)) <= 1e-6
    with pytest.raises(ts.NonFiniteError):
        ts.Elastica(1.0, 0.5, 0.8, 4.0).offset(math.nan)


@pytest.mark.parametrize("d", [0.4, -1.5, 3.0])
def test_offset_of_many_periods_repeats_one_period(d):
    # 12.4 periods: one period's offset moved by the period's translation.
    c = ts.Elastica(2.0, 1.5, 0.7, 12.4 * ts.Elastica(2.0, 1.5, 0.7, 1.0).period)
    tol = 1e-5
    pieces, cusps = c.offset(d, tol)
    k = c.kappa(np.linspace(0, c.length, 400001))
    crossings = np.count_nonzero(np.sign(1 - d * k[1:]) * np.sign(1 - d * k[:-1]) < 0)
    assert len(cusps) == crossings
    assert len(pieces) == len([s for s, _ in cusps if 0 < s < c.length]) + 1
    for s, pt in cusps:
        assert abs(1 - d * c.kappa(s)) < 1e-9
        assert np.allclose(true_offset(c, d, s)[0], pt, atol=1e-11)
    for p in pieces:  # each piece one continuous chain
        assert all(np.array_equal(a[3], b[0]) for a, b in zip(p[:-1], p[1:]))
    pts = bezier_pieces(pieces, n=9)
    assert np.max(distance_to_offset(c, d, pts)) <= tol * (1 + 1e-6)


@pytest.mark.parametrize("d", [0.1, -0.1])
def test_spline_offset_at_a_corner(d):
    # The knot (2, 0) is a corner turning left by Δθ: on the left (d > 0)
    # the two segments' offsets cross and a second piece begins; on the
    # right they open by 2|d sin(Δθ/2)| and an arc of radius |d| about the
    # knot joins them. (It once failed with a bogus tolerance error.)
    sp = ts.spline([(0, 0), (1, 0.5), (2, 0), (3, 0.7), (4, 0)], corners=[2])
    tol = 1e-6
    pieces, cusps = sp.offset(d, tol)
    assert not cusps and len(pieces) == (2 if d > 0 else 1)
    segs = sp.segments
    for p in pieces:
        assert np.all(p[1:, 0] == p[:-1, 3])  # continuous within a piece
    pts = bezier_pieces(pieces)
    # Every point is at distance |d| from one of the segments (the round
    # join's from the knot, the end of the segment before it), within tol.
    near = np.min([np.abs(s.distance(pts) - abs(d)) for s in segs], axis=0)
    assert np.max(near) <= tol
    # The offset starts and ends at the offsets of the spline's ends.
    assert np.allclose(pieces[0][0, 0], true_offset(segs[0], d, 0.0)[0], atol=1e-12)
    assert np.allclose(pieces[-1][-1, 3], true_offset(segs[-1], d, segs[-1].length)[0], atol=1e-12)
    if d < 0:
        # On the opening side no point comes nearer the spline than |d|.
        assert np.min(sp.distance(pts)) >= abs(d) - tol
