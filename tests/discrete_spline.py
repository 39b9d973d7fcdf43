"""An independent discretised spline, for the campaign of
tests/test_spline_campaign.py. Nothing here calls truespline.

Each segment, from knot P to knot Q (chord d, direction φc), is a polyline of
M equal links of length h = 1/w, with link angles ψ1 … ψM measured from the
chord. The knot angles α, β (also from the chord) enter through half-link
turns, so the discrete bending energy is

    Q(ψ) = 2(ψ1 − α)² + Σ (ψj+1 − ψj)² + 2(β − ψM)²,   ∫κ² ≈ w·Q,

and the segment closes on its chord: Σ sin ψj = 0, Σ cos ψj = d·w. A knot's
two half-link turns add up to the turn between the links either side of it
over their mean length, so the knot angle is a free variable of the whole
curve (at an open end it settles on the end link: a natural end).

`Segments.solve` finds, for all segments at once, a stationary point of
w·Q + σ·M/w (tension σ; σ = 0 the free length) or of w·Q at a given length
M/w, by Newton's method on the KKT equations; the Hessian is tridiagonal in
ψ with a border of three columns, solved by one banded solve and a 3×3
Schur complement per segment. `Segments.minimum` checks that the point is a
constrained minimum (inertia of the KKT matrix, by Sylvester's law). The
knot angles (and the tension of the scale-invariant energy, or the
segment lengths at a total length) are then minimised by L-BFGS-B
(`minimise`, from the starts of `Problem.starts` or a curve's own); the
campaign extrapolates the energy to M → ∞ from M, 2M, 4M links.

The scale-invariant energy L·∫κ² is minimised as min over σ of
F(σ)²/(4σ), F(σ) = min (∫κ² + σL): for every curve J + σL ≥ 2√(σLJ), with
equality at σ = J/L, so the two minima coincide.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import solve_banded
from scipy.optimize import minimize

TWO_PI = 2 * math.pi
# Newton iterations per inner solve, and halvings per line search.
MAX_NEWTON = 40
MAX_HALVINGS = 40
# Converged at a scaled residual of TOL per link; a line search that stalls
# below STALL per link has met the rounding floor.
TOL = 1e-13
STALL = 1e-10
# The outer energy where an inner problem has no solution (finite: L-BFGS-B's
# line search interpolates it and steps back).
PENALTY = 1e12
# The outer variables in units of X_SCALE radians: L-BFGS-B's first step has
# unit norm, 0.1 rad of knot angle.
X_SCALE = 0.1
# A minimum of the outer energy: L-BFGS-B converged with every derivative
# below this (the energies are of order 1–100).
GRAD_TOL = 1e-7
# A descent that meets this many points without a polyline is pressing on
# the edge of where one exists (a free-length segment about to grow
# without bound): its start has no minimum.
MAX_MISSES = 6


class InnerFailure(Exception):
    """An inner problem did not converge from its start."""


@dataclass
class Segments:
    """All segments' polylines, their lengths and multipliers."""

    d: np.ndarray  # (S,) chord lengths
    m: int  # links per segment
    fixed_w: bool  # the length of each segment is given (w fixed)
    psi: np.ndarray = field(init=False)
    w: np.ndarray = field(init=False)
    lam: np.ndarray = field(init=False)  # (S, 2): the multipliers of Σ sin ψ and Σ cos ψ − d·w
    a: np.ndarray = field(init=False)
    b: np.ndarray = field(init=False)

    def start(self, a, b, sigma=0.0, w=None):
        """Solve from a known solution by continuation in the knot angles.
        Free length (w None): the straight polyline (α = β = 0, w = M/d,
        λc = σd/M). Given length: the arc of uniform turn, ψ from ψ0 to −ψ0
        with Σ cos ψ = d·w (ψ0 by bisection), λ = 0."""
        s, m = len(self.d), self.m
        a, b = np.array(a, float), np.array(b, float)
        t = (np.arange(m) + 0.5) / m
        self.lam = np.zeros((s, 2))
        if w is None:
            a0 = b0 = np.zeros(s)
            self.w = m / self.d
            self.lam[:, 1] = sigma * self.d / m
        else:
            self.w = np.array(w, float)
            lo, hi = np.zeros(s), np.full(s, math.pi)
            for _ in range(60):
                mid = (lo + hi) / 2
                short = np.cos(mid[:, None] * (1 - 2 * t)).sum(axis=1) < self.d * self.w
                lo, hi = np.where(short, lo, mid), np.where(short, mid, hi)
            a0 = lo * np.where(a >= b, 1.0, -1.0)
            b0 = -a0
        self.a, self.b = a0, b0
        self.psi = a0[:, None] + (b0 - a0)[:, None] * t
        tau, step = 0.0, 0.25
        while tau < 1.0:
            nxt = min(1.0, tau + step)
            saved = (self.psi, self.w, self.lam, self.a, self.b)
            try:
                self.shift(a0 + nxt * (a - a0), b0 + nxt * (b - b0))
                self.solve(sigma)
                tau, step = nxt, min(2 * step, 0.5)
            except InnerFailure:
                self.psi, self.w, self.lam, self.a, self.b = saved
                step /= 2
                if step < 1e-3:
                    raise

    def start_from(self, a, b, psi, w, lam=None):
        """Start from given polylines (ψ per link, w) and multipliers (0 if
        not given), then solve."""
        self.a, self.b = np.array(a, float), np.array(b, float)
        self.psi, self.w = np.array(psi, float), np.array(w, float)
        self.lam = np.zeros((len(self.d), 2)) if lam is None else np.array(lam, float)

    def shift(self, a, b):
        """Warm start for new knot angles: the angles blended linearly."""
        t = (np.arange(self.m) + 0.5) / self.m
        da, db = np.asarray(a) - self.a, np.asarray(b) - self.b
        self.psi = self.psi + da[:, None] * (1 - t) + db[:, None] * t
        self.a, self.b = np.array(a, float), np.array(b, float)

    # Q and its derivatives.
    def _q(self, psi):
        dp = np.diff(psi, axis=1)
        return 2 * (psi[:, 0] - self.a) ** 2 + np.sum(dp * dp, axis=1) + 2 * (self.b - psi[:, -1]) ** 2

    def _grad_q(self, psi):
        g = np.zeros_like(psi)
        dp = np.diff(psi, axis=1)
        g[:, :-1] -= 2 * dp
        g[:, 1:] += 2 * dp
        g[:, 0] += 4 * (psi[:, 0] - self.a)
        g[:, -1] += 4 * (psi[:, -1] - self.b)
        return g

    def _residuals(self, psi, w, lam, sigma):
        gq = self._grad_q(psi)
        r_psi = w[:, None] * gq - lam[:, :1] * np.cos(psi) + lam[:, 1:] * np.sin(psi)
        r_w = self._q(psi) - sigma * self.m / w**2 + lam[:, 1] * self.d
        c_s = np.sin(psi).sum(axis=1)
        c_c = np.cos(psi).sum(axis=1) - self.d * w
        return r_psi, r_w, c_s, c_c

    def _merit(self, psi, w, lam, sigma, scale):
        """The residual's squared norm, each part divided by its size at the
        iterate (`scale` = its w: r_psi ~ w·Δψ). The scale stays fixed along a
        line search, so that the Newton step is a descent direction."""
        r_psi, r_w, c_s, c_c = self._residuals(psi, w, lam, sigma)
        m = np.sum((r_psi / scale[:, None]) ** 2, axis=1) + c_s**2 + c_c**2
        if not self.fixed_w:
            m = m + (r_w / (self.d * scale)) ** 2
        return m

    def _tridiagonal(self, psi, w, lam):
        """The band of ∂²ℒ/∂ψ² = w∇²Q + diag(λs sin ψ + λc cos ψ), stacked."""
        s, m = psi.shape
        diag = np.full((s, m), 4.0)
        diag[:, 0] = diag[:, -1] = 6.0
        diag = w[:, None] * diag + lam[:, :1] * np.sin(psi) + lam[:, 1:] * np.cos(psi)
        off = np.repeat(-2 * w[:, None], m, axis=1)
        off[:, -1] = 0.0  # no coupling between segments
        ab = np.zeros((3, s * m))
        ab[0, 1:] = off.ravel()[:-1]
        ab[1] = diag.ravel()
        ab[2, :-1] = off.ravel()[:-1]
        return ab, diag, off

    def _step(self, psi, w, lam, sigma):
        s, m = psi.shape
        r_psi, r_w, c_s, c_c = self._residuals(psi, w, lam, sigma)
        g, ca, sb = self._grad_q(psi), np.cos(psi), np.sin(psi)
        ab, _, _ = self._tridiagonal(psi, w, lam)
        rhs = np.stack([-r_psi, g, ca, sb], axis=-1).reshape(s * m, 4)
        x = solve_banded((1, 1), ab, rhs).reshape(s, m, 4)
        x0, xg, xa, xb = x[..., 0], x[..., 1], x[..., 2], x[..., 3]

        def dot(u, v):
            return np.sum(u * v, axis=1)

        if self.fixed_w:
            k = np.empty((s, 2, 2))
            k[:, 0, 0], k[:, 0, 1] = -dot(ca, xa), dot(ca, xb)
            k[:, 1, 0], k[:, 1, 1] = dot(sb, xa), -dot(sb, xb)
            rhs2 = np.stack([c_s + dot(ca, x0), c_c - dot(sb, x0)], axis=1)
            z = np.linalg.solve(k, rhs2[..., None])[..., 0]
            dw = np.zeros(s)
            dls, dlc = z[:, 0], z[:, 1]
        else:
            h = 2 * sigma * m / w**3
            k = np.empty((s, 3, 3))
            k[:, 0] = np.stack([h - dot(g, xg), dot(g, xa), self.d - dot(g, xb)], axis=1)
            k[:, 1] = np.stack([dot(ca, xg), -dot(ca, xa), dot(ca, xb)], axis=1)
            k[:, 2] = np.stack([self.d - dot(sb, xg), dot(sb, xa), -dot(sb, xb)], axis=1)
            rhs3 = np.stack([-r_w - dot(g, x0), c_s + dot(ca, x0), c_c - dot(sb, x0)], axis=1)
            z = np.linalg.solve(k, rhs3[..., None])[..., 0]
            dw, dls, dlc = z[:, 0], z[:, 1], z[:, 2]
        dpsi = x0 - xg * dw[:, None] + xa * dls[:, None] - xb * dlc[:, None]
        return dpsi, dw, np.stack([dls, dlc], axis=1)

    def solve(self, sigma=0.0):
        """Newton on the KKT equations from the current state, damped per
        segment so that the merit (the scaled residual) falls. A segment
        is done below TOL per link; one below STALL whose step no longer
        lowers the merit has met the rounding floor and is done too."""
        done_at, floor_at = TOL**2 * self.m, STALL**2 * self.m
        merit = self._merit(self.psi, self.w, self.lam, sigma, self.w)
        done = merit < done_at
        for _ in range(MAX_NEWTON):
            if np.all(done):
                return
            try:
                dpsi, dw, dlam = self._step(self.psi, self.w, self.lam, sigma)
            except (np.linalg.LinAlgError, ValueError) as err:
                raise InnerFailure(str(err)) from err
            t = np.where(done, 0.0, 1.0)
            for _ in range(MAX_HALVINGS):
                w_new = self.w + t * dw
                ok = w_new > 0
                psi = self.psi + t[:, None] * dpsi
                lam = self.lam + t[:, None] * dlam
                new = np.where(ok, self._merit(psi, np.where(ok, w_new, 1.0), lam, sigma, self.w), np.inf)
                accept = ~done & (new < merit * (1 - 1e-4 * t))
                # Below the floor one halving is enough to know.
                settled = done | accept | ((merit < floor_at) & (t < 1))
                if np.all(settled):
                    break
                t = np.where(accept, t, t / 2)
            else:
                raise InnerFailure(f"line search stalled (merit {merit.max():.3g})")
            t = np.where(accept, t, 0.0)
            done = done | ~accept
            self.psi = self.psi + t[:, None] * dpsi
            self.w = self.w + t * dw
            self.lam = self.lam + t[:, None] * dlam
            merit = self._merit(self.psi, self.w, self.lam, sigma, self.w)
            done = done | (merit < done_at)
        if not np.all(done):
            raise InnerFailure(f"no convergence in {MAX_NEWTON} Newton steps (merit {merit.max():.3g})")

    def minimum(self, sigma=0.0):
        """Whether each segment's point is a constrained local minimum: the
        KKT matrix has exactly as many negative eigenvalues as constraints
        (2), counted as those of the tridiagonal block (its LDLᵀ pivots) plus
        those of its Schur complement."""
        s, m = self.psi.shape
        _, diag, off = self._tridiagonal(self.psi, self.w, self.lam)
        neg = np.zeros(s, int)
        p = diag[:, 0].copy()
        neg += p < 0
        for j in range(1, m):
            p = diag[:, j] - off[:, j - 1] ** 2 / p
            neg += p < 0
        g, ca, sb = self._grad_q(self.psi), np.cos(self.psi), np.sin(self.psi)
        ab, _, _ = self._tridiagonal(self.psi, self.w, self.lam)
        cols = [-ca, sb] if self.fixed_w else [g, -ca, sb]
        bmat = np.stack(cols, axis=-1)  # (S, M, k): the border
        x = solve_banded((1, 1), ab, bmat.reshape(s * m, -1)).reshape(s, m, -1)
        # S = C − BᵀT⁻¹B, C the border's own block: zero at a given length;
        # else, in (w, λs, λc), h = 2σM/w³ at (w, w) and d at (w, λc).
        schur = -np.einsum("smi,smj->sij", bmat, x)
        if not self.fixed_w:
            schur[:, 0, 0] += 2 * sigma * m / self.w**3
            schur[:, 0, 2] += self.d
            schur[:, 2, 0] += self.d
        neg += np.sum(np.linalg.eigvalsh(schur) < 0, axis=1)
        return neg == 2

    def energy(self):
        """Per segment: ∫κ² (w·Q), the length M/w."""
        return self.w * self._q(self.psi), self.m / self.w

    def knot_gradient(self):
        """∂(w·Q)/∂α and ∂(w·Q)/∂β at the solution (the constraints do not
        involve the knot angles, so these are the derivatives of the
        minimum)."""
        return -4 * self.w * (self.psi[:, 0] - self.a), 4 * self.w * (self.b - self.psi[:, -1])

    def length_gradient(self):
        """d(minimum of w·Q)/dℓ at a given segment length ℓ = M/w:
        ∂ℒ/∂w · dw/dℓ, ∂ℒ/∂w = Q + λc·d."""
        return (self._q(self.psi) + self.lam[:, 1] * self.d) * (-(self.w**2) / self.m)


