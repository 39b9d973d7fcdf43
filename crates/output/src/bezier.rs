//! Cubic Bézier approximation of an arc-length curve within a distance
//! tolerance.
//!
//! Each piece interpolates the curve's end points and end tangent
//! *directions* (G¹); the two handle lengths are the least-squares fit to
//! interior samples with Newton re-parametrisation (Schneider, "An algorithm
//! for automatically fitting digitized curves", Graphics Gems 1990). The
//! pieces are chosen greedily — each as long as the tolerance allows, found
//! by bisection on its end — which gives the fewest pieces whenever a
//! sub-piece of a fitting piece also fits. The distance of every piece is
//! measured both ways (curve samples to the Bézier and Bézier samples to the
//! curve) at [`CHECK_SAMPLES`] points each.

use truespline_core::{ArcLengthCurve, CurveState, Error};

/// Most pieces one fit may produce; a tolerance that needs more is refused.
pub const MAX_SEGMENTS: usize = 100_000;
/// Interior samples used for the least-squares handle fit.
const FIT_SAMPLES: usize = 16;
/// Points per direction used to measure a piece's distance.
const CHECK_SAMPLES: usize = 48;
/// Alternations of handle fit and re-parametrisation.
const FIT_ROUNDS: usize = 4;
/// Newton steps for a nearest point (each side of the distance check).
const NEWTON_STEPS: usize = 6;
/// Bisection steps when searching the longest piece that fits.
const LONGEST_PIECE_STEPS: usize = 40;

/// A cubic Bézier segment `B(t) = Σ C(3,i) (1−t)^{3−i} t^i p_i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CubicBez {
    /// Control points.
    pub p: [[f64; 2]; 4],
}

impl CubicBez {
    /// Point at parameter `t ∈ [0, 1]`.
    pub fn eval(&self, t: f64) -> [f64; 2] {
        let mt = 1.0 - t;
        let w = [mt * mt * mt, 3.0 * mt * mt * t, 3.0 * mt * t * t, t * t * t];
        let mut out = [0.0; 2];
        for (wi, pi) in w.iter().zip(&self.p) {
            out[0] += wi * pi[0];
            out[1] += wi * pi[1];
        }
        out
    }
    /// First and second derivative at `t`.
    fn derivs(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        let p = &self.p;
        let mt = 1.0 - t;
        let mut d1 = [0.0; 2];
        let mut d2 = [0.0; 2];
        for k in 0..2 {
            d1[k] = 3.0 * (mt * mt * (p[1][k] - p[0][k]) + 2.0 * mt * t * (p[2][k] - p[1][k]) + t * t * (p[3][k] - p[2][k]));
            d2[k] = 6.0 * (mt * (p[2][k] - 2.0 * p[1][k] + p[0][k]) + t * (p[3][k] - 2.0 * p[2][k] + p[1][k]));
        }
        (d1, d2)
    }
}

/// A chain of cubic pieces approximating a curve, with the measured
/// largest distance between the two.
#[derive(Debug, Clone, PartialEq)]
pub struct BezierPath {
    /// Start point (also `segments[0].p[0]` when there are segments).
    pub start: [f64; 2],
    /// The pieces, in order; `segments[i].p[3] == segments[i+1].p[0]`.
    pub segments: Vec<CubicBez>,
    /// Largest distance measured between curve and path (≤ the tolerance).
    pub max_error: f64,
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}
fn pt(st: &CurveState) -> [f64; 2] {
    [st.x, st.y]
}

