//! The polygon engine under the discrete problems: Newton's method on the
//! KKT system of a cost over link directions `Ψ0 … ΨN` (ends fixed) with the
//! closure constraint `ΔY = Σ sin Ψi = 0` (and `ΔX = Σ cos Ψi` fixed for
//! [`Cost::FixedLength`]), the inertia of its bordered tridiagonal matrix
//! (O(N) per step), and the reduced Hessian's lowest eigenvalue and mode.
//!
//! Bruckstein & Netravali's trajectories ([`crate::discrete`]) are its
//! stationary points; the continuous solvers' stability verdicts
//! ([`crate::free`], [`crate::fixed_length`]) are its inertia counts on the
//! discretised second variation.

use nalgebra::{DMatrix, DVector};
use truespline_core::{Elastica, Error};

/// Newton iterations per start.
const NEWTON_STEPS: usize = 100;
/// Newton steps without a 1 % drop of the residual before a start is dropped.
const STALL_STEPS: usize = 8;
/// A stationary point: KKT residual (gradient relative to its terms, and
/// constraints) below this.
pub const TRAJECTORY_TOL: f64 = 1e-10;

/// The cost of a discrete trajectory (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub enum Cost {
    /// `Σ Δi²` (3.3).
    ScaleInvariant,
    /// `(Σ Δi²)(Σ cos Ψi)` = `Σ Δi²/l` at `ΔX = 1` (3.1, 3.2), `l` free:
    /// Horn's free length, discretised.
    Length,
    /// `Σ Δi²/l` with `l = L/(N + 1)` given, `ΔX = 1`, `ΔY = 0` (3.1, 3.2).
    FixedLength {
        /// The total length `L > 1` (the chord is 1).
        length: f64,
    },
    /// `Σ Wi Δi²` (4.2), one weight per turn `i = 1 … N`.
    Weighted(Vec<f64>),
    /// `Σ |Δi/K|^m` (4.6, 4.7).
    Barrier {
        /// The curvature scale K > 0.
        k: f64,
        /// The exponent m ≥ 2.
        m: f64,
    },
}

impl Cost {
    /// The API names of the cost families: the scale-invariant `Σ Δi²`
    /// (with its weighted and barrier variants), the length cost `Σ Δi²/l`
    /// (fixed total length, or free), and its free-length name.
    pub const NAMES: [&'static str; 3] = [Self::SCALE_INVARIANT, Self::LENGTH, Self::FREE_LENGTH];
    /// API name of the scale-invariant family (with its weighted and barrier variants).
    pub const SCALE_INVARIANT: &'static str = "scale_invariant";
    /// API name of [`Cost::FixedLength`] with a total length, and of
    /// [`Cost::Length`] without one (its earlier meaning, kept).
    pub const LENGTH: &'static str = "length";
    /// API name of [`Cost::Length`].
    pub const FREE_LENGTH: &'static str = "free_length";

    /// The cost called `name` (one of [`Cost::NAMES`]); `weights` (4.2) or
    /// `barrier = (K, m)` (4.7) select a variant of the scale-invariant
    /// cost, `total_length` the fixed-length problem of the length cost.
    ///
    /// # Errors
    /// [`Error::UnknownName`] for another name; [`Error::Argument`] for
    /// both variants at once, a variant of the length cost, or a total
    /// length for another cost.
    pub fn new(
        name: &str,
        weights: Option<Vec<f64>>,
        barrier: Option<(f64, f64)>,
        total_length: Option<f64>,
    ) -> Result<Cost, Error> {
        if let Some(length) = total_length {
            return match (name, &weights, &barrier) {
                (Self::LENGTH, None, None) => Ok(Cost::FixedLength { length }),
                _ => Err(Error::Argument {
                    name: "total_length",
                    why: "total_length applies to cost='length' without weights or barrier",
                }),
            };
        }
        Ok(match (name, weights, barrier) {
            (_, Some(_), Some(_)) => {
                return Err(Error::Argument { name: "weights", why: "give weights or barrier, not both" })
            }
            (Self::SCALE_INVARIANT, Some(w), None) => Cost::Weighted(w),
            (Self::SCALE_INVARIANT, None, Some((k, m))) => Cost::Barrier { k, m },
            (Self::SCALE_INVARIANT, None, None) => Cost::ScaleInvariant,
            (Self::LENGTH | Self::FREE_LENGTH, None, None) => Cost::Length,
            (Self::LENGTH | Self::FREE_LENGTH, _, _) => {
                return Err(Error::Argument {
                    name: "cost",
                    why: "weights and barrier apply to the scale-invariant cost, not cost='length'",
                })
            }
            (other, _, _) => return Err(Error::UnknownName { name: "cost", given: other.into(), known: &Cost::NAMES }),
        })
    }
}

/// One stationary trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Link directions `Ψ0 … ΨN`.
    pub psi: Vec<f64>,
    /// The Lagrange multiplier of `ΔY = 0` (unit links).
    pub lambda: f64,
    /// For [`Cost::FixedLength`]: the multipliers `(λx, λy)` of `ΔX = 1` and
    /// `ΔY = 0` in `C_D + λx(ΔX − 1) + λy ΔY` (links of length `l`); `None`
    /// for the other costs.
    pub multipliers: Option<[f64; 2]>,
    /// The cost (for [`Cost::Length`] at `ΔX = 1`).
    pub cost: f64,
    /// KKT residual: max of `|∂(cost + λΔY)/∂Ψi|` relative to `1 + max
    /// |φ'(Δi)|` (the size of its terms) and the constraints' (unit links).
    pub residual: f64,
    /// Whether it is a strict local minimum under `ΔY = 0` (reduced Hessian
    /// positive definite).
    pub stable: bool,
    /// `ΔX = Σ cos Ψi` with unit links, before scaling.
    pub delta_x: f64,
}

