//! The globally nearest point of a curve to a point, by branch and bound.
//!
//! On a cell `[a, b]` (midpoint `m`, half-width `w`) two lower bounds of
//! `d(s) = |x(s) − p|` hold: `d(m) − w` (`d` is 1-Lipschitz in the arc
//! length, `|x'| = 1`), and Taylor's for `f = d²`, `f ≥ f(m) − |f'(m)| w −
//! M w²/2` with `f' = 2(x − p)·t`, `f'' = 2h`, `h = 1 + κ (x − p)·n`,
//! `|h| ≤ |h(m)| + w (κ'_max + κ_max²)(d(m) + w)` (from `h' = κ'(x − p)·n −
//! κ²(x − p)·t`) and `M = 2 max|h|`. The second is what certifies a point
//! near a centre of curvature, where `d` is nearly constant (`h ≈ 0`). A
//! cell whose bound is not below the best distance found cannot hold a
//! nearer point and is dropped; the others are halved.
//! Where `d²` is strictly convex on a cell — the same bound on `h` keeps
//! `d²'' = 2h` above 0 — its minimum is found by a safeguarded Newton
//! iteration on `(x − p)·t = 0` instead. The answer is within `tol` of
//! the global minimum distance (the certificate: every dropped cell's
//! bound). A local Newton from one start, as curve libraries often use,
//! can stop in the wrong basin; this cannot.

use std::collections::BinaryHeap;
use truespline_core::{ArcLengthCurve, CurveState, Elastica, Error};

/// Most curve evaluations of one query: beyond it the query returns an
/// error rather than run on (a tolerance far below the curve's rounding).
pub const MAX_EVALUATIONS: usize = 200_000;
/// Newton steps inside a convex cell.
const NEWTON_STEPS: usize = 30;
/// Cells of the first partition (then halved as needed).
const FIRST_CELLS: usize = 4;

/// `[0, L]` in `n` equal cells, each also cut at the curve's breaks (its
/// tangent discontinuities), in order.
pub(crate) fn first_cells<C: ArcLengthCurve>(curve: &C, n: usize) -> Vec<(f64, f64)> {
    let len = curve.length();
    let mut cuts: Vec<f64> = (0..=n).map(|i| len * i as f64 / n as f64).collect();
    cuts.extend(curve.breaks().into_iter().filter(|&b| b > 0.0 && b < len));
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    cuts.windows(2).map(|w| (w[0], w[1])).filter(|(a, b)| b > a).collect()
}

/// The nearest point of a curve: its arc length `s`, the distance and the
/// foot point `x(s)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Arc length of the foot point.
    pub s: f64,
    /// Distance `|x(s) − p|`.
    pub distance: f64,
    /// The foot point `x(s)`.
    pub point: [f64; 2],
}

/// A cell `[a, b]` with its lower bound, ordered for a min-heap on it.
#[derive(Debug, Clone, Copy)]
struct Cell {
    a: f64,
    b: f64,
    mid: f64,
    /// The state at `mid`.
    at_mid: CurveState,
    /// A lower bound of `h = 1 + κ (x − p)·n` on the cell (`d²'' = 2h`).
    h_low: f64,
    bound: f64,
}

impl PartialEq for Cell {
    fn eq(&self, o: &Self) -> bool {
        self.bound == o.bound
    }
}
impl Eq for Cell {}
impl PartialOrd for Cell {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Cell {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.bound.total_cmp(&self.bound)
    }
}

/// Bounds of `|κ|` and `|κ'|` on the whole curve. For an elastica
/// `|κ| ≤ |κ_m|` and, from the first integral `4κ'² = R² − (κ² − σ)²`,
/// `|κ'| ≤ R/2` with `R = κ_m² − σ` (BW eqs. 7–8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CurvatureBounds {
    /// `max |κ|`.
    pub kappa: f64,
    /// `max |κ'|`.
    pub dkappa: f64,
}

impl CurvatureBounds {
    /// The bounds over all `curves`: `|κ| ≤ |κ_m|`, `|κ'| ≤ |κ_m² − σ|/2`,
    /// with a hair of slack (1e-12 relative) for the rounding of `κ_m`.
    pub fn of_elastica<'a>(curves: impl IntoIterator<Item = &'a Elastica>) -> CurvatureBounds {
        let (mut kappa, mut dkappa) = (0.0f64, 0.0f64);
        for c in curves {
            let km = c.kappa_m();
            kappa = kappa.max(km.abs());
            dkappa = dkappa.max(0.5 * (km * km - c.sigma()).abs());
        }
        CurvatureBounds { kappa: kappa * (1.0 + 1e-12), dkappa: dkappa * (1.0 + 1e-12) }
    }
}

/// The search state: the curve, the point, the best so far, the cells.
struct Search<'a, C> {
    curve: &'a C,
    p: [f64; 2],
    bounds: CurvatureBounds,
    evals: usize,
    best: (CurveState, f64),
    heap: BinaryHeap<Cell>,
}

