//! Where every unknown of the spline lives (knots in running order,
//! segments with their end slots, a slot per knot angle) and the Newton
//! state: slot angles, each segment's `(κ0, κ0', L)`, σ.

use super::memo::{Inputs, SegMemo};
use super::problem::SplineProblem;
use truespline_core::{CurveState, Elastica, Pose};

/// Where every unknown lives: the knots in the order the spline runs
/// (rotated to start at a corner when a closed spline has one), the
/// segments with their end slots, and a slot (a knot angle) per knot, two at
/// a corner.
#[derive(Debug, Clone)]
pub(super) struct Layout {
    /// Knot positions in the unit-mean-chord frame, in running order.
    pub(super) pts: Vec<[f64; 2]>,
    /// Per segment: start point, end point, start slot, end slot.
    pub(super) segs: Vec<[usize; 4]>,
    /// Per slot: incoming and outgoing segment, given angle.
    pub(super) slots: Vec<Slot>,
    /// Closed without corners: the last segment ends at slot 0.
    pub(super) cyclic: bool,
    /// Original index of each running-order segment.
    pub(super) seg_orig: Vec<usize>,
    /// Origin and scale of the unit-mean-chord frame.
    pub(super) origin: [f64; 2],
    pub(super) scale: f64,
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Slot {
    pub(super) inc: Option<usize>,
    pub(super) out: Option<usize>,
    pub(super) fixed: Option<f64>,
}

impl Layout {
    /// The layout in the frame of unit mean chord at the first knot.
    pub(super) fn new(p: &SplineProblem) -> Layout {
        let n = p.knots.len();
        let chords = if p.closed { n } else { n - 1 };
        Layout::in_frame(p, p.knots[0], p.polygon_length() / chords as f64)
    }

    /// The layout in the frame with `origin` and `scale` (a warm start keeps
    /// its predecessor's, so that segments away from a moved knot keep their
    /// inputs).
    pub(super) fn in_frame(p: &SplineProblem, origin: [f64; 2], scale: f64) -> Layout {
        let n = p.knots.len();
        let first_corner = if p.closed { p.corners.iter().position(|&c| c) } else { None };
        let cyclic = p.closed && first_corner.is_none();
        let order: Vec<usize> = match first_corner {
            Some(c) => (0..=n).map(|t| (c + t) % n).collect(),
            None => (0..n).collect(),
        };
        let pts: Vec<[f64; 2]> =
            order.iter().map(|&k| [(p.knots[k][0] - origin[0]) / scale, (p.knots[k][1] - origin[1]) / scale]).collect();
        let nseg = if cyclic { n } else { order.len() - 1 };
        let seg_orig = (0..nseg).map(|t| first_corner.map_or(t, |c| (c + t) % n)).collect();
        let mut slots = Vec::with_capacity(order.len() + 8);
        let mut segs = vec![[0usize; 4]; nseg];
        let last = order.len() - 1;
        for (t, &k) in order.iter().enumerate() {
            let inc = if cyclic { Some((t + nseg - 1) % nseg) } else { (t > 0).then(|| t - 1) };
            let out = if cyclic || t < last { Some(t) } else { None };
            let fixed = p.tangents[k];
            let split = !cyclic && t > 0 && t < last && p.corners[k];
            if split {
                slots.push(Slot { inc, out: None, fixed });
                slots.push(Slot { inc: None, out, fixed });
            } else {
                slots.push(Slot { inc, out, fixed });
            }
        }
        for (j, s) in slots.iter().enumerate() {
            if let Some(i) = s.inc {
                segs[i][3] = j;
            }
            if let Some(i) = s.out {
                segs[i][2] = j;
            }
        }
        for (t, seg) in segs.iter_mut().enumerate() {
            seg[0] = t;
            seg[1] = if cyclic { (t + 1) % n } else { t + 1 };
        }
        Layout { pts, segs, slots, cyclic, seg_orig, origin, scale }
    }
}

/// The Newton state: slot angles, segment `(κ0, κ0', L)`, σ, and for a
/// closed spline the turning `2πW` of the whole loop.
#[derive(Debug, Clone)]
pub(super) struct State {
    pub(super) theta: Vec<f64>,
    pub(super) u: Vec<[f64; 3]>,
    pub(super) sigma: f64,
    pub(super) wrap: f64,
}

/// The side equation where σ is unknown.
#[derive(Debug, Clone, Copy)]
pub(super) enum Side {
    Given,
    Length(f64),
    ScaleInvariant,
}

impl State {
    /// The spline's length `ΣL_i`.
    pub(super) fn length(&self) -> f64 {
        self.u.iter().map(|u| u[2]).sum()
    }
    /// Start pose of segment `i` in its own frame: at the origin, so that
    /// differences of nearby end points are not rounded to the size of the
    /// coordinates (a chord 1e-5 of the others keeps its digits).
    pub(super) fn start(&self, lay: &Layout, i: usize) -> Pose {
        Pose::new(0.0, 0.0, self.theta[lay.segs[i][2]])
    }
    /// Target end pose of segment `i`, relative to its start point.
    pub(super) fn target(&self, lay: &Layout, i: usize) -> [f64; 3] {
        let [p, q, _, b] = lay.segs[i];
        let w = if lay.cyclic && i + 1 == lay.segs.len() { self.wrap } else { 0.0 };
        [lay.pts[q][0] - lay.pts[p][0], lay.pts[q][1] - lay.pts[p][1], self.theta[b] + w]
    }
    pub(super) fn end(&self, lay: &Layout, i: usize) -> Option<CurveState> {
        let [k0, dk0, len] = self.u[i];
        let e = Elastica::new(self.start(lay, i), self.sigma, k0, dk0, len).ok()?.end();
        [e.x, e.y, e.theta, e.kappa, e.energy].iter().all(|v| v.is_finite()).then_some(e)
    }
    pub(super) fn ends(&self, lay: &Layout) -> Option<Vec<CurveState>> {
        (0..lay.segs.len()).map(|i| self.end(lay, i)).collect()
    }
    /// What segment `i`'s end and linearisation depend on.
    pub(super) fn inputs(&self, lay: &Layout, i: usize) -> Inputs {
        let t = self.target(lay, i);
        let u = self.u[i];
        [self.theta[lay.segs[i][2]], t[0], t[1], t[2], u[0], u[1], u[2], self.sigma]
    }
    /// Every end, from `memo` where the inputs did not move.
    pub(super) fn memo_ends(&self, lay: &Layout, memo: &mut [SegMemo]) -> Option<Vec<CurveState>> {
        (0..lay.segs.len())
            .map(|i| {
                let at = self.inputs(lay, i);
                if let Some(e) = memo[i].end_at(&at) {
                    return Some(e);
                }
                let e = self.end(lay, i)?;
                memo[i].end = Some((at, e));
                Some(e)
            })
            .collect()
    }
}
