"""Independent references for the tests: random segments in every regime and
a tight ODE integration of the elastica equations: a fixed-step
8th-order Runge–Kutta method (the DOP853 tableau, from SciPy) in extended
precision.

Nothing here calls truespline: the generator builds (σ, κ0, κ0', L) from the
regime's defining relations, and the integrator solves

    x' = cos θ,  y' = sin θ,  θ' = κ,  κ'' = −κ³/2 + σκ/2,  E' = κ²

(Brunnett–Wendt eq. 3) from (0, 0, 0, κ0, κ0', 0).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as d853


def _near(rng, n, lo, hi):
    return rng.uniform(lo, hi, n)


def random_segments(seed: int = 20261214) -> dict[str, np.ndarray]:
    """Rows (sigma, kappa0, dkappa0, length) per regime family, 10,000 in all.

    Lengths are 1 for most families (the ODE runs on the normalised segment and
    results scale exactly); families that exercise length itself say so.
    """
    rng = np.random.default_rng(seed)
    fam: dict[str, np.ndarray] = {}

    def rows(sig, k0, dk0, length):
        return np.column_stack([sig, k0, dk0, length]).astype(float)

    n = 3000
    fam["generic"] = rows(rng.uniform(-50, 50, n), rng.normal(0, 3, n), rng.normal(0, 6, n), _near(rng, n, 0.05, 4))
    n = 1000
    fam["sigma_zero"] = rows(np.zeros(n), rng.normal(0, 3, n), rng.normal(0, 5, n), _near(rng, n, 0.05, 4))
    fam["sigma_negative"] = rows(
        -rng.uniform(0, 100, n), rng.normal(0, 3, n), rng.normal(0, 8, n), _near(rng, n, 0.05, 3)
    )

    # κ_m² within 1e-8 (relative) of 2σ, both sides: pick σ, κ0 with κ0² < 2σ,
    # and κ0' from 4κ0'² = N − κ0²(κ0² − 2σ), N = (κ_m² − 2σ) κ_m².
    n = 1500
    sig = rng.uniform(0.1, 40, n)
    k0 = rng.uniform(-1, 1, n) * np.sqrt(2 * sig) * 0.999
    delta = rng.choice([-1, 1], n) * 10 ** rng.uniform(-16, -8, n)
    km2 = 2 * sig * (1 + delta)
    dk0 = np.sqrt(np.maximum(km2 * (km2 - 2 * sig) - k0**2 * (k0**2 - 2 * sig), 0) / 4) * rng.choice([-1, 1], n)
    # Near the borderline the data's rounding grows like e^(L·sqrt(σ/2)) in any
    # double-precision method; L·sqrt(σ/2) ≤ 10 keeps that below 1e-11.
    fam["near_borderline"] = rows(sig, k0, dk0, np.minimum(_near(rng, n, 0.2, 3), 10 / np.sqrt(sig / 2)))

    # Exactly on the borderline: κ0' = 0, σ = κ0²/2 (exact in binary).
    n = 200
    k0 = rng.uniform(0.1, 5, n) * rng.choice([-1, 1], n)
    fam["borderline"] = rows(k0 * k0 / 2, k0, np.zeros(n), _near(rng, n, 0.2, 4))

    # κ_m² within 1e-8 (relative) of σ: R = sqrt(4κ0'² + (κ0² − σ)²) tiny.
    n = 1000
    sig = rng.uniform(0.1, 50, n)
    r = sig * 10 ** rng.uniform(-16, -8, n)
    ang = rng.uniform(0, 2 * np.pi, n)
    k0 = np.sqrt(sig + r * np.cos(ang)) * rng.choice([-1, 1], n)
    fam["near_circle"] = rows(sig, k0, r * np.sin(ang) / 2, _near(rng, n, 0.2, 3))

    n = 200
    k0 = rng.uniform(0.1, 4, n) * rng.choice([-1, 1], n)
    fam["circle"] = rows(k0 * k0, k0, np.zeros(n), _near(rng, n, 0.2, 4))

    n = 100
    fam["line"] = rows(rng.uniform(-20, 20, n), np.zeros(n), np.zeros(n), _near(rng, n, 0.1, 5))

    # Nearly straight: curvature data 1e-12 .. 1e-6 of the length scale.
    n = 1000
    tiny = 10 ** rng.uniform(-12, -6, n)
    fam["nearly_straight"] = rows(
        rng.choice([0.0, 1.0, -1.0, 10.0], n) * rng.uniform(0, 1, n),
        tiny * rng.normal(0, 1, n),
        tiny * rng.normal(0, 1, n),
        np.ones(n),
    )

    # Many periods: choose data of moderate curvature and a length of 5–30 periods
    # measured on a coarse ODE-free estimate (period of the linearised or
    # circular motion is not needed: just long in units of 1/κ).
    n = 500
    fam["long"] = rows(rng.uniform(-10, 10, n), rng.normal(0, 2, n), rng.normal(0, 3, n), rng.uniform(20, 60, n))

    # Scale: the same shapes at lengths 1e-4 .. 1e4 (σ ~ 1/L², κ ~ 1/L).
    n = 500
    lam = 10 ** rng.uniform(-4, 4, n)
    fam["scaled"] = rows(
        rng.uniform(-20, 20, n) / lam**2,
        rng.normal(0, 2, n) / lam,
        rng.normal(0, 3, n) / lam**2,
        lam * rng.uniform(0.2, 3, n),
    )
    return fam


def degenerate_segments(n: int, seed: int = 20261219) -> dict[str, np.ndarray]:
    """Rows (sigma, kappa0, dkappa0, length), ``n`` per degenerate limit of
    the closed form, with the small quantity log-uniform down to the
    subnormal range (1e-320): where it is squared it underflows.

    near_circle   κ0² = σ (as rounded), κ0' tiny: R ≈ 2|κ0'|, k² ≈ 0.
    near_line     σ = 0, κ0 and κ0' tiny (one of them may be 0).
    tense_line    σ ≠ 0, κ0 and κ0' tiny: the line as a saddle (σ > 0,
                  growth e^(L·sqrt(σ/2)) kept ≤ e^3) or a centre (σ < 0).
    borderline    σ = κ0²/2 exactly, κ0' tiny: k² ≈ 1.
    tiny_scale    whole shapes at scale 1e70..1e140 (σ, κ0' ~ 1e-280): the
                  data, not the shape, are tiny.
    """
    rng = np.random.default_rng(seed)
    sign = lambda: rng.choice([-1.0, 1.0], n)  # noqa: E731
    tiny = lambda lo=-320, hi=-150: sign() * 10 ** rng.uniform(lo, hi, n)  # noqa: E731
    fam: dict[str, np.ndarray] = {}

    def rows(sig, k0, dk0, length):
        return np.column_stack([sig, k0, dk0, length]).astype(float)

    sig = rng.uniform(0.1, 4, n)
    fam["near_circle"] = rows(sig, sign() * np.sqrt(sig), tiny(), rng.uniform(0.2, 1.5, n))
    k0, dk0 = tiny(), tiny()
    k0[: n // 4], dk0[n // 4 : n // 2] = 0.0, 0.0
    fam["near_line"] = rows(np.zeros(n), k0, dk0, rng.uniform(0.1, 10, n))
    sig = rng.uniform(0.1, 4, n) * sign()
    fam["tense_line"] = rows(sig, tiny(), tiny(), rng.uniform(0.1, 1, n) * np.minimum(3, 3 / np.sqrt(np.abs(sig) / 2)))
    k0 = rng.uniform(0.3, 2, n) * sign()
    fam["borderline"] = rows(k0 * k0 / 2, k0, tiny(), rng.uniform(0.2, 1, n) * np.minimum(3, 3 / np.abs(k0)))
    lam = 10 ** rng.uniform(70, 140, n)
    fam["tiny_scale"] = rows(
        rng.uniform(-4, 4, n) / lam**2,
        rng.normal(0, 1, n) / lam,
        rng.normal(0, 1.5, n) / lam**2,
        lam * rng.uniform(0.2, 1.5, n),
    )
    return fam


def frequency(rows: np.ndarray) -> np.ndarray:
    """A bound on how fast the normalised solution turns and oscillates:
    max(|κ0|L, sqrt(|σ|)L, sqrt(|κ0'|)L, 1) (κ_m ≤ |κ0| + sqrt(2|κ0'|) + sqrt(2|σ|))."""
    sig, k0, dk0, length = rows.T
    return np.maximum.reduce(
        [np.abs(k0) * length, np.sqrt(np.abs(sig)) * length, np.sqrt(np.abs(dk0)) * length, np.ones(len(rows))]
    )


def _rk8(rows, steps, fractions):
    """Fixed-step 8th-order Runge–Kutta (the DOP853 tableau) in extended
    precision (numpy longdouble, 64-bit mantissa) on s ∈ [0, L] per row.
    The data enter unrounded: near the borderline the solution amplifies a
    relative change of the initial data by up to e^(L·sqrt(σ/2))."""
    a = d853.A[: d853.N_STAGES, : d853.N_STAGES].astype(np.longdouble)
    b = d853.B.astype(np.longdouble)
    sig, k0, dk0, length = (col.astype(np.longdouble) for col in rows.T)
    n = len(rows)
    y = np.zeros((6, n), dtype=np.longdouble)
    y[3], y[4] = k0, dk0
    h = length / steps

    def rhs(z):
        th, k, dk = z[2], z[3], z[4]
        return np.stack([np.cos(th), np.sin(th), k, dk, -(k**3) / 2 + sig * k / 2, k * k])

    marks = {int(round(f * steps)): i for i, f in enumerate(fractions)}
    out = np.empty((len(fractions), 6, n), dtype=np.longdouble)
    ks = np.empty((d853.N_STAGES, 6, n), dtype=np.longdouble)
    for step in range(1, steps + 1):
        for i in range(d853.N_STAGES):
            ks[i] = rhs(y + h * np.tensordot(a[i, :i], ks[:i], axes=1) if i else y)
        y = y + h * np.tensordot(b, ks, axes=1)
        if step in marks:
            out[marks[step]] = y
    return out


def integrate(rows: np.ndarray, fractions=(0.25, 0.5, 0.75, 1.0), refine: int = 1) -> np.ndarray:
    """Reference states at s = f·L for each row, shape (len(rows), len(fractions), 6)
    with columns x, y, θ, κ, κ', E.

    The step is h ≤ L/(40·ω·refine), ω from :func:`frequency`; the
    reference's own error is checked against refine=2.
    """
    steps = 4 * int(np.ceil(10 * refine * frequency(rows).max()))
    return _rk8(rows, steps, fractions).astype(float).transpose(2, 0, 1).copy()


def end_errors_by_ode(sol, start, end):
    """|x(L) − end|/chord and the tangent error of a solver's solution (its
    σ, κ0, κ0', L placed at ``start``), by the RK8 reference."""
    c = sol.curve
    ref = integrate(np.array([[c.sigma, c.kappa0, c.dkappa0, c.length]]), fractions=(1.0,))[0, 0]
    x0, y0, t0 = start
    ct, st = math.cos(t0), math.sin(t0)
    x = x0 + ref[0] * ct - ref[1] * st
    y = y0 + ref[0] * st + ref[1] * ct
    chord = math.hypot(end[0] - x0, end[1] - y0)
    dth = (t0 + ref[2] - end[2] + math.pi) % (2 * math.pi) - math.pi
    return math.hypot(x - end[0], y - end[1]) / chord, abs(dth)
