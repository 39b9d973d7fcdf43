"""Discrete trajectories (Bruckstein & Netravali sections 3–4) against a
direct constrained minimisation over all angles (Newton's method in
tests/constrained.py, independent of our KKT/shooting code), plus the CLI contract and bad input."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import truespline as ts
from constrained import local_minimum


def cost_fn(kind, weights=None, barrier=None):
    """The discrete cost C(Ψ) over all angles Ψ0…ΨN, with its gradient and
    Hessian (analytic; the link differences d = ΔΨ enter through D, the
    difference matrix)."""

    def terms(psi):
        # Σ φ(d_i) with φ, φ', φ'' per link.
        d = np.diff(psi)
        if barrier is not None:
            k, m = barrier
            a = np.abs(d / k)
            return np.sum(a**m), m * a ** (m - 1) * np.sign(d) / k, m * (m - 1) * a ** (m - 2) / k**2
        w = np.ones_like(d) if weights is None else np.asarray(weights, dtype=float)
        return np.sum(w * d * d), 2 * w * d, 2 * w

    def diff_t(v):  # Dᵀv
        return np.concatenate([[-v[0]], v[:-1] - v[1:], [v[-1]]])

    def f(psi):
        s = float(terms(psi)[0])
        return s * float(np.sum(np.cos(psi))) if kind == "length" else s

    def grad(psi):
        s, g1, _ = terms(psi)
        gs = diff_t(g1)
        if kind != "length":
            return gs
        return np.sum(np.cos(psi)) * gs - s * np.sin(psi)

    def hess(psi):
        s, g1, g2 = terms(psi)
        n = len(psi)
        dm = np.diff(np.eye(n), axis=0)
        hs = dm.T @ (g2[:, None] * dm)
        if kind != "length":
            return hs
        gs, gc = diff_t(g1), -np.sin(psi)
        return np.sum(np.cos(psi)) * hs - s * np.diag(np.cos(psi)) + np.outer(gs, gc) + np.outer(gc, gs)

    f.grad, f.hess = grad, hess
    return f


def direct_minima(links, a, b, f, starts=12, seed=0):
    """Strict local minima of f over Ψ1..ΨN−1 with Σ sin Ψ = 0, Σ cos Ψ > 0
    (the tests' own Newton method, tests/constrained.py, which keeps
    ΔX > 0), from the linear angles, from angles that leave the ends
    quickly for the chord's direction (ΔX > 0 even where both ends turn
    away from it), and from random smooth perturbations of both."""
    rng = np.random.default_rng(seed)
    n = links - 1
    t = np.linspace(0, 1, n + 1)[1:-1]
    bases = [a + (b - a) * t, a * (1 - t) ** 6 + b * t**6]
    full = lambda x: np.concatenate([[a], x, [b]])
    inner = lambda v: v[1:-1]
    cons = lambda x: (np.array([np.sum(np.sin(full(x)))]), np.cos(x)[None, :], [np.diag(-np.sin(x))])
    out = []
    for k in range(starts):
        x0 = bases[k % 2] + (0 if k < 2 else rng.normal(0, 0.6, n - 1) * np.sin(np.pi * t))
        r = local_minimum(
            lambda x: f(full(x)),
            lambda x: inner(f.grad(full(x))),
            lambda x: f.hess(full(x))[1:-1, 1:-1],
            x0,
            cons,
            inside=lambda x: np.sum(np.cos(full(x))) > 0,
        )
        if r is not None and r.strict:
            out.append((r.fun, full(r.x)))
    return out


CASES = [
    ("scale_invariant", None, None),
    ("length", None, None),
    ("scale_invariant", "middle", None),
    ("scale_invariant", None, (0.4, 4.0)),
]


@pytest.mark.parametrize("kind,weights,barrier", CASES)
@pytest.mark.parametrize("links", [6, 12])
def test_minimiser_matches_direct_constrained_minimisation(kind, weights, barrier, links):
    rng = np.random.default_rng(links)
    for _ in range(4):
        a, b = rng.uniform(-1.2, 1.2, 2)
        w = None
        if weights == "middle":
            n = links - 1
            w = [10.0 if n / 3 <= i <= 2 * n / 3 else 1.0 for i in range(1, n + 1)]
        res = ts.trajectory(links, a, b, cost=kind, weights=w, barrier=barrier)
        f = cost_fn(kind, w, barrier)
        direct = direct_minima(links, a, b, f)
        assert direct, "the direct minimisation found nothing to compare with"
        assert res.status == "ok"
        # Our cost is the value of the sequence we return (independently recomputed) ...
        assert abs(f(res.psi) - res.cost) <= 1e-12 * max(1.0, res.cost)
        # ... no direct local minimum is cheaper than our minimiser ...
        assert res.cost <= min(c for c, _ in direct) + 1e-9
        # ... and each direct local minimum is one of our stable solutions (to
        # 1e-5: both stop at the rounding level of the cost, √ε in the angles
        # where the Hessian is small).
        for c, x in direct:
            assert any(s["stable"] and np.max(np.abs(s["psi"] - x)) < 1e-5 for s in res.solutions), (c, x)


def test_points_are_scaled_to_unit_displacement():
    res = ts.trajectory(20, 0.3, -0.9)
    p = res.points
    assert p.shape == (21, 2)
    assert np.allclose(p[0], [0, 0], atol=0) and abs(p[-1][0] - 1) < 1e-13 and abs(p[-1][1]) < 1e-13
    seg = np.hypot(*np.diff(p, axis=0).T)
    assert np.ptp(seg) < 1e-13
    assert np.allclose(np.arctan2(*np.diff(p, axis=0).T[::-1]), res.psi, atol=1e-13)


def test_convergence_towards_the_continuous_cost_bound():
    # Symmetric data: the optimum is the discrete circle, N·C*_D = (Δψ)² exactly.
    for links in (10, 100, 1000):
        r = ts.trajectory(links, 0.7, -0.7)
        assert abs((links - 1) * r.cost - 1.4**2) < 1e-11


@pytest.mark.parametrize(
    "kwargs,err",
    [
        (dict(links=1, psi0=0, psiN=1), ValueError),
        (dict(links=10, psi0=math.nan, psiN=1), ValueError),
        (dict(links=10, psi0=0, psiN=math.inf), ValueError),
        (dict(links=10, psi0="a", psiN=1), TypeError),
        (dict(links=2.5, psi0=0, psiN=1), TypeError),
        (dict(links=10, psi0=0, psiN=1, weights=[1.0] * 8), ValueError),
        (dict(links=10, psi0=0, psiN=1, weights=[1.0] * 8 + [-1.0]), ValueError),
        (dict(links=10, psi0=0, psiN=1, barrier=(0.0, 4)), ValueError),
        (dict(links=10, psi0=0, psiN=1, barrier=(1.0, 0.5)), ValueError),
        (dict(links=10, psi0=0, psiN=1, cost="nope"), ValueError),
    ],
)
def test_bad_input(kwargs, err):
    with pytest.raises(err):
        ts.trajectory(**kwargs)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "truespline", "trajectory", *args], capture_output=True, text=True)


def test_cli_json_contract():
    r = run_cli("--links", "10", "--start-angle", "0", "--end-angle", "60", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    for key in ("status", "message", "psi", "points", "lambda", "cost", "residual"):
        assert key in d
    lib = ts.trajectory(10, 0.0, math.radians(60))
    assert d["cost"] == lib.cost and d["psi"] == lib.psi.tolist()


def test_cli_weights_barrier_svg(tmp_path):
    svg = tmp_path / "t.svg"
    r = run_cli(
        "--links",
        "10",
        "--start-angle=-45",
        "--end-angle",
        "30",
        "--weights",
        ",".join(["1"] * 3 + ["10"] * 3 + ["1"] * 3),
        "--svg",
        str(svg),
    )
    assert r.returncode == 0, r.stderr
    import xml.etree.ElementTree as ET

    assert ET.parse(svg).getroot().tag.endswith("svg")
    r = run_cli("--links", "10", "--start-angle", "0", "--end-angle", "30", "--barrier", "0.5,4", "--json")
    assert json.loads(r.stdout)["status"] == "ok"


@pytest.mark.parametrize(
    "args",
    [
        ["--links", "1", "--start-angle", "0", "--end-angle", "1"],
        ["--links", "10", "--start-angle", "nan", "--end-angle", "1"],
        ["--links", "10", "--start-angle", "0", "--end-angle", "1", "--weights", "1,2"],
        ["--links", "10", "--start-angle", "0", "--end-angle", "1", "--barrier", "x"],
    ],
)
def test_cli_bad_input_exits_2(args):
    r = run_cli(*args)
    # Exit 2; the error itself is one line (argparse puts its usage line before it).
    assert r.returncode == 2 and r.stderr.strip().splitlines()[-1].startswith("truespline trajectory: error:"), r.stderr
    assert "Traceback" not in r.stderr


def _descent_after_perturbation(psi, lam):
    """Cost change C*_D(Ψ + tδ + correction) − C*_D(Ψ) along the most negative
    direction of the Lagrangian's Hessian on the constraint's tangent space,
    with ΔY = Σ sin Ψi = 0 restored exactly (Newton along ∇ΔY). Negative:
    a feasible perturbation lowers the cost, so Ψ is not a local minimum."""
    psi = np.asarray(psi, dtype=float)
    n = len(psi) - 2
    inner = psi[1:-1]
    # ∇²(Σ Δi² + λ Σ sin Ψi) over the inner angles: 2·tridiag(−1, 2, −1) − λ diag(sin Ψi).
    h = 4 * np.eye(n) - 2 * np.eye(n, k=1) - 2 * np.eye(n, k=-1) - lam * np.diag(np.sin(inner))
    g = np.cos(inner)
    z = np.linalg.svd(g[None, :])[2][1:].T  # orthonormal basis of g⊥
    w, v = np.linalg.eigh(z.T @ h @ z)
    d = z @ v[:, 0]
    cost = lambda p: float(np.sum(np.diff(p) ** 2))
    best = 0.0
    for t in (1e-2, 3e-3, 1e-3):
        q = psi.copy()
        q[1:-1] += t * d
        for _ in range(50):
            r = np.sum(np.sin(q))
            gq = np.cos(q[1:-1])
            q[1:-1] -= r * gq / (gq @ gq)
        assert abs(np.sum(np.sin(q))) < 1e-13 and np.sum(np.cos(q)) > 0
        best = min(best, cost(q) - cost(psi))
    return w[0], best


def test_unstable_trajectories_have_a_cost_lowering_feasible_perturbation_and_stable_ones_do_not():
    seen = {True: 0, False: 0}
    for p0 in np.linspace(-3, 3, 7):
        for pn in np.linspace(-3, 3, 7):
            for s in ts.trajectory(10, p0, pn).solutions:
                lowest, change = _descent_after_perturbation(s["psi"], s["lambda"])
                seen[s["stable"]] += 1
                if s["stable"]:
                    assert lowest > 0 and change == 0.0
                else:
                    assert lowest < 0 and change < 0, (p0, pn, s["cost"])
    assert seen[True] > 40 and seen[False] > 40


def test_fast_path_is_a_stable_stationary_trajectory_and_usually_the_minimiser():
    rng = np.random.default_rng(9)
    same = 0
    for links in (10, 100):
        for a, b in rng.uniform(-1.2, 1.2, (20, 2)):
            fast, full = ts.trajectory(links, a, b, fast=True), ts.trajectory(links, a, b)
            assert fast.status == "ok" and len(fast.solutions) == 1 and fast.solutions[0]["stable"]
            # It is one of the stationary trajectories the full search lists.
            assert any(np.abs(s["psi"] - fast.psi).max() < 1e-7 for s in full.solutions)
            assert fast.residual <= 1e-10 and abs(np.sum(np.sin(fast.psi))) <= 1e-10
            same += abs(fast.cost - full.cost) <= 1e-12 * full.cost
    assert same >= 36
    with pytest.raises(TypeError, match="fast"):
        ts.trajectory(10, 0.1, 0.2, fast="yes")


def test_batch_fast_path_matches_single_calls():
    rng = np.random.default_rng(2)
    a, b = rng.uniform(-1.2, 1.2, (2, 40))
    out = ts.trajectory_many(50, a, b)
    assert out["psi"].shape == (40, 50) and out["points"].shape == (40, 51, 2)
    for i in range(40):
        one = ts.trajectory(50, a[i], b[i], fast=True)
        assert out["found"][i] == (one.status == "ok")
        if out["found"][i]:
            assert np.array_equal(out["psi"][i], one.psi) and out["cost"][i] == one.cost
            assert np.abs(out["points"][i] - one.points).max() < 1e-14
    # A bad row reports its error without failing the batch.
    bad = ts.trajectory_many(10, [0.1, math.nan], [0.2, 0.3])
    assert bad["found"][0] and not bad["found"][1] and "finite" in bad["error"][1]
    with pytest.raises(ValueError, match="one length"):
        ts.trajectory_many(10, [0.1, 0.2], [0.3])


# The paper's length-constrained problem (3.1)–(3.2): links of length L/n.
A30, B50 = math.radians(30), math.radians(-50)


def test_fixed_length_matches_direct_minimisation_with_both_constraints():
    rng = np.random.default_rng(3)
    for links in (6, 10):
        for _ in range(3):
            a, b = rng.uniform(-1.0, 1.0, 2)
            L = rng.uniform(1.1, 2.5)
            res = ts.trajectory(links, a, b, cost="length", total_length=L)
            assert res.status == "ok"
            n, l = links, L / links
            full = lambda x: np.concatenate([[a], x, [b]])
            f = lambda psi: float(np.sum(np.diff(psi) ** 2)) / l
            for s in res.solutions:
                psi = s["psi"]
                # Links of length l from (0, 0) to (1, 0) (to the KKT bound 1e-10
                # with unit links), and the cost recomputed.
                assert abs(l * np.sum(np.cos(psi)) - 1) < 1e-10 * l and abs(l * np.sum(np.sin(psi))) < 1e-10 * l
                assert abs(f(psi) - s["cost"]) <= 1e-12 * s["cost"]
                np.testing.assert_allclose(s["points"][-1], [1.0, 0.0], atol=1e-10 * l)
            # The direct minimisation over Ψ1…Ψn−1 with both end conditions.
            g = cost_fn("scale_invariant")
            cons = lambda x: (
                l * np.array([np.sum(np.sin(full(x))), np.sum(np.cos(full(x))) - 1 / l]),
                l * np.vstack([np.cos(x), -np.sin(x)]),
                [l * np.diag(-np.sin(x)), l * np.diag(-np.cos(x))],
            )
            found = 0
            for k in range(8):
                x0 = np.linspace(a, b, n)[1:-1] + (0 if k == 0 else rng.normal(0, 0.5, n - 2))
                r = local_minimum(
                    lambda x: f(full(x)),
                    lambda x: g.grad(full(x))[1:-1] / l,
                    lambda x: g.hess(full(x))[1:-1, 1:-1] / l,
                    x0,
                    cons,
                )
                if r is not None and r.strict:
                    found += 1
                    # No direct minimum is cheaper than the minimiser ...
                    assert res.cost <= r.fun + 1e-9
                    # ... and each that discretises a smooth curve is listed. The
                    # solver's starts come from Kallay's continuous curves; random
                    # starts also reach minima with a link doubling back (a turn of
                    # 3 rad or more between two links), which are not claimed.
                    if np.max(np.abs(np.diff(full(r.x)))) < 2.5:
                        assert any(np.max(np.abs(s["psi"] - full(r.x))) < 1e-5 for s in res.solutions), r.fun
            assert found, "the direct minimisation found nothing to compare with"


def test_fixed_length_multipliers_are_the_cost_sensitivities():
    # C* at ΔX = 1 + h (same L) is C*(L/(1+h))/(1+h) by similarity, so
    # λx = −dC*/dΔX = L dC*/dL + C*; ΔY = h is a rotation of the data by h,
    # so λy = −dC*/dΔY = −d/dφ C*(Ψ0 − φ, ΨN − φ). Central differences, h = 1e-5.
    L, n, h = 1.5, 100, 1e-5
    cost = lambda L=L, p=0.0: ts.trajectory(n, A30 - p, B50 - p, cost="length", total_length=L).cost
    res = ts.trajectory(n, A30, B50, cost="length", total_length=L)
    best = res.solutions[res.best]
    lx = L * (cost(L + h) - cost(L - h)) / (2 * h) + res.cost
    ly = -(cost(p=h) - cost(p=-h)) / (2 * h)
    # Central differences: error O(h²·C''') ≈ 1e-9 relative, plus rounding ε·C/h.
    assert abs(best["lambda_x"] - lx) <= 1e-7 * abs(lx)
    assert abs(best["lambda_y"] - ly) <= 1e-7 * abs(lx)


def test_fixed_length_converges_to_kallay_at_first_order():
    # Every continuous stationary curve that turns by ΨN − Ψ0 (Kallay's, in
    # closed form) has one discrete counterpart with the same stability; the
    # cost error is a/n + b/n²: first order, removed by two Richardson levels.
    L = 1.5
    cont = [c for c in ts.solve_length((0, 0, A30), (1, 0, B50), L, periods=3) if abs(c.curve.end[2] - B50) < 1e-9]
    costs = {}
    for n in (200, 400, 800):
        res = ts.trajectory(n, A30, B50, cost="length", total_length=L)
        assert len(res.solutions) == len(cont)
        assert [s["stable"] for s in res.solutions] == [c.stable for c in cont]
        costs[n] = np.array([s["cost"] for s in res.solutions])
    exact = np.array([c.curve.bending_energy for c in cont])
    e = {n: np.abs(costs[n] - exact) / exact for n in costs}
    order = np.log2(e[400] / e[800])
    assert np.all(np.abs(order - 1.0) < 0.05), order
    r1 = {n: 2 * costs[n] - costs[n // 2] for n in (400, 800)}
    r2 = (4 * r1[800] - r1[400]) / 3
    # What remains is O(n⁻³), larger for the wigglier curves: 1.7e-8 for
    # the minimiser, 1.1e-6 for the ninth.
    rel = np.abs(r2 - exact) / exact
    assert rel[0] < 1e-7 and np.max(rel) < 2e-6, rel


def test_fixed_length_refusals_and_names():
    with pytest.raises(ts.OutOfRangeError, match="above the chord"):
        ts.trajectory(20, 0.1, -0.1, cost="length", total_length=1.0)
    with pytest.raises(ts.ArgumentError, match="total_length"):
        ts.trajectory(20, 0.1, -0.1, total_length=2.0)
    with pytest.raises(ts.OutOfRangeError):
        ts.trajectory(20, 0.1, -0.1, barrier=(1.0, 10**400))
    # "free_length" is the free-length discretisation "length" meant without a total length.
    a, b = ts.trajectory(12, 0.4, -0.7, cost="free_length"), ts.trajectory(12, 0.4, -0.7, cost="length")
    assert a.to_json() == b.to_json() and "lambda_x" not in a.solutions[0]


def test_cli_total_length_json():
    out = subprocess.run(
        [sys.executable, "-m", "truespline", "trajectory", "--links", "40", "--start-angle", "30", "--end-angle", "-50"]
        + ["--total-length", "1.5", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    doc = json.loads(out.stdout)
    res = ts.trajectory(40, A30, B50, cost="length", total_length=1.5)
    assert doc["lambda_x"] == res.solutions[res.best]["lambda_x"] and "lambda_y" in doc
    assert all("lambda_x" in s and "lambda_y" in s for s in doc["solutions"])


@pytest.mark.parametrize("m", [4.0, 6.0, 8.0])
def test_barrier_minimisers_at_large_turns_match_direct_minimisation(m):
    # End directions 90° or more from the chord and K small: turns of many
    # K, costs up to 1e6. Every direct local minimum is found and none is
    # cheaper than the minimiser.
    rng = np.random.default_rng(int(m))
    for _ in range(3):
        a = rng.uniform(1.5, 2.6) * rng.choice([-1, 1])
        b = rng.uniform(-2.6, 2.6)
        k = rng.uniform(0.05, 0.1)
        links = 12
        res = ts.trajectory(links, a, b, barrier=(k, m))
        f = cost_fn("scale_invariant", barrier=(k, m))
        direct = direct_minima(links, a, b, f, seed=int(m))
        assert direct, "the direct minimisation found nothing to compare with"
        assert res.status == "ok", res.message
        assert abs(f(res.psi) - res.cost) <= 1e-12 * res.cost
        best = min(c for c, _ in direct)
        assert res.cost <= best * (1 + 1e-9)
        for _, x in direct:
            assert any(s["stable"] and np.max(np.abs(s["psi"] - x)) < 1e-4 for s in res.solutions), x


def test_barrier_m8_example_of_the_issue():
    # 50 links, K = 0.05, ends 120° and 60°: the minimiser costs about 7.7e4.
    res = ts.trajectory(50, math.radians(120), math.radians(60), barrier=(0.05, 8))
    assert res.status == "ok" and 5e4 < res.cost < 1e5
    psi = res.psi
    assert abs(np.sum(np.sin(psi))) < 1e-9 and np.sum(np.cos(psi)) > 0


def test_fast_barrier_trajectory_meets_its_constraint():
    # It once ended at ΔY = −1.2e-8 (scaled) and was returned.
    res = ts.trajectory(19, -2.8665, 3.0857, barrier=(1.0, 6), fast=True)
    assert res.status == "ok"
    np.testing.assert_allclose(res.points[-1], [1.0, 0.0], rtol=0, atol=1e-10)
