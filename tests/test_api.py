"""The Python surface: shapes, scalars, errors, pickling, transforms."""

import math
import pickle

import numpy as np
import pytest

import truespline as ts


@pytest.fixture
def curve():
    return ts.Elastica(2.0, 0.7, -1.3, 3.0, x0=0.5, y0=-1.0, theta0=0.3)


def test_scalar_in_scalar_out_array_shape_kept(curve):
    assert isinstance(curve.kappa(1.0), float)
    s = np.linspace(0, 3, 12).reshape(3, 4)
    assert curve.kappa(s).shape == (3, 4)
    assert curve.point(s).shape == (3, 4, 2)
    assert curve.evaluate(s).shape == (3, 4, 6)
    assert curve.point([0.0, 1.0]).shape == (2, 2)
    np.testing.assert_array_equal(curve.point(0.0), [0.5, -1.0])
    assert curve.theta(0.0) == 0.3 and curve.psi(0.0) == 0.0


def test_columns_agree_with_single_calls(curve):
    s = np.linspace(0, 3, 7)
    ev = curve.evaluate(s)
    np.testing.assert_array_equal(ev[:, :2], curve.point(s))
    np.testing.assert_array_equal(ev[:, 2], curve.theta(s))
    np.testing.assert_array_equal(ev[:, 3], curve.kappa(s))
    np.testing.assert_array_equal(ev[:, 4], curve.dkappa(s))
    np.testing.assert_array_equal(ev[:, 5], curve.energy(s))


def test_large_arrays_run_in_parallel_and_match(curve):
    s = np.linspace(0, 3, 100_001)
    big = curve.point(s)
    small = np.array([curve.point(v) for v in s[::5000]])
    np.testing.assert_array_equal(big[::5000], small)


def test_samples(curve):
    smp = curve.sample(101)
    assert len(smp) == 101 and smp.points.shape == (101, 2)
    assert smp.s[0] == 0.0 and smp.s[-1] == 3.0
    np.testing.assert_allclose(smp.points, curve.point(smp.s), rtol=0, atol=1e-13)
    np.testing.assert_allclose(smp.energy, curve.energy(smp.s), rtol=0, atol=1e-13)
    big = curve.sample(20_011)  # split across threads in chunks
    np.testing.assert_array_equal(big.s, np.concatenate([[0.0], np.arange(1, 20_010) * (3.0 / 20_010), [3.0]]))
    np.testing.assert_allclose(big.points, curve.point(big.s), rtol=0, atol=1e-13)


def test_derived_numbers(curve):
    assert curve.total_energy == pytest.approx(curve.bending_energy + 2.0 * 3.0, rel=1e-15)
    assert curve.bending_energy == curve.energy(3.0)
    assert curve.end == (
        pytest.approx(curve.point(3.0)[0], abs=0),
        pytest.approx(curve.point(3.0)[1], abs=0),
        curve.theta(3.0),
    )
    km2 = 2.0 + math.hypot(2 * -1.3, 0.7**2 - 2.0)
    assert curve.kappa_m**2 == pytest.approx(km2, rel=1e-14)
    assert curve.modulus == pytest.approx(math.sqrt(curve.parameter), rel=1e-15)


def test_pickle_repr_eq_hash(curve):
    again = pickle.loads(pickle.dumps(curve))
    assert again == curve and hash(again) == hash(curve)
    assert eval(repr(curve), {"Elastica": ts.Elastica}) == curve
    assert curve != ts.Elastica(2.0, 0.7, -1.3, 3.1) and curve != "x"


def test_transforms_and_split(curve):
    a, b = curve.split(1.2)
    assert a.length == pytest.approx(1.2) and b.length == pytest.approx(1.8)
    np.testing.assert_allclose(b.point(0.5), curve.point(1.7), atol=1e-13)
    r = curve.reversed()
    np.testing.assert_allclose(r.point(0.0), curve.point(3.0), atol=1e-14)
    np.testing.assert_allclose(r.point(3.0), curve.point(0.0), atol=1e-12)
    sc = curve.scaled(3.0)
    assert sc.sigma == pytest.approx(2.0 / 9)
    np.testing.assert_allclose(sc.point(9.0 * 0.5), 3.0 * curve.point(1.5), atol=1e-12)
    rot = curve.rotated(math.pi / 2, center=(0.5, -1.0))
    p, q = curve.point(2.0), rot.point(2.0)
    np.testing.assert_allclose(q, [0.5 - (p[1] + 1.0), -1.0 + (p[0] - 0.5)], atol=1e-13)
    np.testing.assert_allclose(curve.translated(1, 2).point(2.0), curve.point(2.0) + [1, 2], atol=1e-14)
    np.testing.assert_allclose(curve.mirrored().point(2.0), curve.point(2.0) * [1, -1], atol=1e-14)
    sub = curve.subsegment(0.5, 2.5)
    np.testing.assert_allclose(sub.point(1.0), curve.point(1.5), atol=1e-13)


