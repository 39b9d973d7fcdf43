//! Descent to a local minimum of the energy reduced to the knot angles,
//! for a given σ (tension, and the free length at σ = 0).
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
//! spline (Haynsworth, the module doc of [`super`]).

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
/// `r_k = κ_end − κ0` (half the gradient; 0 at clamped slots) and the slot
/// matrix `A` (half the Hessian).
struct Point {
    energy: f64,
    moments: Vec<f64>,
    hessian: Bordered,
}

/// Put every segment of `st` at a minimiser of its own two-pose problem
/// for the current angles: the stationary curve Newton reaches from its
/// present `(κ0, κ0', L)`, else (or where that curve has a conjugate point)
/// Brunnett–Wendt's least-energy curve of the same turning. Returns the
/// reduced energy there, or `None` where a segment has no minimiser.
fn relax(lay: &Layout, st: &mut State) -> Option<Point> {
    let m = lay.segs.len();
    let mut ends = Vec::with_capacity(m);
    let mut lins = Vec::with_capacity(m);
    for i in 0..m {
        let (start, target) = (st.start(lay, i), st.target(lay, i));
        let warm = polish(start, target, st.sigma, st.u[i]);
        let mut done = None;
        if let Some(u) = warm {
            st.u[i] = u;
            if let Some((0, _, lin)) = segment_stability(lay, st, i, false) {
                done = Some(lin);
            }
        }
        let lin = match done {
            Some(l) => l,
            None => {
                let (u, turns) = segment_minimiser(start, target, st.sigma)?;
                if turns != 0.0 {
                    rewind(lay, st, i, turns);
                }
                st.u[i] = u;
                match segment_stability(lay, st, i, false)? {
                    (0, _, lin) => lin,
                    _ => return None,
                }
            }
        };
        ends.push(st.end(lay, i)?);
        lins.push(lin);
    }
    Some(point(lay, st, &ends, &lins))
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
fn point(lay: &Layout, st: &State, ends: &[CurveState], lins: &[SegLin]) -> Point {
    let mut moments = vec![0.0; lay.slots.len()];
    for (k, s) in lay.slots.iter().enumerate() {
        if s.fixed.is_none() {
            moments[k] = s.inc.map_or(0.0, |i| ends[i].kappa) - s.out.map_or(0.0, |i| st.u[i][0]);
        }
    }
    let energy = ends.iter().map(|e| e.energy).sum::<f64>() + st.sigma * st.length();
    Point { energy, moments, hessian: assemble(lay, st, lins, Side::Given) }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Whether `sym(A) + λI` is positive definite (a pivot within 1e-13 of
/// the matrix's scale counts as not).
fn definite(a: &Bordered, lambda: f64) -> Option<Bordered> {
    let s = a.sym_shifted(lambda);
    let i = s.symmetric_inertia(1e-13);
    (!i.degenerate && i.negative == 0).then_some(s)
}

/// The trust-region step (Moré–Sorensen): `p` minimising `rᵀp + ½pᵀAp`
/// (half the quadratic model of `E`) over `‖p‖ ≤ Δ`: `(sym(A) + λI)p = −r`
/// with `λ ≥ max(0, −λ_min)` and `λ(Δ − ‖p‖) = 0`; in the hard case (`r`
/// orthogonal to the lowest mode) `p` is completed to the boundary along
/// that mode. The shift is found by bisection on the inertia (Sylvester)
/// and on `‖p(λ)‖`, which falls monotonically for `λ > −λ_min`.
fn trust_step(a: &Bordered, r: &[f64], radius: f64) -> Option<Vec<f64>> {
    let minus: Vec<f64> = r.iter().map(|v| -v).collect();
    if let Some(s) = definite(a, 0.0) {
        let p = s.solve_for(&minus)?;
        if norm(&p) <= radius {
            return Some(p);
        }
    }
    let g = a.gershgorin().max(f64::MIN_POSITIVE);
    // The least shift that makes it definite, from above (λ ∈ (lo, hi]).
    let (mut lo, mut hi) = (0.0, 2.0 * g);
    if definite(a, 0.0).is_some() {
        hi = 0.0;
    } else {
        for _ in 0..SHIFT_BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if definite(a, mid).is_some() {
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
    let at = |lambda: f64| definite(a, lambda)?.solve_for(&minus);
    let p_floor = at(floor.max(1e-14 * g)).filter(|p| p.iter().all(|v| v.is_finite()));
    match p_floor {
        Some(p) if norm(&p) <= radius => {
            // The hard case: along the lowest mode (inverse iteration at
            // the floor) to the boundary, the sign that lowers the model.
            let shifted = definite(a, floor.max(1e-14 * g))?;
            let mut v: Vec<f64> =
                (0..r.len()).map(|k| if a.is_fixed(k) { 0.0 } else { 1.0 + 0.1 * k as f64 }).collect();
            for _ in 0..3 {
                v = shifted.solve_for(&v)?;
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

/// Descend from `st` (angles and first `(κ0, κ0', L)`, σ given) to a local
/// minimum of the reduced energy, then converge it with the global Newton
/// and check it with the stability verdict. Returns whether `st` ends at a
/// minimum (`stable` says it); `used` counts trust-region and Newton
/// iterations.
pub(super) fn descend(
    lay: &Layout,
    st: &mut State,
    memo: &mut [SegMemo],
    used: &mut usize,
    stable: impl Fn(&State, &mut [SegMemo]) -> Option<bool>,
) -> bool {
    let Some(mut here) = relax(lay, st) else { return false };
    let mut radius = FIRST_RADIUS;
    for _ in 0..MAX_DESCENT {
        if super::budget_spent(lay, *used) {
            return false;
        }
        *used += 1;
        let small = here.moments.iter().all(|m| m.abs() < HANDOVER);
        if small && definite(&here.hessian, 0.0).is_some() {
            let mut polished = st.clone();
            let (it, good, _) = newton(lay, &mut polished, Side::Given, MAX_NEWTON, memo);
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
        let next = relax(lay, &mut trial);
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