impl<C: ArcLengthCurve> Search<'_, C> {
    fn at(&mut self, s: f64) -> Result<CurveState, Error> {
        self.evals += 1;
        let st = self.curve.state_at(s)?;
        let d = self.dist(&st);
        if d < self.best.1 {
            self.best = (st, d);
        }
        Ok(st)
    }
    fn dist(&self, st: &CurveState) -> f64 {
        (st.x - self.p[0]).hypot(st.y - self.p[1])
    }
    fn push(&mut self, a: f64, b: f64) -> Result<(), Error> {
        let mid = 0.5 * (a + b);
        let st = self.at(mid)?;
        let d = self.dist(&st);
        let w = 0.5 * (b - a);
        let (sn, cs) = st.theta.sin_cos();
        let (dx, dy) = (st.x - self.p[0], st.y - self.p[1]);
        let f1 = 2.0 * (dx * cs + dy * sn);
        let h = 1.0 + st.kappa * (-dx * sn + dy * cs);
        let CurvatureBounds { kappa, dkappa } = self.bounds;
        let spread = w * (dkappa + kappa * kappa) * (d + w);
        let m = 2.0 * (h.abs() + spread);
        let taylor = d * d - f1.abs() * w - 0.5 * m * w * w;
        let bound = (d - w).max(taylor.max(0.0).sqrt());
        self.heap.push(Cell { a, b, mid, at_mid: st, h_low: h - spread, bound });
        Ok(())
    }

    /// The minimum of `|x(s) − p|²` on a cell where it is strictly convex:
    /// Newton on `g(s) = (x − p)·t` (`g' = 1 + κ (x − p)·n > 0`) from the
    /// midpoint, kept inside the cell by bisection on the sign of `g`
    /// (every point evaluated competes for the best). Where a step leaves
    /// the cell, the end it points to is evaluated first: if `g` has the
    /// same sign there, `g` has no root in the cell and that end is the
    /// cell's minimum.
    fn convex_min(&mut self, c: Cell) -> Result<(), Error> {
        let p = self.p;
        let g = |st: &CurveState| {
            let (sn, cs) = st.theta.sin_cos();
            let (dx, dy) = (st.x - p[0], st.y - p[1]);
            (dx * cs + dy * sn, 1.0 + st.kappa * (-dx * sn + dy * cs))
        };
        let (mut lo, mut hi) = (c.a, c.b);
        let (mut s, mut st) = (c.mid, c.at_mid);
        let mut ends_open = [true, true];
        for _ in 0..NEWTON_STEPS {
            let (gv, dg) = g(&st);
            if gv > 0.0 {
                hi = s;
            } else {
                lo = s;
            }
            let mut next = s - gv / dg;
            let side = usize::from(next >= hi);
            if !(next > lo && next < hi) && [lo, hi][side] == [c.a, c.b][side] && ends_open[side] {
                ends_open[side] = false;
                let (ge, _) = g(&self.at([c.a, c.b][side])?);
                if (side == 0 && ge >= 0.0) || (side == 1 && ge <= 0.0) {
                    return Ok(());
                }
            }
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (next - s).abs() <= 1e-15 * (1.0 + s.abs()) {
                break;
            }
            s = next;
            st = self.at(s)?;
        }
        Ok(())
    }
}

/// `argmin_s |x(s) − p|` over the whole curve, within `tol` (absolute, in
/// the curve's units) of the least distance; `bounds` bound `|κ|` everywhere
/// on the curve and `|κ'|` by the bounds given (for an elastica, see
/// [`CurvatureBounds`]).
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite point, tolerance or bound;
/// [`Error::OutOfRange`] for `tol ≤ 0`, or when [`MAX_EVALUATIONS`] is not
/// enough (a tolerance below the rounding of the curve's coordinates).
pub fn nearest<C: ArcLengthCurve>(curve: &C, p: [f64; 2], bounds: CurvatureBounds, tol: f64) -> Result<Nearest, Error> {
    let kappa_max = bounds.kappa;
    for (name, v) in [("x", p[0]), ("y", p[1]), ("tol", tol), ("kappa_max", kappa_max), ("dkappa_max", bounds.dkappa)] {
        if !v.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    if !(tol > 0.0) {
        return Err(Error::OutOfRange { name: "tol", value: tol, expected: "tol > 0" });
    }
    let len = curve.length();
    let start = curve.state_at(0.0)?;
    let d0 = (start.x - p[0]).hypot(start.y - p[1]);
    let mut q = Search { curve, p, bounds, evals: 1, best: (start, d0), heap: BinaryHeap::new() };
    q.at(len)?;
    if len > 0.0 {
        // Uniform cells, cut at the breaks too (the bounds need a continuous tangent).
        for (a, b) in first_cells(curve, FIRST_CELLS) {
            q.push(a, b)?;
        }
    }
    while let Some(c) = q.heap.pop() {
        if c.bound >= q.best.1 - tol {
            break;
        }
        if q.evals > MAX_EVALUATIONS {
            return Err(Error::OutOfRange {
                name: "tol",
                value: tol,
                expected: "a tolerance the nearest-point search reaches in 2e5 evaluations (above the rounding of \
                           the curve's coordinates)",
            });
        }
        // d² strictly convex on the cell (d²'' = 2h ≥ 2 h_low > 0): the
        // cell's minimum is the root of (x − p)·t, or an end.
        if c.h_low > 0.05 {
            q.convex_min(c)?;
            continue;
        }
        q.push(c.a, c.mid)?;
        q.push(c.mid, c.b)?;
    }
    let (st, d) = q.best;
    Ok(Nearest { s: st.s, distance: d, point: [st.x, st.y] })
}
