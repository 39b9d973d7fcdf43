"""Property-based campaign over the public Python API (hypothesis).

Strategies are biased to the hard values: NaN, ±inf, −0.0, subnormals,
1e±300, chords 1e-12 and 1e12, angles 1e6 rad, lengths 0 and 1e9, huge
and negative integers, bools, strings, wrong shapes and empty arrays.
Every call must return a result that keeps its promises (finite numbers,
non-negative energies, solutions that meet their data) or raise a
``TruesplineError`` (a ``ValueError``) or ``TypeError`` with a message;
each example within the deadline. ``make test`` runs the ``ci`` profile;
``make fuzz`` the ``nightly`` one (10⁵ examples per function).
"""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import truespline as ts

settings.register_profile(
    "ci", max_examples=60, deadline=5000, suppress_health_check=[HealthCheck.too_slow], derandomize=True
)
settings.register_profile("nightly", max_examples=100_000, deadline=5000, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("TRUESPLINE_FUZZ", "ci"))

HARD = [math.nan, math.inf, -math.inf, -0.0, 0.0, 5e-324, 1e-300, -1e-300, 1e-12, 1e12, 1e300, -1e300, 1e6, 1e9]
hard = st.sampled_from(HARD)
#: Numbers: mostly ordinary, often hard.
number = st.one_of(st.floats(-10, 10), hard, st.floats(allow_nan=True, allow_infinity=True))
#: Wrong types in a number's place.
junk = st.sampled_from([None, "1", [1.0], True, {}, 10**400, -(2**64)])
maybe_number = st.one_of(number, number, number, junk)
count = st.one_of(
    st.integers(-3, 300), st.sampled_from([2**31, 2**63, 2**64, 10**400, -(2**63)]), st.sampled_from([True, 1.5, "3"])
)
angle = st.one_of(st.floats(-7, 7), st.sampled_from([1e6, -1e6, 1e12, math.nan]))
pose = st.tuples(maybe_number, maybe_number, st.one_of(angle, maybe_number))
periods = st.one_of(st.integers(-1, 3), st.sampled_from([65, 10**400, True, 1.5]))

ERRORS = (ts.TruesplineError, TypeError)


def _finite(*values):
    for v in values:
        assert np.all(np.isfinite(np.asarray(v, dtype=float))), values


def _call(f, *args, **kwargs):
    """f(...) or None when it refused with one of the package's errors and a message."""
    try:
        return f(*args, **kwargs)
    except ERRORS as e:
        assert str(e), f"{type(e).__name__} without a message"
        return None


def _check_curve(c):
    _finite(c.sigma, c.kappa0, c.dkappa0, c.length, c.start, c.end, c.total_energy)
    assert c.bending_energy >= 0.0 and c.length >= 0.0


@given(sigma=maybe_number, k0=maybe_number, dk0=maybe_number, length=maybe_number, start=pose)
def test_elastica(sigma, k0, dk0, length, start):
    c = _call(ts.Elastica, sigma, k0, dk0, length, *start)
    if c is not None:
        _check_curve(c)


curves = st.builds(
    lambda s, k, d, l, th: _call(ts.Elastica, s, k, d, l, 0.0, 0.0, th),
    st.one_of(st.floats(-50, 50), hard),
    st.one_of(st.floats(-5, 5), hard),
    st.one_of(st.floats(-5, 5), hard),
    st.one_of(st.floats(0, 20), st.sampled_from([0.0, 1e-12, 1e3, 1e6, 1e9])),
    angle,
).filter(lambda c: c is not None)


