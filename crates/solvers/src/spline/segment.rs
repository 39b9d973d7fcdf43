//! One segment's linearisation: its end state as a function of its start
//! angle `θs`, its unknowns `u = (κ0, κ0', L)` and σ, with its own three
//! end conditions solved for `δu` in terms of the two knot angles.

use truespline_core::{wrap_angle, CurveState, Elastica, Pose};

/// Most iterations of the 3×3 Newton that polishes a first guess.
const POLISH_NEWTON: usize = 40;
/// Halvings of a polishing step.
const POLISH_BACKTRACK: usize = 30;
/// The polish has converged at this end error (unit mean chord).
const POLISH_TOL: f64 = 1e-13;
/// Where no step lowers the end error any more, it is accepted below this:
/// the rounding floor of the closed form's end on segments of a few mean
/// chords with turns of several radians (seen at 1.04e-13), far below the
/// spline's [`SPLINE_TOL`](super::SPLINE_TOL) after the global Newton.
const POLISH_FLOOR: f64 = 1e-11;

/// Forward-difference step for `v`: `sqrt(ε)` relative (the closed form is
/// accurate to a few ulp, so the derivative is good to ~1e-8, which keeps
/// Newton's convergence fast: each step multiplies the error by ~1e-8).
pub(super) fn step(v: f64) -> f64 {
    1.5e-8 * (1.0 + v.abs())
}

/// The shift direction is used where `|v| ≥ SHIFT_MIN (1 + |κ0| + |κ0'|)`:
/// its derivative is exact but is divided by `|v|`, so its rounding
/// (~1e-16 of the curve's size) grows to at most ~1e-11 there.
const SHIFT_MIN: f64 = 1e-5;

/// How the state at arc length `s` is differentiated in `(κ0, κ0')` (σ,
/// `L` and the start pose fixed).
///
/// The curvature equation `κ'' = σκ/2 − κ³/2` (BW eq. 3) is autonomous, so
/// starting the curve ε further along itself, from the same start pose, is
/// the variation `(δκ0, δκ0') = ε v`, `v = (κ0', κ0'')`, and its effect
/// follows from the curve itself: `c_ε(s) = P0 + R(−(θ(ε) − θ0))(c(s + ε) −
/// c(ε))`, so at ε = 0
/// `δx = cos θ(s) − cos θ0 + κ0 (y(s) − y0)`,
/// `δy = sin θ(s) − sin θ0 − κ0 (x(s) − x0)`,
/// `δθ = κ(s) − κ0`, `δκ = κ'(s)`, `δE = κ(s)² − κ0²` (`E = ∫₀ˢ κ²`).
/// That derivative is exact; one forward difference along the unit `w ⊥ v`
/// gives the other direction, so a linearisation costs two evaluations
/// instead of three. Where `v` is too short (near the line and the circle)
/// both coordinate directions are differenced.
#[derive(Debug, Clone, Copy)]
pub(super) struct Variation {
    start: Pose,
    /// `(sin θ0, cos θ0)`.
    start_dir: (f64, f64),
    kappa0: f64,
    /// `Some((v, w, h))`: the shift direction, the unit `w ⊥ v` and the
    /// step along `w`; `None`: the coordinate directions.
    shift: Option<([f64; 2], [f64; 2], f64)>,
    /// The steps of the perturbed curves in `(κ0, κ0')` (the second unused
    /// with a shift).
    steps: [[f64; 2]; 2],
}

impl Variation {
    /// The variation of the curve from `start` with σ, `κ0`, `κ0'`.
    pub(super) fn new(start: Pose, sigma: f64, kappa0: f64, dkappa0: f64) -> Variation {
        let v = [dkappa0, 0.5 * kappa0 * (sigma - kappa0 * kappa0)];
        let norm = v[0].hypot(v[1]);
        let size = 1.0 + kappa0.abs() + dkappa0.abs();
        let (shift, steps) = if norm >= SHIFT_MIN * size && norm.is_finite() {
            let w = [-v[1] / norm, v[0] / norm];
            let h = 1.5e-8 * size;
            (Some((v, w, h)), [[h * w[0], h * w[1]], [0.0; 2]])
        } else {
            (None, [[step(kappa0), 0.0], [0.0, step(dkappa0)]])
        };
        Variation { start, start_dir: start.theta.sin_cos(), kappa0, shift, steps }
    }

