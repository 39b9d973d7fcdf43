//! Kallay's fixed-length problem (Bruckstein & Netravali eqs. 2.5–2.7):
//! minimise `∫κ² ds` among curves of given length L through given end poses.
//! The length constraint's Lagrange multiplier is the tension: stationary
//! curves are elastic curves (BW eq. 3) with σ unknown, of any sign.
//!
//! Method (ours): in the unit-chord frame the elastica through the data
//! form curves (branches) in `(κ0, κ0', σ, L)`. Every solution of the
//! tension problem (complete, [`solve_tension`]) at a grid of σ ≥ 0 is a
//! point on one; each branch is followed both ways by pseudo-arclength
//! continuation (closed-form curves, so it passes folds in L and in σ and
//! goes on to negative σ), and wherever it crosses L the crossing is solved
//! by Newton's method at that length. A branch passing another grid point
//! is not traced again from it. Every result is verified in the caller's
//! frame. This is not proven complete (a branch that meets no grid tension
//! within one period is not reached); tests compare it with multi-start
//! shooting. Where L is within a few per cent of the chord and the end
//! tangents are not along it, the curves turn in end layers whose tension
//! ([`end_layer_tension`]) exceeds what double precision resolves
//! ([`crate::RESOLVABLE_TENSION`]); none is then found, and the no-solution
//! message of the bindings says why.
//!
//! Stability (a strict local minimum among curves of the same length and
//! ends): the lowest eigenvalue of the reduced Hessian of the discretised
//! problem (equal links, both position constraints), from the inertia of
//! its KKT matrix (tridiagonal plus a rank-2 border, O(N)), on two
//! resolutions, Richardson-extrapolated as in `free`.

use crate::interpolant::{dedupe_and_sort, Interpolant, Origin};
use crate::model::check_periods;
use crate::polygon::{link_angles, lowest_by_bisection, tridiag};
use crate::stability::{verdict, StationaryCurve, StationaryResult};
use crate::tension::solve_tension;
use nalgebra::{Matrix4, Vector4};
use std::f64::consts::{PI, TAU};
use truespline_core::{ChordFrame, Elastica, Error, Pose};

/// Tensions (at unit chord) whose tension-problem solutions seed the search:
/// 0 and 0.1·1.5^k, k = 0..24 (up to 1683). Branches can be closed loops within a factor
/// 2 of σ (met with 2 periods between σ = 3.5 and 5.7), and at large σ they
/// are many and hard to trace.
const SEED_SIGMAS: [f64; 26] = {
    let mut s = [0.0; 26];
    let mut k = 1;
    let mut v = 0.1;
    while k < 26 {
        s[k] = v;
        v *= 1.5;
        k += 1;
    }
    s
};
/// Newton iterations for a crossing and for a continuation step (a step
/// needing more is refused and halved).
const CROSSING_ITERS: usize = 12;
const STEP_ITERS: usize = 8;
/// Residual at which a point of a trace is taken, and where it stalls (at
/// large σ the closed form's rounding is amplified): crossings are solved
/// to full precision from there.
const TRACE_TOL: f64 = 1e-10;
const TRACE_FLOOR: f64 = 1e-8;
/// Steps tried per traced direction.
const TRACE_STEPS: usize = 300;
/// Largest and smallest step along a branch (scaled units, see `Frame::scale`).
const STEP_MAX: f64 = 0.25;
const STEP_MIN: f64 = 1e-7;
/// Largest end residual accepted where rounding stops Newton's method (the
/// closed form loses digits at large σ); the results are verified again.
const FLOOR: f64 = 1e-11;
/// Links of the coarser of the two discretisations deciding stability.
pub const LENGTH_STABILITY_LINKS: usize = 200;

/// A point of a branch of elastica through the data, in the unit-chord
/// frame: `(κ0, κ0', σ, L)`.
type Point = [f64; 4];
/// ∂(residual)/∂(κ0, κ0', σ, L).
type Jacobian = [[f64; 4]; 3];
/// The end residual `r` and its derivative `dl` in L.
struct Residual {
    r: [f64; 3],
    dl: [f64; 3],
}
/// Indices of σ and L in a [`Point`].
const SIG: usize = 2;
const LEN: usize = 3;

fn dot4(a: &Point, b: &Point) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Size of the residual `r` at `p` with the condition `c·p = v`: the
/// largest of |r_i| and the distance of `p` from the plane.
fn merit(c: &Point, v: f64, p: &Point, r: &[f64; 3]) -> f64 {
    r.iter().fold((dot4(c, p) - v).abs() / dot4(c, c).sqrt(), |a, x| a.max(x.abs()))
}

