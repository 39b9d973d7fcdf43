//! Descent to a local minimum of the energy reduced to the knot angles,
//! for a given σ (tension, and the free length at σ = 0) or a fixed total
//! length (σ then follows the angles: [`relax_length`]).
//!
//! With every segment at the minimiser of its own two-pose problem
//! (Brunnett–Wendt: the least-energy curve between its knots with the knot
//! angles as end tangents), the spline's energy is a function of the free
//! slot angles alone, `E(θ) = Σ E_i(θ_a(i), θ_b(i))`, with gradient
//! `∂E/∂θ_k = 2(κ_end,k−1 − κ0,k)` (the moments at the knot) and Hessian
//! `2·sym(A)`, `A` the tridiagonal slot matrix of the Newton step
//! ([`assemble`]). A trust-region Newton on `E(θ)` (Moré & Sorensen 1983:
//! the step minimises the quadratic model in a ball, taking the direction of
//! negative curvature where the Hessian is indefinite) decreases `E` at
//! every accepted step, so it cannot end on a saddle: it ends where the
//! gradient vanishes and the Hessian is positive definite, and with every
//! segment free of conjugate points that is a strict local minimum of the
//! spline (Haynsworth, the module doc of [`super`]). At a fixed length the
//! Hessian gains a positive rank-one term; the step solves with it by
//! Sherman–Morrison and counts its inertia by the determinant lemma
//! ([`Hessian`]).

use super::layout::{Layout, Side, State};
use super::linear::Bordered;
use super::memo::SegMemo;
use super::newton::{assemble, newton};
use super::segment::{chord_guess, polish, SegLin};
use super::stability::segment_stability;
use super::MAX_NEWTON;
use crate::tension::solve_tension;
use std::f64::consts::TAU;
use truespline_core::{CurveState, Pose};

/// Most trust-region iterations of one descent.
pub(super) const MAX_DESCENT: usize = 300;

/// The descent hands over to the global Newton where every moment is below
/// this (unit mean chord) and the reduced Hessian is positive definite:
/// Newton then converges to the minimum quadratically.
const HANDOVER: f64 = 1e-7;

/// First and largest trust radius, radians of the knot angles (max norm
/// over the slots, Euclidean norm for the ball).
const FIRST_RADIUS: f64 = 0.25;
const MAX_RADIUS: f64 = 2.0;
/// The descent gives up below this radius.
const MIN_RADIUS: f64 = 1e-12;

/// Bisection steps of the trust-region subproblem's shift.
const SHIFT_BISECTIONS: usize = 60;

/// Whole periods of κ searched for a segment's minimiser (BW): a minimiser
/// never holds a full period (it would have conjugate points), so 2 covers
/// every candidate with room.
const SEGMENT_PERIODS: u32 = 2;

/// One evaluation of the reduced energy: the energy, the moments
/// `r_k = κ_end − κ0` (half the gradient; 0 at clamped slots) and half the
/// Hessian.
struct Point {
    energy: f64,
    moments: Vec<f64>,
    hessian: Hessian,
}

/// Half the reduced Hessian: `sym(A) + c·ggᵀ`, `A` the slot matrix, the
/// rank-one term that of a fixed length ([`relax_length`]; `c = 0` where
/// σ is given).
struct Hessian {
    a: Bordered,
    c: f64,
    g: Vec<f64>,
}

/// `M + c·ggᵀ` with `M = sym(A) + λI` positive definite in the sum:
/// `z = M⁻¹g` and `d = 1 + c·gᵀz` for Sherman–Morrison.
struct Shifted<'a> {
    m: Bordered,
    h: &'a Hessian,
    z: Vec<f64>,
    d: f64,
}