    /// The `(δκ0, δκ0')` of the curves to evaluate besides the base curve
    /// (one with a shift, two without).
    pub(super) fn perturbed(&self) -> &[[f64; 2]] {
        if self.shift.is_some() {
            &self.steps[..1]
        } else {
            &self.steps
        }
    }

    /// `∂f/∂κ0` and `∂f/∂κ0'` of `f = (x, y, θ, κ, E)` at one arc length,
    /// from the base curve's state `base` there and the perturbed curves'
    /// states `fd` there (in the order of [`perturbed`](Self::perturbed)).
    pub(super) fn columns(&self, base: &CurveState, fd: &[CurveState]) -> [[f64; 5]; 2] {
        let f0 = vals(base);
        let diff = |e: &CurveState, h: f64| {
            let f = vals(e);
            [0, 1, 2, 3, 4].map(|i| (f[i] - f0[i]) / h)
        };
        match self.shift {
            None => [diff(&fd[0], self.steps[0][0]), diff(&fd[1], self.steps[1][1])],
            Some((v, w, h)) => {
                let (sin0, cos0) = self.start_dir;
                let k0 = self.kappa0;
                let dv = [
                    base.theta.cos() - cos0 + k0 * (base.y - self.start.y),
                    base.theta.sin() - sin0 - k0 * (base.x - self.start.x),
                    base.kappa - k0,
                    base.dkappa,
                    base.kappa * base.kappa - k0 * k0,
                ];
                let dw = diff(&fd[0], h);
                // In the basis (v, w): e = (e·v/|v|²) v + (e·w) w.
                let n2 = v[0] * v[0] + v[1] * v[1];
                let along = |e: [f64; 2]| {
                    let (a, b) = ((e[0] * v[0] + e[1] * v[1]) / n2, e[0] * w[0] + e[1] * w[1]);
                    [0, 1, 2, 3, 4].map(|i| a * dv[i] + b * dw[i])
                };
                [along([1.0, 0.0]), along([0.0, 1.0])]
            }
        }
    }
}

/// The derivatives of `(x, y, θ, κ, E)` at the end in `κ0`, `κ0'` and σ
/// (zero where σ is given).
pub(super) type Columns = [[f64; 5]; 3];

/// `cols` with their `(x, y)` parts rotated by `angle`: the columns of the
/// same shape with its start angle moved by `angle`.
pub(super) fn rotated(cols: &Columns, angle: f64) -> Columns {
    let (sin, cos) = angle.sin_cos();
    cols.map(|c| [c[0] * cos - c[1] * sin, c[0] * sin + c[1] * cos, c[2], c[3], c[4]])
}

/// The columns at `u` (end state `base`): `κ0`, `κ0'` by [`Variation`],
/// σ (where `with_sigma`) by a forward difference. `None` where an
/// evaluation fails.
pub(super) fn columns(start: Pose, sigma: f64, u: [f64; 3], base: &CurveState, with_sigma: bool) -> Option<Columns> {
    let var = Variation::new(start, sigma, u[0], u[1]);
    let mut fd = [CurveState::default(); 2];
    for (e, d) in fd.iter_mut().zip(var.perturbed()) {
        *e = end_of(start, sigma, [u[0] + d[0], u[1] + d[1], u[2]])?;
    }
    let [d0, d1] = var.columns(base, &fd[..var.perturbed().len()]);
    let ds = if with_sigma { sigma_column(start, sigma, u, base)? } else { [0.0; 5] };
    Some([d0, d1, ds])
}

/// `∂(x, y, θ, κ, E)/∂σ` at the end by a forward difference.
pub(super) fn sigma_column(start: Pose, sigma: f64, u: [f64; 3], base: &CurveState) -> Option<[f64; 5]> {
    let (f0, f) = (vals(base), vals(&Elastica::new(start, sigma + step(sigma), u[0], u[1], u[2]).ok()?.end()));
    Some([0, 1, 2, 3, 4].map(|i| (f[i] - f0[i]) / step(sigma)))
}

/// An affine function of the step in the start and end knot angles and σ:
/// `c + s·δθs + e·δθe + sig·δσ`.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Lin {
    pub c: f64,
    pub s: f64,
    pub e: f64,
    pub sig: f64,
}

/// `δu = a + p δθs + q δθe + w δσ`, and the end curvature, start
/// curvature, length and bending energy after that step, as [`Lin`]s.
#[derive(Debug, Clone, Copy)]
pub(super) struct SegLin {
    a: [f64; 3],
    p: [f64; 3],
    q: [f64; 3],
    w: [f64; 3],
    pub kend: Lin,
    pub kstart: Lin,
    pub len: Lin,
    pub energy: Lin,
    /// Length and bending energy now.
    pub base_len: f64,
    pub base_energy: f64,
}

