//! Distances between polylines, and a certified bound of the directed
//! Hausdorff distance `sup_{a ∈ A} dist(a, B)`.
//!
//! Nearest edges come from an R*-tree (the `rstar` crate). Along an edge
//! `[a, b]` of `A` the distance to one edge `e` of `B` is convex (the
//! distance to a convex set along a line), so it stays below `max(d(a, e),
//! d(b, e))`; with `e` the edge of `B` nearest to `a` or to `b`, the lesser
//! of the two is an upper bound of `dist(·, B)` on `[a, b]`, exact where
//! both ends have the same nearest edge. Edges are bisected, the largest
//! such bound first (branch and bound), until it is within `slack` of the
//! largest distance evaluated: the result is an upper bound of the
//! supremum, and within `slack` of it.

use rstar::primitives::{GeomWithData, Line};
use rstar::{PointDistance, RTree};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

type Edge = GeomWithData<Line<[f64; 2]>, usize>;

/// A polyline with an R*-tree over its edges.
pub(crate) struct Indexed {
    tree: RTree<Edge>,
    edges: Vec<([f64; 2], [f64; 2])>,
}

impl Indexed {
    /// The polyline through `pts` (closed: with the closing edge).
    pub(crate) fn new(pts: &[[f64; 2]], closed: bool) -> Indexed {
        let n = pts.len();
        let edges = if closed { n } else { n.saturating_sub(1) };
        let edges: Vec<_> = (0..edges).map(|i| (pts[i], pts[(i + 1) % n])).collect();
        let items = edges.iter().enumerate().map(|(i, &(a, b))| GeomWithData::new(Line::new(a, b), i)).collect();
        Indexed { tree: RTree::bulk_load(items), edges }
    }

    /// Distance from `p` to edge `i`.
    fn to_edge(&self, p: [f64; 2], i: usize) -> f64 {
        let (a, b) = self.edges[i];
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let f = if len2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
        (p[0] - a[0] - f * dx).hypot(p[1] - a[1] - f * dy)
    }

    /// Distance from `p` to the polyline, the nearest edge and the
    /// fraction along it of the nearest point.
    pub(crate) fn nearest(&self, p: [f64; 2]) -> (f64, usize, f64) {
        let e = self.tree.nearest_neighbor(&p).expect("a polyline has an edge");
        let (a, b) = (e.geom().from, e.geom().to);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let f = if len2 > 0.0 { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) } else { 0.0 };
        (e.distance_2(&p).sqrt(), e.data, f)
    }
}

/// The largest distance found on `A`, where, and the certified bound.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Directed {
    /// Upper bound of `sup_A dist(·, B)`.
    pub(crate) bound: f64,
    /// The point of `A` farthest from `B` among those evaluated.
    pub(crate) at: [f64; 2],
}

/// A sub-edge `[a, b]` of `A` with its end distances, ordered by bound.
struct Piece {
    bound: f64,
    a: End,
    b: End,
}

/// A point of `A` with its distance to `B` and the nearest edge of `B`.
#[derive(Clone, Copy)]
pub(crate) struct End {
    pub(crate) p: [f64; 2],
    pub(crate) d: f64,
    pub(crate) edge: usize,
}

impl PartialEq for Piece {
    fn eq(&self, o: &Self) -> bool {
        self.bound.total_cmp(&o.bound) == Ordering::Equal
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Piece {
    fn cmp(&self, o: &Self) -> Ordering {
        self.bound.total_cmp(&o.bound)
    }
}

fn piece(b_line: &Indexed, a: End, b: End) -> Piece {
    let bound = if a.edge == b.edge {
        a.d.max(b.d)
    } else {
        let via_a = a.d.max(b_line.to_edge(b.p, a.edge));
        let via_b = b.d.max(b_line.to_edge(a.p, b.edge));
        via_a.min(via_b)
    };
    Piece { bound, a, b }
}

impl Indexed {
    /// `p` as an [`End`]: its distance to this polyline and nearest edge.
    pub(crate) fn end(&self, p: [f64; 2]) -> End {
        let (d, edge, _) = self.nearest(p);
        End { p, d, edge }
    }
}

/// `sup_{A} dist(·, B)` bounded as in the module doc, `A` the polyline
/// through the points of `a` (closed: with its closing edge), each with its
/// distance and nearest edge of `B`; at most `budget` extra evaluations
/// (then the bound is the largest left, still an upper bound).
pub(crate) fn directed(a: &[End], closed: bool, b: &Indexed, slack: f64, budget: usize) -> Directed {
    let n = a.len();
    let (mut value, mut at) = (0.0f64, a[0].p);
    for e in a {
        if e.d > value {
            (value, at) = (e.d, e.p);
        }
    }
    let edges = if closed { n } else { n - 1 };
    let mut heap: BinaryHeap<Piece> = (0..edges).map(|i| piece(b, a[i], a[(i + 1) % n])).collect();
    let mut left = budget;
    while let Some(top) = heap.peek() {
        if top.bound <= value + slack || left == 0 {
            return Directed { bound: top.bound.max(value), at };
        }
        let p = heap.pop().expect("peeked");
        let m = b.end([0.5 * (p.a.p[0] + p.b.p[0]), 0.5 * (p.a.p[1] + p.b.p[1])]);
        left -= 1;
        if m.d > value {
            (value, at) = (m.d, m.p);
        }
        heap.push(piece(b, p.a, m));
        heap.push(piece(b, m, p.b));
    }
    Directed { bound: value, at }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two parallel segments 1 apart, the second shorter: the directed
    /// distance from the longer is attained at its end (`hypot(1, 1)`), from
    /// the shorter it is 1.
    #[test]
    fn parallel_segments() {
        let long = [[0.0, 0.0], [3.0, 0.0]];
        let short = [[1.0, 1.0], [2.0, 1.0]];
        let (il, is) = (Indexed::new(&long, false), Indexed::new(&short, false));
        let ends = |pts: &[[f64; 2]], b: &Indexed| pts.iter().map(|&p| b.end(p)).collect::<Vec<_>>();
        let r = directed(&ends(&long, &is), false, &is, 1e-9, 10_000);
        assert!((r.bound - 2f64.sqrt()).abs() < 1e-9);
        let r = directed(&ends(&short, &il), false, &il, 1e-9, 10_000);
        assert!((r.bound - 1.0).abs() < 1e-9);
        // A vertex in the middle of B: the bound finds the interior maximum of a tent.
        let tent = [[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]];
        let it = Indexed::new(&tent, false);
        let r = directed(&ends(&[[0.0, 0.0], [2.0, 0.0]], &it), false, &it, 1e-9, 100_000);
        assert!((r.bound - 0.5 / 1.25f64.sqrt()).abs() < 2e-9, "{r:?}");
    }
}
