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


def test_shooting_functions_vanish_at_each_trajectory():
    # Figures 3–8 panels (b), (c): the binding's ψ(Ψ1; λ), δ(Ψ1; λ) at a
    # KKT solution's (Ψ1, λ) give its ΨN and ΔY = 0.
    from truespline import _core

    for links, p0, pn in [(10, 0.0, 1.0), (100, -math.pi / 4, 0.5), (10, -math.pi / 2, -2.0)]:
        t = ts.trajectory(links, p0, pn)
        end, delta = _core.shoot_scale_invariant(links, p0, [float(t.psi[1])], t.lam)
        assert abs(end[0] - pn) < 1e-9 and abs(delta[0]) < 1e-9


def test_barrier_pushes_the_largest_turn_below_k():
    # The report's barrier figure: K = 0.8 × the largest turn at m = 2.
    import numpy as np

    base = ts.trajectory(100, math.pi / 2, 0.0)
    k = 0.8 * float(np.abs(np.diff(base.psi)).max())
    largest = [
        float(np.abs(np.diff(ts.trajectory(100, math.pi / 2, 0.0, barrier=(k, m)).psi)).max()) for m in (2, 4, 8, 16)
    ]
    assert largest == sorted(largest, reverse=True)
    assert largest[0] > k and all(x < k for x in largest[1:])


def test_fixed_length_branch_through_horns_data_has_an_inflection_at_his_length():
    # The report's claim: along the fixed-length minimiser σ ≥ 0 on both
    # sides of Horn's length and 0 there, so E(L) falls through it (dE/dL = −σ).
    import numpy as np

    from truespline.report.horn import fixed_length_branch

    g = math.gamma(0.25)
    horn = g**4 / (2 * math.pi) ** 2
    rows = fixed_length_branch([horn - 0.4, horn - 0.1, horn, horn + 0.1, horn + 0.4])
    assert abs(rows[2, 2]) < 1e-9 and rows[2, 1] == pytest.approx(2 * (2 * math.pi) ** 3 / g**4, rel=1e-12)
    assert np.all(rows[[0, 1, 3, 4], 2] > 1e-6)
    assert np.all(np.diff(rows[:, 1]) < 0)