impl Trajectory {
    /// The polygon scaled to `ΔX = 1`: `N + 2` points from `(0, 0)` to `(1, 0)`.
    pub fn points(&self) -> Vec<[f64; 2]> {
        let l = 1.0 / self.delta_x;
        let mut p = [0.0, 0.0];
        let mut out = vec![p];
        for &a in &self.psi {
            p = [p[0] + l * a.cos(), p[1] + l * a.sin()];
            out.push(p);
        }
        out
    }
}

/// Cost of one turn `Δ` at index `i` (1-based): value, first and second derivative.
pub(crate) fn turn(cost: &Cost, i: usize, d: f64) -> (f64, f64, f64) {
    match cost {
        Cost::ScaleInvariant | Cost::Length | Cost::FixedLength { .. } => (d * d, 2.0 * d, 2.0),
        Cost::Weighted(w) => {
            let w = w[i - 1];
            (w * d * d, 2.0 * w * d, 2.0 * w)
        }
        Cost::Barrier { k, m } => {
            let a = (d / k).abs();
            (a.powf(*m), m * d.signum() * a.powf(m - 1.0) / k, m * (m - 1.0) * a.powf(m - 2.0) / (k * k))
        }
    }
}

/// Cost of the whole sequence (see [`Cost`]).
pub fn trajectory_cost(psi: &[f64], cost: &Cost) -> f64 {
    let s: f64 = (1..psi.len()).map(|i| turn(cost, i, psi[i] - psi[i - 1]).0).sum();
    match cost {
        Cost::Length => s * psi.iter().map(|a| a.cos()).sum::<f64>(),
        // Σ Δi²/l, l = L/(N + 1).
        Cost::FixedLength { length } => s * psi.len() as f64 / length,
        _ => s,
    }
}

/// Newton system at `(Ψ, λ, μ)`: residual `F` (n + 1 entries, n + 2 for
/// [`Cost::FixedLength`]) and, if wanted, the step in `(Ψ, λ, μ)` and the
/// count of negative eigenvalues of the KKT matrix less the extra
/// constraints (one negative for a minimum, as with `ΔY = 0` alone).
struct Kkt {
    residual: Vec<f64>,
    /// `1 + max |φ'(Δi)|`: the size of the gradient's terms, to which its
    /// residual is compared (a barrier's terms reach 1e9 where its turns
    /// are many times K, and rounding with them).
    scale: f64,
    /// `ΔX = Σ cos Ψi` (unit links): the result is scaled by `1/ΔX`, and
    /// so is the error of `ΔY = 0`.
    delta_x: f64,
    step: Option<(Vec<f64>, [f64; 2])>,
    negative: Option<usize>,
}

