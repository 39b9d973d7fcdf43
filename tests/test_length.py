"""Kallay's fixed-length problem (solve_length): end conditions by the RK8
reference, dE/dL = −σ, Horn's curve at its own length, agreement with a
direct discretised minimisation (400 links, second-order discretisation,
by the tests' own Newton method), bad input and the CLI."""

import json
import math
import re

import numpy as np
import pytest

import truespline as ts
from constrained import local_minimum
from reference import end_errors_by_ode
from truespline.cli import main


def problems(n, seed=21):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        s = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi))
        a, d = rng.uniform(0, 2 * math.pi), 10 ** rng.uniform(-0.3, 0.3)
        e = (s[0] + d * math.cos(a), s[1] + d * math.sin(a), rng.uniform(-math.pi, math.pi))
        yield s, e, d * rng.uniform(1.05, 3.0)


def test_every_solution_has_the_length_and_meets_the_ends_by_ode():
    checked = 0
    for s, e, length in problems(15):
        res = ts.solve_length(s, e, length)
        assert [x.bending_energy for x in res] == sorted(x.bending_energy for x in res)
        for sol in res:
            assert sol.length == length
            dp, dt = end_errors_by_ode(sol, s, e)
            assert dp < 1e-10 and dt < 1e-10
            checked += 1
        if res.minimizer is not None:
            assert res.minimizer.stable and res.status == "ok"
    assert checked >= 15


def test_energy_derivative_is_minus_sigma():
    # Along a branch E(L) of stationary curves, dE/dL = −σ (σ the multiplier).
    s, e = (0.0, 0.0, 0.3), (1.0, 0.2, -0.5)
    for length in (1.2, 2.0):
        best = ts.solve_length(s, e, length).minimizer
        h = 1e-5 * length

        def near(l):
            return min(ts.solve_length(s, e, l), key=lambda x: abs(x.kappa0 - best.kappa0) + abs(x.sigma - best.sigma))

        de = (near(length + h).bending_energy - near(length - h).bending_energy) / (2 * h)
        assert de == pytest.approx(-best.sigma, rel=1e-6, abs=1e-7)


def test_horns_curve_at_its_own_length_has_zero_tension():
    g = math.gamma(0.25)
    length = 2 * 0.5 * g**4 / (2 * math.pi) ** 2
    res = ts.solve_length((-1, 0, math.pi / 2), (1, 0, -math.pi / 2), length)
    best = res.minimizer
    assert abs(best.sigma) < 1e-9 and best.bending_energy == pytest.approx(
        2 / (g**2 / (2 * math.pi) ** 1.5) ** 2, rel=1e-12
    )
    assert best.stable is True  # with the length fixed, Horn's curve is a strict minimum


def discrete_minimum(s, e, length, n=400):
    """The direct minimisation over angles Ψ_1…Ψ_{n−1} at nodes s_i = i·h
    (Ψ_0, Ψ_n the data): energy Σ(Ψi − Ψi−1)²/h, end point by the
    trapezoid rule (both second order), by the tests' Newton method
    (tests/constrained.py) from the linear angles plus a detour either way
    that gives room for the length; the cheaper strict local minimum."""
    h = length / n
    d = np.array(e[:2]) - np.array(s[:2])
    w = np.full(n + 1, h)
    w[0] = w[-1] = h / 2
    diff = np.diff(np.eye(n + 1), axis=0)[:, 1:-1]  # ΔΨ as a function of the inner angles

    def full(x):
        return np.concatenate([[s[2]], x, [e[2]]])

    def cons(x):
        p, wi = full(x), w[1:-1]
        c = np.array([w @ np.cos(p) - d[0], w @ np.sin(p) - d[1]])
        return c, np.vstack([-wi * np.sin(x), wi * np.cos(x)]), [np.diag(-wi * np.cos(x)), np.diag(-wi * np.sin(x))]

    best = None
    e2 = s[2] + math.remainder(e[2] - s[2], 2 * math.pi)
    for amp in (1.5, -1.5):
        t = np.linspace(0, 1, n + 1)[1:-1]
        r = local_minimum(
            lambda x: float(np.sum(np.diff(full(x)) ** 2) / h),
            lambda x: 2 * diff.T @ np.diff(full(x)) / h,
            lambda x: 2 * diff.T @ diff / h,
            s[2] + (e2 - s[2]) * t + amp * np.sin(2 * math.pi * t),
            cons,
            scale=length,
        )
        if r is not None and r.strict and (best is None or r.fun < best.fun):
            best = r
    return best


