//! Every intersection of a curve with a line, with another curve, or with
//! itself, by subdivision with certified exclusion.
//!
//! Curve–line: the signed distance `f(s) = (x(s) − q) × u` to the line
//! through `q` with unit direction `u` has `|f'| ≤ 1` and `|f''| = |κ cos| ≤
//! κ_max`, so a cell of half-width `w` with `|f(m)| > |f'(m)| w + κ_max w²/2`
//! has no zero. The other cells are halved; one where `|f'(m)| > κ_max w`
//! is monotone and its zero (if its ends differ in sign) is found by
//! bisection-safeguarded Newton. Where `f` and `f'` both nearly vanish (a
//! tangency) the cells shrink to [`MIN_CELL`] of the length, and the point
//! of least `|f|` counts when `|f| ≤ tol` (the tangential case).
//!
//! Curve–curve: the arc of a cell of half-length `w` lies in the disk of
//! radius `w` about its midpoint (`|x'| = 1`) and, where `κ_max w ≤ π/2`,
//! within the sagitta `(1 − cos κ_max w)/κ_max` of its midpoint tangent (a
//! fat line). The other arc's distance to that tangent moves from its
//! midpoint value by at most `min(w, |sin γ| w + κ_max w²/2)` (`γ` the
//! angle between the midpoint tangents); pairs of cells apart by the disks
//! or by either fat line are dropped. Where the tangent cones of the two
//! cells (half-angles `κ_max w`) are disjoint as lines, the arcs meet at
//! most once, and each arc's signed distance to the other's midpoint
//! tangent is monotone: a pair where one arc's two ends lie beyond the
//! other's fat line on one side is dropped, a pair holding a point already
//! found is done, else Newton on `x₁(s) − x₂(t) = 0` from the midpoints
//! decides (a point where the curves meet is kept wherever Newton finds
//! it). Other pairs are halved, down to [`MIN_CELL`] (tangential
//! contacts), where Newton's point is kept when the two points meet to
//! `tol`. A curve meets itself only at points at least `π/κ_max` apart in
//! arc length (Schur's comparison theorem: a shorter arc's chord is at
//! least that of the circle of curvature `κ_max`), so for
//! self-intersections pairs of cells closer than that are skipped.
//!
//! Cells carry the states at their ends and midpoints, so each pair costs
//! at most its new midpoints; a curve read through a
//! [`StateCache`](crate::StateCache) keeps those across queries, and then
//! only Newton's points are evaluated.

use crate::nearest::CurvatureBounds;
use truespline_core::{ArcLengthCurve, CurveState, Error};

/// Cells shorter than this fraction of the curve's length are final.
pub const MIN_CELL: f64 = 1e-9;
/// Most cells (or cell pairs) one query may visit.
pub const MAX_CELLS: usize = 2_000_000;
/// Newton steps of one local solve.
const NEWTON_STEPS: usize = 40;

/// One intersection: the arc length on each curve (the same curve twice
/// for a self-intersection, `s < t`; `t` is the line's parameter for a
/// line) and the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Arc length on the (first) curve.
    pub s: f64,
    /// Arc length on the second curve, or the signed distance along the
    /// line from its point `q`.
    pub t: f64,
    /// The intersection point.
    pub point: [f64; 2],
}

fn too_many(tol: f64) -> Error {
    Error::OutOfRange {
        name: "tol",
        value: tol,
        expected: "an intersection query that ends within 2e6 cells (curves that overlap along an arc have \
                   infinitely many intersections)",
    }
}

/// The largest intersection tolerance, as a fraction of the shorter
/// curve's length: `tol` is the accuracy of a meeting point, and one of the
/// curves' own size makes every cell a candidate (the search then runs to
/// its cell budget).
pub const MAX_TOL_FRACTION: f64 = 1e-3;

/// `(f, f')` of the signed distance to the line at state `st`.
fn line_f(st: &CurveState, q: [f64; 2], u: [f64; 2]) -> (f64, f64) {
    let (sn, cs) = st.theta.sin_cos();
    ((st.x - q[0]) * u[1] - (st.y - q[1]) * u[0], cs * u[1] - sn * u[0])
}

