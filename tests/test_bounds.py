"""κ_m bound (BW Theorem 9 / Corollary 10) against mpmath: the ε* where
σ + ε = 32 K(1 − ε/(2(σ+ε)))², bound sqrt(2σ + ε*)."""

import mpmath as mp
import pytest

import truespline as ts

mp.mp.dps = 30


def reference(sigma):
    if sigma == 0:
        return float(4 * mp.sqrt(2) * mp.ellipk(0.5))
    s = mp.mpf(sigma)
    eps = mp.findroot(
        lambda e: s + e - 32 * mp.ellipk(1 - e / (2 * (s + e))) ** 2,
        (mp.mpf("1e-40"), 1e6),
        solver="bisect",
        verify=False,
    )
    return float(mp.sqrt(2 * s + eps))


@pytest.mark.parametrize("sigma", [0.0, 1e-6, 0.3, 7.0, 10.99, 40.0, 1000.0, 1e4])
def test_bound_matches_mpmath(sigma):
    assert ts.kappa_m_bound(sigma)[0] == pytest.approx(reference(sigma), rel=1e-12)


@pytest.mark.parametrize("sigma", [-1.0, float("nan"), float("inf"), 1e13])
def test_bad_sigma(sigma):
    with pytest.raises(ValueError, match="sigma"):
        ts.kappa_m_bound(sigma)
