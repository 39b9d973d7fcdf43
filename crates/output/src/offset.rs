//! The parallel curve at signed distance `d`, `o(s) = x(s) + d·n(s)` (`n`
//! the left normal), as cubic Béziers within a tolerance, with its cusps.
//!
//! `o'(s) = (1 − dκ(s))·t(s)`: the offset is regular where `1 − dκ ≠ 0` and
//! has a cusp where the radius of curvature equals `d` (`κ = 1/d`); there
//! its direction reverses (or, at a double root, only its speed vanishes).
//! The cusps are the zeros of `g = 1 − dκ`, isolated with the bound
//! `|g'| = |d κ'| ≤ |d| κ'_max` (a cell of half-width `w` with `|g(m)| >
//! |d| κ'_max w` has none) and refined by bisection. Between cusps the
//! offset is parametrised by its own arc length `σ = ±[(s − s_a) − d(θ(s)
//! − θ(s_a))]` (the integral of `|1 − dκ|`), its tangent angle is `θ` (or
//! `θ + π` where `1 − dκ < 0`) and its curvature `κ/|1 − dκ|`; each piece
//! is fitted by [`fit_bezier`] like any arc-length curve, so the tolerance
//! is measured against the true offset, and no piece spans a cusp.

use crate::bezier::{fit_bezier, BezierPath};
use truespline_core::{ArcLengthCurve, CurveState, Error};

/// Bisection steps refining a cusp (to the spacing of doubles).
const CUSP_STEPS: usize = 64;
/// Most cells of the cusp search.
const MAX_CUSP_CELLS: usize = 1 << 20;
/// Most periods of κ an offset may span: one period is computed and
/// repeated, and this bounds the answer's size (refused at once beyond).
pub const MAX_OFFSET_PERIODS: f64 = 10000.0;
/// Newton/bisection steps inverting `σ(s)`.
const INVERT_STEPS: usize = 80;

/// The offset of a curve: the regular pieces between cusps, each a Bézier
/// path within the tolerance, and the arc lengths `s` (on the base curve)
/// of the cusps.
#[derive(Debug, Clone, PartialEq)]
pub struct Offset {
    /// The pieces between consecutive cusps (and the ends), in order.
    pub pieces: Vec<BezierPath>,
    /// Arc lengths on the base curve where `κ = 1/d`.
    pub cusps: Vec<f64>,
}

/// One regular piece of the offset on `[a, b]` of the base curve.
struct Piece<'c, C> {
    base: &'c C,
    d: f64,
    a: f64,
    b: f64,
    /// Sign of `1 − dκ` on the piece.
    sign: f64,
    theta_a: f64,
    length: f64,
}

impl<C: ArcLengthCurve> Piece<'_, C> {
    fn sigma(&self, st: &CurveState) -> f64 {
        self.sign * ((st.s - self.a) - self.d * (st.theta - self.theta_a))
    }
}

impl<C: ArcLengthCurve> ArcLengthCurve for Piece<'_, C> {
    fn length(&self) -> f64 {
        self.length
    }
    fn state_at(&self, sigma: f64) -> Result<CurveState, Error> {
        // σ(s) is increasing on the piece: Newton (σ' = |1 − dκ|) kept in
        // a bracket by bisection.
        let (mut lo, mut hi) = (self.a, self.b);
        let mut s = self.a + (self.b - self.a) * (sigma / self.length.max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
        let mut st = self.base.state_at(s)?;
        for _ in 0..INVERT_STEPS {
            let f = self.sigma(&st) - sigma;
            if f == 0.0 {
                break;
            }
            if f > 0.0 {
                hi = s;
            } else {
                lo = s;
            }
            let speed = (1.0 - self.d * st.kappa).abs();
            let mut next = s - f / speed;
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - s).abs() <= 1e-16 * (1.0 + s.abs()) {
                break;
            }
            s = next;
            st = self.base.state_at(s)?;
        }
        let (sn, cs) = st.theta.sin_cos();
        let g = 1.0 - self.d * st.kappa;
        Ok(CurveState {
            s: sigma,
            x: st.x - self.d * sn,
            y: st.y + self.d * cs,
            theta: if self.sign > 0.0 { st.theta } else { st.theta + std::f64::consts::PI },
            kappa: st.kappa / g.abs().max(f64::MIN_POSITIVE),
            dkappa: 0.0,
            energy: 0.0,
        })
    }
}