/// Every point where `curve` meets the line through `q` with direction
/// `dir` (any length > 0), sorted by `s`: transversal crossings to the
/// rounding of the closed form, tangencies where the distance falls to
/// `tol`.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for bad `q`, `dir`, `tol`;
/// [`Error::OutOfRange`] beyond [`MAX_CELLS`].
pub fn intersect_line<C: ArcLengthCurve>(
    curve: &C,
    bounds: CurvatureBounds,
    q: [f64; 2],
    dir: [f64; 2],
    tol: f64,
) -> Result<Vec<Hit>, Error> {
    for (name, v) in [("x", q[0]), ("y", q[1]), ("dx", dir[0]), ("dy", dir[1]), ("tol", tol)] {
        if !v.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    let norm = dir[0].hypot(dir[1]);
    if !(norm > 0.0) || !(tol > 0.0) {
        return Err(Error::OutOfRange { name: "dir", value: norm, expected: "a direction of length > 0 and tol > 0" });
    }
    let u = [dir[0] / norm, dir[1] / norm];
    let len = curve.length();
    let k = bounds.kappa;
    let mut hits: Vec<f64> = Vec::new();
    // One cell per smooth piece: the bounds need a continuous tangent.
    let mut stack = crate::nearest::first_cells(curve, 1);
    let mut visited = 0usize;
    while let Some((a, b)) = stack.pop() {
        visited += 1;
        if visited > MAX_CELLS {
            return Err(too_many(tol));
        }
        let (m, w) = (0.5 * (a + b), 0.5 * (b - a));
        let st = curve.state_at(m)?;
        let (f, f1) = line_f(&st, q, u);
        if f.abs() > f1.abs() * w + 0.5 * k * w * w + tol {
            continue;
        }
        if f1.abs() > k * w {
            // Monotone on the cell: a zero iff the ends differ in sign.
            let (fa, fb) = (line_f(&curve.state_at(a)?, q, u).0, line_f(&curve.state_at(b)?, q, u).0);
            if fa == 0.0 {
                hits.push(a);
            } else if fa * fb < 0.0 {
                hits.push(root(curve, q, u, (a, b), fa, (f, f1))?);
            }
            continue;
        }
        if b - a <= MIN_CELL * len.max(1e-300) {
            // Tangency: f' changes sign here; the least |f| is near m.
            if f.abs() <= tol {
                hits.push(m);
            }
            continue;
        }
        stack.push((m, b));
        stack.push((a, m));
    }
    hits.sort_by(f64::total_cmp);
    // One tangency can be reported by neighbouring cells: hits whose
    // midpoint stays within tol of the line are the same contact.
    let mut merged: Vec<f64> = Vec::with_capacity(hits.len());
    for s in hits {
        if let Some(&last) = merged.last() {
            if (s - last).abs() <= 1e-9 * len.max(1.0)
                || (s - last <= 1e-4 * len.max(1.0) && line_f(&curve.state_at(0.5 * (s + last))?, q, u).0.abs() <= tol)
            {
                continue;
            }
        }
        merged.push(s);
    }
    let hits = merged;
    hits.into_iter()
        .map(|s| {
            let st = curve.state_at(s)?;
            Ok(Hit { s, t: (st.x - q[0]) * u[0] + (st.y - q[1]) * u[1], point: [st.x, st.y] })
        })
        .collect()
}

/// The zero of the monotone `f` on `[a, b]` (`f(a) = fa`, sign change),
/// from the midpoint, where `(f, f') = at_mid`.
fn root<C: ArcLengthCurve>(
    curve: &C,
    q: [f64; 2],
    u: [f64; 2],
    (a, b): (f64, f64),
    fa: f64,
    at_mid: (f64, f64),
) -> Result<f64, Error> {
    let (mut lo, mut hi) = (a, b);
    let mut s = 0.5 * (a + b);
    let (mut f, mut f1) = at_mid;
    for it in 0..NEWTON_STEPS {
        if it > 0 {
            (f, f1) = line_f(&curve.state_at(s)?, q, u);
        }
        if f == 0.0 {
            return Ok(s);
        }
        if (f > 0.0) == (fa > 0.0) {
            lo = s;
        } else {
            hi = s;
        }
        let mut next = s - f / f1;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - s).abs() <= 1e-16 * (1.0 + s.abs()) {
            break;
        }
        s = next;
    }
    Ok(s)
}