class Problem:
    """The knots, and the energy: `model` one of "tension", "free",
    "scale_invariant", "length"."""

    def __init__(self, pts, closed, model, sigma=None, total_length=None):
        self.pts = np.asarray(pts, float)
        self.closed = closed
        self.model = model
        self.sigma = sigma
        self.total_length = total_length
        self.misses = 0
        n = len(self.pts)
        self.i0 = np.arange(n if closed else n - 1)
        self.i1 = (self.i0 + 1) % n
        c = self.pts[self.i1] - self.pts[self.i0]
        self.d = np.hypot(c[:, 0], c[:, 1])
        self.phi = np.arctan2(c[:, 1], c[:, 0])

    def _relative(self, theta):
        return theta[self.i0] - self.phi + self.wrap_a, theta[self.i1] - self.phi + self.wrap_b

    def _set_wraps(self, theta, rel=None):
        """Knot angles measured from each chord: `rel` = (α, β) per segment
        at `theta` (a curve's own, loops included), else in (−π, π]; then
        followed continuously (a turn of 2π would be a loop)."""
        ra, rb = theta[self.i0] - self.phi, theta[self.i1] - self.phi
        if rel is None:
            rel = (np.remainder(ra + math.pi, TWO_PI) - math.pi, np.remainder(rb + math.pi, TWO_PI) - math.pi)
        self.wrap_a = np.asarray(rel[0]) - ra
        self.wrap_b = np.asarray(rel[1]) - rb

    def _unpack(self, x):
        n = len(self.pts)
        return x[:n], x[n:]

    def lengths(self, u):
        """Segment lengths ℓ = d + (L − Σd)·softmax(u): each above its chord,
        summing to the total length."""
        p = np.exp(u - u.max())
        p /= p.sum()
        spare = self.total_length - self.d.sum()
        return self.d + spare * p, p, spare

    def objective(self, x, segs):
        """The energy of the variables x (knot angles, then log σ or the
        length weights) and its gradient."""
        theta, extra = self._unpack(x)
        a, b = self._relative(theta)
        segs.shift(a, b)
        if self.model == "length":
            ell, p, spare = self.lengths(extra)
            segs.w = segs.m / ell
            sigma = 0.0
        elif self.model == "scale_invariant":
            sigma = math.exp(extra[0])
        else:
            sigma = self.sigma if self.model == "tension" else 0.0
        saved = (segs.psi, segs.w, segs.lam, segs.a, segs.b)
        try:
            try:
                segs.solve(sigma)
            except InnerFailure:
                if self.model == "free":
                    raise  # a free-length segment may have no polyline at all
                # Under tension or a given length every segment has one.
                segs.start(a, b, sigma, segs.w if segs.fixed_w else None)
        except InnerFailure:
            # No polyline here: L-BFGS-B's line search steps back.
            segs.psi, segs.w, segs.lam, segs.a, segs.b = saved
            self.misses += 1
            if self.misses > MAX_MISSES:
                raise
            return PENALTY, np.zeros_like(x)
        bend, length = segs.energy()
        ga, gb = segs.knot_gradient()
        gtheta = np.zeros(len(self.pts))
        np.add.at(gtheta, self.i0, ga)
        np.add.at(gtheta, self.i1, gb)
        if self.model == "length":
            g = segs.length_gradient()
            gu = spare * p * (g - np.dot(g, p))
            return bend.sum(), np.r_[gtheta, gu]
        f = bend.sum() + sigma * length.sum()
        if self.model == "scale_invariant":
            big_l = length.sum()
            return f * f / (4 * sigma), np.r_[gtheta * f / (2 * sigma), [f * big_l / 2 - f * f / (4 * sigma)]]
        return f, gtheta

    def value(self, segs):
        """The model's energy of the current curve: ∫κ² + σL, ∫κ², L·∫κ²."""
        bend, length = segs.energy()
        if self.model == "tension":
            return bend.sum() + self.sigma * length.sum()
        if self.model == "scale_invariant":
            return bend.sum() * length.sum()
        return bend.sum()

    def starts(self, rng, count=8):
        """Knot-angle starts: Catmull–Rom (the direction from the previous
        to the next knot), the chords' bisector, the circle through three
        knots, then random perturbations of those."""
        p, n = self.pts, len(self.pts)
        prev = np.roll(p, 1, axis=0)
        nxt = np.roll(p, -1, axis=0)
        if not self.closed:
            prev[0], nxt[-1] = 2 * p[0] - p[1], 2 * p[-1] - p[-2]
        cr = np.arctan2(*(nxt - prev)[:, ::-1].T)
        din = np.arctan2(*(p - prev)[:, ::-1].T)
        dout = np.arctan2(*(nxt - p)[:, ::-1].T)
        turn = np.remainder(dout - din + math.pi, TWO_PI) - math.pi
        bis = din + turn / 2
        # The circle through the knot and its neighbours: its tangent at the
        # knot is as far from the bisector as Catmull–Rom, on the other side.
        circle = cr + 2 * (np.remainder(bis - cr + math.pi, TWO_PI) - math.pi)
        rules = [cr, bis, circle]
        out = list(rules)
        while len(out) < count:
            out.append(rules[len(out) % 3] + rng.normal(0, 0.3, n))
        return out[:count]