/// The problem in the unit-chord frame: from `(0, 0, ψ0)` to `(1, 0, ψ1)`.
struct Frame {
    psi0: f64,
    psi1: f64,
    periods: u32,
}

impl Frame {
    fn curve(&self, p: &Point) -> Option<Elastica> {
        Elastica::new(Pose::new(0.0, 0.0, self.psi0), p[SIG], p[0], p[1], p[LEN]).ok()
    }

    /// End conditions: end point minus (1, 0), end angle minus ψ1 (mod 2π);
    /// with their exact derivative in L (the end moves along its tangent and
    /// turns by κ1).
    fn residual(&self, p: &Point) -> Option<Residual> {
        let e = self.curve(p)?.end();
        let dth = e.theta - self.psi1;
        Some(Residual {
            r: [e.x - 1.0, e.y, dth - TAU * (dth / TAU).round()],
            dl: [e.theta.cos(), e.theta.sin(), e.kappa],
        })
    }

    /// The residual's 3×4 Jacobian at `p` (central differences in κ0, κ0',
    /// σ: at large σ the end depends on them almost through one combination,
    /// the tangent comes from near-cancelling minors, and forward
    /// differences lost branches there).
    fn jacobian(&self, p: &Point, at: &Residual) -> Option<Jacobian> {
        let mut jac = [[0.0; 4]; 3];
        for j in 0..3 {
            let h = 1e-8 * (1.0 + p[j].abs());
            let (mut a, mut b) = (*p, *p);
            a[j] += h;
            b[j] -= h;
            let (ra, rb) = (self.residual(&a)?.r, self.residual(&b)?.r);
            for i in 0..3 {
                jac[i][j] = (ra[i] - rb[i]) / (2.0 * h);
            }
        }
        for (row, dl) in jac.iter_mut().zip(at.dl) {
            row[LEN] = dl;
        }
        Some(jac)
    }

    /// Newton's method for `residual(p) = 0` with the linear condition
    /// `c·p = v` (4 equations), halving steps that do not reduce the
    /// residual. Converged at a residual below 1e-13, or below
    /// [`FLOOR`] where rounding stops the descent (the step is negligible or
    /// no fraction of it helps); otherwise `None`. Also returns the Jacobian
    /// of the last iteration (at the solution to within its last step, good
    /// enough for a tangent).
    fn correct(&self, mut p: Point, c: &Point, v: f64, iters: usize) -> Option<(Point, Jacobian)> {
        let merit = |p: &Point, r: &[f64; 3]| merit(c, v, p, r);
        let w = Self::scale(&p);
        let mut at = self.residual(&p)?;
        let mut jac = None;
        let mut done = false;
        for _ in 0..iters {
            let m = merit(&p, &at.r);
            if m < 1e-13 {
                done = true;
                break;
            }
            let j = self.jacobian(&p, &at)?;
            jac = Some(j);
            let a = Matrix4::from_fn(|i, k| if i < 3 { j[i][k] } else { c[k] });
            let step = a.lu().solve(&Vector4::new(at.r[0], at.r[1], at.r[2], dot4(c, &p) - v))?;
            if m < FLOOR && (0..4).all(|i| step[i].abs() <= 1e-12 * w[i]) {
                done = true;
                break;
            }
            let mut t = 1.0;
            loop {
                let q = [p[0] - t * step[0], p[1] - t * step[1], p[2] - t * step[2], p[3] - t * step[3]];
                if let Some(rq) = (q[LEN] > 0.0).then(|| self.residual(&q)).flatten() {
                    if merit(&q, &rq.r) < m {
                        (p, at) = (q, rq);
                        break;
                    }
                }
                t *= 0.5;
                if t < 1e-4 {
                    done = m < FLOOR;
                    break;
                }
            }
            if t < 1e-4 {
                break;
            }
        }
        if !done {
            return None;
        }
        let jac = match jac {
            Some(j) => j,
            None => self.jacobian(&p, &at)?,
        };
        Some((p, jac))
    }

    /// Scales of the unknowns near `p`, so that a step of 0.1 is a small
    /// change of the curve in every coordinate.
    fn scale(p: &Point) -> Point {
        [1.0 + p[0].abs(), 1.0 + p[1].abs(), 1.0 + p[SIG].abs(), p[LEN]]
    }

