"""Closed form against an independent ODE integration, 10,000 random segments
(2,500 in `make test`) and 10⁵ per degenerate limit (10³).

Error measures (all dimensionless, "relative to the segment's length"):
  point     |Δx| / L
  angle     |Δθ| / max(1, |θ|)                 (θ in radians)
  curvature |Δκ|·L / max(1, max|κ|·L)
  energy    |ΔE|·L / max(1, E·L)
The closed forms must agree to 1e-10 in every family. The reference is a
fixed-step 8th-order Runge–Kutta integration in extended precision (see
reference.py); its own error is checked by halving the step. The measured worst
cases are printed (pytest -s) and recorded in docs/accuracy.md.
"""

import numpy as np
import pytest

import truespline as ts
from reference import degenerate_segments, frequency, integrate, random_segments
from sizes import size

FRACTIONS = (0.25, 0.5, 0.75, 1.0)
TOL = 1e-10
# 10,000 segments under `make test-full`, every fourth of them in `make test`.
FAMILIES = {k: v[:: size(4, 1)] for k, v in random_segments().items()}


def closed_form(rows):
    out = np.empty((len(rows), len(FRACTIONS), 6))
    for i, (sig, k0, dk0, length) in enumerate(rows):
        c = ts.Elastica(sig, k0, dk0, length)
        out[i] = c.evaluate(np.asarray(FRACTIONS) * length)
    return out


def errors(rows, got, ref):
    length = rows[:, 3][:, None]
    pos = np.hypot(got[..., 0] - ref[..., 0], got[..., 1] - ref[..., 1]) / length
    ang = np.abs(got[..., 2] - ref[..., 2]) / np.maximum(1, np.abs(ref[..., 2]))
    kmax = np.max(np.abs(ref[..., 3]), axis=1, keepdims=True)
    kap = np.abs(got[..., 3] - ref[..., 3]) * length / np.maximum(1, kmax * length)
    en = np.abs(got[..., 5] - ref[..., 5]) * length / np.maximum(1, ref[..., 5] * length)
    return {"point": pos.max(axis=1), "angle": ang.max(axis=1), "curvature": kap.max(axis=1), "energy": en.max(axis=1)}


def reference(rows, refine=2):
    """The ODE reference, in chunks of similar frequency (the step is set by
    the fastest row of a chunk)."""
    order = np.argsort(frequency(rows))
    ref = np.empty((len(rows), len(FRACTIONS), 6))
    for chunk in np.array_split(order, max(1, len(rows) // 1000)):
        ref[chunk] = integrate(rows[chunk], FRACTIONS, refine=refine)
    return ref


def family_errors(name):
    rows = FAMILIES[name]
    return rows, errors(rows, closed_form(rows), reference(rows))


@pytest.mark.campaign
def test_segment_count():
    assert sum(len(r) for r in FAMILIES.values()) >= size(2_500, 10_000)


@pytest.mark.campaign
@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_closed_form_matches_ode(name):
    rows, err = family_errors(name)
    worst = {k: float(v.max()) for k, v in err.items()}
    print(f"\n{name:16s} n={len(rows):5d} " + " ".join(f"{k}={v:.1e}" for k, v in worst.items()))
    for k, v in err.items():
        i = int(np.argmax(v))
        assert v[i] <= TOL, f"{name}: {k} error {v[i]:.2e} for (sigma, kappa0, dkappa0, L) = {tuple(rows[i])}"


@pytest.mark.campaign
def test_regimes_are_covered():
    seen = set()
    for rows in FAMILIES.values():
        for sig, k0, dk0, length in rows[:200]:
            seen.add(ts.Elastica(sig, k0, dk0, length).regime)
    assert seen == {"line", "circle", "non_inflectional", "borderline", "inflectional"}


@pytest.mark.campaign
@pytest.mark.parametrize("name", sorted(FAMILIES))
def test_reference_self_consistency(name):
    """The reference's own error: halving its step changes it by far less
    than the tolerance (8th order: the refined run is ~256x closer still)."""
    rows = FAMILIES[name][:: max(1, len(FAMILIES[name]) // 50)]
    err = errors(rows, reference(rows, refine=1), reference(rows, refine=2))
    assert max(float(v.max()) for v in err.values()) < TOL / 10


def test_period_closes_the_curvature():
    """After one period T the ODE solution has κ, κ' back at κ0, κ0' and has
    turned by 0 (inflectional) or ±2π (non-inflectional)."""
    rows = []
    for sig, k0, dk0, _ in FAMILIES["generic"][:400]:
        c = ts.Elastica(sig, k0, dk0, 1.0)
        if np.isfinite(c.period) and c.period < 50:
            rows.append((sig, k0, dk0, c.period, 0.0 if c.inflectional else 2 * np.pi * np.sign(k0)))
    rows = np.array(rows)
    ref = reference(rows[:, :4])[:, -1]
    k = rows[:, 1]
    scale = np.maximum(1, np.abs(k) * rows[:, 3])
    assert np.max(np.abs(ref[:, 3] - k) * rows[:, 3] / scale) < TOL
    assert np.max(np.abs(ref[:, 4] - rows[:, 2]) * rows[:, 3] ** 2 / scale**2) < TOL
    assert np.max(np.abs(ref[:, 2] - rows[:, 4])) < TOL


# The degenerate limits of the closed form, n curves each (10⁵ in
# `make test-full`): positions, angles, curvature and energy to TOL.
DEGENERATE = degenerate_segments(size(1_000, 100_000))


@pytest.mark.campaign
@pytest.mark.parametrize("name", sorted(DEGENERATE))
def test_degenerate_limits_match_ode(name):
    rows = DEGENERATE[name]
    err = errors(rows, closed_form(rows), reference(rows, refine=1))
    for k, v in err.items():
        i = int(np.argmax(v))
        assert v[i] <= TOL, f"{name}: {k} error {v[i]:.2e} for (sigma, kappa0, dkappa0, L) = {tuple(rows[i])}"


def test_the_reported_rotated_curves():
    # Once rotated by 90°: the line with κ0' = 1e-300 and the unit circle
    # with κ0' = 1e-170 (their shapes are the line and the circle to all digits).
    import math

    np.testing.assert_allclose(ts.Elastica(0.0, 0.0, 1e-300, 10.0).end, (10.0, 0.0, 0.0), rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        ts.Elastica(1.0, 1.0, 1e-170, 3.0).end, (math.sin(3.0), 1 - math.cos(3.0), 3.0), rtol=0, atol=1e-14
    )