/// Every point where `c1` meets `c2` (`same`: `c2` is `c1`, its
/// self-intersections, where a `closed` curve's ends count as neighbours),
/// within `tol`, sorted by `s`.
///
/// # Errors
/// [`Error::OutOfRange`] for `tol ≤ 0` or beyond [`MAX_CELLS`] (curves
/// that overlap along an arc).
pub fn intersect_curves<A: ArcLengthCurve, B: ArcLengthCurve>(
    c1: &A,
    b1: CurvatureBounds,
    c2: &B,
    b2: CurvatureBounds,
    same: bool,
    closed: bool,
    tol: f64,
) -> Result<Vec<Hit>, Error> {
    let (l1, l2) = (c1.length(), c2.length());
    let shorter = l1.min(l2);
    if !(tol > 0.0) || !tol.is_finite() || (shorter > 0.0 && tol > MAX_TOL_FRACTION * shorter) {
        return Err(Error::OutOfRange {
            name: "tol",
            value: tol,
            expected: "tol > 0 and at most 1e-3 of the shorter curve's length (the accuracy of a meeting point)",
        });
    }
    let gap = if same { std::f64::consts::PI / b1.kappa.max(1e-300) } else { 0.0 };
    let mut found: Vec<Hit> = Vec::new();
    // Each cell carries the states at its ends (and at its midpoint, once
    // known), so only a new midpoint is evaluated (curves read through a
    // `StateCache` keep those across calls).
    let mut stack = Vec::with_capacity(64);
    // Every pair of smooth pieces (the bounds need a continuous tangent).
    let (pieces1, pieces2) = (Arc::pieces(c1)?, Arc::pieces(c2)?);
    for a in &pieces1 {
        for b in &pieces2 {
            stack.push((*a, *b));
        }
    }
    let mut visited = 0usize;
    while let Some((mut arc1, mut arc2)) = stack.pop() {
        let ((a1, e1), (a2, e2)) = ((arc1.a, arc1.e), (arc2.a, arc2.e));
        visited += 1;
        if visited > MAX_CELLS {
            return Err(too_many(tol));
        }
        if same {
            // Each unordered pair once, and none wholly within π/κ_max of
            // the diagonal s = t (no arc of one smooth piece that short
            // meets itself).
            if e2 < a1 || (arc1.piece == arc2.piece && (e2 - a1).max(e1 - a2) < gap) {
                continue;
            }
            // Closed: the ends are neighbours too (s near 0, t near L).
            if closed && arc1.piece == arc2.piece && (l1 - a2) + e1 < gap {
                continue;
            }
        }
        let (m1, w1, m2, w2) = (0.5 * (a1 + e1), 0.5 * (e1 - a1), 0.5 * (a2 + e2), 0.5 * (e2 - a2));
        let (k1, k2) = (b1.kappa, b2.kappa);
        let (Mid { at: p, dir: t1, band: band1 }, Mid { at: r, dir: t2, band: band2 }) =
            (arc1.mid(c1, k1)?, arc2.mid(c2, k2)?);
        let reach = w1 + w2 + tol;
        if (p.x - r.x).powi(2) + (p.y - r.y).powi(2) > reach * reach {
            continue;
        }
        let small1 = e1 - a1 <= MIN_CELL * l1.max(1e-300);
        let small2 = e2 - a2 <= MIN_CELL * l2.max(1e-300);
        // Fat lines: an arc of half-length w with |κ| ≤ k, k w ≤ π/2, stays
        // within the circle's sagitta (1 − cos kw)/k ≤ k w²/2 of its midpoint
        // tangent (its tangent turns by at most k|s| there: `band`); the
        // other arc's disk beyond that band cannot meet it.
        // The other arc's distance g to that tangent has |g'(m)| = |sin γ|
        // at its midpoint (γ the angle between the midpoint tangents) and
        // |g''| ≤ k, so it strays from g(m) by at most
        // min(w, |sin γ| w + k w²/2) (the line test of `intersect_line`).
        let sin_gamma = (t1.1 * t2.0 - t1.0 * t2.1).abs();
        let reach1 = w1.min(sin_gamma * w1 + 0.5 * k1 * w1 * w1);
        let reach2 = w2.min(sin_gamma * w2 + 0.5 * k2 * w2 * w2);
        let off1 = ((r.x - p.x) * t1.0 - (r.y - p.y) * t1.1).abs();
        let off2 = ((p.x - r.x) * t2.0 - (p.y - r.y) * t2.1).abs();
        if off1 > band1 + reach2 + tol || off2 > band2 + reach1 + tol {
            continue;
        }
        // The cone test (Sederberg): the tangents of each arc lie within
        // k·w of its midpoint tangent; where the two cones (as lines) are
        // disjoint, the arcs meet at most once, and Newton from the
        // midpoints finds the point, inside the cells or not.
        let (alpha1, alpha2) = (k1 * w1, k2 * w2);
        let cones_apart = alpha1 < 0.5 && alpha2 < 0.5 && sin_gamma.asin() > alpha1 + alpha2 + 1e-3;
        if cones_apart {
            // Each arc's signed distance to the other's midpoint tangent is
            // monotone (its derivative sin(θ(s) − θ_m) keeps its sign: the
            // tangents stay within α of their midpoint one and γ > α), so
            // an arc whose two ends lie beyond the other's band, on one
            // side, never enters it: no intersection.
            if beyond(&arc1, &r, t2, band2 + tol) || beyond(&arc2, &p, t1, band1 + tol) {
                continue;
            }
        }
        let inside = |h: &Hit| h.s >= a1 - tol && h.s <= e1 + tol && h.t >= a2 - tol && h.t <= e2 + tol;
        // Arcs with cones apart meet at most once: a point already found
        // in these cells (by Newton from a neighbouring pair) is that one.
        if cones_apart && found.iter().any(inside) {
            continue;
        }
        if cones_apart || (small1 && small2) {
            if let Some(h) = newton_pair(c1, c2, (p, r), (m1, m2), (a1, e1), (a2, e2), (k1, k2), tol)? {
                if small1 && small2 && coincide(c1, c2, (h.s, h.t), tol)? {
                    return Err(Error::Overlap { s: h.s, t: h.t });
                }
                // A point where the curves meet to tol is an intersection
                // wherever Newton found it; the pair that holds it skips
                // its own search (above), and duplicates merge below.
                let apart = (h.t - h.s).abs();
                if !(same && (apart < gap || (closed && l1 - apart < gap))) {
                    found.push(h);
                }
                if inside(&h) || cones_apart {
                    continue;
                }
            } else if small1 && small2 {
                // Newton fails where the curves coincide (its system is singular there).
                if coincide(c1, c2, (m1, m2), w1 + w2 + tol)? {
                    return Err(Error::Overlap { s: m1, t: m2 });
                }
                continue;
            }
            // (Newton did not converge: halve and try again.)
        }
        if w1 >= w2 {
            let (lo, hi) = arc1.halves(m1, p);
            stack.push((hi, arc2));
            stack.push((lo, arc2));
        } else {
            let (lo, hi) = arc2.halves(m2, r);
            stack.push((arc1, hi));
            stack.push((arc1, lo));
        }
    }
    let scale = (l1 + l2).max(1.0);
    found.sort_by(|x, y| x.s.total_cmp(&y.s).then(x.t.total_cmp(&y.t)));
    found.dedup_by(|x, y| (x.s - y.s).abs() <= 1e-9 * scale && (x.t - y.t).abs() <= 1e-9 * scale);
    if same {
        for h in &mut found {
            if h.t < h.s {
                (h.s, h.t) = (h.t, h.s);
            }
        }
        found.sort_by(|x, y| x.s.total_cmp(&y.s));
        found.dedup_by(|x, y| (x.s - y.s).abs() <= 1e-9 * scale && (x.t - y.t).abs() <= 1e-9 * scale);
    }
    Ok(found)
}