    /// Unit tangent of the branch at `p` in scaled coordinates (the null
    /// vector of the scaled Jacobian `jac`, by signed 3×3 minors).
    fn tangent(p: &Point, jac: &Jacobian) -> Option<Point> {
        let w = Self::scale(p);
        let m = |skip: usize| {
            let cols: Vec<usize> = (0..4).filter(|&j| j != skip).collect();
            nalgebra::Matrix3::from_fn(|i, k| jac[i][cols[k]] * w[cols[k]]).determinant()
        };
        let t = [m(0), -m(1), m(2), -m(3)];
        let n = dot4(&t, &t).sqrt();
        (n > 0.0 && n.is_finite()).then(|| t.map(|x| x / n))
    }

    /// Corrector of a continuation step: Newton's method for `residual(p) =
    /// 0`, `c·p = v` that keeps the Jacobian `jac` of a nearby point (the
    /// previous point of the trace) while it contracts the residual four
    /// times per iteration, and takes a new one where it does not (at large
    /// σ the Jacobian turns fast along a branch). Converged at a residual
    /// below [`TRACE_TOL`], or below [`TRACE_FLOOR`] where it stalls; `None`
    /// where a Newton step fails to halve the residual or after
    /// [`STEP_ITERS`] (the step is then too long). Also says whether a new
    /// Jacobian was needed.
    fn step_corrector(&self, mut p: Point, c: &Point, v: f64, jac: &Jacobian) -> Option<(Point, Residual, bool)> {
        let factor = |j: &Jacobian| Matrix4::from_fn(|i, k| if i < 3 { j[i][k] } else { c[k] }).lu();
        let mut lu = factor(jac);
        let mut at = self.residual(&p)?;
        // `fresh`: the last iteration was a Newton step.
        let (mut last, mut fresh, mut slow) = (f64::INFINITY, false, false);
        for _ in 0..STEP_ITERS {
            let m = merit(c, v, &p, &at.r);
            if m < TRACE_TOL {
                return Some((p, at, slow));
            }
            fresh = if m <= 0.25 * last {
                false
            } else if m < TRACE_FLOOR {
                return Some((p, at, slow));
            } else if fresh && m > 0.5 * last {
                return None;
            } else {
                lu = factor(&self.jacobian(&p, &at)?);
                slow = true;
                true
            };
            last = m;
            let step = lu.solve(&Vector4::new(at.r[0], at.r[1], at.r[2], dot4(c, &p) - v))?;
            p = std::array::from_fn(|i| p[i] - step[i]);
            if !(p[LEN] > 0.0) {
                return None;
            }
            at = self.residual(&p)?;
        }
        None
    }

    /// Follow the branch through `seed` by pseudo-arclength continuation
    /// (tangent predictor, [`step_corrector`](Self::step_corrector) corrector orthogonal to
    /// it; a step is refused where the corrector fails, lands far from the
    /// prediction or the tangent turns sharply, which keeps it from jumping
    /// to a neighbouring branch), starting in direction `dir` of L. The
    /// next step is sized so that the prediction misses by about a tenth of
    /// it, and does not grow after a refused step or a new Jacobian in the
    /// corrector. Where the branch crosses `lstar` the crossing is solved at L =
    /// `lstar` and pushed to `hits`; where it passes near a seed not yet
    /// reached (in `seeds`), the point at the seed's tension is pushed to
    /// `passed`. Stops after [`TRACE_STEPS`], beyond `periods + 1` periods,
    /// above `lmax` in length or `sigma_max` in tension, or where no step
    /// down to [`STEP_MIN`] is accepted.
    fn trace(
        &self,
        seed: Point,
        dir: f64,
        [lstar, lmax, sigma_max]: [f64; 3],
        seeds: &[Point],
        hits: &mut Vec<Point>,
        passed: &mut Vec<Point>,
    ) {
        let Some(mut jac) = self.residual(&seed).and_then(|at| self.jacobian(&seed, &at)) else { return };
        let Some(mut t) = Self::tangent(&seed, &jac) else { return };
        if t[LEN] * dir < 0.0 {
            t = t.map(|x| -x);
        }
        let (mut p, mut h, mut refused) = (seed, 0.02, false);
        for _ in 0..TRACE_STEPS {
            let w = Self::scale(&p);
            let pred: Point = std::array::from_fn(|i| p[i] + h * w[i] * t[i]);
            let c: Point = std::array::from_fn(|i| t[i] / w[i]);
            let next = self.step_corrector(pred, &c, dot4(&c, &pred), &jac).and_then(|(q, at, slow)| {
                let dist = (0..4).map(|i| ((q[i] - pred[i]) / w[i]).powi(2)).sum::<f64>().sqrt();
                if dist > 0.3 * h {
                    return None;
                }
                let jq = self.jacobian(&q, &at)?;
                let tq = Self::tangent(&q, &jq)?;
                let turn = dot4(&tq, &t);
                (turn.abs() >= 0.9).then(|| (q, if turn < 0.0 { tq.map(|x| -x) } else { tq }, jq, dist, slow))
            });
            let Some((q, tq, jq, dist, slow)) = next else {
                refused = true;
                h *= 0.5;
                if h < STEP_MIN {
                    return;
                }
                continue;
            };
            // Where the branch crosses coordinate k = v, the point there.
            let solve_at = |k: usize, v: f64| {
                let f = (v - p[k]) / (q[k] - p[k]);
                let mut e = [0.0; 4];
                e[k] = 1.0;
                self.correct(std::array::from_fn(|i| p[i] + f * (q[i] - p[i])), &e, v, CROSSING_ITERS).map(|(x, _)| x)
            };
            let crosses = |k: usize, v: f64| (p[k] - v) * (q[k] - v) <= 0.0 && p[k] != q[k];
            if crosses(LEN, lstar) {
                hits.extend(solve_at(LEN, lstar));
            }
            for &s in &SEED_SIGMAS {
                // Only where a seed not yet reached lies near the step.
                let near = |x: &Point| (0..4).map(|i| ((x[i] - p[i]) / w[i]).powi(2)).sum::<f64>().sqrt() <= 2.0 * h;
                if crosses(SIG, s) && seeds.iter().any(|x| x[SIG] == s && near(x) && !passed.iter().any(|y| same(x, y)))
                {
                    passed.extend(solve_at(SIG, s));
                }
            }
            (p, t, jac) = (q, tq, jq);
            // Predictor error grows as h²: aim at a tenth of the step.
            let grow = if refused || slow { 1.0 } else { 2.0 };
            h = (h * (0.1 * h / dist.max(1e-300)).clamp(0.5, grow)).min(STEP_MAX);
            refused = false;
            let beyond = self.curve(&p).is_none_or(|c| c.periods() > self.periods as f64 + 1.0);
            if beyond || p[LEN] > lmax || p[SIG] > sigma_max {
                return;
            }
        }
    }
}