/// The G¹ cubic on `[a, b]` with handle lengths fitted to the curve.
fn fit_piece<C: ArcLengthCurve>(curve: &C, a: &CurveState, b: &CurveState) -> Result<CubicBez, Error> {
    let (p0, p3) = (pt(a), pt(b));
    let t0 = [a.theta.cos(), a.theta.sin()];
    let t1 = [b.theta.cos(), b.theta.sin()];
    let chord = dist(p0, p3);
    let h = b.s - a.s;
    let mut samples = [[0.0; 2]; FIT_SAMPLES];
    let mut ts = [0.0; FIT_SAMPLES];
    for (j, (q, t)) in samples.iter_mut().zip(ts.iter_mut()).enumerate() {
        *t = (j + 1) as f64 / (FIT_SAMPLES + 1) as f64;
        *q = pt(&curve.state_at(a.s + *t * h)?);
    }
    // Start from the handle length of a circular arc of the same turning,
    // (4/3)·tan(Δθ/4)·radius, which is exact for circles.
    let turn = (b.theta - a.theta).abs();
    let arc_guess = if turn > 1e-6 && turn < 3.0 { 4.0 / 3.0 * (turn / 4.0).tan() * h / turn } else { h / 3.0 };
    let build = |al: f64, be: f64| CubicBez {
        p: [p0, [p0[0] + al * t0[0], p0[1] + al * t0[1]], [p3[0] - be * t1[0], p3[1] - be * t1[1]], p3],
    };
    let mut bez = build(arc_guess, arc_guess);
    for _ in 0..FIT_ROUNDS {
        // Least squares for (α, β): B(t) = fixed(t) + α b1 t0 − β b2 t1.
        let (mut c00, mut c01, mut c11, mut x0, mut x1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (q, &t) in samples.iter().zip(&ts) {
            let mt = 1.0 - t;
            let (b0, b1, b2, b3) = (mt * mt * mt, 3.0 * mt * mt * t, 3.0 * mt * t * t, t * t * t);
            let a1 = [b1 * t0[0], b1 * t0[1]];
            let a2 = [-b2 * t1[0], -b2 * t1[1]];
            let fixed = [(b0 + b1) * p0[0] + (b2 + b3) * p3[0], (b0 + b1) * p0[1] + (b2 + b3) * p3[1]];
            let r = sub(*q, fixed);
            c00 += dot(a1, a1);
            c01 += dot(a1, a2);
            c11 += dot(a2, a2);
            x0 += dot(a1, r);
            x1 += dot(a2, r);
        }
        let det = c00 * c11 - c01 * c01;
        let (al, be) = if det.abs() > 1e-12 * c00 * c11 { ((x0 * c11 - x1 * c01) / det, (c00 * x1 - c01 * x0) / det) } else { (f64::NAN, f64::NAN) };
        // Handles must point forward and stay shorter than the arc.
        let ok = |v: f64| v.is_finite() && v > 1e-9 * h && v < h.max(chord);
        bez = if ok(al) && ok(be) { build(al, be) } else { build(arc_guess, arc_guess) };
        for (q, t) in samples.iter().zip(ts.iter_mut()) {
            *t = nearest_t(&bez, *q, *t);
        }
    }
    Ok(bez)
}

/// Parameter of the point of `bez` nearest to `q`, by Newton from `t`.
fn nearest_t(bez: &CubicBez, q: [f64; 2], mut t: f64) -> f64 {
    for _ in 0..NEWTON_STEPS {
        let d = sub(bez.eval(t), q);
        let (d1, d2) = bez.derivs(t);
        let f = dot(d, d1);
        let fp = dot(d1, d1) + dot(d, d2);
        if fp <= 0.0 || !fp.is_finite() {
            break;
        }
        t = (t - f / fp).clamp(0.0, 1.0);
    }
    t
}

/// Distance of `q` to the curve near arc length `s` (Newton on
/// `(x(s) − q)·T(s) = 0`, kept inside `[lo, hi]`).
fn curve_distance<C: ArcLengthCurve>(curve: &C, q: [f64; 2], mut s: f64, lo: f64, hi: f64) -> Result<f64, Error> {
    let mut st = curve.state_at(s)?;
    for _ in 0..NEWTON_STEPS {
        let d = sub(pt(&st), q);
        let (tc, ts) = (st.theta.cos(), st.theta.sin());
        let f = d[0] * tc + d[1] * ts;
        // d/ds[(x − q)·T] = 1 + (x − q)·N κ.
        let fp = 1.0 + (-d[0] * ts + d[1] * tc) * st.kappa;
        if fp <= 0.1 {
            break;
        }
        s = (s - f / fp).clamp(lo, hi);
        st = curve.state_at(s)?;
    }
    Ok(dist(pt(&st), q))
}

/// Largest distance between the curve on `[a, b]` and `bez`, both ways.
fn piece_error<C: ArcLengthCurve>(curve: &C, a: f64, b: f64, bez: &CubicBez) -> Result<f64, Error> {
    let mut worst: f64 = 0.0;
    for j in 1..CHECK_SAMPLES {
        let t = j as f64 / CHECK_SAMPLES as f64;
        let q = pt(&curve.state_at(a + t * (b - a))?);
        let tb = nearest_t(bez, q, t);
        worst = worst.max(dist(bez.eval(tb), q));
        let pb = bez.eval(t);
        worst = worst.max(curve_distance(curve, pb, a + t * (b - a), a, b)?);
    }
    Ok(worst)
}

/// Fit `curve` by cubic Bézier pieces whose distance from the curve is at
/// most `tol` (absolute, in the curve's units).
///
/// # Errors
/// [`Error::OutOfRange`] if `tol` is not positive, or if more than
/// [`MAX_SEGMENTS`] pieces would be needed (a tolerance below rounding).
pub fn fit_bezier<C: ArcLengthCurve>(curve: &C, tol: f64) -> Result<BezierPath, Error> {
    if !tol.is_finite() {
        return Err(Error::NonFinite { name: "tol" });
    }
    if tol <= 0.0 {
        return Err(Error::OutOfRange { name: "tol", value: tol, expected: "tol > 0" });
    }
    let l = curve.length();
    let first = curve.state_at(0.0)?;
    let mut path = BezierPath { start: pt(&first), segments: Vec::new(), max_error: 0.0 };
    if l == 0.0 {
        return Ok(path);
    }
    let mut a = first;
    let mut guess = l;
    while a.s < l {
        if path.segments.len() >= MAX_SEGMENTS {
            return Err(Error::OutOfRange { name: "tol", value: tol, expected: "a tolerance reachable with at most 100000 Bezier pieces" });
        }
        let try_end = |e: f64| -> Result<(CubicBez, f64, CurveState), Error> {
            let b = curve.state_at(e)?;
            let bez = fit_piece(curve, &a, &b)?;
            let err = piece_error(curve, a.s, e, &bez)?;
            Ok((bez, err, b))
        };
        // Longest piece from a: from the last piece's length, double while it
        // fits, then bisect between the longest fit and the shortest miss.
        let mut e = (a.s + guess).min(l);
        let mut best = None;
        let mut miss = None;
        for _ in 0..LONGEST_PIECE_STEPS {
            let cand = try_end(e)?;
            if cand.1 <= tol {
                best = Some(cand);
                if e >= l {
                    break;
                }
            } else {
                miss = Some(e);
            }
            let lo = best.as_ref().map_or(a.s, |c| c.2.s);
            e = match miss {
                None => (a.s + 2.0 * (e - a.s)).min(l),
                Some(hi) if hi - lo > 0.02 * (lo - a.s) || best.is_none() => 0.5 * (lo + hi),
                Some(_) => break,
            };
        }
        let Some(best) = best else {
            return Err(Error::OutOfRange { name: "tol", value: tol, expected: "a tolerance above the rounding level of the curve" });
        };
        let (bez, err, b) = best;
        guess = (b.s - a.s) * 1.5;
        path.max_error = path.max_error.max(err);
        path.segments.push(bez);
        a = b;
    }
    Ok(path)
}