/// Fraction of the shorter curve's length over which [`coincide`] checks
/// that two meeting arcs stay together.
const OVERLAP_PROBE: f64 = 1e-2;

/// Whether `c1` at `s` and `c2` at `t` (within `slack` of each other, in
/// cells of the smallest size) lie on one common arc: parallel tangents and
/// equal curvature (of opposite sign where the tangents are opposite: the
/// reversed curve has κ̃(t) = −κ(L − t)), both to 1e-6 plus what `slack`
/// allows along the curve, and still within `slack` of each other at
/// [`OVERLAP_PROBE`] of the shorter length along both, on every side that
/// both curves reach. A crossing or an isolated tangency separates there;
/// an overlap does not, and would otherwise fill the cell budget with
/// meeting points.
fn coincide<A: ArcLengthCurve, B: ArcLengthCurve>(
    c1: &A,
    c2: &B,
    (s, t): (f64, f64),
    slack: f64,
) -> Result<bool, Error> {
    let (p, r) = (c1.state_at(s)?, c2.state_at(t)?);
    let (sin, cos) = (p.theta - r.theta).sin_cos();
    let dir = if cos > 0.0 { 1.0 } else { -1.0 };
    let k = p.kappa.abs().max(r.kappa.abs());
    let dk = p.dkappa.abs().max(r.dkappa.abs());
    if (p.x - r.x).hypot(p.y - r.y) > slack
        || sin.abs() > 1e-6 + k * slack
        || (p.kappa - dir * r.kappa).abs() > 1e-6 * (1.0 + k) + dk * slack
    {
        return Ok(false);
    }
    let (l1, l2) = (c1.length(), c2.length());
    let d = OVERLAP_PROBE * l1.min(l2);
    let mut probed = false;
    for side in [-1.0, 1.0] {
        let (ss, tt) = (s + side * d, t + side * dir * d);
        if !(0.0..=l1).contains(&ss) || !(0.0..=l2).contains(&tt) {
            continue;
        }
        let (a, b) = (c1.state_at(ss)?, c2.state_at(tt)?);
        if (a.x - b.x).hypot(a.y - b.y) > slack {
            return Ok(false);
        }
        probed = true;
    }
    Ok(probed)
}