impl Hessian {
    /// `sym(A) + c·ggᵀ + λI` factorised where it is positive definite (a
    /// pivot within 1e-13 of the scale counts as not). By the matrix
    /// determinant lemma and Haynsworth's inertia additivity on
    /// `[[M, g], [gᵀ, −1/c]]`, with `c > 0` the sum has
    /// `neg(M) − [d < 0]` negative eigenvalues.
    fn definite(&self, lambda: f64) -> Option<Shifted<'_>> {
        let m = self.a.sym_shifted(lambda);
        let i = m.symmetric_inertia(1e-13);
        if i.degenerate {
            return None;
        }
        if self.c == 0.0 {
            return (i.negative == 0).then(|| Shifted { m, h: self, z: Vec::new(), d: 1.0 });
        }
        let z = m.solve_for(&self.g)?;
        let d = 1.0 + self.c * dot(&self.g, &z);
        let negative = i.negative as i64 - i64::from(d < 0.0);
        (negative == 0 && d.abs() > 1e-13 && d.is_finite()).then_some(Shifted { m, h: self, z, d })
    }

    /// `(sym(A) + c·ggᵀ) x`.
    fn mul(&self, x: &[f64]) -> Vec<f64> {
        let mut y = self.a.mul(x);
        if self.c != 0.0 {
            let t = self.c * dot(&self.g, x);
            y.iter_mut().zip(&self.g).for_each(|(v, g)| *v += t * g);
        }
        y
    }

    /// Every eigenvalue lies in `[−b, b]` (Gershgorin, plus `c‖g‖²`).
    fn bound(&self) -> f64 {
        self.a.gershgorin() + self.c * dot(&self.g, &self.g)
    }
}

impl Shifted<'_> {
    /// `(M + c·ggᵀ)⁻¹ b = y − (c·gᵀy/d) z`, `y = M⁻¹b` (Sherman–Morrison).
    fn solve(&self, b: &[f64]) -> Option<Vec<f64>> {
        let mut y = self.m.solve_for(b)?;
        if self.h.c != 0.0 {
            let t = self.h.c * dot(&self.h.g, &y) / self.d;
            y.iter_mut().zip(&self.z).for_each(|(v, z)| *v -= t * z);
        }
        y.iter().all(|v| v.is_finite()).then_some(y)
    }
}

/// Put every segment of `st` at a minimiser of its own two-pose problem
/// for the current angles, and evaluate the reduced energy of `side`:
/// σ given, or the fixed total length `L` (σ set by `ΣL_i(θ, σ) = L`,
/// [`relax_length`]). `None` where a segment has no minimiser.
fn relax(lay: &Layout, st: &mut State, side: Side, memo: &mut [SegMemo]) -> Option<Point> {
    match side {
        Side::Length(total) => relax_length(lay, st, total, memo),
        _ => {
            let (ends, lins) = relax_at(lay, st, false, memo)?;
            Some(point(lay, st, &ends, &lins, None))
        }
    }
}

/// Every segment at a minimiser at σ = `st.sigma`: the stationary curve
/// Newton reaches from its present `(κ0, κ0', L)`, else (or where that
/// curve has a conjugate point) Brunnett–Wendt's least-energy curve of the
/// same turning. Returns the segments' ends and linearisations (in σ too
/// where `with_sigma`).
fn relax_at(
    lay: &Layout,
    st: &mut State,
    with_sigma: bool,
    memo: &mut [SegMemo],
) -> Option<(Vec<CurveState>, Vec<SegLin>)> {
    let m = lay.segs.len();
    let mut ends = Vec::with_capacity(m);
    let mut lins = Vec::with_capacity(m);
    for (i, memo) in memo.iter_mut().enumerate().take(m) {
        let (start, target) = (st.start(lay, i), st.target(lay, i));
        let warm = polish(start, target, st.sigma, st.u[i]);
        let mut done = None;
        if let Some(u) = warm {
            st.u[i] = u;
            done = minimiser_lin(lay, st, i, with_sigma, memo);
        }
        let lin = match done {
            Some(l) => l,
            None => {
                let (u, turns) = segment_minimiser(start, target, st.sigma)?;
                if turns != 0.0 {
                    rewind(lay, st, i, turns);
                }
                st.u[i] = u;
                minimiser_lin(lay, st, i, with_sigma, memo)?
            }
        };
        ends.push(st.end(lay, i)?);
        lins.push(lin);
    }
    Some((ends, lins))
}

