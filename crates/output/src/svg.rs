//! SVG path data and polylines.

use crate::bezier::BezierPath;
use std::fmt::Write;
use truespline_core::{ArcLengthCurve, Error};

/// SVG path data `M x0 y0 C x1 y1 x2 y2 x3 y3 …` for a Bézier path, in the
/// curve's own coordinates (y up; flip with a transform when drawing in
/// SVG's y-down space). Numbers are the shortest decimals that round-trip.
pub fn svg_path_data(path: &BezierPath) -> String {
    let mut out = String::new();
    let Some(first) = path.segments.first() else {
        let [x, y] = path.start;
        let _ = write!(out, "M {x} {y}");
        return out;
    };
    let [x, y] = first.p[0];
    let _ = write!(out, "M {x} {y}");
    for seg in &path.segments {
        let [[x1, y1], [x2, y2], [x3, y3]] = [seg.p[1], seg.p[2], seg.p[3]];
        let _ = write!(out, " C {x1} {y1} {x2} {y2} {x3} {y3}");
    }
    out
}

/// `n ≥ 2` points at equal arc-length spacing, `s_i = iL/(n − 1)`.
///
/// # Errors
/// [`Error::OutOfRange`] for `n < 2`; evaluation errors of the curve.
pub fn polyline<C: ArcLengthCurve>(curve: &C, n: usize) -> Result<Vec<[f64; 2]>, Error> {
    if !(2..=truespline_core::MAX_SAMPLES).contains(&n) {
        return Err(Error::OutOfRange { name: "n", value: n as f64, expected: "n >= 2 points and at most 5e7" });
    }
    let l = curve.length();
    (0..n)
        .map(|i| {
            let s = if i + 1 == n { l } else { l * i as f64 / (n - 1) as f64 };
            curve.state_at(s).map(|st| [st.x, st.y])
        })
        .collect()
}