/// How far an arc of half-length `w` with `|κ| ≤ k` can stray from its
/// midpoint tangent: the sagitta `(1 − cos kw)/k = 2 sin²(kw/2)/k` where
/// `kw ≤ π/2`, else unbounded (infinite).
fn band(k: f64, w: f64) -> f64 {
    if k * w > std::f64::consts::FRAC_PI_2 {
        f64::INFINITY
    } else if k > 0.0 {
        2.0 * (0.5 * k * w).sin().powi(2) / k
    } else {
        0.0
    }
}

/// Whether `arc`, whose signed distance to the line through `o` with
/// direction angle `(sin, cos)` = `t` is monotone, has both ends beyond
/// `band` of that line on one side.
fn beyond(arc: &Arc, o: &CurveState, t: (f64, f64), band: f64) -> bool {
    let side = |st: &CurveState| (st.x - o.x) * t.0 - (st.y - o.y) * t.1;
    let (u, v) = (side(&arc.at_a), side(&arc.at_e));
    (u > band && v > band) || (u < -band && v < -band)
}

/// A cell `[a, e]` of a curve with the states at its ends and, once
/// evaluated, what the tests need at its midpoint.
#[derive(Clone, Copy)]
struct Arc {
    a: f64,
    e: f64,
    at_a: CurveState,
    at_e: CurveState,
    at_mid: Option<Mid>,
    /// The smooth piece (between breaks) the arc lies in.
    piece: usize,
}

/// The midpoint of a cell: its state, `(sin θ, cos θ)` and the [`band`]
/// of its fat line.
#[derive(Clone, Copy)]
struct Mid {
    at: CurveState,
    dir: (f64, f64),
    band: f64,
}

