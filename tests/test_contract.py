"""The one problem/result contract: Problem in, SolveResult out; validation
once in Rust with the package's exception classes; pickling and equality;
the JSON schema shared by the CLI and the server."""

import json
import math
import pickle
import subprocess
import sys

import numpy as np
import pytest
from starlette.testclient import TestClient

import truespline as ts
from truespline import schema
from truespline.cli import main
from truespline.server.app import create_app

A, B = (0.0, 0.0, 0.4), (1.0, 0.2, -0.3)
SOLVERS = {
    "tension": lambda a, b, **k: ts.solve_tension(a, b, 2.0, **k),
    "free": lambda a, b, **k: ts.solve_free(a, b, **k),
    "length": lambda a, b, **k: ts.solve_length(a, b, 1.6, **k),
    "scale_invariant": lambda a, b, **k: ts.solve_scale_invariant(a, b, **k),
}
PARAMS = {"tension": {"sigma": 2.0}, "length": {"length": 1.6}, "free": {}, "scale_invariant": {}}


def test_models_and_limits_come_from_the_core():
    assert ts.MODELS == ["tension", "free", "length", "scale_invariant"] == list(SOLVERS)
    top = ts.LIMITS["max_periods"]
    assert ts.Problem(A, B, "free", periods=top).periods == top
    with pytest.raises(ts.OutOfRangeError, match=f"1 <= periods <= {top}"):
        ts.Problem(A, B, "free", periods=top + 1)
    with pytest.raises(ts.OutOfRangeError, match="links"):
        ts.trajectory(ts.LIMITS["max_links"] + 1, 0.1, -0.1)


@pytest.mark.parametrize("model", ts.MODELS)
def test_solve_is_the_per_model_function(model):
    res = ts.solve(ts.Problem(A, B, model, **PARAMS[model]))
    ref = SOLVERS[model](A, B)
    assert res == ref and len(res) >= 1 and res.status == ref.status and res.message == ref.message
    assert res.problem.model == model and res.problem.start == A and res.problem.end == B
    assert [s.kappa0 for s in res] == [s.kappa0 for s in ref.solutions]
    assert res.minimizer is res[res.minimizer_index]


@pytest.mark.parametrize("model", ts.MODELS)
def test_every_bad_value_raises_the_packages_subclass(model):
    solver = SOLVERS[model]
    with pytest.raises(ts.NonFiniteError, match="start.theta"):
        solver((0, 0, math.nan), B)
    with pytest.raises(ts.NonFiniteError, match="end.x"):
        solver(A, (math.inf, 0, 0))
    with pytest.raises(ts.OutOfRangeError, match="different from the start"):
        solver(A, (0.0, 0.0, 1.0))
    with pytest.raises(ts.OutOfRangeError, match="periods"):
        solver(A, B, periods=0)
    with pytest.raises(ts.OutOfRangeError, match="periods"):
        solver(A, B, periods=10**400)
    with pytest.raises(TypeError, match="periods"):
        solver(A, B, periods=True)
    with pytest.raises(TypeError, match="three numbers"):
        solver((0, 0), B)
    for exc in (ts.NonFiniteError, ts.OutOfRangeError, ts.ArgumentError):
        assert issubclass(exc, ts.TruesplineError) and issubclass(exc, ValueError)


def test_model_parameters():
    with pytest.raises(ts.NonFiniteError, match="sigma"):
        ts.solve_tension(A, B, math.nan)
    with pytest.raises(ts.NonFiniteError, match="length"):
        ts.solve_length(A, B, math.nan)
    with pytest.raises(ts.OutOfRangeError, match="sigma >= 0"):
        ts.solve_tension(A, B, -1.0)
    with pytest.raises(ts.ArgumentError, match="needs sigma"):
        ts.Problem(A, B, "tension")
    with pytest.raises(ts.ArgumentError, match="unknown model"):
        ts.Problem(A, B, "spline")
    with pytest.raises(TypeError, match="sigma"):
        ts.Problem(A, B, "tension", sigma=True)
    # A parameter the model cannot use is refused, not dropped.
    with pytest.raises(ts.ArgumentError, match="only model 'tension' takes sigma"):
        ts.Problem(A, B, "free", sigma=1.0)
    with pytest.raises(ts.ArgumentError, match="only model 'length' takes a length"):
        ts.Problem(A, B, "tension", sigma=1.0, length=2.0)