@pytest.mark.parametrize(
    "args,kwargs,match",
    [
        ((float("nan"), 0, 0, 1), {}, "sigma must be a finite number"),
        ((0, float("inf"), 0, 1), {}, "kappa0 must be a finite number"),
        ((0, 0, float("-inf"), 1), {}, "dkappa0 must be a finite number"),
        ((0, 0, 0, -1), {}, "length = -1 is out of range: expected length >= 0"),
        ((0, 0, 0, 1), {"theta0": float("nan")}, "theta0 must be a finite number"),
        ((0, 1e200, 0, 1), {}, "kappa0"),
        ((1, 1, 1, 1e300), {}, "periods"),
    ],
)
def test_bad_construction_raises_value_error(args, kwargs, match):
    with pytest.raises(ValueError, match=match):
        ts.Elastica(*args, **kwargs)


def test_error_classes():
    assert issubclass(ts.NonFiniteError, ts.TruesplineError) and issubclass(ts.TruesplineError, ValueError)
    with pytest.raises(ts.OutOfRangeError):
        ts.Elastica(0, 0, 0, -1)
    with pytest.raises(ts.NonFiniteError):
        ts.Elastica(0, 0, 0, 1).kappa([0.5, float("nan")])


def test_bad_calls(curve):
    with pytest.raises(TypeError):
        ts.Elastica("a", 0, 0, 1)
    with pytest.raises(TypeError, match="s must be a number"):
        curve.kappa("abc")
    with pytest.raises(ValueError, match="n >= 2"):
        curve.sample(1)
    with pytest.raises(ts.OutOfRangeError, match="count >= 0"):
        curve.sample(-1)
    with pytest.raises(ts.OutOfRangeError, match="count >= 0"):
        curve.to_polyline(-(2**70))
    with pytest.raises(ts.OutOfRangeError, match="at most 5e7"):
        curve.sample(2**64)
    with pytest.raises(TypeError):
        curve.sample(True)
    with pytest.raises(ValueError, match="at most 5e7"):
        curve.sample(10**12)
    with pytest.raises(ValueError, match="at most 5e7"):
        curve.to_polyline(10**12)
    with pytest.raises(ValueError, match="factor > 0"):
        curve.scaled(-2.0)
    with pytest.raises(ValueError, match="tol"):
        curve.to_svg_path(0.0)
    with pytest.raises(ValueError, match="0 <= a <= b <= length"):
        curve.subsegment(1.0, 9.0)


def test_query_defaults_are_the_published_ones():
    """The defaults a call leaves out are ``DEFAULTS``' values (written once, in Rust)."""
    c = ts.Elastica(0.0, 0.0, 1.0, 2.0)
    sp = ts.spline([[0, 0], [1, 1], [2, 0]])
    for curve in (c, sp):
        base, tips = curve.curvature_comb()
        assert base.shape == tips.shape == (ts.DEFAULTS["comb_samples"], 2)
        # A point off the curve by the normal: taken as on it just inside the
        # default distance, refused just outside.
        s = 0.37 * curve.length
        (x, y), th = curve.point(s), float(curve.theta(s))
        n = np.array([-math.sin(th), math.cos(th)])
        tol = ts.DEFAULTS["on_curve_tol"] * max(curve.length, 1.0)
        assert abs(curve.s_at_point(tuple(np.array([x, y]) + 0.5 * tol * n)) - s) < 1e-6
        with pytest.raises(ts.OutOfRangeError, match="from the curve"):
            curve.s_at_point(tuple(np.array([x, y]) + 2.0 * tol * n))