/// Segment `i`'s linearisation where it has no conjugate point (a
/// minimiser of its own two-pose problem), else `None`; the count from
/// `memo` while the shape moved less than its reuse margin
/// ([`COUNT_REUSE`](super::memo::COUNT_REUSE): the last steps of σ's root
/// at a fixed length, and of a descent).
fn minimiser_lin(lay: &Layout, st: &State, i: usize, with_sigma: bool, memo: &mut SegMemo) -> Option<SegLin> {
    let at = st.inputs(lay, i);
    if let Some(n) = memo.count_at(&at) {
        let end = st.end(lay, i).filter(|_| n == 0)?;
        return SegLin::new(st.start(lay, i), st.target(lay, i), st.sigma, st.u[i], &end, with_sigma);
    }
    let (n, margin, lin) = segment_stability(lay, st, i, with_sigma)?;
    memo.conjugate = Some(([at[4], at[5], at[6], at[7]], n, margin));
    (n == 0).then_some(lin)
}

/// Most σ steps of one [`relax_length`].
const MAX_LENGTH_STEPS: usize = 40;

/// The fixed-length reduced energy `F(θ) = Σ B_i(θ, σ(θ))`, `σ(θ)` the
/// root of `Λ(θ, σ) = ΣL_i(θ, σ) = L` with every segment at its minimiser
/// (Λ falls with σ: `∂Λ/∂σ = ∂²T/∂σ²` of the concave
/// `T(σ) = min Σ(B_i + σL_i)`). Newton in σ, kept inside the bracket of
/// the signs seen (bisection where it leaves it or a σ has no minimisers).
/// With `T(θ, σ) = Σ(B_i + σL_i)`, `F = T − σL`, and the envelope
/// theorem: `∇F = ∂_θT = 2r` (the moments) and
/// `∇²F = ∂²_θT − Λ_θ Λ_θᵀ/Λ_σ`, i.e. the slot matrix plus the rank-one
/// term `c·ggᵀ`, `g = Λ_θ`, `c = −1/(2Λ_σ) > 0` (half the Hessian).
fn relax_length(lay: &Layout, st: &mut State, total: f64, memo: &mut [SegMemo]) -> Option<Point> {
    // σ with Λ > L (too slack: σ must rise) and with Λ < L.
    let (mut below, mut above) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut sigma = st.sigma;
    for _ in 0..MAX_LENGTH_STEPS {
        let mut trial = State { sigma, ..st.clone() };
        let Some((ends, lins)) = relax_at(lay, &mut trial, true, memo) else {
            // No minimisers at this σ (too compressed): back towards the
            // last σ with Λ < L.
            if !above.is_finite() {
                return None;
            }
            below = below.max(sigma);
            sigma = 0.5 * (below + above);
            continue;
        };
        *st = trial;
        let len = st.length();
        let dl: f64 = lins.iter().map(|l| l.len.sig).sum();
        if (len - total).abs() <= LENGTH_TOL * total {
            let (g, c) = (length_gradient(lay, &lins), -0.5 / dl);
            return (dl < 0.0).then(|| point(lay, st, &ends, &lins, Some((c, g))));
        }
        if len > total {
            below = below.max(sigma);
        } else {
            above = above.min(sigma);
        }
        let newton = sigma + (total - len) / dl;
        sigma = if dl < 0.0 && newton > below && newton < above {
            newton
        } else if below.is_finite() && above.is_finite() {
            0.5 * (below + above)
        } else if len > total {
            sigma + (sigma.abs()).max(1.0)
        } else {
            sigma - (sigma.abs()).max(1.0)
        };
    }
    None
}

/// `|ΣL_i − L| ≤ LENGTH_TOL·L` ends [`relax_length`] (the global Newton
/// then converges the spline to [`super::SPLINE_TOL`]).
const LENGTH_TOL: f64 = 1e-12;

/// `∂Λ/∂θ_k` per slot (0 at clamped slots) from the segments' linearised
/// lengths.
fn length_gradient(lay: &Layout, lins: &[SegLin]) -> Vec<f64> {
    let mut g = vec![0.0; lay.slots.len()];
    for (i, l) in lins.iter().enumerate() {
        let [_, _, a, b] = lay.segs[i];
        g[a] += l.len.s;
        g[b] += l.len.e;
    }
    for (k, s) in lay.slots.iter().enumerate() {
        if s.fixed.is_some() {
            g[k] = 0.0;
        }
    }
    g
}

