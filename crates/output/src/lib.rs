//! # truespline-output
//!
//! Turning exact curves into what other tools read: cubic Bézier paths that
//! stay within a stated distance of the curve ([`fit_bezier`]), SVG path data
//! ([`svg_path_data`]), polylines ([`polyline`]) and offsets with their
//! cusps ([`offset`]). Works for any
//! [`ArcLengthCurve`], not only elastica.

mod bezier;
mod offset;
mod svg;

pub use bezier::{fit_bezier, fit_bezier_chain, BezierPath, CubicBez, BEZIER_TOL, MAX_SEGMENTS};
pub use offset::{offset, offset_chain, Offset, MAX_OFFSET_PERIODS};
pub use svg::{polyline, svg_path_data};
pub use truespline_core::{ArcLengthCurve, Error};

#[cfg(feature = "kurbo")]
mod kurbo_traits;
#[cfg(feature = "kurbo")]
pub use kurbo_traits::{KurboElastica, KurboNormal, KurboTangent};