/// LDLᵀ solve of a symmetric tridiagonal system (`diag`, `off`); returns the
/// solutions for each right-hand side and the number of negative pivots, or
/// `None` on a (near) zero pivot. Written here: O(n), no library offers the
/// inertia with it.
pub(crate) fn tridiag(diag: &[f64], off: &[f64], rhs: &[Vec<f64>]) -> Option<(Vec<Vec<f64>>, usize)> {
    let n = diag.len();
    let mut d = vec![0.0; n];
    let mut l = vec![0.0; n];
    let scale = diag.iter().fold(0.0f64, |a, x| a.max(x.abs())).max(off.iter().fold(0.0f64, |a, x| a.max(x.abs())));
    let mut neg = 0;
    for i in 0..n {
        d[i] = diag[i] - if i > 0 { l[i] * off[i - 1] } else { 0.0 };
        if !(d[i].abs() > 1e-14 * scale) {
            return None;
        }
        neg += usize::from(d[i] < 0.0);
        if i + 1 < n {
            l[i + 1] = off[i] / d[i];
        }
    }
    let sols = rhs
        .iter()
        .map(|b| {
            let mut y = b.clone();
            for i in 1..n {
                y[i] -= l[i] * y[i - 1];
            }
            for i in 0..n {
                y[i] /= d[i];
            }
            for i in (0..n.saturating_sub(1)).rev() {
                y[i] -= l[i + 1] * y[i + 1];
            }
            y
        })
        .collect();
    Some((sols, neg))
}

/// The Newton system; with `solve = false` only its residual (line search).
fn kkt(psi: &[f64], mult: [f64; 2], cost: &Cost, shift: f64, solve: bool) -> Kkt {
    kkt_with(psi, mult, cost, shift, solve, None)
}