/// Zeros of `1 − dκ(s)` on `[0, L]`, sorted.
fn cusps<C: ArcLengthCurve>(curve: &C, d: f64, dkappa_max: f64) -> Result<Vec<f64>, Error> {
    let g = |s: f64| -> Result<f64, Error> { Ok(1.0 - d * curve.state_at(s)?.kappa) };
    let len = curve.length();
    let slope = d.abs() * dkappa_max;
    let mut out = Vec::new();
    let mut stack = vec![(0.0, len, g(0.0)?, g(len)?)];
    let mut cells = 0usize;
    while let Some((a, b, ga, gb)) = stack.pop() {
        cells += 1;
        if cells > MAX_CUSP_CELLS {
            return Err(Error::OutOfRange {
                name: "d",
                value: d,
                expected: "an offset distance whose cusps can be isolated (the curvature touches 1/d along an arc)",
            });
        }
        let m = 0.5 * (a + b);
        let gm = g(m)?;
        if gm.abs() > slope * 0.5 * (b - a) {
            continue;
        }
        if b - a <= 1e-12 * len.max(1.0) {
            // A root (a sign change or a touch of 1/d) to the resolution.
            if ga * gb <= 0.0 || gm.abs() <= 1e-12 {
                out.push(refine(&g, a, b, ga)?);
            }
            continue;
        }
        stack.push((m, b, gm, gb));
        stack.push((a, m, ga, gm));
    }
    // A cusp at an end (to the resolution) is at the end.
    let snap = 1e-9 * len.max(1.0);
    for s in &mut out {
        if *s < snap {
            *s = 0.0;
        } else if len - *s < snap {
            *s = len;
        }
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|x, y| (*x - *y).abs() <= snap);
    Ok(out)
}

