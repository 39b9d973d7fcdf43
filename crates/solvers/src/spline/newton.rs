//! The global Newton: residuals, the condensed knot-angle system of one
//! step, the damped iteration, and continuation in a parameter.

use super::layout::{Layout, Side, State};
use super::linear::Bordered;
use super::memo::{self, SegMemo};
use super::segment::{self, Lin, SegLin};
use super::{MAX_NEWTON, SPLINE_TOL};
use truespline_core::CurveState;

/// Halvings of a Newton step before it is given up.
pub(super) const MAX_BACKTRACK: usize = 40;

/// Every residual: 3 per segment, 1 per slot, 1 for the side equation.
pub(super) fn residuals(lay: &Layout, st: &State, ends: &[CurveState], side: Side) -> Vec<f64> {
    let mut r = Vec::with_capacity(3 * lay.segs.len() + lay.slots.len() + 1);
    for (i, e) in ends.iter().enumerate() {
        let t = st.target(lay, i);
        r.extend([e.x - t[0], e.y - t[1], e.theta - t[2]]);
    }
    for s in &lay.slots {
        if s.fixed.is_some() {
            continue;
        }
        let left = s.inc.map_or(0.0, |i| ends[i].kappa);
        let right = s.out.map_or(0.0, |i| st.u[i][0]);
        r.push(left - right);
    }
    let (len, bend): (f64, f64) = (ends.iter().map(|e| e.s).sum(), ends.iter().map(|e| e.energy).sum());
    match side {
        Side::Given => {}
        Side::Length(total) => r.push(len - total),
        Side::ScaleInvariant => r.push(st.sigma - bend / len),
    }
    r
}