/// [`kkt`], solving for the right side `(v, 0)` instead of the residual when
/// `rhs` is `Some(v)`: the step is then `x` with `(H + shift)x + Bw = v`,
/// `Bᵀx = 0` (an inverse-iteration step on the constraints' tangent space).
fn kkt_with(psi: &[f64], mult: [f64; 2], cost: &Cost, shift: f64, solve: bool, rhs: Option<&[f64]>) -> Kkt {
    let [lambda, mu] = mult;
    let nn = psi.len() - 1; // N
    let n = nn - 1; // unknowns Ψ1 … ΨN−1
    let turns: Vec<(f64, f64, f64)> = (1..=nn).map(|i| turn(cost, i, psi[i] - psi[i - 1])).collect();
    // (sin Ψi, cos Ψi), computed once.
    let sc: Vec<(f64, f64)> = psi.iter().map(|a| a.sin_cos()).collect();
    let g: f64 = sc.iter().map(|v| v.0).sum();
    // Gradient and tridiagonal Hessian of Σφ_i over the unknowns.
    let mut grad: Vec<f64> = (1..nn).map(|j| turns[j - 1].1 - turns[j].1).collect();
    let mut diag: Vec<f64> = (1..nn).map(|j| turns[j - 1].2 + turns[j].2).collect();
    let mut off: Vec<f64> = (1..nn.saturating_sub(1)).map(|j| -turns[j].2).collect();
    // Border columns B and block E of the augmented system [T B; Bᵀ E].
    let a: Vec<f64> = (1..nn).map(|j| sc[j].1).collect();
    let mut border = vec![a.clone()];
    let mut e = DMatrix::<f64>::zeros(1, 1);
    let mut aux_negative = 0;
    if let Cost::Length = cost {
        // cost = S·C: ∇ = C∇S + S∇C, ∇² = C∇²S + S∇²C + ∇S∇Cᵀ + ∇C∇Sᵀ; the
        // rank-2 part goes to the border with z = M Uᵀ dy, M = [[0,1],[1,0]].
        let s: f64 = turns.iter().map(|t| t.0).sum();
        let c: f64 = sc.iter().map(|v| v.1).sum();
        let gs = grad.clone();
        let gc: Vec<f64> = (1..nn).map(|j| -sc[j].0).collect();
        for j in 0..n {
            grad[j] = c * gs[j] + s * gc[j];
            diag[j] = c * diag[j] - s * sc[j + 1].1;
        }
        for o in off.iter_mut() {
            *o *= c;
        }
        border.push(gs);
        border.push(gc);
        e = DMatrix::from_row_slice(3, 3, &[0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, -1.0, 0.0]);
        aux_negative = 1;
    }
    // The second constraint Σ cos Ψi = (N + 1)/L, multiplier μ.
    let mut ends_x = None;
    if let Cost::FixedLength { length } = cost {
        let gc: Vec<f64> = (1..nn).map(|j| -sc[j].0).collect();
        for j in 0..n {
            grad[j] += mu * gc[j];
            diag[j] -= mu * sc[j + 1].1;
        }
        border.push(gc);
        e = DMatrix::zeros(2, 2);
        aux_negative = 1;
        ends_x = Some(sc.iter().map(|v| v.1).sum::<f64>() - psi.len() as f64 / length);
    }
    for j in 0..n {
        grad[j] += lambda * a[j];
        diag[j] += -lambda * sc[j + 1].0 + shift;
    }
    let mut residual = grad.clone();
    residual.push(g);
    residual.extend(ends_x);
    let scale = 1.0 + turns.iter().fold(0.0f64, |a, t| a.max(t.1.abs()));
    let delta_x = sc.iter().map(|v| v.1).sum::<f64>();
    if !solve {
        return Kkt { residual, scale, delta_x, step: None, negative: None };
    }
    let k = border.len();
    let given = rhs;
    let mut rhs: Vec<Vec<f64>> = border.clone();
    rhs.push(given.map_or_else(|| grad.iter().map(|x| -x).collect(), <[f64]>::to_vec));
    let Some((sol, neg_t)) = tridiag(&diag, &off, &rhs) else {
        return Kkt { residual, scale, delta_x, step: None, negative: None };
    };
    // Schur complement E − BᵀT⁻¹B and right side s − BᵀT⁻¹r, s = (−g, 0, 0).
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let schur = DMatrix::from_fn(k, k, |r, c| e[(r, c)] - dot(&border[r], &sol[c]));
    let srhs = DVector::from_fn(k, |r, _| {
        let s = match (r, ends_x, given) {
            (_, _, Some(_)) => 0.0,
            (0, _, _) => -g,
            (1, Some(cx), _) => -cx,
            _ => 0.0,
        };
        s - dot(&border[r], &sol[k])
    });
    let (neg_s, w) = if k == 1 {
        // One constraint: a scalar Schur complement (no allocation, the common case).
        let s = schur[(0, 0)];
        if s == 0.0 {
            return Kkt { residual, scale, delta_x, step: None, negative: None };
        }
        (usize::from(s < 0.0), DVector::from_element(1, srhs[0] / s))
    } else {
        let neg = schur.clone().symmetric_eigenvalues().iter().filter(|v| **v < 0.0).count();
        let Some(w) = schur.lu().solve(&srhs) else {
            return Kkt { residual, scale, delta_x, step: None, negative: None };
        };
        (neg, w)
    };
    let dy: Vec<f64> = (0..n).map(|j| sol[k][j] - (0..k).map(|c| sol[c][j] * w[c]).sum::<f64>()).collect();
    let dmu = if ends_x.is_some() { w[1] } else { 0.0 };
    Kkt {
        residual,
        scale,
        delta_x,
        step: Some((dy, [w[0], dmu])),
        negative: Some((neg_t + neg_s).saturating_sub(aux_negative)),
    }
}

fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, x| a.max(x.abs()))
}

impl Kkt {
    /// The stationarity residual relative to [`Kkt::scale`] and the
    /// constraints' residual (unit links, relative to `ΔX` where that is
    /// below 1: the polygon is scaled by `1/ΔX`), the larger of the two.
    fn error(&self, unknowns: usize) -> f64 {
        let (grad, cons) = self.residual.split_at(unknowns);
        let reach = if self.delta_x > 0.0 { self.delta_x.min(1.0) } else { 0.0 };
        (norm_inf(grad) / self.scale).max(norm_inf(cons) / reach)
    }
}