@given(c=curves, s=maybe_number, n=count, tol=maybe_number, other=maybe_number)
def test_curve_methods(c, s, n, tol, other):
    L = c.length
    for method, args in [
        ("kappa", (s,)),
        ("theta", (s,)),
        ("dkappa", (s,)),
        ("point", (s,)),
        ("split", (s,)),
        ("subsegment", (0.0, s)),
        ("translated", (s, other)),
        ("rotated", (s,)),
        ("scaled", (s,)),
    ]:
        out = _call(getattr(c, method), *args)
        if out is None:
            continue
        if isinstance(out, ts.Elastica):
            _check_curve(out)
        elif isinstance(out, tuple) and isinstance(out[0], ts.Elastica):
            for part in out:
                _check_curve(part)
            assert math.isclose(out[0].length + out[1].length, L, rel_tol=1e-12, abs_tol=1e-300)
        else:
            _finite(out)
    for method in ("reversed", "mirrored"):
        out = _call(getattr(c, method))
        if out is not None:
            _check_curve(out)
            assert math.isclose(out.bending_energy, c.bending_energy, rel_tol=1e-9, abs_tol=1e-12)
    for method, args in [("sample", (n,)), ("to_polyline", (n,))]:
        out = _call(getattr(c, method), *args)
        if out is not None:
            _finite(np.asarray(out.x if hasattr(out, "x") else out))
    box = _call(c.bounding_box)
    if box is not None:
        _finite(box)
        assert box[0] <= box[2] and box[1] <= box[3]
    for method in ("to_bezier", "to_svg_path"):
        out = _call(getattr(c, method), tol)
        if out is not None and method == "to_bezier":
            _finite(out)
    near = _call(c.nearest, (s, other))
    if near is not None:
        _finite(near[0], near[1])
        assert near[1] >= 0.0
    for method, args in [("offset", (s, tol)), ("intersect_line", ((s, other), (1.0, 0.5)))]:
        _call(getattr(c, method), *args)


def _check_solutions(res, start, end):
    assert res.status in ("ok", "no_solution", "no_stable_minimizer") and res.message
    scale = 1.0 + max(abs(v) for v in (*start[:2], *end[:2]))
    for sol in res:
        c = sol.curve
        _check_curve(c)
        e = c.end
        # Each solution meets its end pose (the solvers verify in the chord's frame).
        assert math.hypot(e[0] - end[0], e[1] - end[1]) <= 1e-8 * scale, (e, end)
        # Directions mod 2π: reducing an angle θ by a rounded 2π costs up to
        # about 1e-15·|θ| (1e-3 at θ = 1e12 rad), on top of the solvers' 1e-7.
        d = (e[2] - end[2] + math.pi) % (2 * math.pi) - math.pi
        assert abs(d) <= 1e-7 + 1e-15 * abs(end[2]), (e, end)


solvers = st.sampled_from(["tension", "free", "length", "scale_invariant"])


@given(model=solvers, start=pose, end=pose, sigma=maybe_number, length=maybe_number, periods=periods)
def test_solvers(model, start, end, sigma, length, periods):
    call = {
        "tension": lambda: ts.solve_tension(start, end, sigma, periods),
        "free": lambda: ts.solve_free(start, end, periods),
        "length": lambda: ts.solve_length(start, end, length, periods),
        "scale_invariant": lambda: ts.solve_scale_invariant(start, end, periods),
    }[model]
    res = _call(call)
    if res is not None:
        _check_solutions(res, start, end)


# Ordinary poses at every scale: chords from 1e-12 to 1e12, angles up to 1e6 rad.
scaled_pose = st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.one_of(st.floats(-7, 7), st.just(1e6)))


@given(
    model=solvers,
    a=scaled_pose,
    b=scaled_pose,
    scale=st.sampled_from([1e-12, 1e-6, 1.0, 1e6, 1e12]),
    sigma=st.floats(0, 100),
    stretch=st.floats(1.0, 5.0),
)
def test_solvers_at_every_scale(model, a, b, scale, sigma, stretch):
    start = (a[0] * scale, a[1] * scale, a[2])
    end = (b[0] * scale, b[1] * scale, b[2])
    chord = math.hypot(end[0] - start[0], end[1] - start[1])
    call = {
        "tension": lambda: ts.solve_tension(start, end, sigma / scale**2),
        "free": lambda: ts.solve_free(start, end),
        "length": lambda: ts.solve_length(start, end, stretch * chord),
        "scale_invariant": lambda: ts.solve_scale_invariant(start, end),
    }[model]
    res = _call(call)
    if res is not None:
        _check_solutions(res, start, end)


