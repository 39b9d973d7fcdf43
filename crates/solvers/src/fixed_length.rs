//! Kallay's fixed-length problem (Bruckstein & Netravali eqs. 2.5–2.7):
//! minimise `∫κ² ds` among curves of given length L through given end poses.
//! The length constraint's Lagrange multiplier is the tension: stationary
//! curves are elastic curves (BW eq. 3) with σ unknown, of any sign.
//!
//! Method (ours): in the unit-chord frame, each solution of the tension
//! problem (complete, [`solve_tension`]) at a grid of σ ≥ 0 is a point on a
//! branch of elastica through the data; each is continued in its length to
//! L by Newton's method on the end conditions in `(κ0, κ0', σ)` (closed-form
//! curves, finite-difference Jacobian, adaptive steps), so branches that
//! reach L at negative σ are followed there. Every result is verified in
//! the caller's frame. This is not proven complete (a branch whose every
//! grid point lies beyond a fold in L is not reached); the tests compare it
//! with a direct discretised minimisation.
//!
//! Stability (a strict local minimum among curves of the same length and
//! ends): the lowest eigenvalue of the reduced Hessian of the discretised
//! problem (equal links, both position constraints), from the inertia of
//! its KKT matrix (tridiagonal plus a rank-2 border, O(N)), on two
//! resolutions, Richardson-extrapolated as in `free`.

use crate::free::{StationaryCurve, StationaryResult, DEGENERATE};
use crate::tension::{dedupe_and_sort, solve_tension, Objective, TensionSolution, ACCEPT, MAX_PERIODS};
use crate::discrete::{lowest_by_bisection, tridiag};
use nalgebra::DMatrix;
use std::f64::consts::{PI, TAU};
use truespline_core::{Elastica, Error, Pose};

/// Tensions (at unit chord) whose tension-problem solutions seed the search.
const SEED_SIGMAS: [f64; 9] = [0.0, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0, 300.0];
/// Newton iterations per solve; continuation steps per seed.
const NEWTON_STEPS: usize = 30;
const MAX_STEPS: usize = 400;
/// Links of the coarser of the two discretisations deciding stability.
pub const LENGTH_STABILITY_LINKS: usize = 200;

/// The problem in the unit-chord frame: from `(0, 0, ψ0)` to `(1, 0, ψ1)`.
struct Frame {
    psi0: f64,
    psi1: f64,
}

impl Frame {
    fn residual(&self, u: [f64; 3], l: f64) -> Option<[f64; 3]> {
        let c = Elastica::new(Pose::new(0.0, 0.0, self.psi0), u[2], u[0], u[1], l).ok()?;
        let e = c.end();
        let dth = e.theta - self.psi1;
        Some([e.x - 1.0, e.y, dth - TAU * (dth / TAU).round()])
    }

    /// Newton's method for the end conditions at length `l` from `u`
    /// (unknowns κ0, κ0', σ), with halving of steps that do not reduce the
    /// residual; `None` if it does not converge to 1e-13.
    fn newton(&self, mut u: [f64; 3], l: f64) -> Option<[f64; 3]> {
        let norm = |r: [f64; 3]| r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let mut r = self.residual(u, l)?;
        for _ in 0..NEWTON_STEPS {
            if norm(r) < 1e-13 {
                return Some(u);
            }
            let mut jac = DMatrix::<f64>::zeros(3, 3);
            for j in 0..3 {
                let h = 1e-7 * (1.0 + u[j].abs());
                let mut v = u;
                v[j] += h;
                let rv = self.residual(v, l)?;
                for i in 0..3 {
                    jac[(i, j)] = (rv[i] - r[i]) / h;
                }
            }
            let step = jac.lu().solve(&nalgebra::DVector::from_row_slice(&r))?;
            let mut t = 1.0;
            loop {
                let v = [u[0] - t * step[0], u[1] - t * step[1], u[2] - t * step[2]];
                if let Some(rv) = self.residual(v, l) {
                    if norm(rv) < norm(r) {
                        (u, r) = (v, rv);
                        break;
                    }
                }
                t *= 0.5;
                if t < 1e-6 {
                    return None;
                }
            }
        }
        (norm(r) < 1e-13).then_some(u)
    }

    /// Continue a solution `u` of length `l0` to length `l1` (natural
    /// continuation in the length, steps of at most 10 %, halved on failure).
    fn continue_to(&self, mut u: [f64; 3], l0: f64, l1: f64) -> Option<[f64; 3]> {
        let mut l = l0;
        let mut step = (0.1 * l0).max(1e-3);
        for _ in 0..MAX_STEPS {
            if l == l1 {
                return Some(u);
            }
            let next = if (l1 - l).abs() <= step { l1 } else { l + step * (l1 - l).signum() };
            match self.newton(u, next) {
                Some(v) => {
                    (u, l) = (v, next);
                    step *= 1.5;
                }
                None => {
                    step *= 0.5;
                    if step < 1e-7 * l1 {
                        return None;
                    }
                }
            }
        }
        None
    }
}

