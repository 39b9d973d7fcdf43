"""Horn's free-length problem for any data (solve_free): the stability
verdicts against a direct test on the continuous curves (admissible
perturbations of the tangent angle with the length free and the end points
restored), Horn's figure-6 family, the fold at Horn's symmetric data, the
extensibility property, the CLI contract."""

import json
import math

import numpy as np
import pytest

import truespline as ts
from reference import end_errors_by_ode
from truespline.cli import main

M, MODES = 4000, 10


class Perturbed:
    """∫κ² along an admissible family of curves (end points and end tangents
    kept, length free) through a stationary curve, at c = 0; u = s/L and
    trapezoid quadrature on M cells. The angle is θ(u) + Σ c_k sin(kπu)
    (+ corrections that vanish at the ends). ``length_coordinate=False``:
    the length L·e^b and the amplitude a of sin²(πu) are solved (Newton)
    so that the end point is kept. ``True``: the length L·e^{c_0} is a
    coordinate too, and the amplitudes of sin²(πu) and sin²(πu)cos(πu) are
    solved (this family holds the zero mode of Horn's curve)."""

    def __init__(self, curve, length_coordinate=False):
        self.L = curve.length
        self.lc = length_coordinate
        self.u = np.linspace(0, 1, M + 1)
        self.th = np.asarray(curve.theta(self.u * self.L))
        p = curve.point(np.array([0.0, self.L]))
        self.target = p[1] - p[0]
        self.w = np.full(M + 1, 1.0 / M)
        self.w[0] = self.w[-1] = 0.5 / M
        self.basis = [np.sin(k * math.pi * self.u) for k in range(1, MODES + 1)]
        s = np.sin(math.pi * self.u) ** 2
        self.corr = [s, s * np.cos(math.pi * self.u)]
        self.n = MODES + int(length_coordinate)
        self.e0 = self.energy(np.zeros(self.n))

    def energy(self, c):
        c = np.asarray(c, dtype=float)
        lc = c[0] if self.lc else 0.0
        t = self.th + sum(ci * b for ci, b in zip(c[int(self.lc) :], self.basis))
        x = np.zeros(2)  # solved: (a, b) or (a1, a2)
        for _ in range(40):
            shape = [self.corr[0], self.corr[1]] if self.lc else [self.corr[0]]
            tt = t + sum(xi * s for xi, s in zip(x, shape))
            length = self.L * math.exp(lc if self.lc else x[1])
            chord = np.array([self.w @ np.cos(tt), self.w @ np.sin(tt)])
            r = length * chord - self.target
            if np.abs(r).max() < 1e-14:
                break
            cols = [length * np.array([self.w @ (-np.sin(tt) * s), self.w @ (np.cos(tt) * s)]) for s in shape]
            if not self.lc:
                cols.append(length * chord)
            x = x - np.linalg.solve(np.column_stack(cols), r)
        assert np.abs(r).max() < 1e-12
        return (self.w @ np.gradient(tt, self.u) ** 2) / length

    def hessian(self, eps=1e-4):
        n = self.n
        h = np.zeros((n, n))
        for i in range(n):
            for j in range(i, n):

                def f(si, sj):
                    c = np.zeros(n)
                    c[i] += si * eps
                    c[j] += sj * eps
                    return self.energy(c)

                h[i, j] = h[j, i] = (f(1, 1) - f(1, -1) - f(-1, 1) + f(-1, -1)) / (4 * eps * eps)
        return np.linalg.eigh(h)


def random_problems(n, seed=8):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        start = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi))
        ang, d = rng.uniform(0, 2 * math.pi), 10 ** rng.uniform(-0.5, 0.5)
        yield start, (start[0] + d * math.cos(ang), start[1] + d * math.sin(ang), rng.uniform(-math.pi, math.pi))


