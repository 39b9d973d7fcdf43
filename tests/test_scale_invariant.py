"""Scale-invariant curves (Bruckstein & Netravali eqs. 2.8–2.12) through
Python: end conditions by the independent RK8 reference, completeness
against brute-force multi-start shooting of the paper's own formulation
(2.9–2.10 at L = 1, integrated here with RK4), (2.12), symmetric data,
convergence of the discrete optimum, CLI contract, bad input."""

import json
import math

import numpy as np
import pytest

import truespline as ts
from reference import end_errors_by_ode
from sizes import size
from truespline.cli import main

TOL = 1e-10


def random_problems(n, seed=5):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        start = (rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-math.pi, math.pi))
        ang, d = rng.uniform(0, 2 * math.pi), 10 ** rng.uniform(-1, 1)
        yield start, (start[0] + d * math.cos(ang), start[1] + d * math.sin(ang), rng.uniform(-math.pi, math.pi))


def chord_angles(start, end):
    """Ψ0, Ψ1: the tangent angles relative to the chord, in (−π, π]."""
    phi = math.atan2(end[1] - start[1], end[0] - start[0])
    return [math.remainder(t - phi, 2 * math.pi) for t in (start[2], end[2])]


def test_every_solution_meets_the_end_conditions_by_ode_and_the_identities():
    checked = 0
    for start, end in random_problems(40):
        res = ts.solve_scale_invariant(start, end)
        cs = [s.scale_invariant_energy for s in res]
        assert cs == sorted(cs) and res.minimizer is (res[0] if len(res) else None)
        for s in res:
            dp, dt = end_errors_by_ode(s, start, end)
            assert dp < TOL and dt < TOL, (start, end, s)
            c = s.curve
            # (2.12) with the total turning θ(L) − θ(0).
            turn = c.theta(c.length) - c.theta(0.0)
            assert s.scale_invariant_energy >= turn**2 * (1 - 1e-12)
            # Stationarity of L·∫κ²: σL = ∫κ² (force perpendicular to the chord).
            assert abs(s.sigma * s.length - s.bending_energy) <= 1e-8 * s.bending_energy + 1e-14
            assert s.periods <= 1 + 1e-9
            checked += 1
    assert checked >= 40


@pytest.mark.parametrize("psi", [0.1, 0.5, 1.0, math.pi / 2, 2.5, 3.1])
def test_symmetric_data_give_the_circular_arc(psi):
    # Ψ0 = ψ, Ψ1 = −ψ: the arc turning by −2ψ, C* = (2ψ)² (eq. 2.12 with equality).
    for phi in (0.0, 1.0, -2.5):
        start = (0.3, -0.2, phi + psi)
        end = (0.3 + 2 * math.cos(phi), -0.2 + 2 * math.sin(phi), phi - psi)
        best = ts.solve_scale_invariant(start, end).minimizer
        assert best.curve.regime == "circle"
        assert abs(best.scale_invariant_energy - 4 * psi * psi) <= 1e-12 * 4 * psi * psi


def shoot_rk4(k, a, psi0, steps=500):
    """(Ψ(1), X(1), Y(1)) of 2Ψ'' = λ cos Ψ (a = λ/2), Ψ(0) = ψ0, Ψ'(0) = k,
    X' = cos Ψ, Y' = sin Ψ, by classical RK4, vectorised over the starts."""
    h = 1.0 / steps
    y = np.stack([np.full_like(k, psi0), k, np.zeros_like(k), np.zeros_like(k)])

    def f(y):
        return np.stack([y[1], a * np.cos(y[0]), np.cos(y[0]), np.sin(y[0])])

    for _ in range(steps):
        k1 = f(y)
        k2 = f(y + 0.5 * h * k1)
        k3 = f(y + 0.5 * h * k2)
        k4 = f(y + h * k3)
        y = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return y[0], y[2], y[3]