@pytest.mark.parametrize("model", ts.MODELS)
def test_pickling_equality_and_hash_agree(model):
    res = SOLVERS[model](A, B)
    for obj in (res.problem, res, *res):
        again = pickle.loads(pickle.dumps(obj))
        assert again == obj and hash(again) == hash(obj) and repr(again) == repr(obj)
    again = pickle.loads(pickle.dumps(res))
    assert again.status == res.status and again.message == res.message and again.minimizer_index == res.minimizer_index
    assert [s.objective for s in again] == [s.objective for s in res] and again.case == res.case
    assert again.to_json() == res.to_json()


def test_signed_zero_hashes_as_equal_values_do():
    a, b = ts.Elastica(1.0, 0.0, 1.0, 2.0), ts.Elastica(1.0, -0.0, 1.0, 2.0)
    assert a == b and hash(a) == hash(b)
    p, q = ts.Problem((0.0, 0.0, 0.0), B, "free"), ts.Problem((-0.0, 0.0, -0.0), B, "free")
    assert p == q and hash(p) == hash(q)


def test_sequence_protocol():
    res = ts.solve_tension(A, B, 2.0)
    n = len(res)
    assert list(res) == res.solutions == res[:] and res[-1] == res[n - 1] and res[::-1] == res.solutions[::-1]
    with pytest.raises(IndexError, match="out of range"):
        res[n]


def test_trajectory_status_and_message_come_from_the_core():
    ok = ts.trajectory(10, 0.3, -0.2)
    assert ok.status == "ok" and f"solution {ok.best} is the minimiser" in ok.message
    with pytest.raises(ts.ArgumentError, match="not both"):
        ts.trajectory(10, 0.3, -0.2, weights=[1.0] * 9, barrier=(1.0, 4))
    with pytest.raises(ts.ArgumentError, match="unknown cost"):
        ts.trajectory(10, 0.3, -0.2, cost="nope")
    with pytest.raises(ts.OutOfRangeError, match="m"):
        ts.trajectory(10, 0.3, -0.2, barrier=(1.0, ts.LIMITS["max_barrier_exponent"] + 1))


@pytest.mark.parametrize("model", ts.MODELS)
def test_json_is_the_schema_and_round_trips(model):
    out = SOLVERS[model](A, B).to_json()
    again = schema.dump(schema.SolveResponse.model_validate(out))
    assert again == out
    assert ("stable" in out["solutions"][0]) == (model in ("free", "length"))
    # The problem of the answer is a valid request, and solving it again gives the same answer.
    req = schema.SolveRequest.model_validate(out["problem"])
    assert ts.solve(req.to_problem()).to_json() == out


def test_server_publishes_limits_and_the_openapi_document():
    with TestClient(create_app()) as c:
        health = c.get("/api/health").json()
        assert health["models"] == ts.MODELS and health["limits"] == ts.LIMITS
        doc = c.get("/api/openapi.json").json()
    assert doc["openapi"].startswith("3.1")
    body = doc["paths"]["/api/solve"]["post"]["requestBody"]["content"]["application/json"]["schema"]
    req = doc["components"]["schemas"][body["$ref"].rsplit("/", 1)[1]]
    assert req["properties"]["model"]["enum"] == ts.MODELS
    assert req["properties"]["periods"]["maximum"] == ts.LIMITS["max_periods"]
    assert {"start", "end"} <= set(req["required"])


def test_compare_has_one_family_shape():
    cli = ts.compare_json(A, B)["families"][2:]
    with TestClient(create_app()) as c:
        problem = {"start": {"x": A[0], "y": A[1], "theta": A[2]}, "end": {"x": B[0], "y": B[1], "theta": B[2]}}
        server = c.post("/api/solve", json={**problem, "model": "free", "compare": True}).json()["comparison"]
    for a, b in zip(cli, server):
        assert {k: b[k] for k in a} == a and set(b) - set(a) <= {"x", "y"}