fn same(a: &Point, b: &Point) -> bool {
    (0..4).all(|i| (a[i] - b[i]).abs() <= 1e-7 * (1.0 + a[i].abs()))
}

/// Tension `σ·d²` (d the chord) of the curves of length `length` made of
/// the chord and two end layers, each turning the shorter way: at large σ
/// an end turning by ψ adds `(4/a)·sin²(ψ/4)` to the length, `a =
/// sqrt(σ/2)` (the loop soliton, see `solve_length`). Where this is
/// above [`crate::RESOLVABLE_TENSION`] such curves cannot be resolved in
/// double precision. `None` for bad data.
pub fn end_layer_tension(start: Pose, end: Pose, length: f64) -> Option<f64> {
    let (d, psi0, psi1) = chord_frame(start, end).ok()?;
    // The shorter way round: |ψ| ≤ π.
    let turn = |p: f64| (0.25 * p.abs()).sin().powi(2);
    let a = 4.0 * (turn(psi0) + turn(psi1)) / (length / d - 1.0);
    (a.is_finite() && a > 0.0).then_some(2.0 * a * a)
}

/// The chord `d` and the end tangent angles relative to it, in (−π, π].
fn chord_frame(start: Pose, end: Pose) -> Result<(f64, f64, f64), Error> {
    let f = ChordFrame::new(start, end)?;
    Ok((f.chord, f.psi0, f.psi1))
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
    check_periods(periods)?;
    let (d, psi0, psi1) = chord_frame(start, end)?;
    let lstar = length / d;
    let frame = Frame { psi0, psi1, periods };
    let check = |c: Elastica| Interpolant::verified(c, end, d, Origin::FixedLength, 0);
    if lstar < 1.0 - 1e-12 {
        return Err(Error::OutOfRange {
            name: "length",
            value: length,
            expected: "a length of at least the chord |end - start|",
        });
    }
    if lstar <= 1.0 + 1e-12 {
        // Only the segment is as long as the chord.
        let seg = Elastica::new(start, 0.0, 0.0, 0.0, d)?;
        let sol = check(seg).ok_or(Error::OutOfRange {
            name: "length",
            value: length,
            expected: "a length above the chord: a curve as long as its chord is the segment, and these end tangents are not along it",
        })?;
        return Ok(StationaryResult {
            solutions: vec![StationaryCurve {
                solution: sol,
                stable: Some(true),
                instability: None,
                lowest_mode: f64::INFINITY,
            }],
            minimizer: Some(0),
        });
    }
    let (s_n, e_n) = (Pose::new(0.0, 0.0, frame.psi0), Pose::new(1.0, 0.0, frame.psi1));
    // At large σ a curve is the chord plus loops and end layers of width
    // 1/a, a = sqrt(σ/2): a loop adds 4/a to the length (the loop soliton),
    // and a window of one period holds two loops' worth where κ changes sign
    // (one where it does not), so L − 1 ≤ 8·periods/a in the limit, i.e.
    // σ ≤ 128·periods²/(L − 1)². The curves found reach it from slightly
    // above (the largest σ of 576 curves of one period on 200 random
    // problems is 1.012 times it, of 673 of two periods on 60 problems 1.014
    // times): the bound used is 4 times it.
    let excess = lstar - 1.0;
    let sigma_bound = 512.0 * (periods as f64).powi(2) / excess.powi(2);
    // Seeds: every tension solution at the seed tensions up to the first at
    // or above the bound. A piece of a branch below that top tension which
    // crosses L passes a seed tension, or reaches the top one, where its
    // point is a seed. Each branch is traced both ways from its first seed,
    // seeds it passes are skipped, and traces stop above the top tension.
    let top = SEED_SIGMAS.iter().position(|&s| s >= sigma_bound).unwrap_or(SEED_SIGMAS.len() - 1);
    let sigma_max = sigma_bound.max(SEED_SIGMAS[top]);
    let mut seeds: Vec<Point> = Vec::new();
    for &sigma in &SEED_SIGMAS[..=top] {
        let Ok(r) = solve_tension(s_n, e_n, sigma, periods) else { continue };
        seeds.extend(r.solutions.iter().map(|s| [s.curve.kappa0(), s.curve.dkappa0(), sigma, s.curve.length()]));
    }
    let lmax = 4.0 * lstar.max(seeds.iter().fold(1.0, |a, s| a.max(s[LEN])));
    let (mut hits, mut passed) = (Vec::new(), Vec::new());
    for seed in &seeds {
        if passed.iter().any(|p| same(p, seed)) {
            continue;
        }
        passed.push(*seed);
        for dir in [1.0, -1.0] {
            frame.trace(*seed, dir, [lstar, lmax, sigma_max], &seeds, &mut hits, &mut passed);
        }
    }
    let mut found: Vec<Interpolant> = Vec::new();
    for u in hits {
        let Some(unit) = frame.curve(&u) else { continue };
        if unit.period().is_finite() && lstar > periods as f64 * unit.period() * (1.0 + 1e-9) {
            continue;
        }
        // In the caller's frame.
        if let Some(sol) = Elastica::new(start, u[SIG] / (d * d), u[0] / d, u[1] / (d * d), length).ok().and_then(check)
        {
            found.push(sol);
        }
    }
    dedupe_and_sort(&mut found, periods, |s| s.curve.bending_energy());
    Ok(StationaryResult::classify(found, |c| {
        let (stable, mode) = fixed_length_stability(c, LENGTH_STABILITY_LINKS);
        (stable, mode, (stable == Some(false)).then_some(crate::stability::Instability::Saddle))
    }))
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
    let mut psi = link_angles(curve, links)?;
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
    Some(Discretised {
        diag,
        off: vec![-2.0 / h; n - 1],
        grads: vec![gx, gy],
        unit: 2.0 / h * (PI / (links - 1) as f64).powi(2),
    })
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
        let s = [
            [-dot(&self.grads[0], &sol[0]), -dot(&self.grads[0], &sol[1])],
            [-dot(&self.grads[1], &sol[0]), -dot(&self.grads[1], &sol[1])],
        ];
        // Negative eigenvalues of the symmetric 2×2 block.
        let (tr, det) = (s[0][0] + s[1][1], s[0][0] * s[1][1] - 0.25 * (s[0][1] + s[1][0]).powi(2));
        let neg_s = if det < 0.0 {
            1
        } else if tr < 0.0 {
            2
        } else {
            0
        };
        Some(neg + neg_s > 2)
    }
}

/// Lowest eigenvalue of the reduced Hessian of the discretised fixed-length
/// problem at `curve` on `links` links (see `Discretised`), in units of the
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
/// `links` and `2·links` (Richardson), `None` within [`crate::DEGENERATE`] of zero.
pub fn fixed_length_stability(curve: &Elastica, links: usize) -> (Option<bool>, f64) {
    let base = discretised(curve, links);
    // `extra(t)`: the shifted KKT matrix has an extra negative eigenvalue,
    // i.e. the lowest mode is below −t.
    let below = |t: f64| base.as_ref()?.extra(-t * base.as_ref()?.unit);
    verdict(below, |n| fixed_length_lowest_mode(curve, n), links)
}
