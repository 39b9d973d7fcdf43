"""The spline as a plane curve: each transform and part is checked against
an independent fresh solve of the transformed problem and against the
original curve point by point; the bounding box and the sampling within a
distance against dense sampling."""

from __future__ import annotations

import math

import numpy as np
import pytest

import truespline as ts
from test_spline import ENERGIES, random_knots, solve

# Two solves of one problem agree to the Newton tolerance (1e-12 in the
# unit-chord frame) times the conditioning: 1e-9 relative.
SAME = 1e-9


def cases():
    rng = np.random.default_rng(11)
    for energy in ENERGIES:
        for closed in (False, True):
            yield energy, closed, random_knots(rng, 7, closed)


CASES = list(cases())


def same_curve(a: ts.Spline, b: ts.Spline) -> None:
    assert a.status == b.status == "ok", (a.message, b.message)
    assert abs(a.bending_energy - b.bending_energy) <= SAME * b.bending_energy
    s = np.linspace(0, b.length, 257)
    assert np.abs(a.point(s * a.length / b.length) - b.point(s)).max() <= SAME * (1 + np.abs(b.knots).max())


@pytest.mark.parametrize("energy, closed, pts", CASES)
def test_transforms_are_the_splines_of_the_transformed_knots(energy, closed, pts):
    sp = solve(pts, energy, closed=closed)
    assert sp.status == "ok", sp.message
    length = sp.length if energy == "length" else None
    kw = {"closed": closed, **({"total_length": length} if length else {})}
    a, c = 0.7, np.array([0.3, -1.2])
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    moved = (pts - c) @ rot.T + c + [2.0, 0.5]
    same_curve(sp.rotated(a, tuple(c)).translated(2.0, 0.5), solve(moved, energy, **kw))
    # Scaling: tension σ/λ², a fixed length λL.
    lam = 2.5
    scaled_kw = dict(kw)
    if energy == "tension":
        scaled_kw["sigma"] = ts.DEFAULTS["spline_sigma"] / lam**2
    if energy == "length":
        scaled_kw["total_length"] = kw["total_length"] * lam
    same_curve(sp.scaled(lam), solve(pts * lam, energy, **scaled_kw))
    mirrored = sp.mirrored()
    same_curve(mirrored, solve(pts * [1, -1], energy, **kw))
    # Reversed: x̃(s) = x(L − s), θ̃(s) = θ(L − s) + π.
    rev = sp.reversed()
    s = np.linspace(0, sp.length, 101)
    assert np.abs(rev.point(s) - sp.point(sp.length - s)).max() < 1e-10 * (1 + np.abs(pts).max())
    turn = np.remainder(rev.theta(s) - sp.theta(sp.length - s) - math.pi + math.pi, 2 * math.pi) - math.pi
    assert np.abs(turn).max() < 1e-9
    order = np.r_[0, np.arange(len(pts) - 1, 0, -1)] if closed else np.arange(len(pts) - 1, -1, -1)
    same_curve(rev, solve(pts[order], energy, **kw))
    assert length is None or abs(rev.length - length) < 1e-10 * length


@pytest.mark.parametrize("energy, closed, pts", CASES)
def test_parts_are_minima_of_their_own_problem(energy, closed, pts):
    sp = solve(pts, energy, closed=closed)
    total = sp.length
    for a, b in [(0.13 * total, 0.71 * total), (0.0, 0.4 * total), (0.5 * total, total)]:
        part = sp.subsegment(a, b)
        assert abs(part.length - (b - a)) < 1e-12 * total
        # Point by point the original, energy ∫ₐᵇκ² from the original's E(s).
        t = np.linspace(0, b - a, 65)
        assert np.abs(part.point(t) - sp.point(a + t)).max() < 1e-10 * (1 + np.abs(pts).max())
        e = sp.evaluate(np.array([a, b]))[:, 5]
        assert abs(part.bending_energy - (e[1] - e[0])) < 1e-10 * sp.bending_energy
        # Its knots: the cut points and the original knots between them.
        inside = [k for k, s in zip(sp.knots, np.cumsum([0] + [c.length for c in sp.segments])) if a < s < b]
        assert len(part.knots) == len(inside) + 2
        assert np.array_equal(part.knots[1:-1], np.reshape(inside, (-1, 2)))
        # The part solved afresh as its own problem (clamped ends, same σ) is this curve.
        tangents = np.full(len(part.knots), np.nan)
        tangents[[0, -1]] = part.tangents[[0, -1]]
        kw = {"energy": part.model, "tangents": tangents}
        if part.model == "tension":
            kw["sigma"] = part.sigma
        if part.model == "length":
            kw["total_length"] = b - a
        fresh = ts.spline(part.knots, **kw)
        same_curve(part, fresh)
        assert part.stable is True and fresh.stable is True
    left, right = sp.split(0.3 * total)
    assert abs(left.length + right.length - total) < 1e-12 * total
    assert np.allclose(left.point(left.length), right.point(0.0), atol=1e-12)