def test_stability_verdicts_agree_with_direct_perturbation():
    rng = np.random.default_rng(1)
    seen = {True: 0, False: 0, None: 0}
    for start, end in random_problems(14):
        res = ts.solve_free(start, end)
        assert [s.bending_energy for s in res] == sorted(s.bending_energy for s in res)
        for s in res:
            assert s.sigma == 0.0 and s.stable in (True, False, None)
            dp, dt = end_errors_by_ode(s, start, end)
            assert dp < 1e-10 and dt < 1e-10
            seen[s.stable] += 1
            if s.stable is None:
                continue
            p = Perturbed(s.curve)
            assert abs(p.e0 - s.bending_energy) < 1e-6 * s.bending_energy
            ev, vec = p.hessian()
            if s.stable:
                # Positive on the subspace, and random admissible perturbations raise ∫κ².
                assert ev[0] > 0, (start, end, ev[:3])
                for _ in range(10):
                    assert p.energy(3e-3 * rng.normal(size=MODES)) > p.e0
            else:
                # A perturbation that lowers the energy: along the negative mode.
                assert ev[0] < 0, (start, end, ev[:3])
                assert p.energy(1e-2 * vec[:, 0]) < p.e0 and p.energy(-1e-2 * vec[:, 0]) < p.e0
        if res.minimizer is not None:
            assert res.status == "ok" and res.minimizer.stable
            assert all(not t.stable for t in res.solutions[: res.minimizer_index])
        else:
            assert res.status in ("no_solution", "no_stable_minimizer")
    assert seen[True] >= 5 and seen[False] >= 5, seen


def test_horn_symmetric_curve_is_a_fold_not_a_strict_minimum():
    # Vertical tangents at (−1, 0), (1, 0): Horn's curve. The second variation
    # has a zero mode, and along it the energy changes at third order: one
    # side lowers it, so Horn's curve is not a local minimum. The solver's
    # verdict ("fold") is checked here on the continuous curve, independently.
    res = ts.solve_free((-1, 0, math.pi / 2), (1, 0, -math.pi / 2))
    assert len(res) == 1 and res.status == "no_stable_minimizer" and res.minimizer is None
    assert res[0].stable is False and res[0].instability == "fold" and "1 at a fold" in res.message
    p = Perturbed(res[0].curve, length_coordinate=True)
    ev, vec = p.hessian()
    assert abs(ev[0]) < 1e-4 * ev[2]
    d = [p.energy(t * vec[:, 0]) - p.e0 for t in (-0.1, -0.05, 0.05, 0.1)]
    assert d[0] * d[3] < 0 and d[1] * d[2] < 0  # odd in t: a cubic term
    assert min(d) < -1e-5
    # On either side of the fold: two curves (a minimum and a saddle) below
    # π/2, none above.
    lo = ts.solve_free((-1, 0, 1.4), (1, 0, -1.4))
    assert [s.stable for s in lo] == [True, False]
    assert len(ts.solve_free((-1, 0, 1.7), (1, 0, -1.7))) == 0


def test_horn_figure_6_family():
    # 1/2, 3/2, 5/2, 7/2 cycles through Horn's data: the same length, energies
    # (2k + 1)² times the first (the n-cycle curve is the first traversed
    # with curvature scaled by 2k + 1 over the same length).
    res = ts.solve_free((-1, 0, math.pi / 2), (1, 0, -math.pi / 2), periods=4)
    assert [round(s.periods, 12) for s in res] == [0.5, 1.5, 2.5, 3.5]
    e1 = res[0].bending_energy
    for k, s in enumerate(res):
        assert abs(s.bending_energy / e1 - (2 * k + 1) ** 2) < 1e-10 * (2 * k + 1) ** 2
        assert abs(s.length / res[0].length - 1) < 1e-12
    assert all(s.stable is False for s in res[1:])


def test_extensibility_a_sub_arc_of_a_minimiser_is_one():
    res = ts.solve_free((0, 0, 0.3), (1, 0.2, -0.5))
    best = res.minimizer
    assert best is not None and best.stable
    c = best.curve
    a, b = 0.2 * c.length, 0.7 * c.length
    (xa, ya), (xb, yb) = c.point(np.array([a, b]))
    sub = ts.solve_free((xa, ya, float(c.theta(a))), (xb, yb, float(c.theta(b))))
    assert sub.minimizer is not None
    m = sub.minimizer
    assert abs(m.length - (b - a)) < 1e-9 * (b - a) and abs(m.kappa0 - float(c.kappa(a))) < 1e-8 * (1 + abs(m.kappa0))


