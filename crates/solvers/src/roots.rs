//! Every zero of a univariate function on an interval, without assuming
//! how many there are: the bracketing of Brunnett & Wendt section 4 made
//! robust (tanh-sinh sampling, slope-certified cells, Brent's method,
//! golden-section probes for tangential zeros). Used by the tension and
//! scale-invariant solvers. Written by hand: no crate certifies cells
//! zero-free, which completeness needs; Brent's method is inlined so the
//! objective can fail (`None`) where the curve does not exist.
//!
//! The objective returns two components: the first is the one searched;
//! the second is a fallback searched on cells where the first vanishes at
//! both ends up to rounding (pass the first twice when there is none).
//!
//! Also plain bisection of one known sign change ([`bisect`], [`bracket`]),
//! for the comparison curves' constructions.

use std::f64::consts::FRAC_PI_2;
use truespline_core::golden_min;

/// Brent's method tolerance in the parameter, relative.
const ROOT_TOL: f64 = 1e-15;
/// Golden-section steps when probing a local minimum of |f|.
const GOLDEN_STEPS: usize = 40;

/// Point `t(v)` of the double-exponential map of `[a, b]` (tanh-sinh):
/// `t = a + (b − a)(1 + tanh(π/2·sinh v))/2`, written from the nearer end so
/// that distances down to `1e-15·(b − a)` from either end are exact.
pub(crate) fn tanh_sinh(a: f64, b: f64, v: f64) -> f64 {
    let x = FRAC_PI_2 * v.sinh();
    if x < 0.0 {
        a + (b - a) / (1.0 + (-2.0 * x).exp())
    } else {
        b - (b - a) / (1.0 + (2.0 * x).exp())
    }
}

/// `|v|` where the tanh-sinh points come within 1e-15 of the ends:
/// `π/2·sinh V = 17.3`, i.e. `(1 + e^{2x})⁻¹ = 1e-15`.
const TANH_SINH_EDGE: f64 = 3.09;
/// A cell is bisected at most this many times (a factor 2^-12 in v).
const MAX_DEPTH: u32 = 12;
/// Safety factor on the local slope estimate when certifying a cell zero-free.
/// Against 8 times denser sampling on 35,000 random problems the first real
/// loss (a pair in a second period) appears at 1.5; 4 keeps a margin.
const SLOPE_SAFETY: f64 = 4.0;
/// Below this |f| (chord units) the objective is at its rounding level: no
/// further bisection, one golden-section probe per run of such cells.
pub(crate) const FLAT: f64 = 1e-9;
/// |f| (chord units) beyond which a monotone run of samples is taken as
/// zero-free cell by cell (see `open_cell`).
const FAR: f64 = 1e3;
/// Rounding level of an objective value (chord units): Brent stops there.
const NOISE: f64 = 1e-14;

