//! The spline problem and its validation: knots, closure, clamps, corners
//! and the energy, checked once.

use super::MAX_KNOTS;
use crate::model::Model;
use truespline_core::Error;

/// A knot closer than this (relative to the size of the coordinates) to its
/// neighbour is refused: the chord would be rounding noise.
pub(super) const COINCIDENT: f64 = 1e-12;

/// A validated spline problem.
#[derive(Debug, Clone, PartialEq)]
pub struct SplineProblem {
    /// Knot positions in order.
    pub knots: Vec<[f64; 2]>,
    /// Whether the last knot joins the first.
    pub closed: bool,
    /// A given tangent angle (radians) per knot, `None` where free.
    pub tangents: Vec<Option<f64>>,
    /// Whether each knot is a corner.
    pub corners: Vec<bool>,
    /// The energy: tension, free length, fixed total length or
    /// scale-invariant ([`Model`]).
    pub model: Model,
}

impl SplineProblem {
    /// The problem after every check on its data: 2 to [`MAX_KNOTS`] knots
    /// (3 for a closed spline), finite, consecutive knots distinct,
    /// `tangents` empty or one per knot (finite or `None`), corners interior
    /// knots (any knot when closed) without a tangent, σ finite and ≥ 0, a
    /// total length finite and longer than the polygon through the knots.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`], [`Error::OutOfBounds`]
    /// or [`Error::Knot`] saying which value and why.
    pub fn new(
        knots: Vec<[f64; 2]>,
        closed: bool,
        tangents: Vec<Option<f64>>,
        corners: &[usize],
        model: Model,
    ) -> Result<Self, Error> {
        let n = knots.len();
        let least = if closed { 3 } else { 2 };
        if n < least || n > MAX_KNOTS {
            return Err(Error::OutOfBounds { name: "knots", value: n as f64, lo: least as f64, hi: MAX_KNOTS as f64 });
        }
        if knots.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { name: "points" });
        }
        let tangents = if tangents.is_empty() { vec![None; n] } else { tangents };
        if tangents.len() != n {
            return Err(Error::Argument { name: "tangents", why: "tangents must have one entry (or NaN) per knot" });
        }
        if tangents.iter().flatten().any(|t| !t.is_finite()) {
            return Err(Error::NonFinite { name: "tangents" });
        }
        let mut is_corner = vec![false; n];
        for &c in corners {
            if c >= n {
                return Err(Error::OutOfBounds { name: "corner", value: c as f64, lo: 0.0, hi: (n - 1) as f64 });
            }
            if !closed && (c == 0 || c == n - 1) {
                return Err(Error::Knot { index: c, why: "a corner must be an interior knot of an open spline" });
            }
            if tangents[c].is_some() {
                return Err(Error::Knot {
                    index: c,
                    why: "a corner cannot have a tangent: give the tangent or the corner, not both",
                });
            }
            is_corner[c] = true;
        }
        let size = knots.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
        let chords = if closed { n } else { n - 1 };
        let mut polygon = 0.0;
        for i in 0..chords {
            let (a, b) = (knots[i], knots[(i + 1) % n]);
            let d = (b[0] - a[0]).hypot(b[1] - a[1]);
            if !(d > COINCIDENT * size) {
                return Err(Error::Knot {
                    index: (i + 1) % n,
                    why: "coincides with the knot before it (to the rounding of the coordinates): \
                          consecutive knots must be distinct",
                });
            }
            polygon += d;
        }
        match model {
            Model::Tension { sigma } if !sigma.is_finite() => return Err(Error::NonFinite { name: "sigma" }),
            Model::Tension { sigma } if sigma < 0.0 => {
                return Err(Error::OutOfRange { name: "sigma", value: sigma, expected: "sigma >= 0" })
            }
            Model::FixedLength { length } if !length.is_finite() => {
                return Err(Error::NonFinite { name: "total_length" })
            }
            Model::FixedLength { length } if !(length > polygon * (1.0 + 1e-12)) => {
                return Err(Error::OutOfRange {
                    name: "total_length",
                    value: length,
                    expected: "a total length longer than the polygon through the knots (the shortest curve \
                               through them)",
                })
            }
            _ => {}
        }
        Ok(SplineProblem { knots, closed, tangents, corners: is_corner, model })
    }

    /// Length of the polygon through the knots (closed: with the closing chord).
    pub fn polygon_length(&self) -> f64 {
        let n = self.knots.len();
        let chords = if self.closed { n } else { n - 1 };
        (0..chords)
            .map(|i| {
                let (a, b) = (self.knots[i], self.knots[(i + 1) % n]);
                (b[0] - a[0]).hypot(b[1] - a[1])
            })
            .sum()
    }
}
