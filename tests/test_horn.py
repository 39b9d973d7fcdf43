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