@given(
    links=count,
    a=st.one_of(angle, maybe_number),
    b=st.one_of(angle, maybe_number),
    cost=st.sampled_from(["scale_invariant", "length", "barrier", "nonsense"]),
    k=st.one_of(st.floats(0, 2), hard),
    m=st.sampled_from([2, 4, 6, 8, 3, 0, -2, 10**400]),
    fast=st.booleans(),
)
def test_trajectory(links, a, b, cost, k, m, fast):
    kwargs = {"barrier": (k, m)} if cost == "barrier" else {"cost": cost}
    if isinstance(links, int) and not isinstance(links, bool) and links > 2000:
        links = 2000  # the bound itself is tested in test_contract; keep examples fast
    res = _call(ts.trajectory, links, a, b, fast=fast, **kwargs)
    if res is None:
        return
    assert res.status and res.message
    for sol in res.solutions:
        psi = np.asarray(sol["psi"])
        _finite(psi)
        # One direction per link, the given ends, and ΔY = Σ sin ψi = 0 < ΔX.
        assert len(psi) == links and psi[0] == float(a) and psi[-1] == float(b)
        y, x = np.sum(np.sin(psi)), np.sum(np.cos(psi))
        assert abs(y) <= 1e-9 * len(psi) and x > 0, (y, x)


points = st.one_of(
    st.lists(st.tuples(st.floats(-10, 10), st.floats(-10, 10)), min_size=0, max_size=12),
    st.lists(st.tuples(maybe_number, maybe_number), min_size=0, max_size=6),
    st.sampled_from([[], [[0.0]], [[0.0, 0.0, 0.0]], "abc", None, [[1e300, 0.0], [-1e300, 0.0], [0.0, 1.0]]]),
)


@given(
    pts=points,
    closed=st.booleans(),
    energy=st.sampled_from(["tension", "free", "scale_invariant", "length", "bending"]),
    sigma=st.one_of(st.none(), st.floats(0, 10), hard),
    total=st.one_of(st.none(), st.floats(0, 200), hard),
)
def test_spline(pts, closed, energy, sigma, total):
    sp = _call(ts.spline, pts, closed=closed, energy=energy, sigma=sigma, total_length=total)
    if sp is None or sp.status != "ok":
        assert sp is None or sp.message
        return
    knots = np.asarray(pts, dtype=float)
    scale = 1.0 + np.abs(knots).max()
    segs = sp.segments
    for i, seg in enumerate(segs):
        _check_curve(seg)
        a, b = knots[i], knots[(i + 1) % len(knots)]
        assert math.hypot(seg.start[0] - a[0], seg.start[1] - a[1]) <= 1e-9 * scale
        assert math.hypot(seg.end[0] - b[0], seg.end[1] - b[1]) <= 1e-9 * scale
    _finite(sp.kappa_jumps)


@given(m=maybe_number, mc=st.one_of(st.none(), maybe_number), u=maybe_number)
def test_special_functions(m, mc, u):
    out = _call(ts.complete_integrals, m, mc)
    if out is not None:
        _finite(out)
    out = _call(ts.jacobi, u, m, mc)
    if out is not None:
        _finite(out)


@pytest.mark.parametrize("bad", [[[0, 0], [0, 0], [1, 1]], [[0, 0]], [[math.nan, 0], [1, 1]]])
def test_spline_refusals_are_errors(bad):
    with pytest.raises(ts.TruesplineError):
        ts.spline(bad)


arrays = st.one_of(
    st.lists(st.tuples(st.floats(-3, 3), st.floats(-3, 3), st.floats(-4, 4)), min_size=0, max_size=5),
    st.lists(st.tuples(maybe_number, maybe_number, maybe_number), min_size=1, max_size=3),
    st.sampled_from([[], [[0.0, 0.0]], "x", None, [[1.0, 2.0, 3.0, 4.0]]]),
)


