"""Numbers the report prints that are not covered elsewhere."""

import math

import mpmath as mp
import pytest

import truespline as ts
from truespline.report.regimes import FIGURE_EIGHT_K2, R, gallery


def test_figure_eight_parameter_and_closure():
    # 2E(m) = K(m) (Love): the figure-eight elastica closes after one period.
    ref = mp.findroot(lambda m: 2 * mp.ellipe(m) - mp.ellipk(m), 0.82)
    assert FIGURE_EIGHT_K2 == pytest.approx(float(ref.real), rel=1e-15)
    km2 = 2 * R * FIGURE_EIGHT_K2
    c = ts.Elastica(km2 - R, math.sqrt(km2), 0.0, 1.0)
    x, y, theta = ts.Elastica(c.sigma, c.kappa0, 0.0, c.period).end
    assert abs(x) < 1e-12 and abs(y) < 1e-12 and abs(theta) < 1e-12


def test_gallery_is_normalised_and_classified():
    seen = set()
    for label, c in gallery():
        seen.add(c.regime)
        if c.regime == "inflectional":
            assert c.kappa_m**2 - c.sigma == pytest.approx(R, rel=1e-14)
            assert c.periods == pytest.approx(2.0, rel=1e-14)
        if c.regime == "non_inflectional":
            assert c.parameter == pytest.approx(float(label.split("=")[1]), rel=1e-14)
    assert seen == {"inflectional", "non_inflectional", "borderline", "circle"}