/// Every stationary curve found of `∫κ²` among curves of length `length`
/// from `start` to `end` (positions and tangent directions), of at most
/// `periods` periods of κ, each with σ (the multiplier) and stability;
/// sorted by energy (module doc).
///
/// # Errors
/// NaN/inf data, coincident points, `length` shorter than the chord (or
/// equal to it where the end tangents are not along the chord), `periods`
/// outside 1..=64.
pub fn solve_length(start: Pose, end: Pose, length: f64, periods: u32) -> Result<StationaryResult, Error> {
    if !length.is_finite() {
        return Err(Error::NonFinite { name: "length" });
    }
    if !(1..=MAX_PERIODS).contains(&periods) {
        return Err(Error::OutOfRange { name: "periods", value: periods as f64, expected: "1 <= periods <= 64" });
    }
    let norm = crate::tension::Normalized::new(start, end, 0.0)?;
    let d = norm.chord;
    let lstar = length / d;
    let phi = (end.y - start.y).atan2(end.x - start.x);
    let wrap = |t: f64| {
        let w = (t - phi).rem_euclid(TAU);
        if w > PI { w - TAU } else { w }
    };
    let frame = Frame { psi0: wrap(start.theta), psi1: wrap(end.theta) };
    let check = |c: Elastica| -> Option<TensionSolution> {
        let e = c.end();
        let dpos = (e.x - end.x).hypot(e.y - end.y) / d;
        let dang = e.theta - end.theta;
        let err = dpos.max((dang - TAU * (dang / TAU).round()).abs());
        (err <= ACCEPT).then_some(TensionSolution { curve: c, objective: Objective::FixedLength, extra_periods: 0, end_error: err })
    };
    if lstar < 1.0 - 1e-12 {
        return Err(Error::OutOfRange { name: "length", value: length, expected: "a length of at least the chord |end - start|" });
    }
    if lstar <= 1.0 + 1e-12 {
        // Only the segment is as long as the chord.
        let seg = Elastica::new(start, 0.0, 0.0, 0.0, d)?;
        let sol = check(seg).ok_or(Error::OutOfRange {
            name: "length",
            value: length,
            expected: "a length above the chord: a curve as long as its chord is the segment, and these end tangents are not along it",
        })?;
        return Ok(StationaryResult { solutions: vec![StationaryCurve { solution: sol, stable: Some(true), lowest_mode: f64::INFINITY }], minimizer: Some(0) });
    }
    let (s_n, e_n) = (Pose::new(0.0, 0.0, frame.psi0), Pose::new(1.0, 0.0, frame.psi1));
    let mut found: Vec<TensionSolution> = Vec::new();
    for &sigma in &SEED_SIGMAS {
        let Ok(r) = solve_tension(s_n, e_n, sigma, periods) else { continue };
        for s in &r.solutions {
            let c = s.curve;
            let u0 = [c.kappa0(), c.dkappa0(), c.sigma()];
            let Some(u) = frame.continue_to(u0, c.length(), lstar) else { continue };
            let Ok(unit) = Elastica::new(s_n, u[2], u[0], u[1], lstar) else { continue };
            if unit.period().is_finite() && lstar > periods as f64 * unit.period() * (1.0 + 1e-9) {
                continue;
            }
            // In the caller's frame.
            if let Some(sol) = Elastica::new(start, u[2] / (d * d), u[0] / d, u[1] / (d * d), length).ok().and_then(check) {
                found.push(sol);
            }
        }
    }
    dedupe_and_sort(&mut found, periods, |s| s.curve.bending_energy());
    Ok(StationaryResult::classify(found, |c| fixed_length_stability(c, LENGTH_STABILITY_LINKS)))
}

/// The discretised fixed-length problem at `curve` on `links` equal links:
/// link angles `Ψi` at the link midpoints (ends exact), cost
/// `Σ(Ψi − Ψi−1)²/h`, constraints `h Σ cos Ψi = X`, `h Σ sin Ψi = Y`,
/// multipliers by least squares. Returns the Lagrangian's tridiagonal
/// Hessian over the inner angles (diagonal, off-diagonal), the constraint
/// gradients and the mode unit `(2/h)(π/N)²`.
struct Discretised {
    diag: Vec<f64>,
    off: Vec<f64>,
    grads: Vec<Vec<f64>>,
    unit: f64,
}

