"""The comparison families for any data (biarc, clothoid, cubic) against
independent SciPy computations, and ``compare`` / ``truespline compare``."""

import json
import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import minimize, minimize_scalar

import truespline as ts
from truespline import _core
from truespline.cli import main


def problems(n, seed=12):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        s = (rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi))
        a, d = rng.uniform(0, 2 * math.pi), 10 ** rng.uniform(-0.5, 0.5)
        yield s, (s[0] + d * math.cos(a), s[1] + d * math.sin(a), s[2] + rng.uniform(-2.5, 2.5))


def families(s, e):
    return {f["name"]: f for f in _core.compare_families(s, e)}


def arc_end(x, y, t, k, l):
    if k == 0:
        return x + l * math.cos(t), y + l * math.sin(t), t
    return x + (math.sin(t + k * l) - math.sin(t)) / k, y - (math.cos(t + k * l) - math.cos(t)) / k, t + k * l


def wrap(a):
    return math.remainder(a, 2 * math.pi)


@pytest.mark.filterwarnings("ignore::RuntimeWarning")  # the reference energy is inf where a length is negative
def test_biarc_meets_the_data_and_is_the_least_energy_biarc():
    for s, e in problems(25):
        f = families(s, e)["biarc"]
        if "error" in f:
            continue
        k1, l1, k2, l2 = f["params"]
        x, y, t = arc_end(*s, k1, l1)
        x, y, t = arc_end(x, y, t, k2, l2)
        chord = math.hypot(e[0] - s[0], e[1] - s[1])
        assert math.hypot(x - e[0], y - e[1]) < 1e-12 * max(1, chord) and abs(wrap(t - e[2])) < 1e-12
        assert f["energy"] == pytest.approx(k1 * k1 * l1 + k2 * k2 * l2, rel=1e-12)

        # Independent: the biarc through the junction tangent angle tj, by the
        # junction point J on the circle of the classic construction — here
        # simply by solving the 2x2 system for the two chord lengths.
        def energy(tj):
            d1, d2 = wrap(tj - s[2]), wrap(e[2] - tj)
            u1 = np.array([math.cos(s[2] + d1 / 2), math.sin(s[2] + d1 / 2)]) * np.sinc(d1 / 2 / math.pi)
            u2 = np.array([math.cos(tj + d2 / 2), math.sin(tj + d2 / 2)]) * np.sinc(d2 / 2 / math.pi)
            l = np.linalg.solve(np.column_stack([u1, u2]), np.array(e[:2]) - np.array(s[:2]))
            return np.inf if l.min() < 0 else d1 * d1 / l[0] + d2 * d2 / l[1]

        grid = np.linspace(-math.pi, math.pi, 4001)
        vals = np.array([energy(t) for t in grid])
        i = int(np.argmin(vals))
        ref = minimize_scalar(
            energy,
            bounds=(grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]),
            method="bounded",
            options={"xatol": 1e-12},
        ).fun
        assert f["energy"] <= ref * (1 + 1e-9)


@pytest.mark.filterwarnings("ignore::scipy.integrate.IntegrationWarning")  # quad at its rounding level
def test_clothoid_meets_the_data_with_linear_curvature():
    for s, e in problems(25):
        f = families(s, e)["clothoid"]
        k0, dk, length = f["params"]
        th = lambda u: s[2] + k0 * u + 0.5 * dk * u * u
        x = s[0] + quad(lambda u: math.cos(th(u)), 0, length, epsabs=1e-15, epsrel=1e-13, limit=200)[0]
        y = s[1] + quad(lambda u: math.sin(th(u)), 0, length, epsabs=1e-15, epsrel=1e-13, limit=200)[0]
        chord = math.hypot(e[0] - s[0], e[1] - s[1])
        assert math.hypot(x - e[0], y - e[1]) < 1e-10 * chord and abs(wrap(th(length) - e[2])) < 1e-12
        ref = quad(lambda u: (k0 + dk * u) ** 2, 0, length, epsabs=0, epsrel=1e-13)[0]
        assert f["energy"] == pytest.approx(ref, rel=1e-12) and f["length"] == length


def cubic_energy_ref(s, e, a, b):
    p0, p3 = np.array(s[:2]), np.array(e[:2])
    p1 = p0 + a * np.array([math.cos(s[2]), math.sin(s[2])])
    p2 = p3 - b * np.array([math.cos(e[2]), math.sin(e[2])])

    def k2ds(t):
        d1 = 3 * ((1 - t) ** 2 * (p1 - p0) + 2 * (1 - t) * t * (p2 - p1) + t * t * (p3 - p2))
        d2 = 6 * ((1 - t) * (p2 - 2 * p1 + p0) + t * (p3 - 2 * p2 + p1))
        return (d1[0] * d2[1] - d1[1] * d2[0]) ** 2 / np.hypot(*d1) ** 5

    return quad(k2ds, 0, 1, epsabs=0, epsrel=1e-12, limit=400)[0]


def test_cubic_energy_and_optimal_handles():
    checked = 0
    for s, e in problems(12):
        f = families(s, e)["cubic"]
        if "error" in f:
            assert "handles" in f["error"]
            continue
        a, b = f["params"]
        ref = cubic_energy_ref(s, e, a, b)
        assert f["energy"] == pytest.approx(ref, rel=1e-8)
        # A local minimum: SciPy from our handles does not go lower (to 1e-7).
        r = minimize(
            lambda v: cubic_energy_ref(s, e, *np.exp(v)),
            np.log([a, b]),
            method="Nelder-Mead",
            options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 400},
        )
        assert r.fun >= ref * (1 - 1e-7)
        checked += 1
    assert checked >= 6


def test_compare_rows_and_symmetric_data():
    free, si, biarc, clothoid, cubic = ts.compare((-1, 0, math.pi / 2), (1, 0, -math.pi / 2))
    assert free.family.startswith("elastica, free") and free.status.startswith("no stable minimiser")
    for r in (si, biarc, clothoid):
        assert r.status == "ok" and r.energy == pytest.approx(math.pi, rel=1e-12)  # the semicircle
    assert cubic.status == "ok" and cubic.energy > 2 * 1.435540022  # above Horn's curve (2E)


def test_cli_compare_json(capsys, tmp_path):
    svg = tmp_path / "c.svg"
    assert main(["compare", "--start", "0,0,30", "--end", "1,0.2,-20", "--json", "--svg", str(svg)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [f["family"].split(" ")[0] for f in out["families"]] == [
        "elastica,",
        "elastica,",
        "biarc",
        "clothoid",
        "cubic",
    ]
    assert all(f["status"] == "ok" and f["energy"] > 0 for f in out["families"])
    import xml.etree.ElementTree as ET

    assert len(ET.parse(svg).getroot().findall(".//{http://www.w3.org/2000/svg}polyline")) == 5


def test_bad_input():
    with pytest.raises(ValueError):
        ts.compare((0, 0, 0), (0, 0, 1))
    with pytest.raises(ValueError):
        ts.compare((0, 0, math.nan), (1, 0, 1))
    with pytest.raises(TypeError):
        ts.compare((0, 0), (1, 0, 1))
