//! Cubic Bézier approximation of an arc-length curve within a distance
//! tolerance.
//!
//! Each piece interpolates the curve's end points and end tangent
//! *directions* (G¹); the two handle lengths are the least-squares fit of
//! the normal distances of interior curve samples (Gauss–Newton). The
//! pieces are chosen greedily, each within [`LONG_ENOUGH`] of the longest the
//! tolerance allows: the next end is predicted from the error model
//! `error ∝ h⁵` (one power below the h⁶ of a circular arc, so the prediction
//! errs short), kept inside the bracket of the longest fit and the shortest
//! miss, else bisected. The distance of every piece is
//! measured both ways (curve samples to the Bézier and Bézier samples to the
//! curve) at [`CHECK_SAMPLES`] points each.

use truespline_core::{golden_min, ArcLengthCurve, CurveState, Error};

/// Most pieces one fit may produce; a tolerance that needs more is refused.
pub const MAX_SEGMENTS: usize = 100_000;

/// The default distance between the exact curve and its Bézier output
/// (SVG, DXF, pens), in the curve's units: far below any drawing's
/// resolution at the sizes the papers' examples have.
pub const BEZIER_TOL: f64 = 1e-6;
/// Interior samples used for the least-squares handle fit.
const FIT_SAMPLES: usize = 16;
/// Points per direction used to measure a piece's distance.
const CHECK_SAMPLES: usize = 48;
/// Gauss–Newton iterations of the handle fit.
const FIT_ROUNDS: usize = 8;
/// Newton steps for a nearest point (each side of the distance check).
const NEWTON_STEPS: usize = 6;
/// Golden-section steps refining the largest sampled distance (0.618^20 ≈ 1e-4 of the bracket).
const GOLDEN_STEPS: usize = 20;
/// Tries when searching the longest piece that fits.
const LONGEST_PIECE_STEPS: usize = 40;
/// A fitting piece is accepted once it is this fraction of the longest one.
const LONG_ENOUGH: f64 = 0.9;
/// Power of the piece length in the error model.
const ERROR_ORDER: f64 = 5.0;
/// Pieces fitted before the count is projected over the whole curve.
const PROJECT_AFTER: usize = 1000;
/// Tolerances below this, relative to the curve's extent, are rounding.
const TOL_FLOOR: f64 = 1e-14;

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
            d1[k] = 3.0
                * (mt * mt * (p[1][k] - p[0][k]) + 2.0 * mt * t * (p[2][k] - p[1][k]) + t * t * (p[3][k] - p[2][k]));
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

