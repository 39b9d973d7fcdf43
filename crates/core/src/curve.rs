//! What every curve of the workspace shares, whatever its shape: a pose,
//! the state at one arc length, the arc-length-parametrised capability that
//! output and geometry queries need ([`ArcLengthCurve`]), the box and
//! curvature extrema they report, and the limits on how much one query may
//! return.

use crate::error::Error;

/// Most samples one call may ask for (56 bytes each): beyond it the memory
/// would run out, so the call is refused instead.
pub const MAX_SAMPLES: usize = 50_000_000;

/// `n` in `2..=MAX_SAMPLES`: the one check of every sampling call.
///
/// # Errors
/// [`Error::OutOfRange`] naming `n`.
pub fn check_sample_count(n: usize) -> Result<(), Error> {
    if (2..=MAX_SAMPLES).contains(&n) {
        Ok(())
    } else {
        Err(Error::OutOfRange { name: "n", value: n as f64, expected: "n >= 2 samples and at most 5e7" })
    }
}

/// Most critical points (inflections, extrema, bounding-box touch points)
/// one query lists; beyond it the query returns an error rather than a
/// list too long to use.
pub const MAX_LISTED: usize = 1 << 20;

/// A position and a tangent direction (angle in radians, counter-clockwise
/// from the x axis).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// x coordinate.
    pub x: f64,
    /// y coordinate.
    pub y: f64,
    /// Tangent angle θ in radians.
    pub theta: f64,
}

impl Pose {
    /// A pose from its coordinates and tangent angle (radians).
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Pose { x, y, theta }
    }
}

/// Everything about the curve at one arc length `s`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CurveState {
    /// Arc length from the start.
    pub s: f64,
    /// Point `x(s)`.
    pub x: f64,
    /// Point `y(s)`.
    pub y: f64,
    /// Tangent angle `θ(s) = θ0 + ψ(s)`, continuous (not wrapped).
    pub theta: f64,
    /// Curvature `κ(s)`.
    pub kappa: f64,
    /// Curvature derivative `κ'(s)`.
    pub dkappa: f64,
    /// Energy function `E(s) = ∫₀ˢ κ²` (BW section 2).
    pub energy: f64,
}

/// A curve parametrised by arc length on `[0, length]`: the one capability
/// that curve output (Bézier fitting, SVG, polylines) needs.
pub trait ArcLengthCurve {
    /// Total arc length `L ≥ 0`.
    fn length(&self) -> f64;
    /// The state at arc length `s`.
    fn state_at(&self, s: f64) -> Result<CurveState, Error>;
    /// An arc length `T > 0` over which the curve repeats by a translation:
    /// `x(s + T) = x(s) + x(T) − x(0)`, `θ(s + T) ≡ θ(s) (mod 2π)`, if it
    /// has one. Fitters and bounds do one period's work and repeat it.
    fn translation_period(&self) -> Option<f64> {
        None
    }
    /// The arc lengths in `(0, L)`, increasing, where the tangent may jump
    /// (a spline's corners): bounds that take the tangent as continuous
    /// hold between them, so queries never let a cell span one.
    fn breaks(&self) -> Vec<f64> {
        Vec::new()
    }
}

/// A curvature extremum inside a segment: `κ'(s) = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// Arc length.
    pub s: f64,
    /// `κ(s)`.
    pub kappa: f64,
    /// `true` where |κ| is largest (`|κ| = |κ_m|`), `false` at a minimum of |κ|.
    pub is_max: bool,
}

/// Axis-aligned bounding box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BBox {
    /// Smallest x.
    pub x_min: f64,
    /// Smallest y.
    pub y_min: f64,
    /// Largest x.
    pub x_max: f64,
    /// Largest y.
    pub y_max: f64,
}