pub(super) fn merit(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

pub(super) fn max_abs(r: &[f64]) -> f64 {
    r.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The knot-angle system of one Newton step: per slot its row (the
/// linearised slot equation after each segment's own equations are solved
/// for its unknowns), σ's column and, where σ is unknown, the side row.
pub(super) fn assemble(lay: &Layout, st: &State, lins: &[SegLin], side: Side) -> Bordered {
    let n = lay.slots.len();
    let unknown_sigma = !matches!(side, Side::Given);
    let fixed = lay.slots.iter().map(|s| s.fixed.is_some()).collect();
    let mut sys = Bordered::new(n, lay.cyclic, unknown_sigma, fixed);
    for (k, s) in lay.slots.iter().enumerate() {
        if s.fixed.is_some() {
            sys.add(k, k, 1.0);
            continue;
        }
        let mut row = |lin: &Lin, seg: usize, sign: f64| {
            let [_, _, a, b] = lay.segs[seg];
            sys.add(k, a, sign * lin.s);
            sys.add(k, b, sign * lin.e);
            sys.add_sigma(k, sign * lin.sig);
            sys.add_rhs(k, -sign * lin.c);
        };
        if let Some(i) = s.inc {
            row(&lins[i].kend, i, 1.0);
        }
        if let Some(i) = s.out {
            row(&lins[i].kstart, i, -1.0);
        }
    }
    match side {
        Side::Given => {}
        Side::Length(total) => {
            let mut c = -total;
            for (i, l) in lins.iter().enumerate() {
                let [_, _, a, b] = lay.segs[i];
                sys.add_side(a, l.len.s);
                sys.add_side(b, l.len.e);
                sys.add_side_sigma(l.len.sig);
                c += l.len.c;
            }
            sys.add_side_rhs(-c);
        }
        Side::ScaleInvariant => {
            // σ − B/L = 0, linearised: δσ − (δB − (B/L) δL)/L.
            let len: f64 = lins.iter().map(|l| l.base_len).sum();
            let bend: f64 = lins.iter().map(|l| l.base_energy).sum();
            let ratio = bend / len;
            let mut c = st.sigma - ratio;
            sys.add_side_sigma(1.0);
            for (i, l) in lins.iter().enumerate() {
                let [_, _, a, b] = lay.segs[i];
                sys.add_side(a, -(l.energy.s - ratio * l.len.s) / len);
                sys.add_side(b, -(l.energy.e - ratio * l.len.e) / len);
                sys.add_side_sigma(-(l.energy.sig - ratio * l.len.sig) / len);
                c -= ((l.energy.c - l.base_energy) - ratio * (l.len.c - l.base_len)) / len;
            }
            sys.add_side_rhs(-c);
        }
    }
    sys
}

/// Damped Newton from `st`; returns the iterations used and whether every
/// residual fell below [`SPLINE_TOL`].
pub(super) fn newton(
    lay: &Layout,
    st: &mut State,
    side: Side,
    budget: usize,
    memo: &mut [SegMemo],
) -> (usize, bool, f64) {
    let unknown_sigma = !matches!(side, Side::Given);
    let Some(mut ends) = st.memo_ends(lay, memo) else { return (0, false, f64::INFINITY) };
    let mut r = residuals(lay, st, &ends, side);
    let mut phi = merit(&r);
    for it in 0..budget {
        if max_abs(&r) < SPLINE_TOL {
            return (it, true, max_abs(&r));
        }
        let lins: Option<Vec<SegLin>> = (0..lay.segs.len())
            .map(|i| {
                let at = st.inputs(lay, i);
                if let Some(l) = memo[i].lin_at(&at, unknown_sigma, memo::EVAL_EPS) {
                    return Some(l);
                }
                let start = st.start(lay, i);
                let cols = match memo[i].columns_at(&at, unknown_sigma) {
                    Some(c) => c,
                    None => {
                        let c = segment::columns(start, st.sigma, st.u[i], &ends[i], unknown_sigma)?;
                        memo[i].keep_columns(&at, unknown_sigma, &c);
                        c
                    }
                };
                let l = SegLin::from_columns(start, st.target(lay, i), st.u[i], &ends[i], cols)?;
                memo[i].lin = Some((at, unknown_sigma, l));
                Some(l)
            })
            .collect();
        let Some(lins) = lins else { return (it, false, max_abs(&r)) };
        let Some((dtheta, dsigma)) = assemble(lay, st, &lins, side).solve() else {
            return (it, false, max_abs(&r));
        };
        let du: Vec<[f64; 3]> = lins
            .iter()
            .enumerate()
            .map(|(i, l)| {
                let [_, _, a, b] = lay.segs[i];
                l.step(dtheta[a], dtheta[b], dsigma)
            })
            .collect();
        // Keep every length positive and the angles' step moderate.
        let mut alpha: f64 = 1.0;
        for (u, d) in st.u.iter().zip(&du) {
            if u[2] + alpha * d[2] < 0.25 * u[2] {
                alpha = 0.75 * u[2] / -d[2];
            }
        }
        let big = max_abs(&dtheta);
        if big > 1.0 {
            alpha = alpha.min(1.0 / big);
        }
        let mut accepted = false;
        'backtrack: for _ in 0..MAX_BACKTRACK {
            // First without the steps below a tenth of the tolerance, so that
            // segments out of the change's reach stay bit for bit what they
            // were (their memo, and in a warm solve their verified
            // predecessors, remain valid); where that trial is refused, whole.
            for drop in [true, false] {
                let (trial, dropped) = stepped(st, &dtheta, &du, dsigma, alpha, drop);
                if let Some(e) = trial.memo_ends(lay, memo) {
                    let rt = residuals(lay, &trial, &e, side);
                    let pt = merit(&rt);
                    if pt < (1.0 - 1e-4 * alpha) * phi || (pt <= phi && max_abs(&rt) < SPLINE_TOL) {
                        (*st, ends, r, phi) = (trial, e, rt, pt);
                        accepted = true;
                        break 'backtrack;
                    }
                }
                if !dropped {
                    break;
                }
            }
            alpha *= 0.5;
        }
        if !accepted {
            return (it + 1, max_abs(&r) < SPLINE_TOL, max_abs(&r));
        }
    }
    let res = max_abs(&r);
    (budget, res < SPLINE_TOL, res)
}

/// `st` moved by `alpha` times the step; where `drop`, without the steps
/// of at most [`TINY_STEP`] (a segment's `(κ0, κ0', L)` only when all
/// three are). Returns whether any step was dropped.
fn stepped(st: &State, dtheta: &[f64], du: &[[f64; 3]], dsigma: f64, alpha: f64, drop: bool) -> (State, bool) {
    let tiny = |d: f64| drop && (alpha * d).abs() <= TINY_STEP;
    let mut dropped = false;
    let theta = st
        .theta
        .iter()
        .zip(dtheta)
        .map(|(&t, &d)| {
            let skip = tiny(d) && d != 0.0;
            dropped |= skip;
            if skip {
                t
            } else {
                t + alpha * d
            }
        })
        .collect();
    let u =
        st.u.iter()
            .zip(du)
            .map(|(&u, d)| {
                let skip = d.iter().all(|&v| tiny(v)) && d.iter().any(|&v| v != 0.0);
                dropped |= skip;
                if skip {
                    u
                } else {
                    [u[0] + alpha * d[0], u[1] + alpha * d[1], u[2] + alpha * d[2]]
                }
            })
            .collect();
    (State { theta, u, sigma: st.sigma + alpha * dsigma, wrap: st.wrap }, dropped)
}

/// Steps of an angle or a segment unknown at most this (unit mean chord)
/// are tried without: a tenth of the tolerance.
const TINY_STEP: f64 = 0.1 * SPLINE_TOL;

/// Most Newton solves of one continuation.
pub(super) const MAX_CONTINUATION: usize = 40;

/// Newton iterations per continuation step (a step that needs more is halved).
pub(super) const STEP_NEWTON: usize = 12;

/// Follow the converged `st` from parameter `from` to `to`: `apply` puts
/// the parameter into a trial state and gives the side equation. Steps
/// grow by half after a success and halve after a failure, at most
/// [`MAX_CONTINUATION`] solves. Returns convergence at `to` and the residual.
pub(super) fn continuation(
    lay: &Layout,
    st: &mut State,
    from: f64,
    to: f64,
    apply: impl Fn(&mut State, f64) -> Side,
    used: &mut usize,
    memo: &mut [SegMemo],
) -> (bool, f64) {
    let (mut t, mut h) = (0.0f64, 0.25f64);
    let mut res = f64::INFINITY;
    for _ in 0..MAX_CONTINUATION {
        let next = (t + h).min(1.0);
        let mut trial = st.clone();
        let side = apply(&mut trial, from + (to - from) * next);
        let (it, good, r) = newton(lay, &mut trial, side, if next == 1.0 { MAX_NEWTON } else { STEP_NEWTON }, memo);
        *used += it;
        res = r;
        if good {
            *st = trial;
            t = next;
            if t == 1.0 {
                return (true, r);
            }
            h *= 1.5;
        } else {
            h *= 0.5;
            if h < 1e-3 {
                break;
            }
        }
    }
    (false, res)
}