fn discretised(curve: &Elastica, links: usize) -> Option<Discretised> {
    if links < 5 {
        return None;
    }
    let h = curve.length() / links as f64;
    let mut psi = Vec::with_capacity(links);
    for i in 0..links {
        psi.push(curve.state((i as f64 + 0.5) * h).ok()?.theta);
    }
    (psi[0], psi[links - 1]) = (curve.start().theta, curve.end().theta);
    let n = links - 2;
    let grad: Vec<f64> = (1..=n).map(|j| 2.0 * (2.0 * psi[j] - psi[j - 1] - psi[j + 1]) / h).collect();
    let gx: Vec<f64> = (1..=n).map(|j| -h * psi[j].sin()).collect();
    let gy: Vec<f64> = (1..=n).map(|j| h * psi[j].cos()).collect();
    // Multipliers μ minimising |∇F + μx ∇gx + μy ∇gy| (2×2 normal equations).
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let (axx, axy, ayy) = (dot(&gx, &gx), dot(&gx, &gy), dot(&gy, &gy));
    let (bx, by) = (-dot(&gx, &grad), -dot(&gy, &grad));
    let det = axx * ayy - axy * axy;
    if !(det.abs() > 0.0) {
        return None;
    }
    let (mx, my) = ((bx * ayy - by * axy) / det, (axx * by - axy * bx) / det);
    let diag = (1..=n).map(|j| 4.0 / h - mx * h * psi[j].cos() - my * h * psi[j].sin()).collect();
    Some(Discretised { diag, off: vec![-2.0 / h; n - 1], grads: vec![gx, gy], unit: 2.0 / h * (PI / (links - 1) as f64).powi(2) })
}

impl Discretised {
    /// Whether the Hessian restricted to the constraints' tangent space has
    /// an eigenvalue below `−t`: by Haynsworth, the KKT matrix of `H + tI`
    /// has `neg(H + tI) + neg(−Jᵀ(H + tI)⁻¹J)` negative eigenvalues, two of
    /// them the constraints'. O(N) (tridiagonal LDLᵀ and a 2×2 Schur block).
    fn extra(&self, t: f64) -> Option<bool> {
        let d: Vec<f64> = self.diag.iter().map(|x| x + t).collect();
        let (sol, neg) = tridiag(&d, &self.off, &self.grads)?;
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let s = [[-dot(&self.grads[0], &sol[0]), -dot(&self.grads[0], &sol[1])], [-dot(&self.grads[1], &sol[0]), -dot(&self.grads[1], &sol[1])]];
        // Negative eigenvalues of the symmetric 2×2 block.
        let (tr, det) = (s[0][0] + s[1][1], s[0][0] * s[1][1] - 0.25 * (s[0][1] + s[1][0]).powi(2));
        let neg_s = if det < 0.0 { 1 } else if tr < 0.0 { 2 } else { 0 };
        Some(neg + neg_s > 2)
    }
}

/// Lowest eigenvalue of the reduced Hessian of the discretised fixed-length
/// problem at `curve` on `links` links (see [`Discretised`]), in units of the
/// lowest eigenvalue `(2/h)(π/N)²` of its bending part, by bisection on the
/// inertia.
pub fn fixed_length_lowest_mode(curve: &Elastica, links: usize) -> Option<f64> {
    let d = discretised(curve, links)?;
    let extra = |t: f64| (0..4).find_map(|k| d.extra(t * (1.0 + 1e-9 * k as f64) + 1e-300));
    Some(lowest_by_bisection(extra, d.unit, 1e-4)? / d.unit)
}

/// Stability verdict for a fixed-length stationary curve: two inertia
/// counts decide where the mode is beyond ±0.5 units (then `NaN` is
/// returned for it); else the sign of the lowest mode extrapolated from
/// `links` and `2·links` (Richardson), `None` within [`DEGENERATE`] of zero.
pub fn fixed_length_stability(curve: &Elastica, links: usize) -> (Option<bool>, f64) {
    if let Some(d) = discretised(curve, links) {
        if d.extra(-0.5 * d.unit) == Some(false) {
            return (Some(true), f64::NAN);
        }
        if d.extra(0.5 * d.unit) == Some(true) {
            return (Some(false), f64::NAN);
        }
    }
    let (Some(m1), Some(m2)) = (fixed_length_lowest_mode(curve, links), fixed_length_lowest_mode(curve, 2 * links)) else {
        return (None, f64::NAN);
    };
    let mu = 2.0 * m2 - m1;
    ((mu.abs() > DEGENERATE).then_some(mu > 0.0), mu)
}
