//! Small numerical helpers shared by every crate: angle wrapping, the
//! chord frame of two poses, and golden-section search. Each exists once
//! here so the solvers and the output fitter agree on conventions.

use crate::{Error, Pose};
use std::f64::consts::{PI, TAU};

/// `a` wrapped to `(−π, π]`: the representative of `a mod 2π` nearest 0.
///
/// ```
/// use truespline_core::wrap_angle;
/// use std::f64::consts::PI;
/// assert_eq!(wrap_angle(3.0 * PI), PI);
/// assert!((wrap_angle(-0.5 - 4.0 * PI) + 0.5).abs() < 1e-15);
/// ```
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(TAU);
    if w > PI {
        w - TAU
    } else {
        w
    }
}

/// Two poses in the frame of their chord: chord length `d = |x1 − x0|`,
/// its direction `φ`, and the tangent angles relative to it,
/// `ψ0 = θ0 − φ`, `ψ1 = θ1 − φ`, wrapped to `(−π, π]` (Bruckstein &
/// Netravali's Ψ0, ΨN; Brunnett–Wendt normalise the same chord to unit
/// length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChordFrame {
    /// Chord length `d > 0`.
    pub chord: f64,
    /// Direction of the chord, `atan2(y1 − y0, x1 − x0)`.
    pub phi: f64,
    /// Start tangent angle relative to the chord.
    pub psi0: f64,
    /// End tangent angle relative to the chord.
    pub psi1: f64,
}

impl ChordFrame {
    /// The chord frame of `start → end`, after the one check every
    /// two-pose problem makes: all six numbers finite and the end point
    /// distinct from the start point (the chord above the rounding level of
    /// the coordinates' size, relative 1e-300, so that `d` is a number).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the coordinate; [`Error::OutOfRange`]
    /// (`end`) for coincident points or a coordinate beyond 1e100
    /// (`MAX_COORDINATE`).
    pub fn new(start: Pose, end: Pose) -> Result<Self, Error> {
        check_poses(start, end)?;
        let size = start.x.abs().max(start.y.abs()).max(end.x.abs()).max(end.y.abs());
        if size > MAX_COORDINATE {
            return Err(Error::OutOfRange {
                name: "end",
                value: size,
                expected:
                    "coordinates of at most 1e100 in magnitude (the curves' lengths and energies must stay finite)",
            });
        }
        let (dx, dy) = (end.x - start.x, end.y - start.y);
        let chord = dx.hypot(dy);
        if !(chord > 0.0) || chord < 1e-300 * (start.x.abs() + start.y.abs()).max(1.0) {
            return Err(Error::OutOfRange {
                name: "end",
                value: chord,
                expected: "an end point different from the start point",
            });
        }
        let phi = dy.atan2(dx);
        Ok(ChordFrame { chord, phi, psi0: wrap_angle(start.theta - phi), psi1: wrap_angle(end.theta - phi) })
    }
}

/// Largest coordinate of a two-pose problem: its curves, up to 1e12 chords
/// long at the extremes of the solvers' ranges, keep lengths, squared
/// lengths and energies finite.
pub const MAX_COORDINATE: f64 = 1e100;

/// Every coordinate of `start` and `end` finite, or the first that is not,
/// named (`start.x` … `end.theta`).
///
/// # Errors
/// [`Error::NonFinite`].
pub fn check_poses(start: Pose, end: Pose) -> Result<(), Error> {
    let named = [
        ("start.x", start.x),
        ("start.y", start.y),
        ("start.theta", start.theta),
        ("end.x", end.x),
        ("end.y", end.y),
        ("end.theta", end.theta),
    ];
    match named.iter().find(|(_, v)| !v.is_finite()) {
        Some((name, _)) => Err(Error::NonFinite { name }),
        None => Ok(()),
    }
}

/// `1/φ = (√5 − 1)/2`, the golden-section ratio.
const INV_PHI: f64 = 0.618_033_988_749_894_8;

/// Golden-section search for a minimum of `g` on `[lo, hi]`: `steps`
/// shrinks of the bracket by `1/φ` each (after n steps it is
/// `0.618ⁿ·(hi − lo)` wide). `g` may stop the search by returning `Err`
/// (an undefined value, or a caller's early exit such as a sign change).
/// Returns the better interior point and its value.
///
/// ```
/// use truespline_core::golden_min;
/// let (x, v) = golden_min(|t: f64| Ok::<_, ()>((t - 0.3).powi(2)), 0.0, 1.0, 60).unwrap();
/// assert!((x - 0.3).abs() < 1e-8 && v < 1e-16);
/// ```
///
/// # Errors
/// The first error `g` returns.
pub fn golden_min<E>(
    mut g: impl FnMut(f64) -> Result<f64, E>,
    lo: f64,
    hi: f64,
    steps: usize,
) -> Result<(f64, f64), E> {
    let (mut lo, mut hi) = (lo, hi);
    let (mut x1, mut x2) = (hi - INV_PHI * (hi - lo), lo + INV_PHI * (hi - lo));
    let (mut f1, mut f2) = (g(x1)?, g(x2)?);
    for _ in 0..steps {
        if f1 < f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - INV_PHI * (hi - lo);
            f1 = g(x1)?;
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + INV_PHI * (hi - lo);
            f2 = g(x2)?;
        }
    }
    Ok(if f1 < f2 { (x1, f1) } else { (x2, f2) })
}