def test_cli_takes_negative_poses_as_typed(capsys):
    assert main(["solve", "--start", "-1,0,90", "--end", "1,0,-90", "--free", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["problem"]["start"] == {"x": -1.0, "y": 0.0, "theta": math.pi / 2}
    assert out["problem"]["end"]["theta"] == -math.pi / 2 and len(out["solutions"]) >= 1
    assert main(["solve", "--start", "-1,-2,-30", "--end", "-0.5,-2,10", "--tension", "1.5", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["problem"]["start"]["y"] == -2.0 and out["problem"]["sigma"] == 1.5
    np.testing.assert_allclose(out["problem"]["start"]["theta"], math.radians(-30), rtol=0, atol=1e-15)


def test_huge_sample_counts_are_refused_before_allocating():
    c = ts.Elastica(1.0, 0.5, 0.2, 2.0)
    for n in (2**63, 2**64 - 1, ts.LIMITS["max_samples"] + 1):
        with pytest.raises(ts.OutOfRangeError, match="at most 5e7"):
            c.sample(n)


def test_bending_energy_is_never_negative():
    # At the saddle κ ≡ 0 of σ > 0 the closed form cancels to rounding.
    c = ts.Elastica(1.0, 1e-155, 0.0, 1.0)
    assert c.bending_energy >= 0.0 and c.total_energy >= 1.0
    assert (c.energy(np.linspace(0.0, 1.0, 101)) >= 0.0).all()


def test_huge_integers_are_out_of_range_not_overflow():
    c = ts.Elastica(1.0, 0.5, 0.2, 2.0)
    calls = [
        lambda: ts.Elastica(10**400, 0.5, 0.2, 2.0),
        lambda: ts.Elastica(1.0, 0.5, 0.2, 2.0, x0=-(10**400)),
        lambda: c.translated(10**400, 0),
        lambda: c.rotated(10**400),
        lambda: c.rotated(0.1, (0, 10**400)),
        lambda: c.scaled(10**400),
        lambda: c.split(10**400),
        lambda: c.subsegment(0, 10**400),
        lambda: ts.solve_tension((0, 0, 0), (1, 0, 0), 10**400),
        lambda: ts.solve_free((10**400, 0, 0), (1, 0, 0)),
        lambda: ts.trajectory(10, 10**400, 0.0),
    ]
    for call in calls:
        with pytest.raises(ts.OutOfRangeError, match="out of range"):
            call()


def test_arc_counts_are_integers_in_range():
    with pytest.raises(TypeError, match="arcs"):
        ts.horn_comparisons([True])
    with pytest.raises(ts.OutOfRangeError, match="arcs"):
        ts.horn_comparisons([10**400])
    with pytest.raises(ts.OutOfRangeError, match="arcs"):
        ts.horn_comparisons([0])
    assert [c["name"] for c in ts.horn_comparisons([3])][-1] == "3 arcs"


def test_curves_that_overflow_are_refused():
    # (σ = 1.54e234 over 1e9 is also 1e126 periods: refused for that first.)
    for args in [(1.54e234, 4.43, 4.85, 1e9), (1e300, 0.51, -4.67, 1e300)]:
        with pytest.raises(ts.OutOfRangeError, match="finite in double precision|half periods"):
            ts.Elastica(*args)


def test_bezier_fits_of_long_curves_are_bounded():
    # The hangs: many periods (fitted once per period and repeated)
    # or more pieces than the budget (refused). Run in a child process so a
    # regression fails on its timeout instead of hanging the suite.
    script = """
import truespline as ts
E = ts.Elastica
for c, tol in ((E(-1.5975, -0.28247, -0.52324, 1e4, 1e6, -1e9, 2.4978), 1e-3), (E(0.0, 0.0, 1e9, 4.0), 1e-6)):
    n = len(c.to_bezier(tol))
    assert n > 10000, n
# At 1e9 from the origin 1e-6 is rounding (the floor is 1e-14 of the extent).
try:
    E(-1.5975, -0.28247, -0.52324, 1e4, 1e6, -1e9, 2.4978).to_bezier(1e-6)
except ts.OutOfRangeError as e:
    assert "rounding level" in str(e)
else:
    raise AssertionError("1e-6 at 1e9")
for c in (E(1e-300, 1e-12, 1e3, 1e6), E(1e12, 0.0, 1.0, 4.0)):
    try:
        c.to_svg_path()
    except ts.OutOfRangeError as e:
        assert "at most 100000 Bezier pieces" in str(e)
    else:
        raise AssertionError(c)
"""
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


def test_bounding_box_of_a_long_curve_is_one_period_of_work():
    c = ts.Elastica(1.0, 0.3, 0.1, 1e6)
    x0, y0, x1, y1 = c.bounding_box()
    # Independent: the extremes of a dense sampling of the first periods
    # and of the last ones, moved by whole periods, agree with the box.
    s = np.linspace(0.0, c.length, 2_000_001)
    pts = c.point(s)
    assert x0 <= pts[..., 0].min() + 1e-9 and x1 >= pts[..., 0].max() - 1e-9
    assert y0 <= pts[..., 1].min() + 1e-9 and y1 >= pts[..., 1].max() - 1e-9
    h = s[1] - s[0]
    gap = h * h * (1.0 + abs(c.kappa_m)) + 1e-9
    assert pts[..., 0].min() - x0 < gap and x1 - pts[..., 0].max() < gap
    assert pts[..., 1].min() - y0 < gap and y1 - pts[..., 1].max() < gap


def test_campaign_regressions_from_the_fuzzer():
    # Found by tests/test_fuzz.py and crates/solvers/tests/no_panic.rs.
    c = ts.Elastica(1.0, 0.5, 0.2, 2.0)
    with pytest.raises(ts.OutOfRangeError):
        c.to_bezier(10**400)
    # Reversal keeps its identity or is refused: near the saddle orbit the
    # rounded end data define another curve.
    near_saddle = ts.Elastica(3.0, 0.0, 2.592489635803718e-09, 1000.0)
    with pytest.raises(ts.OutOfRangeError, match="end data determine"):
        near_saddle.reversed()
    r = c.reversed()
    assert math.isclose(r.bending_energy, c.bending_energy, rel_tol=1e-12)
    # Scaling that under- or overflows the data is refused, not lossy.
    with pytest.raises(ts.OutOfRangeError, match="overflow nor underflow"):
        c.scaled(1e300)
    assert math.isclose(c.scaled(1e3).bending_energy, c.bending_energy / 1e3, rel_tol=1e-12)
    # A start angle of 1e72 rad: the box is that of the same curve at the
    # start angle reduced as the curve's direction uses it.
    far = ts.Elastica(-1e-237, 1.93, -2.12, 3.875, 0.0, 1e6, -2.7494283038364065e72)
    near = ts.Elastica(
        -1e-237, 1.93, -2.12, 3.875, 0.0, 1e6, math.atan2(math.sin(far.start[2]), math.cos(far.start[2]))
    )
    np.testing.assert_allclose(far.bounding_box(), near.bounding_box(), rtol=0, atol=1e-9)
    # Offsets of curves of 4e11 periods are refused at once.
    with pytest.raises(ts.OutOfRangeError, match="periods"):
        ts.Elastica(0.0, 1e12, 0.0, 4.0).offset(1.0, 1.0)


_C = ts.Elastica(1.0, 0.5, 0.8, 4.0)
_SP = ts.spline([(0, 0), (1, 1), (2, 0)])


@pytest.mark.parametrize(
    "call, err, match",
    [
        (lambda: _C.intersect_line((0.5, 0.0), (1.0,)), TypeError, "direction.*two numbers"),
        (lambda: _SP.nearest((1, 2, 3)), TypeError, "point.*two numbers"),
        (lambda: _C.rotated(0.3, (1.0,)), TypeError, "center.*two numbers"),
        (lambda: _C.nearest((True, 0.0)), TypeError, "two numbers"),
        (lambda: _C.distance([[True, False]]), TypeError, "booleans"),
        (lambda: _C.s_at_point((0, 0), tol=math.inf), ts.OutOfRangeError, "tol"),
        (lambda: _SP.s_at_point((0, 0), tol=math.nan), ts.OutOfRangeError, "tol"),
        (lambda: _C.nearest((0, 0), tol=-0.0), ts.OutOfRangeError, "tol"),
        (lambda: _C.split_at_points([(0, 0)], tol=math.inf), ts.OutOfRangeError, "tol"),
        (lambda: _SP.intersections(_C, tol=0.0), ts.OutOfRangeError, "tol"),
        (lambda: _C.curvature_comb(scale=math.inf), ts.OutOfRangeError, "scale"),
        (lambda: _SP.curvature_comb(scale=math.nan), ts.OutOfRangeError, "scale"),
        (lambda: _C.to_dxf(1.5), ts.ArgumentError, "file name"),
    ],
)
def test_geometry_arguments_that_mean_nothing_are_refused(call, err, match):
    # Each was a plain ValueError or accepted (the list).
    with pytest.raises(err, match=match):
        call()


def test_batch_columns_and_scalars_must_be_numbers():
    pd = pytest.importorskip("pandas")
    from truespline.batch import solve_frame

    good = dict(x0=[0.0], y0=[0.0], theta0=[0.0], x1=[1.0], y1=[0.0], theta1=[0.2])
    with pytest.raises(ts.ArgumentError, match="column 'y1'"):
        solve_frame(pd.DataFrame(dict(good, y1=["a"])), "scale_invariant")
    with pytest.raises(TypeError, match="sigma must be a number"):
        solve_frame(pd.DataFrame(good), "tension", sigma="x")


def test_an_intersection_tol_of_the_curves_own_size_is_refused_at_once():
    # With tol = 1 every cell was a candidate: 2 s to a cell-budget refusal.
    with pytest.raises(ts.OutOfRangeError, match="1e-3 of the shorter curve"):
        _C.self_intersections(tol=1.0)
    with pytest.raises(ts.OutOfRangeError, match="1e-3 of the shorter curve"):
        _SP.intersections(_C, tol=10.0)
    assert _C.self_intersections(tol=1e-4) == _C.self_intersections()