/// Newton's method on the KKT system from `psi` (ends fixed) and the
/// multipliers, with backtracking on the residual; `None` if it does not
/// converge.
fn newton(mut psi: Vec<f64>, mut mult: [f64; 2], cost: &Cost) -> Option<Trajectory> {
    let nn = psi.len() - 1;
    // The system at the current point (unshifted); an accepted trial's system
    // is reused for the next step.
    let mut sys = kkt(&psi, mult, cost, 0.0, true);
    // Residual at the last real progress (a 1 % drop) and steps since then.
    let (mut best, mut stalled) = (f64::INFINITY, 0);
    for _ in 0..NEWTON_STEPS {
        let r0 = norm_inf(&sys.residual);
        if r0 < 0.99 * best {
            (best, stalled) = (r0, 0);
        } else {
            stalled += 1;
            // Stuck at a non-zero minimum of the residual: give up this start.
            if stalled > STALL_STEPS {
                return None;
            }
        }
        if sys.error(nn - 1) <= TRAJECTORY_TOL {
            let stable = sys.negative == Some(1);
            let delta_x: f64 = psi.iter().map(|a| a.cos()).sum();
            if !(delta_x > 0.0) {
                return None;
            }
            let multipliers = match cost {
                // Unit-link multipliers are l² times the physical ones.
                Cost::FixedLength { length } => {
                    let l = length / psi.len() as f64;
                    Some([mult[1] / (l * l), mult[0] / (l * l)])
                }
                _ => None,
            };
            return Some(Trajectory {
                cost: trajectory_cost(&psi, cost),
                psi,
                lambda: mult[0],
                multipliers,
                residual: sys.error(nn - 1),
                stable,
                delta_x,
            });
        }
        // A singular Hessian: shift it (Levenberg) until the system solves.
        let mut step = sys.step.take();
        let mut shift = 1e-8;
        while step.is_none() && shift < 1e8 {
            step = kkt(&psi, mult, cost, shift, true).step;
            shift *= 100.0;
        }
        let (dy, dl) = step?;
        let mut t = 1.0;
        loop {
            let mut trial = psi.clone();
            for j in 1..nn {
                trial[j] += t * dy[j - 1];
            }
            let tl = [mult[0] + t * dl[0], mult[1] + t * dl[1]];
            let next = kkt(&trial, tl, cost, 0.0, true);
            if norm_inf(&next.residual) < r0 || t < 1e-4 {
                (psi, mult, sys) = (trial, tl, next);
                break;
            }
            t *= 0.5;
        }
    }
    None
}

/// KKT Newton from the angle sequence `s`, with λ from least squares on the
/// stationarity equations there.
pub(crate) fn solve_from(mut s: Vec<f64>, psi0: f64, psi_n: f64, cost: &Cost) -> Option<Trajectory> {
    let nn = s.len() - 1;
    // Shooting hits ΨN only to its tolerance: the ends are the data.
    (s[0], s[nn]) = (psi0, psi_n);
    let mult = least_squares_multipliers(&s, cost);
    newton(s, mult, cost)
}

/// λ minimising the stationarity residual `|∇cost + λ∇ΔY|` at `psi`.
pub(crate) fn least_squares_lambda(psi: &[f64], cost: &Cost) -> f64 {
    least_squares_multipliers(psi, cost)[0]
}

/// `(λ, μ)` minimising the stationarity residual `|∇cost + λ∇ΔY + μ∇ΔX|`
/// at `psi` (μ = 0 but for [`Cost::FixedLength`]): the 2×2 normal equations.
fn least_squares_multipliers(psi: &[f64], cost: &Cost) -> [f64; 2] {
    let nn = psi.len() - 1;
    let sys = kkt(psi, [0.0, 0.0], cost, 0.0, false);
    let r = &sys.residual[..nn - 1];
    let a: Vec<f64> = (1..nn).map(|j| psi[j].cos()).collect();
    let b: Vec<f64> = (1..nn).map(|j| -psi[j].sin()).collect();
    let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(p, q)| p * q).sum::<f64>();
    let (aa, ar) = (dot(&a, &a), dot(&a, r));
    if !matches!(cost, Cost::FixedLength { .. }) {
        return [if aa > 0.0 { -ar / aa } else { 0.0 }, 0.0];
    }
    let (ab, bb, br) = (dot(&a, &b), dot(&b, &b), dot(&b, r));
    let det = aa * bb - ab * ab;
    if det > 1e-12 * aa * bb {
        [-(bb * ar - ab * br) / det, -(aa * br - ab * ar) / det]
    } else {
        [if aa > 0.0 { -ar / aa } else { 0.0 }, 0.0]
    }
}

/// Whether the Hessian of `cost + λΔY` on the tangent space of `ΔY = 0` at
/// `psi` has an eigenvalue below `t` (one inertia count of the KKT matrix
/// with Hessian `H − tI`); `None` on a singular factorisation.
pub(crate) fn reduced_mode_below(psi: &[f64], lambda: f64, cost: &Cost, t: f64) -> Option<bool> {
    kkt(psi, [lambda, 0.0], cost, -t, true).negative.map(|n| n > 1)
}