fn refine(g: &dyn Fn(f64) -> Result<f64, Error>, a: f64, b: f64, ga: f64) -> Result<f64, Error> {
    let (mut lo, mut hi, mut glo) = (a, b, ga);
    for _ in 0..CUSP_STEPS {
        let m = 0.5 * (lo + hi);
        let gm = g(m)?;
        if (gm > 0.0) == (glo > 0.0) {
            (lo, glo) = (m, gm);
        } else {
            hi = m;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The offset of `curve` at signed distance `d` (left of the direction of
/// travel for `d > 0`) within `tol`; `dkappa_max ≥ |κ'|` on the curve.
///
/// A curve with a [`translation_period`](ArcLengthCurve::translation_period)
/// `T` and `k ≥ 2` whole periods has an offset that repeats by the same
/// translations (the normal at `s + T` is the normal at `s`): the offset of
/// `[0, T]` is computed once and moved by `x(jT) − x(0)`, the rest from
/// `[0, L − kT]`; pieces that meet at a period's end without a cusp are
/// joined.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for bad `d`, `tol`, or a
/// curve of more than [`MAX_OFFSET_PERIODS`] periods; as [`fit_bezier`] for
/// each piece.
pub fn offset<C: ArcLengthCurve>(curve: &C, d: f64, dkappa_max: f64, tol: f64) -> Result<Offset, Error> {
    for (name, v) in [("d", d), ("tol", tol), ("dkappa_max", dkappa_max)] {
        if !v.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    let len = curve.length();
    let Some(t) = curve.translation_period().filter(|t| len / t >= 2.0) else {
        return offset_direct(curve, d, dkappa_max, tol);
    };
    if len / t > MAX_OFFSET_PERIODS {
        return Err(Error::OutOfRange {
            name: "length",
            value: len,
            expected: "a curve of at most 10000 periods of its curvature to offset (split it)",
        });
    }
    let copies = (len / t).floor();
    let one = offset_direct(&Window { base: curve, length: t }, d, dkappa_max, tol)?;
    let rest_len = (len - copies * t).max(0.0);
    let rest = offset_direct(&Window { base: curve, length: rest_len }, d, dkappa_max, tol)?;
    let origin = curve.state_at(0.0)?;
    let mut out = Offset { pieces: Vec::new(), cusps: Vec::new() };
    for j in 0..=copies as usize {
        let (part, span) = if (j as f64) < copies { (&one, t) } else { (&rest, rest_len) };
        if span == 0.0 {
            continue;
        }
        let at = curve.state_at(j as f64 * t)?;
        let shift = [at.x - origin.x, at.y - origin.y];
        let s0 = j as f64 * t;
        // A cusp at a period's start joins nothing across it.
        let joined = !out.cusps.last().is_some_and(|c| *c == s0) && !part.cusps.first().is_some_and(|c| *c == 0.0);
        for (i, piece) in part.pieces.iter().enumerate() {
            let mut moved = moved_path(piece, shift);
            match out.pieces.last_mut() {
                Some(last) if i == 0 && joined => {
                    if let (Some(end), Some(first)) = (last.segments.last(), moved.segments.first_mut()) {
                        first.p[0] = end.p[3]; // exactly continuous across the period's end
                    }
                    last.segments.extend(moved.segments);
                    last.max_error = last.max_error.max(moved.max_error);
                }
                _ => out.pieces.push(moved),
            }
        }
        for c in &part.cusps {
            if out.cusps.last() != Some(&(s0 + c)) {
                out.cusps.push(s0 + c);
            }
        }
    }
    Ok(out)
}

/// Tangent jumps up to this (radians) count as a smooth joint of a chain.
const CORNER: f64 = 1e-9;

/// The offset of a chain of curves that meet end to start (a spline's
/// segments; `closed`: the last ends where the first starts), each by
/// [`offset`]. At a smooth joint the pieces continue one another. At a
/// corner, a tangent jump `Δθ`, the offsets of the two sides are `2|d
/// sin(Δθ/2)|` apart: on the side where they open (`d·Δθ < 0`) the circular
/// arc of radius `|d|` about the joint, the offset of the corner as the limit
/// of a rounded one, closes the gap (a round join); on the other side the
/// two offsets cross, and the next piece starts anew. Cusps are given in
/// arc length along the chain.
///
/// # Errors
/// As [`offset`] and [`fit_bezier`]; [`Error::OutOfRange`] for an empty chain.
pub fn offset_chain<C: ArcLengthCurve>(
    curves: &[C],
    closed: bool,
    d: f64,
    dkappa_max: f64,
    tol: f64,
) -> Result<Offset, Error> {
    if curves.is_empty() {
        return Err(Error::OutOfRange { name: "curves", value: 0.0, expected: "at least one curve to offset" });
    }
    let mut out = Offset { pieces: Vec::new(), cusps: Vec::new() };
    let mut s0 = 0.0;
    // Whether the next curve's first piece continues the last piece of `out`.
    let mut join = false;
    for (i, c) in curves.iter().enumerate() {
        let part = offset(c, d, dkappa_max, tol)?;
        let len = c.length();
        let cusp_at_start = part.cusps.first() == Some(&0.0);
        for (k, piece) in part.pieces.into_iter().enumerate() {
            append(&mut out.pieces, piece, k == 0 && join && !cusp_at_start);
        }
        for cusp in part.cusps {
            if out.cusps.last() != Some(&(s0 + cusp)) {
                out.cusps.push(s0 + cusp);
            }
        }
        s0 += len;
        let next = match curves.get(i + 1) {
            Some(n) => n,
            None if closed => &curves[0],
            None => break,
        };
        let (e, b) = (c.state_at(len)?, next.state_at(0.0)?);
        let turn =
            (b.theta - e.theta + std::f64::consts::PI).rem_euclid(2.0 * std::f64::consts::PI) - std::f64::consts::PI;
        let cusp_at_end = out.cusps.last() == Some(&s0);
        join = turn.abs() <= CORNER && !cusp_at_end;
        if turn.abs() > CORNER && d * turn < 0.0 && d != 0.0 {
            // The round join: a circle (an elastica with κ0² = σ, κ0' = 0).
            let (sn, cs) = e.theta.sin_cos();
            let start = truespline_core::Pose::new(e.x - d * sn, e.y + d * cs, e.theta);
            let kappa = turn.signum() / d.abs();
            let arc = truespline_core::Elastica::new(start, kappa * kappa, kappa, 0.0, d.abs() * turn.abs())?;
            append(&mut out.pieces, fit_bezier(&arc, tol)?, true);
            join = i + 1 < curves.len();
        }
    }
    Ok(out)
}

/// `piece` added to `pieces`: continuing the last one (its first point set
/// to the last one's end, so the path is exactly continuous) or as a new one.
fn append(pieces: &mut Vec<BezierPath>, mut piece: BezierPath, continues: bool) {
    match pieces.last_mut() {
        Some(last) if continues => {
            let end = last.segments.last().map_or(last.start, |b| b.p[3]);
            if let Some(first) = piece.segments.first_mut() {
                first.p[0] = end;
            }
            last.segments.extend(piece.segments);
            last.max_error = last.max_error.max(piece.max_error);
        }
        _ => pieces.push(piece),
    }
}

/// `path` moved by `shift`.
fn moved_path(path: &BezierPath, shift: [f64; 2]) -> BezierPath {
    let mv = |p: [f64; 2]| [p[0] + shift[0], p[1] + shift[1]];
    BezierPath {
        start: mv(path.start),
        segments: path.segments.iter().map(|b| crate::CubicBez { p: b.p.map(mv) }).collect(),
        max_error: path.max_error,
    }
}

/// The first `length` of a curve, as a curve (without its period).
struct Window<'c, C> {
    base: &'c C,
    length: f64,
}

impl<C: ArcLengthCurve> ArcLengthCurve for Window<'_, C> {
    fn length(&self) -> f64 {
        self.length
    }
    fn state_at(&self, s: f64) -> Result<CurveState, Error> {
        self.base.state_at(s)
    }
}

/// [`offset`] without the use of a period.
fn offset_direct<C: ArcLengthCurve>(curve: &C, d: f64, dkappa_max: f64, tol: f64) -> Result<Offset, Error> {
    let len = curve.length();
    let cuts = cusps(curve, d, dkappa_max)?;
    let mut ends = vec![0.0];
    ends.extend(cuts.iter().copied().filter(|s| *s > 0.0 && *s < len));
    ends.push(len);
    let mut pieces = Vec::new();
    for w in ends.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(b > a) {
            continue;
        }
        let (sa, sb, sm) = (curve.state_at(a)?, curve.state_at(b)?, curve.state_at(0.5 * (a + b))?);
        let sign = if 1.0 - d * sm.kappa >= 0.0 { 1.0 } else { -1.0 };
        let length = sign * ((b - a) - d * (sb.theta - sa.theta));
        let piece = Piece { base: curve, d, a, b, sign, theta_a: sa.theta, length: length.max(0.0) };
        if piece.length > 0.0 {
            pieces.push(fit_bezier(&piece, tol)?);
        }
    }
    Ok(Offset { pieces, cusps: cuts })
}
