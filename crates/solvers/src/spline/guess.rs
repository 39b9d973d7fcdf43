//! The first guess: tangents of the circles through three consecutive
//! knots, each segment's small-angle cubic (or its own polish, or
//! Brunnett–Wendt's minimiser), and the scale-invariant spline's first σ.

use super::layout::{Layout, State};
use super::segment::{chord_guess, polish};
use crate::tension::solve_tension;
use std::f64::consts::TAU;
use truespline_core::{wrap_angle, Pose};

/// Tangent at `b` of the circle through `a, b, c`: `θ_b = φ_ab + α` with
/// `tan α = r sin τ / (1 + r cos τ)`, `r = |ab|/|bc|`, `τ` the turn of the
/// polygon at `b` (each chord bisects the tangents at its ends, and the
/// chords are `2R sin` of the half-arcs).
pub(super) fn circle_tangent(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let (d1, d2) = ((b[0] - a[0]).hypot(b[1] - a[1]), (c[0] - b[0]).hypot(c[1] - b[1]));
    let phi1 = (b[1] - a[1]).atan2(b[0] - a[0]);
    let tau = wrap_angle((c[1] - b[1]).atan2(c[0] - b[0]) - phi1);
    let r = d1 / d2;
    phi1 + (r * tau.sin()).atan2(1.0 + r * tau.cos())
}

pub(super) fn chord_angle(lay: &Layout, i: usize) -> f64 {
    let [p, q, _, _] = lay.segs[i];
    (lay.pts[q][1] - lay.pts[p][1]).atan2(lay.pts[q][0] - lay.pts[p][0])
}

/// Tangent at `b` of the Catmull–Rom spline: along the chord from `a` to `c`.
pub(super) fn catmull_rom_tangent(a: [f64; 2], _b: [f64; 2], c: [f64; 2]) -> f64 {
    (c[1] - a[1]).atan2(c[0] - a[0])
}

/// Tangent at `b` along the outgoing chord `bc`.
pub(super) fn chord_tangent(_a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (c[1] - b[1]).atan2(c[0] - b[0])
}

/// The tangent rules of the starts of the minimum search, the first guess first.
pub(super) const START_RULES: [fn([f64; 2], [f64; 2], [f64; 2]) -> f64; 3] =
    [circle_tangent, catmull_rom_tangent, chord_tangent];

/// The first guess of every slot angle (unwrapped along the spline) and
/// of the closed spline's total turning.
pub(super) fn guess_angles(lay: &Layout) -> (Vec<f64>, f64) {
    angles_by(lay, circle_tangent)
}

/// Every slot angle by `rule` at slots with two segments (given tangents
/// kept), the natural-cubic rule at natural ends, unwrapped along the
/// spline, and the closed spline's total turning.
pub(super) fn angles_by(lay: &Layout, rule: fn([f64; 2], [f64; 2], [f64; 2]) -> f64) -> (Vec<f64>, f64) {
    let ns = lay.slots.len();
    let mut theta = vec![f64::NAN; ns];
    // Given tangents and circle tangents at slots with two segments.
    for (k, s) in lay.slots.iter().enumerate() {
        theta[k] = match (s.fixed, s.inc, s.out) {
            (Some(t), _, _) => t,
            (None, Some(i), Some(o)) => rule(lay.pts[lay.segs[i][0]], lay.pts[lay.segs[o][0]], lay.pts[lay.segs[o][1]]),
            _ => f64::NAN,
        };
    }
    // Natural ends: ψ = −ψ_other/2 relative to the chord (natural cubic).
    for (k, s) in lay.slots.iter().enumerate() {
        if !theta[k].is_nan() {
            continue;
        }
        let (seg, other) = match (s.out, s.inc) {
            (Some(o), _) => (o, lay.segs[o][3]),
            (_, Some(i)) => (i, lay.segs[i][2]),
            _ => unreachable!("every slot has a segment"),
        };
        let phi = chord_angle(lay, seg);
        theta[k] = if theta[other].is_nan() { phi } else { phi - 0.5 * wrap_angle(theta[other] - phi) };
    }
    // Unwrap: each segment's end angles within π of its chord.
    let mut wrap = 0.0;
    for i in 0..lay.segs.len() {
        let [_, _, a, b] = lay.segs[i];
        let phi = chord_angle(lay, i);
        let phi = theta[a] - wrap_angle(theta[a] - phi);
        let end = phi + wrap_angle(theta[b] - phi);
        if lay.cyclic && i + 1 == lay.segs.len() {
            wrap = end - theta[b];
        } else {
            theta[b] = end;
        }
    }
    (theta, (wrap / TAU).round() * TAU)
}

/// Each segment's `(κ0, κ0', L)` for the current angles: the small-angle
/// cubic polished by a 3×3 Newton, else BW's minimiser.
pub(super) fn guess_segments(lay: &Layout, st: &mut State) -> bool {
    for i in 0..lay.segs.len() {
        let (start, target) = (st.start(lay, i), st.target(lay, i));
        let u = polish(start, target, st.sigma, chord_guess(start, target)).or_else(|| {
            let end = Pose::new(target[0], target[1], target[2]);
            let r = solve_tension(start, end, st.sigma.max(0.0), 1).ok()?;
            let c = r.solutions.first()?.curve;
            Some([c.kappa0(), c.dkappa0(), c.length()])
        });
        match u {
            Some(u) => st.u[i] = u,
            None => return false,
        }
    }
    true
}

/// Mean squared curvature of the three-knot circles: the first σ of the
/// scale-invariant spline (exact for co-circular knots).
pub(super) fn circle_sigma(lay: &Layout) -> f64 {
    let mut acc = 0.0;
    let mut m = 0usize;
    for s in &lay.slots {
        if let (Some(i), Some(o)) = (s.inc, s.out) {
            let (a, b, c) = (lay.pts[lay.segs[i][0]], lay.pts[lay.segs[o][0]], lay.pts[lay.segs[o][1]]);
            let cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
            let (ab, bc, ca) =
                ((b[0] - a[0]).hypot(b[1] - a[1]), (c[0] - b[0]).hypot(c[1] - b[1]), (a[0] - c[0]).hypot(a[1] - c[1]));
            let k = 2.0 * cross / (ab * bc * ca);
            acc += k * k;
            m += 1;
        }
    }
    if m == 0 {
        0.0
    } else {
        acc / m as f64
    }
}