def test_agrees_with_direct_discretised_minimisation():
    for s, e, length in list(problems(12, seed=4))[:6]:
        r = discrete_minimum(s, e, length)
        assert r is not None, "the direct minimisation found no strict local minimum"
        ours = ts.solve_length(s, e, length)
        # The discrete local minimum is one of our stable stationary curves, to 1e-4 in energy.
        assert any(abs(x.bending_energy - r.fun) <= 1e-4 * x.bending_energy for x in ours if x.stable is not False), (
            s,
            e,
            length,
            r.fun,
            [(x.bending_energy, x.stable) for x in ours],
        )


def test_lengths_at_and_below_the_chord():
    seg = ts.solve_length((0, 0, 0.4), (2 * math.cos(0.4), 2 * math.sin(0.4), 0.4), 2.0)
    assert len(seg) == 1 and seg[0].bending_energy == 0 and seg.minimizer is seg[0]
    with pytest.raises(ValueError, match="at least the chord"):
        ts.solve_length((0, 0, 0), (1, 0, 0), 0.9)
    with pytest.raises(ValueError, match="not along it"):
        ts.solve_length((0, 0, 0.3), (1, 0, 0), 1.0)
    with pytest.raises(ValueError):
        ts.solve_length((0, 0, 0), (1, 0, 0), math.nan)
    with pytest.raises(TypeError):
        ts.solve_length((0, 0, 0), (1, 0, 0), "2")


def test_cli_length_json(capsys):
    assert main(["solve", "--start", "0,0,17.2", "--end", "1,0.2,-28.6", "--length", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "ok" and out["problem"]["model"] == "length" and out["problem"]["length"] == 2.0
    assert all(s["length"] == 2.0 and isinstance(s["stable"], bool) for s in out["solutions"])
    assert [s["minimizer"] for s in out["solutions"]].count(True) == 1
    assert main(["solve", "--start", "0,0,0", "--end", "1,0,0", "--length", "0.5"]) == 2
    assert "chord" in capsys.readouterr().err


def test_near_chord_lengths_say_the_end_layers_cannot_be_resolved():
    # An end turning by ψ towards the chord direction on the loop soliton
    # θ = 4 arctan(exp(−a(s − s0))) adds ∫(1 − cos θ) ds = (4/a) sin²(ψ/4).
    from scipy.integrate import quad

    a, psi = 7.0, 1.9
    s0 = math.log(math.tan(psi / 4)) / a
    excess = quad(lambda s: 1 - math.cos(4 * math.atan(math.exp(-a * (s - s0)))), 0, 60 / a, epsabs=1e-13)[0]
    assert excess == pytest.approx(4 / a * math.sin(psi / 4) ** 2, rel=1e-10)
    # Length 1% above the chord with both ends turned by about 1.9: the
    # end-layer tension is far above what double precision resolves.
    p0, p1, length = 1.916, 1.935, 1.01073
    res = ts.solve_length((0, 0, p0), (1, 0, p1), length)
    t = 2 * (4 * (math.sin(p0 / 4) ** 2 + math.sin(p1 / 4) ** 2) / (length - 1)) ** 2
    said = re.search(r"tension about ([0-9.e+-]+)/chord", res.message)
    assert (
        res.status == "no_solution"
        and said
        and float(said.group(1)) == pytest.approx(t, rel=1e-3)
        and "cannot be computed" in res.message
    )
    # Aligned tangents: the buckled strips (σ < 0) are found and no layer is needed.
    res = ts.solve_length((0, 0, 0), (1, 0, 0), 1.01)
    assert res.status == "ok" and all(s.sigma < 0 for s in res) and "layers" not in res.message