fn solve3(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    // Singular relative to Hadamard's bound |det| ≤ Π‖column‖ (scale-free:
    // the columns of a short segment are of orders L², L³ and 1).
    let norm = |j: usize| (m[0][j].powi(2) + m[1][j].powi(2) + m[2][j].powi(2)).sqrt();
    if !(det.abs() > 1e-300 && det.abs() > 1e-13 * norm(0) * norm(1) * norm(2)) {
        return None;
    }
    // The adjugate: inv[i][j] is the cofactor of m[j][i] over det.
    Some([0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let (r1, r2) = ((j + 1) % 3, (j + 2) % 3);
            let (c1, c2) = ((i + 1) % 3, (i + 2) % 3);
            (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det
        })
    }))
}

fn mul(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The quantities differentiated: `(x, y, θ, κ, E)` at the end.
fn vals(e: &CurveState) -> [f64; 5] {
    [e.x, e.y, e.theta, e.kappa, e.energy]
}

fn end_of(start: Pose, sigma: f64, u: [f64; 3]) -> Option<CurveState> {
    let e = Elastica::new(start, sigma, u[0], u[1], u[2]).ok()?.end();
    vals(&e).iter().all(|v| v.is_finite()).then_some(e)
}

impl SegLin {
    /// The linearisation at `u` (end state `base`), aiming at `target`
    /// `(x, y, θ)`; σ's column where `with_sigma`. `None` where the 3×3
    /// block is singular (a fold of the segment's Hermite problem) or an
    /// evaluation fails.
    pub(super) fn new(
        start: Pose,
        target: [f64; 3],
        sigma: f64,
        u: [f64; 3],
        base: &CurveState,
        with_sigma: bool,
    ) -> Option<SegLin> {
        Self::from_columns(start, target, u, base, columns(start, sigma, u, base, with_sigma)?)
    }

    /// The linearisation from the end state of the segment (`base`) and
    /// its derivatives in `κ0`, `κ0'` and σ ([`columns`]).
    pub(super) fn from_columns(
        start: Pose,
        target: [f64; 3],
        u: [f64; 3],
        base: &CurveState,
        [d0, d1, ds]: Columns,
    ) -> Option<SegLin> {
        let dl = [base.theta.cos(), base.theta.sin(), base.kappa, base.dkappa, base.kappa * base.kappa];
        // ∂(x, y, θ)/∂θs: the rotation about the start point.
        let dt = [-(base.y - start.y), base.x - start.x, 1.0];
        let g = [base.x - target[0], base.y - target[1], base.theta - target[2]];
        let m = [[d0[0], d1[0], dl[0]], [d0[1], d1[1], dl[1]], [d0[2], d1[2], dl[2]]];
        let inv = solve3(m)?;
        let a = mul(&inv, g.map(|v| -v));
        let p = mul(&inv, dt.map(|v| -v));
        let q = mul(&inv, [0.0, 0.0, 1.0]);
        let w = mul(&inv, [-ds[0], -ds[1], -ds[2]]);
        let row = |c: f64, grad: [f64; 3], dsig: f64| Lin {
            c: c + dot(grad, a),
            s: dot(grad, p),
            e: dot(grad, q),
            sig: dot(grad, w) + dsig,
        };
        Some(SegLin {
            a,
            p,
            q,
            w,
            kend: row(base.kappa, [d0[3], d1[3], dl[3]], ds[3]),
            kstart: row(u[0], [1.0, 0.0, 0.0], 0.0),
            len: row(u[2], [0.0, 0.0, 1.0], 0.0),
            energy: row(base.energy, [d0[4], d1[4], dl[4]], ds[4]),
            base_len: u[2],
            base_energy: base.energy,
        })
    }

    /// `δu` for the given steps of the knot angles and σ.
    pub(super) fn step(&self, dts: f64, dte: f64, dsigma: f64) -> [f64; 3] {
        [0, 1, 2].map(|i| self.a[i] + self.p[i] * dts + self.q[i] * dte + self.w[i] * dsigma)
    }
}

/// `(κ0, κ0', L)` of the small-angle cubic from `start` to `target`: with
/// `α, β` the end angles relative to the chord `d`, `ψ(s) = α + κ0 s +
/// κ0' s²/2` and `∫ψ = 0` give `κ0 = −(4α + 2β)/d`, `κ0' = 6(α + β)/d²`,
/// and `L ≈ d(1 + (2α² − αβ + 2β²)/30)` (`d + ½∫ψ²`).
pub(super) fn chord_guess(start: Pose, target: [f64; 3]) -> [f64; 3] {
    let (dx, dy) = (target[0] - start.x, target[1] - start.y);
    let d = dx.hypot(dy);
    let phi = dy.atan2(dx);
    let alpha = wrap_angle(start.theta - phi);
    let beta = target[2] - (start.theta - alpha);
    [
        -(4.0 * alpha + 2.0 * beta) / d,
        6.0 * (alpha + beta) / (d * d),
        d * (1.0 + (2.0 * alpha * alpha - alpha * beta + 2.0 * beta * beta) / 30.0),
    ]
}

/// The segment's own end conditions solved from `u` by damped Newton:
/// `Some(u)` meeting `target` to [`POLISH_TOL`], else `None`.
pub(super) fn polish(start: Pose, target: [f64; 3], sigma: f64, mut u: [f64; 3]) -> Option<[f64; 3]> {
    let err = |e: &CurveState| {
        let g = [e.x - target[0], e.y - target[1], e.theta - target[2]];
        dot(g, g)
    };
    let mut e = end_of(start, sigma, u)?;
    let mut phi = err(&e);
    for _ in 0..POLISH_NEWTON {
        if phi.sqrt() < POLISH_TOL {
            return Some(u);
        }
        let lin = SegLin::new(start, target, sigma, u, &e, false)?;
        let du = lin.step(0.0, 0.0, 0.0);
        let mut alpha: f64 = 1.0;
        if u[2] + du[2] < 0.25 * u[2] {
            alpha = 0.75 * u[2] / -du[2];
        }
        let mut moved = false;
        for _ in 0..POLISH_BACKTRACK {
            let t = [u[0] + alpha * du[0], u[1] + alpha * du[1], u[2] + alpha * du[2]];
            if let Some(et) = end_of(start, sigma, t) {
                let pt = err(&et);
                if pt < (1.0 - 1e-4 * alpha) * phi {
                    (u, e, phi, moved) = (t, et, pt, true);
                    break;
                }
            }
            alpha *= 0.5;
        }
        if !moved {
            break;
        }
    }
    (phi.sqrt() < POLISH_FLOOR).then_some(u)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `Variation::columns` against central differences of the closed form
    /// (step 1e-5: truncation ~1e-10, rounding ~1e-11) in every regime and
    /// where the shift direction is too short (line, circle). Tolerance
    /// 1e-6 relative: the one forward difference is good to ~1e-8.
    #[test]
    fn columns_match_central_differences() {
        let start = Pose::new(0.3, -0.2, 0.7);
        let cases = [
            (0.5, 0.8, -0.3, 1.2),  // inflectional, σ > 0
            (0.0, 1.1, 0.4, 2.0),   // free, σ = 0
            (0.2, 1.5, 0.1, 3.0),   // non-inflectional
            (-0.4, 0.3, 0.9, 1.5),  // σ < 0
            (1.0, 1.0, 0.0, 2.5),   // circle κ² = σ: v = 0
            (0.5, 0.0, 0.0, 1.0),   // line: v = 0
            (0.5, 1e-7, 2e-7, 1.0), // v below SHIFT_MIN
        ];
        for (sigma, k0, dk0, len) in cases {
            let var = Variation::new(start, sigma, k0, dk0);
            let at = |a: f64, b: f64| Elastica::new(start, sigma, a, b, len).unwrap().end();
            let base = at(k0, dk0);
            let fd: Vec<CurveState> = var.perturbed().iter().map(|d| at(k0 + d[0], dk0 + d[1])).collect();
            let cols = var.columns(&base, &fd);
            let h = 1e-5;
            let central = |e1: CurveState, e0: CurveState| {
                let (f1, f0) = (vals(&e1), vals(&e0));
                [0, 1, 2, 3, 4].map(|i| (f1[i] - f0[i]) / (2.0 * h))
            };
            let want = [central(at(k0 + h, dk0), at(k0 - h, dk0)), central(at(k0, dk0 + h), at(k0, dk0 - h))];
            for (c, w) in cols.iter().zip(&want) {
                for (a, b) in c.iter().zip(w) {
                    assert!((a - b).abs() <= 1e-6 * (1.0 + b.abs()), "σ {sigma} κ0 {k0} κ0' {dk0}: {a} vs {b}");
                }
            }
        }
    }
}