/// Zeros of one objective on `[a, b]`, an interval where it is continuous
/// except where Theorem 7's L wraps (handled by the caller) and possibly
/// singular at the ends (borderline cusps). The parameter is sampled at
/// `cells + 1` points uniform in `v` of the tanh-sinh map [`tanh_sinh`], which
/// crowds them doubly exponentially towards the ends where f varies like
/// `ln(t − a)` (the borderline cusps; BW section 4: the paper's "few evaluations per interval",
/// but without relying on its empirical observations (a), (b)). A cell
/// `[v_i, v_{i+1}]` without a sign change is certified free of zeros when
/// `|f_i| + |f_{i+1}| > S·M·h`, M the largest slope of it and its
/// neighbours (a zero inside would need a steeper slope); otherwise it is
/// bisected, up to [`MAX_DEPTH`] times, and a cell still not certified is
/// probed by golden-section search for a minimum of |f| (a tangential zero
/// or a close pair). Sign changes are refined by Brent's method.
pub(crate) fn zeros_between(f: &mut dyn FnMut(f64) -> Option<[f64; 2]>, a: f64, b: f64, cells: usize) -> Vec<f64> {
    let h0 = 2.0 * TANH_SINH_EDGE / cells as f64;
    // Samples (v, t, depth of the cell to the right, f for both coordinates).
    let mut pts: Vec<Sample> = Vec::with_capacity(2 * cells + 4);
    let mut sample = |v: f64, t: f64, depth: u32| -> Sample { (v, t, depth, f(t)) };
    pts.push(sample(-TANH_SINH_EDGE - h0, a, 0));
    for i in 0..=cells {
        let v = -TANH_SINH_EDGE + h0 * i as f64;
        pts.push(sample(v, tanh_sinh(a, b, v), 0));
    }
    pts.push(sample(TANH_SINH_EDGE + h0, b, 0));
    pts.dedup_by(|x, y| x.1 == y.1);
    // Bound on bisections per subinterval (cells left open are probed).
    let mut budget = 8 * cells + 64;
    // Refine until every cell is certified, bracketed or at full depth.
    let mut i = 0;
    while i + 1 < pts.len() && budget > 0 {
        if !open_cell(&pts, i, cell_coord(&pts, i)) || pts[i].2 >= MAX_DEPTH {
            i += 1;
            continue;
        }
        let depth = pts[i].2;
        let v = 0.5 * (pts[i].0 + pts[i + 1].0);
        // The exact end points sit outside the map's range: bisect in t there.
        let t = if pts[i].0 < -TANH_SINH_EDGE || pts[i + 1].0 > TANH_SINH_EDGE {
            0.5 * (pts[i].1 + pts[i + 1].1)
        } else {
            tanh_sinh(a, b, v)
        };
        if !(t > pts[i].1 && t < pts[i + 1].1) {
            pts[i].2 = MAX_DEPTH;
            continue;
        }
        budget -= 1;
        let mid = sample(v, t, depth + 1);
        pts[i].2 = depth + 1;
        pts.insert(i + 1, mid);
        // Re-examine the cell before too: its slope estimate may have grown.
        i = i.saturating_sub(1);
    }
    let scale = b - a;
    let mut out = Vec::new();
    for i in 0..pts.len() {
        let coord = cell_coord(&pts, i);
        let comp = |p: &Sample| p.3.map(|v| v[coord]);
        let Some(fa) = comp(&pts[i]) else { continue };
        if fa == 0.0 {
            out.push(pts[i].1);
        } else if let Some(fb) = pts.get(i + 1).and_then(comp) {
            if fa * fb < 0.0 {
                out.extend(brent(f, coord, pts[i].1, pts[i + 1].1, fa, fb, scale));
            }
        }
    }
    // Probe each run of cells still open or flat, between its outer points.
    let suspect = |i: usize| {
        let c = cell_coord(&pts, i);
        open_cell(&pts, i, c) || flat_cell(&pts, i, c)
    };
    let mut i = 0;
    while i + 1 < pts.len() {
        if !suspect(i) {
            i += 1;
            continue;
        }
        let first = i;
        while i + 2 < pts.len() && suspect(i + 1) {
            i += 1;
        }
        let c = cell_coord(&pts, first);
        out.extend(probe_minimum(
            f,
            c,
            (pts[first].1, value(&pts, first, c)),
            (pts[i + 1].1, value(&pts, i + 1, c)),
            scale,
        ));
        i += 1;
    }
    out
}

/// The component searched on cell `i`: 0, or the fallback 1 where the first
/// vanishes at both samples up to rounding. In the tension solver the first
/// is BW's (35), `x¹ − P¹`, which vanishes identically where κ0' ≡ 0
/// (Theorem 8's exception, e.g. straight-line data); the fallback is
/// `x² − P²`.
fn cell_coord(pts: &[Sample], i: usize) -> usize {
    let zero = |k: usize| pts.get(k).and_then(|p| p.3).is_some_and(|f| f[0].abs() <= 1e-12 * (1.0 + f[1].abs()));
    usize::from(zero(i) && zero(i + 1))
}

/// One sample of [`zeros_between`]: `(v, t, depth of the cell to its right, f for both coordinates)`.
type Sample = (f64, f64, u32, Option<[f64; 2]>);

/// Component `coord` of f at sample `k` (`None`: no such sample, or f undefined there).
fn value(pts: &[Sample], k: usize, coord: usize) -> Option<f64> {
    pts.get(k).and_then(|p| p.3).map(|v| v[coord])
}