def brute_force(psi0, psi1, chord):
    """Every solution multi-start Newton finds on (κ0, a) at L = 1, scaled
    to the chord: (κ0, length) pairs, with x(1) > 0."""
    kk, aa = np.meshgrid(np.linspace(-14, 14, 29), np.sinh(np.linspace(-5, 5, 25)))
    k, a = kk.ravel().astype(float), aa.ravel().astype(float)

    def resid(k, a):
        p, x, y = shoot_rk4(k, a, psi0)
        return np.stack([np.remainder(p - psi1 + math.pi, 2 * math.pi) - math.pi, y]), x

    for _ in range(30):
        r, _ = resid(k, a)
        e = 1e-7
        rk, _ = resid(k + e, a)
        ra, _ = resid(k, a + e * (1 + np.abs(a)))
        j11, j21 = (rk - r) / e
        j12, j22 = (ra - r) / (e * (1 + np.abs(a)))
        det = j11 * j22 - j12 * j21
        with np.errstate(all="ignore"):
            dk = (j22 * r[0] - j12 * r[1]) / det
            da = (-j21 * r[0] + j11 * r[1]) / det
        step = np.where(np.isfinite(dk + da), 1.0, 0.0)
        # Damped: at most 2 in κ0 and 20 % in a per step.
        s = np.minimum(1.0, np.minimum(2.0 / (np.abs(dk) + 1e-300), 0.2 * (1 + np.abs(a)) / (np.abs(da) + 1e-300)))
        k, a = k - step * s * np.nan_to_num(dk), a - step * s * np.nan_to_num(da)
    r, x = resid(k, a)
    ok = (np.abs(r).max(axis=0) < 1e-9) & (x > 0.05)
    out = []
    for ki, ai, xi in zip(k[ok], a[ok], x[ok]):
        sigma = ki * ki - 2 * ai * math.sin(psi0)
        # Only curves of at most one period of κ (the solver's range); the
        # closed form is used to measure the period only, not to solve.
        per = ts.Elastica(sigma=sigma, kappa0=ki, dkappa0=ai * math.cos(psi0), length=1.0).periods
        if per < 1 - 1e-6:
            out.append((ki * xi / chord, chord / xi))
    return out


@pytest.mark.campaign
def test_no_solution_of_brute_force_shooting_is_missed():
    found = 0
    for start, end in random_problems(size(4, 12), seed=17):
        psi0, psi1 = chord_angles(start, end)
        chord = math.hypot(end[0] - start[0], end[1] - start[1])
        ours = [(s.kappa0, s.length) for s in ts.solve_scale_invariant(start, end)]
        for k0, length in brute_force(psi0, psi1, chord):
            found += 1
            # RK4 at h = 1/500 is accurate to ~1e-7 here; matches within 1e-5.
            assert any(
                abs(k0 - k) <= 1e-5 * (1 + abs(k)) / min(chord, 1) and abs(length - l) <= 1e-5 * l for k, l in ours
            ), (start, end, k0, length, ours)
    assert found >= size(4, 12)


def test_discrete_optimum_converges_to_the_continuous_one_at_first_order():
    # N + 1 links with end directions Ψ0, ΨN: N·C*_D → C*. The discrete end
    # directions are those of the first and last links, half a link from the
    # ends, so the error is O(1/N): measured order 1.00 ± 0.01 at N = 640.
    for p0, p1 in [(0.3, 0.1), (-0.7, 0.2), (1.0, 0.5)]:
        c_star = ts.solve_scale_invariant((0, 0, p0), (1, 0, p1)).minimizer.scale_invariant_energy
        err = [(n - 1) * ts.trajectory(n, p0, p1).cost - c_star for n in (160, 320, 640, 1280)]
        assert all(e > 0 for e in err)
        orders = [math.log2(e0 / e1) for e0, e1 in zip(err, err[1:])]
        assert all(0.99 < o < 1.03 for o in orders), orders
        assert abs(orders[-1] - 1) < 0.01


def test_cli_scale_invariant_json_contract(capsys):
    assert main(["solve", "--start", "0,0,40", "--end", "2,0,-40", "--scale-invariant", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "ok" and out["problem"]["model"] == "scale_invariant"
    s = out["solutions"][0]
    for key in (
        "sigma",
        "kappa0",
        "dkappa0",
        "length",
        "bending_energy",
        "total_energy",
        "inflectional",
        "periods",
        "end_error",
        "scale_invariant_energy",
        "minimizer",
    ):
        assert key in s
    assert abs(s["scale_invariant_energy"] - math.radians(80) ** 2) < 1e-12


def test_cli_needs_exactly_one_model(capsys):
    with pytest.raises(SystemExit):
        main(["solve", "--start", "0,0,40", "--end", "2,0,-40"])
    with pytest.raises(SystemExit):
        main(["solve", "--start", "0,0,40", "--end", "2,0,-40", "--tension", "1", "--scale-invariant"])
    capsys.readouterr()


@pytest.mark.parametrize(
    "args, exc, match",
    [
        (((0, 0, 0), (0, 0, 1)), ValueError, "different from the start"),
        (((0, 0, math.nan), (1, 0, 1)), ValueError, "finite"),
        (((0, 0, 0), (1, 0, 1), 0), ValueError, "periods"),
        (((0, 0), (1, 0, 1)), TypeError, "three numbers"),
        (((0, 0, 0), (1, 0, 1), 1.5), TypeError, "periods"),
    ],
)
def test_bad_input(args, exc, match):
    with pytest.raises(exc, match=match):
        ts.solve_scale_invariant(*args)