def test_cli_free_json_contract(capsys):
    assert main(["solve", "--start", "0,0,17.2", "--end", "1,0.2,-28.6", "--free", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "ok" and out["problem"]["model"] == "free"
    assert all(isinstance(s["stable"], bool) for s in out["solutions"])
    assert [s["minimizer"] for s in out["solutions"]].count(True) == 1
    assert main(["solve", "--start=-1,0,90", "--end", "1,0,-90", "--free", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "no_stable_minimizer" and "no stable minimiser" in out["message"]
    assert out["solutions"][0]["stable"] is False and out["solutions"][0]["instability"] == "fold"
    assert not any(s["minimizer"] for s in out["solutions"])


@pytest.mark.parametrize(
    "args, exc",
    [
        (((0, 0, 0), (0, 0, 1)), ValueError),
        (((0, 0, math.inf), (1, 0, 0)), ValueError),
        (((0, 0, 0), (1, 0, 0), 0), ValueError),
        (("abc", (1, 0, 0)), TypeError),
    ],
)
def test_bad_input(args, exc):
    with pytest.raises(exc):
        ts.solve_free(*args)


@pytest.mark.parametrize("scale", [1e-6, 1e6])
def test_scaling_free_length_and_scale_invariant(scale):
    # Scaling the data by λ scales lengths by λ, ∫κ² by 1/λ, leaves L·∫κ²
    # and the stability verdicts unchanged (free, fixed length, scale-invariant).
    s, e = (0.2, -0.1, 0.3), (1.2, 0.1, -0.5)
    S = lambda p: (p[0] * scale, p[1] * scale, p[2])
    for base, big in [
        (ts.solve_free(s, e), ts.solve_free(S(s), S(e))),
        (ts.solve_length(s, e, 1.7), ts.solve_length(S(s), S(e), 1.7 * scale)),
        (ts.solve_scale_invariant(s, e), ts.solve_scale_invariant(S(s), S(e))),
    ]:
        assert len(base) == len(big) >= 1 and base.minimizer_index == big.minimizer_index
        for a, b in zip(base, big):
            assert b.length == pytest.approx(a.length * scale, rel=1e-9)
            assert b.bending_energy == pytest.approx(a.bending_energy / scale, rel=1e-8)
            assert b.scale_invariant_energy == pytest.approx(a.scale_invariant_energy, rel=1e-8)
            assert b.stable == a.stable


@pytest.mark.parametrize("model", ["free", "length", "scale_invariant"])
def test_batch_matches_single_calls(model):
    rng = np.random.default_rng(4)
    n = 30
    starts = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-3, 3, n)])
    ends = starts + np.column_stack([rng.uniform(0.5, 1.5, n), rng.uniform(-0.5, 0.5, n), rng.uniform(-2, 2, n)])
    ends[3] = starts[3]  # a bad row: coincident points
    lengths = 2.0 * np.hypot(*(ends - starts)[:, :2].T) + 0.1
    out = ts.solve_many(model, starts, ends, length=lengths if model == "length" else None)
    assert out["count"][3] == -1 and "different from the start" in out["error"][3]
    for i in range(n):
        if i == 3:
            continue
        single = {
            "free": lambda: ts.solve_free(starts[i], ends[i]),
            "length": lambda: ts.solve_length(starts[i], ends[i], lengths[i]),
            "scale_invariant": lambda: ts.solve_scale_invariant(starts[i], ends[i]),
        }[model]()
        rows = np.flatnonzero(out["problem"] == i)
        assert out["count"][i] == len(single) == len(rows)
        for r, s in zip(rows, single):
            assert out["kappa0"][r] == s.kappa0 and out["length"][r] == s.length
            assert out["stable"][r] == {True: 1, False: 0, None: -1}[s.stable]
    with pytest.raises(ValueError, match="needs length"):
        ts.solve_many("length", starts, ends)
    with pytest.raises(ValueError, match="model"):
        ts.solve_many("tension", starts, ends)


def test_best_raises_with_the_reason_where_there_is_no_minimiser():
    """Both tangents at 170°: no stationary free-length curve; `.minimizer`
    is None and `.best` raises a TruesplineError carrying the status
    message, rather than an AttributeError on None in the next line."""
    import math

    r = ts.solve_free((0, 0, math.radians(170)), (1, 0, math.radians(170)))
    assert r.minimizer is None
    with pytest.raises(ts.TruesplineError, match=r"^no minimiser \(no_solution\): no stationary curve"):
        _ = r.best
    ok = ts.solve_tension((0, 0, 0), (1, 0, 0.5), 1.0)
    assert ok.best.length == ok.minimizer.length