/// Lowest eigenvalue of the Hessian of `cost + λΔY` restricted to the
/// tangent space of `ΔY = 0` at `psi` (ends fixed): the shift `t` at which
/// the KKT matrix with Hessian `H + tI` gains a negative eigenvalue beyond
/// the one the constraint gives (Haynsworth), found by bisection on `t`
/// from a bracket grown from `±scale`, to within `rel·scale`.
pub(crate) fn lowest_reduced_eigenvalue(psi: &[f64], lambda: f64, cost: &Cost, scale: f64, rel: f64) -> Option<f64> {
    // Shifts where the factorisation meets a zero pivot are moved slightly.
    let extra = |t: f64| {
        (0..4)
            .find_map(|k| kkt(psi, [lambda, 0.0], cost, t * (1.0 + 1e-9 * k as f64) + 1e-300, true).negative)
            .map(|n| n > 1)
    };
    lowest_by_bisection(extra, scale, rel)
}

/// The eigenvector of the lowest eigenvalue `mu` of the reduced Hessian of
/// `cost + λΔY` at `psi` (interior angles, `Σ cos Ψi·v_i = 0`), by inverse
/// iteration shifted `gap` below `mu`; scaled to `max |v_i| = 1`. `None` on
/// a failed factorisation.
pub(crate) fn lowest_reduced_mode(psi: &[f64], lambda: f64, cost: &Cost, mu: f64, gap: f64) -> Option<Vec<f64>> {
    let n = psi.len() - 2;
    // Start from the lowest bending mode, sin(πi/N).
    let mut v: Vec<f64> = (1..=n).map(|i| (std::f64::consts::PI * i as f64 / (n + 1) as f64).sin()).collect();
    let shift = gap - mu;
    for _ in 0..INVERSE_ITERATIONS {
        let (x, _) = kkt_with(psi, [lambda, 0.0], cost, shift, true, Some(&v)).step?;
        let top = norm_inf(&x);
        if !(top > 0.0 && top.is_finite()) {
            return None;
        }
        let sign = if x.iter().zip(&v).map(|(p, q)| p * q).sum::<f64>() < 0.0 { -1.0 } else { 1.0 };
        v = x.iter().map(|p| sign * p / top).collect();
    }
    Some(v)
}

/// Inverse-iteration steps for [`lowest_reduced_mode`] (with a gap of 1e-3
/// of the next eigenvalue, each step gains about three digits).
const INVERSE_ITERATIONS: usize = 8;

/// Tangent angles of `curve` at the midpoints of `links` equal links, for
/// the discretised second variations: uniform samples of the sub-arc
/// `[h/2, L − h/2]` (stepped by the addition theorem, about twice as fast
/// as a direct evaluation per point).
pub(crate) fn link_angles(curve: &Elastica, links: usize) -> Option<Vec<f64>> {
    let h = curve.length() / links as f64;
    let mid = curve.subsegment(0.5 * h, curve.length() - 0.5 * h).ok()?;
    Some(mid.sample(links).ok()?.iter().map(|c| c.theta).collect())
}

/// The shift `t*` where `extra(t)` ("the Hessian plus tI still has a
/// negative eigenvalue on the constraints' tangent space") turns false,
/// negated: the lowest reduced eigenvalue. Bracket grown from `±scale`,
/// then bisection to `rel·scale`; `None` if `extra` fails or the bracket
/// cannot be found in 400 steps.
pub(crate) fn lowest_by_bisection(extra: impl Fn(f64) -> Option<bool>, scale: f64, rel: f64) -> Option<f64> {
    let (mut lo, mut hi) = (-scale, scale);
    let mut steps = 0;
    while extra(hi)? {
        (lo, hi) = (hi, 2.0 * hi);
        steps += 1;
        if steps > 200 {
            return None;
        }
    }
    while !extra(lo)? {
        (hi, lo) = (lo, 2.0 * lo);
        steps += 1;
        if steps > 200 {
            return None;
        }
    }
    while hi - lo > rel * scale && steps < 400 {
        let mid = 0.5 * (lo + hi);
        if extra(mid)? {
            lo = mid;
        } else {
            hi = mid;
        }
        steps += 1;
    }
    Some(-0.5 * (lo + hi))
}
