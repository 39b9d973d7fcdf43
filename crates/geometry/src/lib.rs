//! # truespline-geometry
//!
//! Queries on any curve parametrised by arc length ([`ArcLengthCurve`]):
//! an elastic segment, a spline through N knots.
//!
//! * [`nearest`] — the globally nearest point of the curve to a point.
//! * [`intersect_line`], [`intersect_curves`] — every intersection with a
//!   line, another curve, or the curve itself.
//! * [`StateCache`] — states kept across queries on one curve.

mod cache;
mod intersect;
mod nearest;

pub use cache::{Cached, StateCache, MAX_LEVELS, SEGMENT_LEVELS};
pub use intersect::{intersect_curves, intersect_line, Hit, MAX_CELLS, MAX_TOL_FRACTION, MIN_CELL};
pub use nearest::{nearest, CurvatureBounds, Nearest, MAX_EVALUATIONS};
pub use truespline_core::{ArcLengthCurve, Error};
