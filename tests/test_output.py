"""Bézier/SVG/polyline output, checked independently of the fitter: the
distance between curve and path is measured both ways with dense sampling
and exact Newton projection (numpy here, not the library's own check)."""

import math
import re

import numpy as np
import pytest
from scipy.spatial import cKDTree

import truespline as ts


def bezier_points(ctrl, n):
    t = np.linspace(0, 1, n)[:, None]
    p0, p1, p2, p3 = (ctrl[:, i][:, None, :] for i in range(4))
    mt = 1 - t
    return mt**3 * p0 + 3 * mt**2 * t * p1 + 3 * mt * t**2 * p2 + t**3 * p3


def distance_to_curve(curve, pts):
    """Exact distance of points to the curve: from each of the 3 nearest
    dense samples (a point near a self-crossing is near two branches),
    Gauss–Newton on (x(s) − p)·T(s) = 0 with the closed form (|x'| = 1)."""
    s_grid = np.linspace(0, curve.length, 20001)
    _, idx = cKDTree(curve.point(s_grid)).query(pts, k=3)
    best = np.full(len(pts), np.inf)
    for col in idx.T:
        s = s_grid[col]
        for _ in range(10):
            ev = curve.evaluate(s)
            f = (ev[:, 0] - pts[:, 0]) * np.cos(ev[:, 2]) + (ev[:, 1] - pts[:, 1]) * np.sin(ev[:, 2])
            s = np.clip(s - f, 0, curve.length)
        best = np.minimum(best, np.hypot(*(curve.point(s) - pts).T))
    return best


def _project(ctrl, piece, t, pts):
    p0, p1, p2, p3 = (ctrl[piece, i] for i in range(4))

    def at(t):
        tt = t[:, None]
        mt = 1 - tt
        b = mt**3 * p0 + 3 * mt**2 * tt * p1 + 3 * mt * tt**2 * p2 + tt**3 * p3
        d1 = 3 * (mt**2 * (p1 - p0) + 2 * mt * tt * (p2 - p1) + tt**2 * (p3 - p2))
        return b, d1

    for _ in range(10):
        b, d1 = at(t)
        # Gauss–Newton (|B'|² as the derivative): always a descent step.
        t = np.clip(t - np.sum((b - pts) * d1, axis=1) / np.sum(d1 * d1, axis=1), 0, 1)
    return np.hypot(*(at(t)[0] - pts).T)


def distance_to_path(ctrl, pts):
    """Exact distance of points to the Bézier path: from each of the 3
    nearest dense samples, Gauss–Newton on (B(t) − p)·B'(t) = 0 in that
    piece and in both neighbours (a sample at a joint belongs to two)."""
    n = 2001
    dense = bezier_points(ctrl, n)
    _, idx = cKDTree(dense.reshape(-1, 2)).query(pts, k=3)
    last = len(ctrl) - 1
    cands = []
    for col in idx.T:
        piece, t = col // n, (col % n) / (n - 1)
        cands += [
            _project(ctrl, piece, t, pts),
            _project(ctrl, np.maximum(piece - 1, 0), np.ones_like(t), pts),
            _project(ctrl, np.minimum(piece + 1, last), np.zeros_like(t), pts),
        ]
    return np.minimum.reduce(cands)


CURVES = [
    ts.Elastica(0.0, 0.0, 1.0, 4.0),
    ts.Elastica(5.0, 1.0, 3.0, 6.0, x0=1.0, y0=2.0, theta0=0.4),
    ts.Elastica(4.0, 1.9, 0.3, 12.0),
    ts.Elastica(-3.0, 1.0, 2.0, 5.0),
    ts.Elastica(2.0, 2.0, 0.0, 9.0),
    ts.Elastica(1.0, 0.0, 0.0, 3.0),
    ts.Elastica(4.0, 2.0, 0.0, math.pi),
]


@pytest.mark.parametrize("tol", [1e-3, 1e-6])
@pytest.mark.parametrize("k", range(len(CURVES)))
def test_bezier_within_tolerance_both_ways(k, tol):
    c = CURVES[k]
    ctrl = c.to_bezier(tol)
    assert ctrl.ndim == 3 and ctrl.shape[1:] == (4, 2)
    np.testing.assert_allclose(ctrl[0, 0], c.point(0.0), atol=1e-12)
    np.testing.assert_allclose(ctrl[-1, 3], c.point(c.length), atol=1e-12)
    np.testing.assert_array_equal(ctrl[1:, 0], ctrl[:-1, 3])
    path_pts = bezier_points(ctrl, 200).reshape(-1, 2)
    assert distance_to_curve(c, path_pts).max() <= tol
    curve_pts = c.point(np.linspace(0, c.length, 8000))
    assert distance_to_path(ctrl, curve_pts).max() <= tol


@pytest.mark.parametrize("tol", [1e-2, 1e-4, 1e-6])
def test_few_pieces_for_circles(tol):
    """Never more pieces than the classical circle construction needs
    (handles (4/3)tan(φ/4), error r·(4/27)·sin⁶(φ/4)/cos²(φ/4))."""
    r, turn = 1.0, 2 * math.pi
    c = ts.Elastica(1.0, 1.0, 0.0, turn * r)
    n_classic = 1
    while r * 4 / 27 * math.sin(turn / n_classic / 4) ** 6 / math.cos(turn / n_classic / 4) ** 2 > tol:
        n_classic += 1
    assert len(c.to_bezier(tol)) <= n_classic


def test_straight_line_is_one_piece():
    assert len(ts.Elastica(0.0, 0.0, 0.0, 10.0).to_bezier(1e-9)) == 1


def test_svg_path_parses_and_matches_control_points():
    c = CURVES[1]
    d = c.to_svg_path(1e-5)
    assert re.fullmatch(r"M [-\d.e]+ [-\d.e]+( C( [-\d.e]+){6})+", d)
    nums = np.array([float(v) for v in re.findall(r"[-\d.e]+", d)])
    ctrl = c.to_bezier(1e-5)
    np.testing.assert_array_equal(nums[:2], ctrl[0, 0])
    np.testing.assert_array_equal(nums[2:].reshape(-1, 3, 2), ctrl[:, 1:])


def test_polyline():
    c = CURVES[2]
    pts = c.to_polyline(50)
    np.testing.assert_allclose(pts, c.point(np.linspace(0, c.length, 50)), atol=1e-13)
    with pytest.raises(ValueError, match="n >= 2"):
        c.to_polyline(1)


def test_zero_length():
    c = ts.Elastica(1.0, 1.0, 0.0, 0.0, x0=2.0, y0=3.0)
    assert c.to_bezier(1e-6).shape == (0, 4, 2)
    assert c.to_svg_path(1e-6) == "M 2 3"
