//! Fitting: the elastic spline with the fewest knots found within a
//! certified distance of a given curve (cubic Béziers, a polyline, a point
//! trace).
//!
//! **Input** ([`Track`]): the curve as a polyline within a known sag of it
//! (cubics flattened with the bound `|B''| h²/8`; points are their own
//! polyline), with chord length `t` to place knots, tangents and corners.
//!
//! **Deviation**: the two-sided Hausdorff distance between the input and
//! the spline, bounded above by `H(P, Q) + sag(P) + sag(Q)`, with `P` the
//! track, `Q` the spline sampled within `SAG_SHARE · tol`
//! ([`Spline::sample_within`](truespline_solvers::Spline::sample_within)),
//! and `H(P, Q)` bounded by branch and bound over the edges (the distance is
//! 1-Lipschitz along an edge). The bound, not an estimate, is what must be
//! `≤ tol`.
//!
//! **Search** ([`fit`]): knots start at the ends (three evenly spaced on a
//! closed curve) and the corners; the spline through them is solved (the
//! least-energy minimum of the chosen energy); while some span deviates by
//! more than `tol`, a knot is inserted in each such span at its worst
//! point (Schneider-style splitting, the spline solved globally); then one
//! sweep removes every knot whose removal keeps the certified deviation
//! within `tol`. **Guarantee**: the result is within `tol` (certified), and
//! no single knot of it can be removed (at the sweep) without leaving
//! `tol`; it is not proven to have the fewest knots of all splines.

mod deviation;
mod search;
mod track;

pub use search::{fit, Continuity, Fit, FitOptions, PieceError};
pub use track::{Cubic, Track, MAX_TRACK_POINTS, SAG_SHARE};
