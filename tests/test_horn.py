"""Horn 1983, symmetric case: the curve of least energy through (−1, 0) and
(1, 0) with vertical tangents is the σ = 0 stationary curve; its numbers
against Horn's closed forms (Γ from the standard library, independent).
Horn's E, L are for one quadrant (width 1); the full curve has 2E and 2L."""

import math

import pytest

import truespline as ts

G = math.gamma(0.25)
C = G**2 / (2 * math.pi) ** 1.5  # Horn's c = 0.8346268416…
HORN = {"c": C, "H": 2 * C, "L": 0.5 * G**4 / (2 * math.pi) ** 2, "E": 1 / C**2}
PRINTED = {"c": 0.8346268416, "H": 1.669253683, "L": 2.188439615, "E": 1.435540022}


@pytest.fixture(scope="module")
def horn_curve():
    res = ts.solve_tension((-1.0, 0.0, math.pi / 2), (1.0, 0.0, -math.pi / 2), 0.0)
    assert res.status == "ok" and len(res) == 1
    return res[0].curve


def test_closed_forms_match_printed_digits():
    for k, v in PRINTED.items():
        assert HORN[k] == pytest.approx(v, abs=1.5e-9)


def test_symmetric_curve_reproduces_horn(horn_curve):
    c = horn_curve
    assert c.length / 2 == pytest.approx(HORN["L"], rel=1e-12)
    assert c.bending_energy / 2 == pytest.approx(HORN["E"], rel=1e-12)
    assert c.bounding_box()[3] == pytest.approx(HORN["H"], rel=1e-12)
    assert (c.bending_energy / 2) * (c.length / 2) == pytest.approx(math.pi, rel=1e-12)  # E·L = π
    # r_min = c: the largest curvature is 1/c, at the top.
    assert abs(c.kappa(c.length / 2)) == pytest.approx(1 / HORN["c"], rel=1e-12)
    assert c.parameter == pytest.approx(0.5, rel=1e-15)  # rectangular elastica, modulus 1/√2


def test_whewell_cesaro_and_cartesian_forms(horn_curve):
    # Horn's forms (modulus 1/√2, mpmath parameter m = 1/2), on the right half:
    # s from the top, ψ from 0 down to −π/2, y = 0 on the x axis, x = 0 at the top.
    import mpmath as mp
    import numpy as np

    c = horn_curve
    half = c.length / 2
    for f in np.linspace(0.02, 0.98, 25):
        s = half * (1 + f)
        psi = float(c.theta(s))
        kap = float(c.kappa(s))
        x, y = c.point(np.array([s]))[0]
        sh = s - half
        phi = math.acos(math.sqrt(math.cos(psi)))
        assert float(math.sqrt(2) * C * mp.ellipf(phi, 0.5)) == pytest.approx(sh, rel=1e-12, abs=1e-13)  # Whewell
        assert float(math.sqrt(2) * C * mp.ellipf(mp.acos(-C * kap), 0.5)) == pytest.approx(
            sh, rel=1e-12, abs=1e-13
        )  # Cesàro
        assert y / (2 * C) == pytest.approx(math.sqrt(math.cos(psi)), rel=1e-12)  # y = 2c·sqrt(cos ψ)
        ph = mp.acos(y / (2 * C))
        assert float(math.sqrt(2) * C * (2 * mp.ellipe(ph, 0.5) - mp.ellipf(ph, 0.5))) == pytest.approx(
            x, rel=1e-11, abs=1e-12
        )  # Cartesian
        assert -kap == pytest.approx(y / (2 * C * C), rel=1e-12)  # −κ = y/(2c²): curvature linear in height


def test_extensibility_a_sub_arc_of_horns_curve_is_stationary(horn_curve):
    import numpy as np

    c = horn_curve
    a, b = 0.3 * c.length, 0.8 * c.length
    (xa, ya), (xb, yb) = c.point(np.array([a, b]))
    res = ts.solve_tension((xa, ya, float(c.theta(a))), (xb, yb, float(c.theta(b))), 0.0)
    assert any(abs(s.length - (b - a)) < 1e-9 and abs(s.kappa0 - float(c.kappa(a))) < 1e-8 for s in res)


@pytest.mark.parametrize("n, horn", [(3, 1.456879), (6, 0.9176931 * math.pi / 2)])
def test_multi_arc_optimum_by_direct_minimisation(n, horn):
    # Minimise E'·W' over all 2(n − 1) parameters (r_0 = 1) with SciPy, from
    # equal turns and radii: the same optimum as Horn's c-search as computed
    # here, and for n = 6 below Horn's printed value (his search was not
    # converged).
    import numpy as np
    from scipy.optimize import minimize

    def ew(p):
        r = np.concatenate([[1.0], np.exp(p[: n - 1])])
        inc = np.exp(p[n - 1 :])
        alpha = np.concatenate([[0.0], np.cumsum(inc) / inc.sum() * (math.pi / 2)])
        d = np.diff(alpha)
        w = np.sum(r * (np.cos(alpha[:-1]) - np.cos(alpha[1:])))
        return np.sum(d / r) * w

    best = min(
        (
            minimize(
                ew,
                np.concatenate([np.linspace(0, -1.0 * k, n)[1:], np.zeros(n)]),
                method="BFGS",
                options={"gtol": 1e-12, "maxiter": 10000},
            )
            for k in (0.5, 1.0, 1.5)
        ),
        key=lambda r: r.fun,
    )
    ours = next(c for c in ts.horn_comparisons([n]) if c["name"] == f"{n} arcs")["energy"]
    assert best.fun == pytest.approx(ours, rel=1e-9)
    assert ours <= horn + 1e-6