@given(
    model=st.sampled_from(["tension", "free", "length", "scale_invariant", "bogus", 3]),
    a=arrays,
    b=arrays,
    sigma=maybe_number,
    length=maybe_number,
    periods=periods,
)
def test_problem_and_batches(model, a, b, sigma, length, periods):
    start = a[0] if isinstance(a, list) and a and isinstance(a[0], tuple) else (0.0, 0.0, 0.0)
    end = b[0] if isinstance(b, list) and b and isinstance(b[0], tuple) else (1.0, 0.0, 0.0)
    p = _call(ts.Problem, start, end, model, sigma=sigma, length=length, periods=periods)
    if p is not None:
        res = _call(ts.solve, p)
        if res is not None:
            _check_solutions(res, p.start, p.end)
    for call in (
        lambda: ts.solve_tension_many(a, b, sigma, periods),
        lambda: ts.solve_many(model, a, b, length=length, periods=periods),
    ):
        out = _call(call)
        if out is not None:
            assert isinstance(out, dict)


@given(a=pose, b=pose)
def test_compare(a, b):
    rows = _call(ts.compare, a, b)
    if rows is not None:
        for r in rows:
            assert r.family and r.status
            if r.status == "ok":
                _finite(r.energy, r.length)
                assert r.energy >= 0.0
    _call(ts.compare_json, a, b)


@given(
    links=st.one_of(st.integers(-2, 60), st.sampled_from([10**400, True])),
    a=st.one_of(st.lists(st.floats(-3, 3), min_size=0, max_size=4), st.sampled_from([[math.nan], "a", None])),
    b=st.one_of(st.lists(st.floats(-3, 3), min_size=0, max_size=4), st.sampled_from([[math.inf], "b", None])),
)
def test_trajectory_many(links, a, b):
    out = _call(ts.trajectory_many, links, a, b)
    if out is not None:
        assert len(out["psi"]) == len(out["error"])


@given(
    i=st.one_of(st.integers(-6, 6), st.sampled_from([10**400, True, 1.5])),
    x=maybe_number,
    y=maybe_number,
    n=count,
    tol=maybe_number,
)
def test_spline_methods(i, x, y, n, tol):
    sp = ts.spline([(0, 0), (1, 1), (2, 0), (3, 1)], sigma=0.5)
    moved = _call(sp.moved, i, x, y)
    if moved is not None and moved.status == "ok":
        for seg in moved.segments:
            _check_curve(seg)
    for method, args in [("sample", (n,)), ("nearest", ((x, y),)), ("offset", (x, tol)), ("to_bezier", (tol,))]:
        _call(getattr(sp, method), *args)


#: Point arguments: ordinary, hard, and of the wrong shape or kind.
point = st.one_of(
    st.tuples(st.floats(-5, 5), st.floats(-5, 5)),
    st.tuples(maybe_number, maybe_number),
    st.sampled_from([(1.0,), (1.0, 2.0, 3.0), "ab", (True, False), [[1.0, 2.0]], None, 3.0]),
)
_QUERIED = (ts.Elastica(1.0, 0.5, 0.8, 4.0), ts.spline([(0, 0), (1, 1), (2, 0), (3, 1)], sigma=0.5))


@given(which=st.sampled_from([0, 1]), p=point, q=point, tol=maybe_number, scale=maybe_number)
def test_geometry_queries(which, p, q, tol, scale):
    # Every geometry query of Elastica and Spline with hard arguments: an
    # answer with finite numbers, or one of the package's errors.
    c = _QUERIED[which]
    near = _call(c.nearest, p, tol=tol)
    if near is not None:
        _finite(near[0], near[1], near[2])
    for method, args, kwargs in [
        ("distance", ([p],), {"tol": tol}),
        ("intersect_line", (p, q), {"tol": tol}),
        ("s_at_point", (p,), {"tol": tol}),
        ("intersections", (_QUERIED[1 - which],), {"tol": tol}),
        ("self_intersections", (), {"tol": tol}),
    ]:
        _call(getattr(c, method), *args, **kwargs)
    comb = _call(c.curvature_comb, 20, scale)
    if comb is not None:
        _finite(*comb)
    if which == 0:
        moved = _call(c.rotated, 0.3, p)
        if moved is not None:
            _check_curve(moved)
        parts = _call(c.split_at_points, [p], tol=tol)
        if parts is not None:
            for part in parts:
                _check_curve(part)