/// The G¹ cubic on `[a, b]` with handle lengths fitted to the curve: the
/// handle lengths minimise the sum of squared normal distances of
/// [`FIT_SAMPLES`] curve points from the cubic (Gauss–Newton, Jacobian by
/// differences), starting from the circular-arc handles.
fn fit_piece<C: ArcLengthCurve>(curve: &C, a: &CurveState, b: &CurveState) -> Result<CubicBez, Error> {
    let (p0, p3) = (pt(a), pt(b));
    let t0 = [a.theta.cos(), a.theta.sin()];
    let t1 = [b.theta.cos(), b.theta.sin()];
    let h = b.s - a.s;
    let mut samples = [[0.0; 2]; FIT_SAMPLES];
    let mut normals = [[0.0; 2]; FIT_SAMPLES];
    let mut ts = [0.0; FIT_SAMPLES];
    for j in 0..FIT_SAMPLES {
        ts[j] = (j + 1) as f64 / (FIT_SAMPLES + 1) as f64;
        let st = curve.state_at(a.s + ts[j] * h)?;
        samples[j] = pt(&st);
        normals[j] = [-st.theta.sin(), st.theta.cos()];
    }
    // Circular-arc handles (4/3)·tan(Δθ/4)·radius: exact for circles' G¹ data.
    let turn = (b.theta - a.theta).abs();
    let arc_guess = if turn > 1e-6 && turn < 3.0 { 4.0 / 3.0 * (turn / 4.0).tan() * h / turn } else { h / 3.0 };
    let build = |al: f64, be: f64| CubicBez {
        p: [p0, [p0[0] + al * t0[0], p0[1] + al * t0[1]], [p3[0] - be * t1[0], p3[1] - be * t1[1]], p3],
    };
    // Signed normal distances of the samples from the cubic (warm-started t).
    let residuals = |al: f64, be: f64, ts: &mut [f64; FIT_SAMPLES]| {
        let bez = build(al, be);
        let mut r = [0.0; FIT_SAMPLES];
        for j in 0..FIT_SAMPLES {
            ts[j] = nearest_t(&bez, samples[j], ts[j]);
            r[j] = dot(sub(bez.eval(ts[j]), samples[j]), normals[j]);
        }
        r
    };
    let norm2 = |r: &[f64; FIT_SAMPLES]| r.iter().map(|v| v * v).sum::<f64>();
    let (mut al, mut be) = (arc_guess, arc_guess);
    let mut r = residuals(al, be, &mut ts);
    let ok = |v: f64| v.is_finite() && v > 1e-9 * h && v < 2.0 * h;
    for _ in 0..FIT_ROUNDS {
        let d = 1e-7 * h;
        let (mut ta, mut tb) = (ts, ts);
        let ra = residuals(al + d, be, &mut ta);
        let rb = residuals(al, be + d, &mut tb);
        let (mut c00, mut c01, mut c11, mut g0, mut g1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for j in 0..FIT_SAMPLES {
            let (ja, jb) = ((ra[j] - r[j]) / d, (rb[j] - r[j]) / d);
            c00 += ja * ja;
            c01 += ja * jb;
            c11 += jb * jb;
            g0 += ja * r[j];
            g1 += jb * r[j];
        }
        let det = c00 * c11 - c01 * c01;
        if !(det > 0.0) {
            break;
        }
        let (mut da, mut db) = (-(c11 * g0 - c01 * g1) / det, -(c00 * g1 - c01 * g0) / det);
        let mut improved = false;
        for _ in 0..4 {
            let (na, nb) = (al + da, be + db);
            if ok(na) && ok(nb) {
                let mut tn = ts;
                let rn = residuals(na, nb, &mut tn);
                if norm2(&rn) < norm2(&r) {
                    (al, be, r, ts, improved) = (na, nb, rn, tn, true);
                    break;
                }
            }
            da *= 0.5;
            db *= 0.5;
        }
        if !improved {
            break;
        }
    }
    Ok(build(al, be))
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

/// Largest distance between the curve on `[a, b]` and `bez`, both ways:
/// [`CHECK_SAMPLES`] points each way, then the largest sample of each way
/// refined by golden-section search between its neighbours.
fn piece_error<C: ArcLengthCurve>(curve: &C, a: f64, b: f64, bez: &CubicBez) -> Result<f64, Error> {
    // Distance at fraction t: curve point to cubic, and cubic point to curve.
    let curve_to_bez = |t: f64| -> Result<f64, Error> {
        let q = pt(&curve.state_at(a + t * (b - a))?);
        Ok(dist(bez.eval(nearest_t(bez, q, t)), q))
    };
    let bez_to_curve = |t: f64| curve_distance(curve, bez.eval(t), a + t * (b - a), a, b);
    let mut worst: f64 = 0.0;
    for f in [&curve_to_bez as &dyn Fn(f64) -> Result<f64, Error>, &bez_to_curve] {
        let (mut best, mut best_j) = (0.0, 0);
        for j in 1..CHECK_SAMPLES {
            let e = f(j as f64 / CHECK_SAMPLES as f64)?;
            if e > best {
                (best, best_j) = (e, j);
            }
        }
        let n = CHECK_SAMPLES as f64;
        let (lo, hi) = (((best_j as f64 - 1.0) / n).max(0.0), ((best_j as f64 + 1.0) / n).min(1.0));
        // Largest value of f by golden-section search (f unimodal there).
        let (_, neg) = golden_min(|t| f(t).map(|v| -v), lo, hi, GOLDEN_STEPS)?;
        worst = worst.max(best).max(-neg);
    }
    Ok(worst)
}

/// Fit `curve` by cubic Bézier pieces whose distance from the curve is at
/// most `tol` (absolute, in the curve's units), with at most
/// [`MAX_SEGMENTS`] pieces.
///
/// A curve with a [`translation_period`](ArcLengthCurve::translation_period)
/// `T` and `k ≥ 2` whole periods is fitted on `[0, T]` once and the pieces
/// repeated, moved by `x(jT) − x(0)`; the rest `[kT, L]` is `[0, L − kT]`
/// moved by `x(kT) − x(0)`. Translation keeps every distance, so the
/// tolerance holds, and the work is that of one or two periods.
///
/// # Errors
/// [`Error::OutOfRange`] if `tol` is not positive, below the rounding level
/// of the curve, or needs more than [`MAX_SEGMENTS`] pieces (refused as soon
/// as the count is known to exceed it).
pub fn fit_bezier<C: ArcLengthCurve>(curve: &C, tol: f64) -> Result<BezierPath, Error> {
    fit_within(curve, tol, MAX_SEGMENTS)
}

fn too_many(tol: f64) -> Error {
    Error::OutOfRange {
        name: "tol",
        value: tol,
        expected: "a tolerance (or a shorter curve) that needs at most 100000 Bezier pieces",
    }
}

/// [`fit_bezier`] with at most `budget` pieces.
fn fit_within<C: ArcLengthCurve>(curve: &C, tol: f64, budget: usize) -> Result<BezierPath, Error> {
    if !tol.is_finite() {
        return Err(Error::NonFinite { name: "tol" });
    }
    if tol <= 0.0 {
        return Err(Error::OutOfRange { name: "tol", value: tol, expected: "tol > 0" });
    }
    let l = curve.length();
    let first = curve.state_at(0.0)?;
    if tol < TOL_FLOOR * (first.x.abs().max(first.y.abs()) + l) {
        return Err(Error::OutOfRange {
            name: "tol",
            value: tol,
            expected: "a tolerance above the rounding level of the curve (1e-14 of its extent, max(|x0|, |y0|) + L)",
        });
    }
    let mut path = BezierPath { start: pt(&first), segments: Vec::new(), max_error: 0.0 };
    let period = curve.translation_period().filter(|&t| l / t >= 2.0);
    let Some(t) = period else {
        path.max_error = fit_pieces(curve, &first, l, tol, budget, &mut path.segments)?;
        return Ok(path);
    };
    let copies = (l / t).floor();
    if copies > budget as f64 {
        return Err(too_many(tol));
    }
    let copies = copies as usize;
    let mut one = Vec::new();
    let err = fit_pieces(curve, &first, t, tol, budget / copies, &mut one)?;
    let mut rest = Vec::new();
    let rest_len = (l - copies as f64 * t).max(0.0);
    let rest_err = fit_pieces(curve, &first, rest_len, tol, budget - copies * one.len(), &mut rest)?;
    path.max_error = err.max(rest_err);
    path.segments.reserve(copies * one.len() + rest.len());
    for j in 0..=copies {
        let at = curve.state_at(j as f64 * t)?;
        let d = [at.x - first.x, at.y - first.y];
        let join = path.segments.last().map_or(path.start, |b| b.p[3]);
        let pieces = if j < copies { &one } else { &rest };
        for (i, bez) in pieces.iter().enumerate() {
            let mut moved = CubicBez { p: bez.p.map(|q| [q[0] + d[0], q[1] + d[1]]) };
            if i == 0 {
                // The copies join exactly where the last one ended.
                moved.p[0] = join;
            }
            path.segments.push(moved);
        }
    }
    if let Some(last) = path.segments.last_mut() {
        last.p[3] = pt(&curve.state_at(l)?);
    }
    Ok(path)
}

/// The greedy pieces of `curve` on `[a.s, end]`, appended to `out`; returns
/// the largest measured distance. At most `budget` pieces.
fn fit_pieces<C: ArcLengthCurve>(
    curve: &C,
    a: &CurveState,
    end: f64,
    tol: f64,
    budget: usize,
    out: &mut Vec<CubicBez>,
) -> Result<f64, Error> {
    let (mut a, s0) = (*a, a.s);
    let mut max_error: f64 = 0.0;
    // Length the error model predicts for a piece that measured `err` over `h`.
    let predict = |h: f64, err: f64| h * (0.95 * (tol / err).powf(1.0 / ERROR_ORDER)).min(2.0);
    let mut guess = end - a.s;
    let start = out.len();
    while a.s < end {
        // Refused once over budget, or once the pieces so far, spread over
        // the whole range, would exceed it several times over.
        let pieces = out.len() - start;
        let projected = pieces as f64 * (end - s0) / (a.s - s0);
        if pieces >= budget || (pieces >= PROJECT_AFTER && projected > 4.0 * budget as f64) {
            return Err(too_many(tol));
        }
        let try_end = |e: f64| -> Result<(CubicBez, f64, CurveState), Error> {
            let b = curve.state_at(e)?;
            let bez = fit_piece(curve, &a, &b)?;
            let err = piece_error(curve, a.s, e, &bez)?;
            Ok((bez, err, b))
        };
        let mut e = (a.s + guess).min(end);
        let mut best: Option<(CubicBez, f64, CurveState)> = None;
        let mut miss = f64::INFINITY;
        for _ in 0..LONGEST_PIECE_STEPS {
            let cand = try_end(e)?;
            let (h, err) = (e - a.s, cand.1);
            if err <= tol {
                best = Some(cand);
            } else {
                miss = miss.min(e);
            }
            let lo = best.as_ref().map_or(a.s, |c| c.2.s);
            let longest =
                if miss.is_finite() { miss } else { a.s + predict(lo - a.s, best.as_ref().map_or(tol, |c| c.1)) };
            if best.is_some() && (lo >= end || lo - a.s >= LONG_ENOUGH * (longest - a.s)) {
                break;
            }
            let next = a.s + predict(h, err.max(f64::MIN_POSITIVE));
            e = if next > lo && next < miss { next } else { 0.5 * (lo + miss.min(end)) }.min(end);
            if !(e > lo) {
                break;
            }
        }
        let Some((bez, err, b)) = best else {
            return Err(Error::OutOfRange {
                name: "tol",
                value: tol,
                expected: "a tolerance above the rounding level of the curve",
            });
        };
        guess = predict(b.s - a.s, err.max(f64::MIN_POSITIVE));
        max_error = max_error.max(err);
        out.push(bez);
        a = b;
    }
    Ok(max_error)
}

/// Each curve of a chain fitted by [`fit_bezier`] within `tol`, the
/// pieces joined into one path (each curve's ends are piece ends).
///
/// # Errors
/// As [`fit_bezier`] (the piece budget is for the whole chain);
/// [`Error::OutOfRange`] for an empty chain.
pub fn fit_bezier_chain<C: ArcLengthCurve>(curves: &[C], tol: f64) -> Result<BezierPath, Error> {
    let (first, rest) = curves.split_first().ok_or(Error::OutOfRange {
        name: "curves",
        value: 0.0,
        expected: "at least one curve to fit",
    })?;
    let mut path = fit_bezier(first, tol)?;
    for c in rest {
        let part = fit_within(c, tol, MAX_SEGMENTS - path.segments.len())?;
        path.segments.extend(part.segments);
        path.max_error = path.max_error.max(part.max_error);
    }
    Ok(path)
}