def minimise(problem, theta0, m, extra0=None, rel=None, polylines=None):
    """L-BFGS-B from knot angles theta0 (relative to the chords `rel`, see
    `Problem._set_wraps`) with M = m links per segment, the first polylines
    `polylines` = (ψ, w) or (ψ, w, λ) if given (else by continuation from straight
    ones). Returns (energy, x, segments, is_min); the segments' `a`, `b`
    are the relative angles reached."""
    problem._set_wraps(theta0, rel)
    n = len(problem.pts)
    if problem.model == "scale_invariant":
        extra = np.array([extra0 if extra0 is not None else -2 * math.log(problem.d.mean())])
    elif problem.model == "length":
        extra = np.array(extra0) if extra0 is not None else np.zeros(len(problem.d))
    else:
        extra = np.zeros(0)
    segs = Segments(problem.d, m, fixed_w=problem.model == "length")
    a, b = problem._relative(theta0)
    if polylines is not None:
        segs.start_from(a, b, *polylines)
    elif problem.model == "length":
        segs.start(a, b, 0.0, m / problem.lengths(extra)[0])
    else:
        segs.start(a, b, math.exp(extra[0]) if problem.model == "scale_invariant" else (problem.sigma or 0.0))
    x0 = np.r_[theta0, extra]
    # Knot angles within 1.5 rad of the start: a minimum found must be
    # inside (a start that runs to the bound has none near it).
    bounds = [((t - 1.5) / X_SCALE, (t + 1.5) / X_SCALE) for t in theta0] + [(None, None)] * len(extra)

    # An energy below 1 in units of its value at the start: L-BFGS-B's
    # ftol is relative only above 1, and nearly collinear knots have
    # energies of 1e-4 (campaign case 214 stopped with |g| = 1.4e-7 there).
    # Above 1 the energy is left as it is (rescaled, case 13's refinement
    # at 1600 links stopped at |g| = 2e-6).
    unit = abs(problem.objective(x0, segs)[0])
    unit = unit if 0 < unit < 1 else 1.0

    def scaled(y):
        f, g = problem.objective(y * X_SCALE, segs)
        return f / unit, g * (X_SCALE / unit)

    problem.misses = 0
    res = minimize(
        scaled,
        x0 / X_SCALE,
        jac=True,
        method="L-BFGS-B",
        bounds=bounds,
        options={"ftol": 1e-16, "gtol": 1e-12, "maxiter": 3000, "maxfun": 1500, "maxls": 50},
    )
    x = res.x * X_SCALE
    f, g = problem.objective(x, segs)
    theta = x[:n]
    interior = np.all(np.abs(theta - theta0) < 1.5 - 1e-6)
    sigma = math.exp(x[n]) if problem.model == "scale_invariant" else (problem.sigma or 0.0)
    is_min = bool(f < PENALTY and interior and np.max(np.abs(g)) < GRAD_TOL * max(1.0, abs(f)))
    is_min = is_min and bool(np.all(segs.minimum(0.0 if problem.model == "length" else sigma)))
    return problem.value(segs), x, segs, is_min