/// Whether cell `i` (between samples i and i+1) may hide zeros that its
/// samples do not show: with one end undefined, where f continued towards
/// it could reach 0 in the cell; with both ends defined, no sign change,
/// above the noise floor [`FLAT`], and not certified by the slope test
/// `|f_i| + |f_{i+1}| > S·M·Δv`, with M the largest slope of the cell and its
/// neighbours (slopes and magnitudes of f with a zero at a subinterval end
/// divided out, see [`divided`]; the noise floor on f itself). A cell
/// whose own slope exceeds 8 times its neighbours' holds a
/// jump of f (where Theorem 7's L wraps from T to 0+) and is suspect only
/// where a side continued by the neighbours' slope reaches zero in it.
fn open_cell(pts: &[Sample], i: usize, coord: usize) -> bool {
    let raw = |k: usize| value(pts, k, coord);
    let f = |k: usize| divided(pts, k, coord);
    let dv = |k: usize| pts[k + 1].0 - pts[k].0;
    let (fa, fb) = match (f(i), f(i + 1)) {
        (Some(fa), Some(fb)) => (fa, fb),
        (None, None) => return false,
        (a, _) => {
            // One end undefined (the edge of where the curve exists): suspect
            // where f, continued at the slope from its defined neighbour
            // (times the safety factor), reaches 0 in the cell. A zero can sit
            // at such an edge (met in case 3, where f tends to 0 there).
            let (k, outer, side) =
                if a.is_some() { (i, i.checked_sub(1), i.checked_sub(1)) } else { (i + 1, Some(i + 2), Some(i + 1)) };
            let (Some(fk), Some(g), Some(c)) = (f(k), outer.and_then(f), side) else { return false };
            let slope = (fk - g).abs() / dv(c);
            return raw(k).is_some_and(|x| x.abs() > FLAT)
                && fk.abs() < g.abs()
                && fk.abs() <= SLOPE_SAFETY * slope * dv(i);
        }
    };
    // A sign change brackets a zero; but an end at the rounding level (a
    // zero at the sample, or Theorem 8's exception where f vanishes without
    // a solution) brackets nothing else: the rest of the cell is tested.
    let (Some(ra), Some(rb)) = (raw(i), raw(i + 1)) else { return false };
    if ra.abs().max(rb.abs()) <= FLAT || (fa * fb <= 0.0 && ra.abs().min(rb.abs()) > FLAT) {
        return false;
    }
    let slope = |k: usize| match (f(k), f(k + 1)) {
        (Some(x), Some(y)) => (y - x).abs() / (pts[k + 1].0 - pts[k].0),
        _ => 0.0,
    };
    // Next to a simple zero (a sign change in a neighbouring cell) with f
    // monotone over the four samples around at slopes of similar size, the
    // cell is only the zero's flank.
    let monotone = i > 0
        && match (f(i - 1), f(i + 2)) {
            (Some(f0), Some(f3)) => {
                let (d0, d1, d2) = ((fa - f0) / dv(i - 1), (fb - fa) / dv(i), (f3 - fb) / dv(i + 1));
                let flank = f0 * fa <= 0.0 || fb * f3 <= 0.0;
                // Slopes within a factor 4 of each other: a smooth crossing, not a
                // jump, nor a wide cell beside narrow ones (after bisection) whose
                // like steps in f hide a dip.
                let (lo, hi) = (d0.abs().min(d1.abs()).min(d2.abs()), d0.abs().max(d1.abs()).max(d2.abs()));
                flank && d0 * d1 > 0.0 && d1 * d2 > 0.0 && hi <= 4.0 * lo
            }
            _ => false,
        };
    // Far from zero at both samples and monotone over the four around
    // (where L grows without bound as κ0 → 0 at σ = 0, f runs like 1/κ0 and
    // the slope test cannot certify it at any depth): a zero inside would
    // need f to turn twice within the cell.
    let far = i > 0
        && ra.abs().min(rb.abs()) > FAR
        && match (raw(i - 1), raw(i + 2)) {
            (Some(f0), Some(f3)) => (ra - f0) * (rb - ra) > 0.0 && (rb - ra) * (f3 - rb) > 0.0,
            _ => false,
        };
    if monotone || far {
        return false;
    }
    let near = slope(i + 1).max(if i > 0 { slope(i - 1) } else { 0.0 });
    let dv = pts[i + 1].0 - pts[i].0;
    if slope(i) > 8.0 * near {
        // A jump: suspect only where one side, continued, reaches 0 in the
        // cell (a zero at the wrap, L = T, approached from that side).
        return fa.abs().min(fb.abs()) <= SLOPE_SAFETY * near * dv;
    }
    fa.abs() + fb.abs() <= SLOPE_SAFETY * slope(i).max(near) * dv
}