def test_parts_cut_at_a_knot_have_no_empty_segment():
    pts = random_knots(np.random.default_rng(3), 6, False)
    sp = ts.spline(pts)
    s = np.cumsum([0] + [c.length for c in sp.segments])
    part = sp.subsegment(s[1], s[4])
    assert len(part.segments) == 3 and np.allclose(part.knots, pts[1:5], atol=1e-12)
    with pytest.raises(ts.OutOfRangeError, match="a < b"):
        sp.subsegment(1.0, 1.0)
    with pytest.raises(ts.OutOfRangeError):
        sp.subsegment(0.0, 2 * sp.length)


@pytest.mark.parametrize("energy, closed, pts", CASES[::3])
def test_box_theta_kappa_and_sampling_within_a_distance(energy, closed, pts):
    sp = solve(pts, energy, closed=closed)
    dense = sp.sample(20001)
    xmin, ymin, xmax, ymax = sp.bounding_box()
    # Dense samples lie inside, and touch each side to the sampling's
    # resolution (κ h²/2 with h = L/20000).
    h = sp.length / 20000
    slack = 0.5 * np.abs(dense.kappa).max() * h * h + 1e-12
    assert xmin - 1e-12 <= dense.x.min() <= xmin + slack and xmax - slack <= dense.x.max() <= xmax + 1e-12
    assert ymin - 1e-12 <= dense.y.min() <= ymin + slack and ymax - slack <= dense.y.max() <= ymax + 1e-12
    ev = sp.evaluate(dense.s[::97])
    assert np.array_equal(sp.theta(dense.s[::97]), ev[:, 2]) and np.array_equal(sp.kappa(dense.s[::97]), ev[:, 3])
    for tol in (1e-2, 1e-4):
        smp = sp.sample(tol=tol)
        poly = smp.points
        # Every knot is a sample; every dense point within tol of the polyline.
        for k in sp.knots:
            assert np.hypot(*(poly - k).T).min() < 1e-12 * (1 + np.abs(k).max())
        a, d = poly[:-1], np.diff(poly, axis=0)
        worst = 0.0
        for p in np.c_[dense.x, dense.y][::7]:
            t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.einsum("ij,ij->i", d, d), 0, 1)
            worst = max(worst, np.hypot(*(a + t[:, None] * d - p).T).min())
        assert worst <= tol, (worst, tol)
        # Not wastefully dense: the bound K h²/8 is within a factor ~4 of the sag.
        assert len(smp.s) < 4 * sp.length * math.sqrt(np.abs(dense.kappa).max() / (8 * tol)) + 4 * len(sp.knots)
    with pytest.raises(ts.ArgumentError, match="either n"):
        sp.sample(10, tol=1e-3)
    with pytest.raises(ts.OutOfRangeError):
        sp.sample(tol=0.0)


def test_plot_draws_the_sampled_curve_and_its_knots():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sp = ts.spline(random_knots(np.random.default_rng(2), 5, False))
    fig, ax = plt.subplots()
    assert sp.plot(ax, comb=0.1, color="k") is ax
    curve, knots = ax.lines[0], ax.lines[1]
    x0, y0, x1, y1 = sp.bounding_box()
    expected = sp.sample(tol=1e-4 * max(x1 - x0, y1 - y0)).points
    assert np.array_equal(np.c_[curve.get_xdata(), curve.get_ydata()], expected)
    assert np.array_equal(np.c_[knots.get_xdata(), knots.get_ydata()], sp.knots)
    assert len(ax.lines) == 2 + 200 + 1  # curve, knots, 200 teeth, the comb's outline
    plt.close(fig)


def test_queries_do_not_reach_across_a_corner():
    # A tangent break inside one cell made the bounds (which take the
    # tangent as continuous) drop the arm after a corner: nearest points,
    # distances and line hits against dense sampling, on both sides.
    sp = ts.spline([(0, 0), (0, -1), (-2, 0), (-3, 1)], corners=[1], energy="scale_invariant")
    dense = sp.sample(200_001)
    rng = np.random.default_rng(8)
    pts = np.array([0.0, -1.0]) + rng.normal(0, 0.2, (200, 2))
    d = sp.distance(pts)
    brute = np.array([np.hypot(dense.x - x, dense.y - y).min() for x, y in pts])
    # Dense spacing L/2e5: the brute force is above the truth by < h²κ/8 + h/2.
    assert np.all(d <= brute + 1e-12) and np.all(brute - d <= sp.length / 2e5)
    s, dist, _ = sp.nearest((-0.3, -0.95))
    assert s > sp.segments[0].length and abs(dist - sp.distance([[-0.3, -0.95]])[0]) < 1e-12
    hits = sp.intersect_line((-0.5, -0.9), (1.0, 0.0))
    crossings = np.count_nonzero(np.diff(np.sign(dense.y + 0.9)))
    assert len(hits) == crossings
