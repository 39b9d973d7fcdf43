//! # truespline-core
//!
//! The mathematics of truespline: exact plane elastic curves, the curves whose
//! curvature satisfies `κ'' + κ³/2 − σκ/2 = 0` (Brunnett & Wendt 1994, eq. 3),
//! evaluated in closed form with Jacobi elliptic functions.
//!
//! * [`Elastica`] — one segment: start pose, σ, κ(0), κ'(0), length; point,
//!   angle, curvature and energy at any arc length; period, inflections,
//!   extrema, bounding box; rigid motions, scaling, reversal, splitting.
//! * [`JacobiParam`] — `sn, cn, dn, am` and `D = ∫sn²` for `m ∈ [0, 1]`.
//! * [`Pose`], [`CurveState`], [`ArcLengthCurve`] — what every curve of the
//!   workspace shares (a segment or a spline): output and geometry queries
//!   are written against the trait.
//!
//! ```
//! use truespline_core::{Elastica, Pose};
//! // Horn's rectangular elastica (σ = 0) starting at an inflection point.
//! let c = Elastica::new(Pose::new(0.0, 0.0, 0.0), 0.0, 0.0, 1.0, 2.0).unwrap();
//! let end = c.end();
//! assert!(c.is_inflectional() && (c.parameter() - 0.5).abs() < 1e-15);
//! // BW eq. 10, κ(s) − κ(0) = −½(κ_m² − σ)⟨C'(φ+ϑ), x(s) − x(0)⟩, here with
//! // κ_m² − σ = 2 and φ = π/2, says κ(s) = x(s); eq. 12 says E(s) = 2 y(s).
//! assert!((end.kappa - end.x).abs() < 1e-14 && (end.energy - 2.0 * end.y).abs() < 1e-14);
//! ```

mod curve;
mod elastica;
mod error;
mod jacobi;
mod numeric;

pub use curve::{check_sample_count, ArcLengthCurve, BBox, CurveState, Extremum, Pose, MAX_LISTED, MAX_SAMPLES};
pub use elastica::{Elastica, Regime};
pub use error::Error;
pub use jacobi::{JacobiParam, JacobiValues, MAX_HALF_PERIODS};
pub use numeric::{check_poses, golden_min, wrap_angle, ChordFrame};