/// Component `coord` of f at sample `k`, for the slope tests of
/// [`open_cell`], with a zero that f has at an end of the subinterval (f
/// there at the rounding level: a special value (45) where Theorem 8's
/// exception makes f vanish, or a solution at a cut) divided out:
/// `g = f·(b − a)/(t − a)`, and likewise at b. Near such an end the
/// tanh-sinh samples crowd where f ≈ f'(a)(t − a) is tiny and grows by
/// orders of magnitude from sample to sample, which the slope test on f
/// cannot certify short of the depth limit; g is smooth and nearly
/// constant there, and has the same sign and zeros inside. At the end
/// sample itself g is taken from its neighbour. Against 8 times denser
/// sampling on 100,000 random problems (all σ ranges, cases 2 and 3, up to
/// three periods) the search finds the same solutions as on f, with 16 %
/// fewer evaluations in general and 42 % fewer at σ = 0.
fn divided(pts: &[Sample], k: usize, coord: usize) -> Option<f64> {
    let n = pts.len();
    let val = |k: usize| value(pts, k, coord);
    let at_zero = |k: usize| n >= 3 && val(k).is_some_and(|x| x.abs() <= FLAT);
    let (za, zb) = (at_zero(0), at_zero(n - 1));
    if !(za || zb) {
        return val(k);
    }
    let k = if za && k == 0 {
        1
    } else if zb && k == n - 1 {
        n - 2
    } else {
        k
    };
    let (a, b, t) = (pts[0].1, pts[n - 1].1, pts.get(k)?.1);
    let mut w = 1.0;
    if za {
        w *= (b - a) / (t - a);
    }
    if zb {
        w *= (b - a) / (b - t);
    }
    val(k).map(|x| x * w)
}

/// Whether cell `i` lies in the noise floor: both |f| ≤ [`FLAT`], no sign change.
fn flat_cell(pts: &[Sample], i: usize, coord: usize) -> bool {
    let f = |k: usize| value(pts, k, coord);
    // Flat cells beside a sign change are the flanks of that simple zero.
    let beside_zero = |k: Option<usize>| k.and_then(|k| Some(f(k)? * f(k + 1)? <= 0.0)).unwrap_or(false);
    matches!((f(i), f(i + 1)), (Some(fa), Some(fb)) if fa * fb > 0.0 && fa.abs().max(fb.abs()) <= FLAT)
        && !beside_zero(i.checked_sub(1))
        && !beside_zero(Some(i + 1))
}