/// The least-energy two-pose curve from `start` to the point and direction
/// of `target` (Brunnett–Wendt, every winding), polished to the segment's
/// tolerance: its `(κ0, κ0', L)` and the whole turns `2πk` by which its end
/// angle differs from `target[2]`.
fn segment_minimiser(start: Pose, target: [f64; 3], sigma: f64) -> Option<([f64; 3], f64)> {
    let end = Pose::new(target[0], target[1], target[2]);
    let found = solve_tension(start, end, sigma.max(0.0), SEGMENT_PERIODS).ok()?;
    found.solutions.iter().find_map(|s| {
        let c = s.curve;
        let turns = ((c.end().theta - target[2]) / TAU).round() * TAU;
        let aim = [target[0], target[1], target[2] + turns];
        Some((polish(start, aim, sigma, [c.kappa0(), c.dkappa0(), c.length()])?, turns))
    })
}

/// Segment `i` ends `turns` (whole turns) further round: every slot angle
/// from its end on moves by `turns`, and a closed spline's total turning
/// with them, so that every other segment keeps its own turning.
pub(super) fn rewind(lay: &Layout, st: &mut State, i: usize, turns: f64) {
    let b = lay.segs[i][3];
    if !(lay.cyclic && b == 0) {
        st.theta[b..].iter_mut().for_each(|t| *t += turns);
    }
    if lay.cyclic {
        st.wrap += turns;
    }
}