impl Arc {
    /// One arc per smooth piece of the curve (between its breaks).
    fn pieces<C: ArcLengthCurve>(c: &C) -> Result<Vec<Arc>, Error> {
        let cells = crate::nearest::first_cells(c, 1);
        let cells = if cells.is_empty() { vec![(0.0, 0.0)] } else { cells };
        cells
            .into_iter()
            .enumerate()
            .map(|(piece, (a, e))| Ok(Arc { a, e, at_a: c.state_at(a)?, at_e: c.state_at(e)?, at_mid: None, piece }))
            .collect()
    }
    /// The midpoint (evaluated on first use) on a curve with `|κ| ≤ k`.
    fn mid<C: ArcLengthCurve>(&mut self, c: &C, k: f64) -> Result<Mid, Error> {
        if let Some(m) = self.at_mid {
            return Ok(m);
        }
        let at = c.state_at(0.5 * (self.a + self.e))?;
        let m = Mid { at, dir: at.theta.sin_cos(), band: band(k, 0.5 * (self.e - self.a)) };
        self.at_mid = Some(m);
        Ok(m)
    }
    /// The two halves at the midpoint `m` with state `at_m`.
    fn halves(&self, m: f64, at_m: CurveState) -> (Arc, Arc) {
        (
            Arc { a: self.a, e: m, at_a: self.at_a, at_e: at_m, at_mid: None, piece: self.piece },
            Arc { a: m, e: self.e, at_a: at_m, at_e: self.at_e, at_mid: None, piece: self.piece },
        )
    }
}

/// Newton on `x₁(s) − x₂(t) = 0` from `(s, t)` (where the states are
/// `start`), kept near the given
/// cells (`kappa` bounds each curve's `|κ|`), iterated to rounding: the intersection where the points then
/// meet to `tol`, else `None`.
fn newton_pair<A: ArcLengthCurve, B: ArcLengthCurve>(
    c1: &A,
    c2: &B,
    start: (CurveState, CurveState),
    (mut s, mut t): (f64, f64),
    r1: (f64, f64),
    r2: (f64, f64),
    kappa: (f64, f64),
    tol: f64,
) -> Result<Option<Hit>, Error> {
    for it in 0..NEWTON_STEPS {
        let (p, q) = if it == 0 { start } else { (c1.state_at(s)?, c2.state_at(t)?) };
        let (fx, fy) = (p.x - q.x, p.y - q.y);
        if fx == 0.0 && fy == 0.0 {
            return Ok(Some(Hit { s, t, point: [p.x, p.y] }));
        }
        // [cos θ1, −cos θ2; sin θ1, −sin θ2] (ds, dt) = −(fx, fy).
        let (s1, c1_) = p.theta.sin_cos();
        let (s2, c2_) = q.theta.sin_cos();
        let det = -c1_ * s2 + s1 * c2_;
        if det.abs() < 1e-14 {
            return Ok(None);
        }
        let ds = (-fx * -s2 - (-c2_) * -fy) / det;
        let dt = (c1_ * -fy - s1 * -fx) / det;
        // Converged to rounding: the step is below the arc lengths' ulp
        // scale, so this point is the answer.
        if ds.abs() + dt.abs() <= 4e-16 * (1.0 + s.abs() + t.abs()) {
            return Ok((fx.hypot(fy) <= tol).then_some(Hit { s, t, point: [0.5 * (p.x + q.x), 0.5 * (p.y + q.y)] }));
        }
        let next = (
            (s + ds).clamp(r1.0 - (r1.1 - r1.0), r1.1 + (r1.1 - r1.0)).clamp(0.0, c1.length()),
            (t + dt).clamp(r2.0 - (r2.1 - r2.0), r2.1 + (r2.1 - r2.0)).clamp(0.0, c2.length()),
        );
        // Held at the clamps: no intersection in reach.
        if next == (s, t) {
            return Ok(None);
        }
        // A step so short that the tangent lines are the curves to
        // rounding: |x(s + h) − x(s) − h x'(s)| ≤ k h²/2, and Newton's next
        // error is below that over |det|. Its end is the answer, with no
        // evaluation there.
        let remainder = 0.5 * (kappa.0 * ds * ds + kappa.1 * dt * dt);
        if next == (s + ds, t + dt) && remainder <= 1e-16 * det.abs() * (1.0 + s.abs() + t.abs()) {
            let a = [p.x + ds * c1_, p.y + ds * s1];
            let b = [q.x + dt * c2_, q.y + dt * s2];
            let meet = (a[0] - b[0]).hypot(a[1] - b[1]) <= tol;
            return Ok(meet.then_some(Hit { s: next.0, t: next.1, point: [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])] }));
        }
        (s, t) = next;
    }
    let (p, q) = (c1.state_at(s)?, c2.state_at(t)?);
    Ok(((p.x - q.x).hypot(p.y - q.y) <= tol).then_some(Hit { s, t, point: [0.5 * (p.x + q.x), 0.5 * (p.y + q.y)] }))
}