/// Brent's method (bracketed inverse quadratic / secant / bisection) for a
/// sign change of f on [a, b]; `None` if f is undefined inside.
fn brent(
    f: &mut dyn FnMut(f64) -> Option<[f64; 2]>,
    coord: usize,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    scale: f64,
) -> Option<f64> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa.abs() < fb.abs() {
        std::mem::swap(&mut a, &mut b);
        std::mem::swap(&mut fa, &mut fb);
    }
    let (mut c, mut fc, mut d) = (a, fa, b - a);
    let mut bisected = true;
    for _ in 0..200 {
        // Stop at the bracket's last bits, or where f is at its rounding level.
        if fb == 0.0 || fb.abs() <= NOISE || (b - a).abs() <= ROOT_TOL * scale + 4.0 * f64::EPSILON * b.abs() {
            return Some(b);
        }
        let mut s = if fa != fc && fb != fc {
            a * fb * fc / ((fa - fb) * (fa - fc))
                + b * fa * fc / ((fb - fa) * (fb - fc))
                + c * fa * fb / ((fc - fa) * (fc - fb))
        } else {
            b - fb * (b - a) / (fb - fa)
        };
        let lo = (3.0 * a + b) / 4.0;
        let between = if lo < b { s > lo && s < b } else { s > b && s < lo };
        if !between
            || (bisected && (s - b).abs() >= (b - c).abs() / 2.0)
            || (!bisected && (s - b).abs() >= (c - d).abs() / 2.0)
        {
            s = 0.5 * (a + b);
            bisected = true;
        } else {
            bisected = false;
        }
        let fs = f(s)?[coord];
        d = c;
        c = b;
        fc = fb;
        if fa * fs < 0.0 {
            b = s;
            fb = fs;
        } else {
            a = s;
            fa = fs;
        }
        if fa.abs() < fb.abs() {
            std::mem::swap(&mut a, &mut b);
            std::mem::swap(&mut fa, &mut fb);
        }
    }
    Some(b)
}

/// Golden-section minimisation of |f| on [a, b], given f's samples there
/// (`None`: undefined); returns zeros found: a sign change (refined by
/// Brent) or a minimum with |f| below the acceptance level. The search ends
/// at the rounding level of f or of the parameter.
fn probe_minimum(
    f: &mut dyn FnMut(f64) -> Option<[f64; 2]>,
    coord: usize,
    (a, fa): (f64, Option<f64>),
    (b, fb): (f64, Option<f64>),
    scale: f64,
) -> Vec<f64> {
    /// Why the probe stopped before its last step.
    enum Stop {
        Undefined,
        AtNoise(f64),
        SignChange(f64, f64),
    }
    let Some(fa) = fa else { return vec![] };
    // Steps until the bracket, 0.618^k (b − a), is at the parameter's rounding level.
    let steps = (0..GOLDEN_STEPS).take_while(|&k| (b - a) * 0.618_f64.powi(k as i32) > 1e-13 * scale).count();
    let found = golden_min(
        |t| match at(f, coord, t) {
            None => Err(Stop::Undefined),
            Some(v) if v.abs() <= NOISE => Err(Stop::AtNoise(t)),
            Some(v) if v * fa < 0.0 => Err(Stop::SignChange(t, v)),
            Some(v) => Ok(v.abs()),
        },
        a,
        b,
        steps,
    );
    match found {
        Ok((x, _)) | Err(Stop::AtNoise(x)) => vec![x],
        Err(Stop::Undefined) => vec![],
        Err(Stop::SignChange(x, fx)) => {
            // A close pair of zeros: one on each side of x.
            let mut out: Vec<f64> = brent(f, coord, a, x, fa, fx, scale).into_iter().collect();
            out.extend(brent(f, coord, x, b, fx, fb.unwrap_or(fa), scale));
            out
        }
    }
}

/// Component `coord` of `f(t)`.
fn at(f: &mut dyn FnMut(f64) -> Option<[f64; 2]>, coord: usize, t: f64) -> Option<f64> {
    f(t).map(|v| v[coord])
}

/// Bisection steps: 2^-200 of the bracket, i.e. to the last bit.
const BISECT: usize = 200;

/// Root of `f` in `[a, b]` (`f(a)`, `f(b)` of opposite signs) by bisection.
pub(crate) fn bisect(a: f64, b: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    bracket(a, b, f).map(|(a, b)| 0.5 * (a + b))
}

/// The final bracket `(a, b)` of bisection for a sign change of `f`, `a` on
/// the side of the original `a` (to the last bit).
pub(crate) fn bracket(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> Option<(f64, f64)> {
    let (mut fa, fb) = (f(a), f(b));
    if !(fa * fb <= 0.0) {
        return None;
    }
    for _ in 0..BISECT {
        let m = 0.5 * (a + b);
        if m <= a.min(b) || m >= a.max(b) {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return Some((m, m));
        }
        if (fm < 0.0) == (fa < 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    Some((a, b))
}