/// The reduced energy, moments and slot matrix at `st` (segments relaxed).
fn point(lay: &Layout, st: &State, ends: &[CurveState], lins: &[SegLin], rank_one: Option<(f64, Vec<f64>)>) -> Point {
    let mut moments = vec![0.0; lay.slots.len()];
    for (k, s) in lay.slots.iter().enumerate() {
        if s.fixed.is_none() {
            moments[k] = s.inc.map_or(0.0, |i| ends[i].kappa) - s.out.map_or(0.0, |i| st.u[i][0]);
        }
    }
    // At a fixed length `F = ΣB_i`; else `Σ(B_i + σL_i)`.
    let tension = if rank_one.is_some() { 0.0 } else { st.sigma * st.length() };
    let energy = ends.iter().map(|e| e.energy).sum::<f64>() + tension;
    let (c, g) = rank_one.unwrap_or_default();
    Point { energy, moments, hessian: Hessian { a: assemble(lay, st, lins, Side::Given), c, g } }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// The trust-region step (Moré–Sorensen): `p` minimising `rᵀp + ½pᵀAp`
/// (half the quadratic model of `E`) over `‖p‖ ≤ Δ`: `(sym(A) + λI)p = −r`
/// with `λ ≥ max(0, −λ_min)` and `λ(Δ − ‖p‖) = 0`; in the hard case (`r`
/// orthogonal to the lowest mode) `p` is completed to the boundary along
/// that mode. The shift is found by bisection on the inertia (Sylvester)
/// and on `‖p(λ)‖`, which falls monotonically for `λ > −λ_min`.
fn trust_step(a: &Hessian, r: &[f64], radius: f64) -> Option<Vec<f64>> {
    let minus: Vec<f64> = r.iter().map(|v| -v).collect();
    if let Some(s) = a.definite(0.0) {
        let p = s.solve(&minus)?;
        if norm(&p) <= radius {
            return Some(p);
        }
    }
    let g = a.bound().max(f64::MIN_POSITIVE);
    // The least shift that makes it definite, from above (λ ∈ (lo, hi]).
    let (mut lo, mut hi) = (0.0, 2.0 * g);
    if a.definite(0.0).is_some() {
        hi = 0.0;
    } else {
        for _ in 0..SHIFT_BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if a.definite(mid).is_some() {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi - lo <= 1e-12 * g {
                break;
            }
        }
    }
    let floor = hi;
    let at = |lambda: f64| a.definite(lambda)?.solve(&minus);
    let p_floor = at(floor.max(1e-14 * g)).filter(|p| p.iter().all(|v| v.is_finite()));
    match p_floor {
        Some(p) if norm(&p) <= radius => {
            // The hard case: along the lowest mode (inverse iteration at
            // the floor) to the boundary, the sign that lowers the model.
            let shifted = a.definite(floor.max(1e-14 * g))?;
            let mut v: Vec<f64> =
                (0..r.len()).map(|k| if a.a.is_fixed(k) { 0.0 } else { 1.0 + 0.1 * k as f64 }).collect();
            for _ in 0..3 {
                v = shifted.solve(&v)?;
                let nv = norm(&v);
                if !(nv > 0.0 && nv.is_finite()) {
                    return Some(p);
                }
                v.iter_mut().for_each(|x| *x /= nv);
            }
            // ‖p + τv‖ = Δ: τ² + 2(p·v)τ + ‖p‖² − Δ² = 0.
            let (pv, pp) = (dot(&p, &v), dot(&p, &p));
            let disc = (pv * pv + radius * radius - pp).max(0.0).sqrt();
            let model = |q: &[f64]| dot(r, q) + 0.5 * dot(q, &a.mul(q));
            let cand = [-pv + disc, -pv - disc].map(|t| p.iter().zip(&v).map(|(x, y)| x + t * y).collect::<Vec<_>>());
            let [c0, c1] = cand;
            Some(if model(&c0) <= model(&c1) { c0 } else { c1 })
        }
        _ => {
            // ‖p(λ)‖ = Δ on (floor, floor + ‖r‖/Δ + g]: bisection to 10 %.
            let (mut lo, mut hi) = (floor, floor + norm(r) / radius + g);
            let mut best = at(hi)?;
            for _ in 0..SHIFT_BISECTIONS {
                let mid = 0.5 * (lo + hi);
                match at(mid) {
                    Some(p) if norm(&p) <= radius => {
                        hi = mid;
                        let done = norm(&p) >= 0.9 * radius;
                        best = p;
                        if done {
                            break;
                        }
                    }
                    _ => lo = mid,
                }
            }
            Some(best)
        }
    }
}

/// Descend from `st` (angles and first `(κ0, κ0', L)`; σ given, or its
/// first value where `side` is a fixed length) to a local minimum of the
/// reduced energy, then converge it with the global Newton and check it
/// with the stability verdict. Returns whether `st` ends at a minimum
/// (`stable` says it); `used` counts trust-region and Newton iterations.
pub(super) fn descend(
    lay: &Layout,
    st: &mut State,
    side: Side,
    memo: &mut [SegMemo],
    used: &mut usize,
    stable: impl Fn(&State, &mut [SegMemo]) -> Option<bool>,
) -> bool {
    let Some(mut here) = relax(lay, st, side, memo) else { return false };
    let mut radius = FIRST_RADIUS;
    for _ in 0..MAX_DESCENT {
        if super::budget_spent(lay, *used) {
            return false;
        }
        *used += 1;
        let small = here.moments.iter().all(|m| m.abs() < HANDOVER);
        if small && here.hessian.definite(0.0).is_some() {
            let mut polished = st.clone();
            let (it, good, _) = newton(lay, &mut polished, side, MAX_NEWTON, memo);
            *used += it;
            if good && stable(&polished, memo) == Some(true) {
                *st = polished;
                return true;
            }
        }
        let Some(p) = trust_step(&here.hessian, &here.moments, radius) else { return false };
        let step = norm(&p);
        let predicted = -2.0 * (dot(&here.moments, &p) + 0.5 * dot(&p, &here.hessian.mul(&p)));
        let mut trial = st.clone();
        for (t, d) in trial.theta.iter_mut().zip(&p) {
            *t += d;
        }
        // At a fixed length σ moves with the angles: `dσ = −Λ_θ·p/Λ_σ`
        // (= 2c·gᵀp) starts its root.
        trial.sigma += 2.0 * here.hessian.c * dot(&here.hessian.g, &p);
        let next = relax(lay, &mut trial, side, memo);
        let actual = next.as_ref().map_or(f64::NEG_INFINITY, |n| here.energy - n.energy);
        // Near the minimum both reductions are at the rounding of E: a step
        // that keeps E within it and shrinks the moments is taken.
        let noise = 1e-13 * here.energy.abs().max(1.0);
        let rho = if predicted > noise {
            actual / predicted
        } else if actual >= -noise {
            1.0
        } else {
            -1.0
        };
        if rho > 1e-4 {
            *st = trial;
            here = next.expect("a finite reduction comes from a relaxed point");
        }
        if rho < 0.25 {
            radius = 0.25 * step.min(radius);
            if radius < MIN_RADIUS {
                return false;
            }
        } else if rho > 0.75 && step > 0.8 * radius {
            radius = (2.0 * radius).min(MAX_RADIUS);
        }
    }
    false
}

/// Each segment's first `(κ0, κ0', L)` from the chord for the angles of `st`.
pub(super) fn chord_segments(lay: &Layout, st: &mut State) {
    for i in 0..lay.segs.len() {
        st.u[i] = chord_guess(st.start(lay, i), st.target(lay, i));
    }
}

#[cfg(test)]
mod tests {
    use super::super::guess::guess_angles;
    use super::*;
    use crate::model::Model;
    use crate::spline::SplineProblem;

    /// The fixed-length reduced energy's gradient `2r` and half-Hessian
    /// `sym(A) + c·ggᵀ` against central differences of `F` and of `r`
    /// (h = 1e-4). Gradient to 1e-7 of `F` (truncation `h²`, measured
    /// 2e-9). Hessian to 1e-5 of its largest entry: the slot matrix comes
    /// from forward differences of the closed form in `(κ0, κ0', σ)`, which
    /// the measured 1.3e-6 reflects (the same at h = 1e-3 and 1e-5). The
    /// rank-one term is 0.16 of that entry, so leaving it out fails.
    #[test]
    fn fixed_length_gradient_and_hessian_match_differences() {
        let knots: Vec<[f64; 2]> = vec![[0.0, 0.0], [1.0, 0.6], [2.1, 0.2], [3.0, 1.1], [4.2, 0.4]];
        let chords: f64 = knots.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).sum();
        let p = SplineProblem::new(knots, false, vec![], &[], Model::FixedLength { length: 1.03 * chords }).unwrap();
        let lay = Layout::new(&p);
        let total = 1.03 * chords / lay.scale;
        let (theta, wrap) = guess_angles(&lay);
        let mut st = State { theta, u: vec![[0.0; 3]; lay.segs.len()], sigma: 1.0, wrap };
        chord_segments(&lay, &mut st);
        let memo = &mut vec![SegMemo::default(); lay.segs.len()];
        let here = relax_length(&lay, &mut st, total, memo).expect("relaxed");
        assert!((st.length() - total).abs() < 1e-11 * total);
        let h = 1e-4;
        let mut at = |k: usize, d: f64| {
            let mut s = st.clone();
            s.theta[k] += d;
            relax_length(&lay, &mut s, total, memo).expect("relaxed nearby")
        };
        let n = lay.slots.len();
        let scale = (0..n)
            .map(|k| here.hessian.mul(&unit(n, k)).iter().fold(0.0f64, |m, v| m.max(v.abs())))
            .fold(0.0, f64::max);
        let mut rank_one = 0.0f64;
        for k in 0..n {
            let (plus, minus) = (at(k, h), at(k, -h));
            let grad = (plus.energy - minus.energy) / (2.0 * h);
            assert!(
                (grad - 2.0 * here.moments[k]).abs() < 1e-7 * here.energy,
                "slot {k}: {grad} vs {}",
                2.0 * here.moments[k]
            );
            let column = here.hessian.mul(&unit(n, k));
            for (j, (p, m)) in plus.moments.iter().zip(&minus.moments).enumerate() {
                let fd = (p - m) / (2.0 * h);
                assert!((fd - column[j]).abs() < 1e-5 * scale, "H[{j}][{k}]: {fd} vs {}", column[j]);
            }
            rank_one = rank_one.max(
                here.hessian.c * here.hessian.g[k].abs() * here.hessian.g.iter().fold(0.0f64, |m, v| m.max(v.abs())),
            );
        }
        assert!(rank_one > 1e-2 * scale, "the rank-one term {rank_one} is below the tolerance's reach");
    }

    fn unit(n: usize, k: usize) -> Vec<f64> {
        (0..n).map(|j| f64::from(u8::from(j == k))).collect()
    }
}
