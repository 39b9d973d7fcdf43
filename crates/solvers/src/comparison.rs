//! Horn's comparison curves for his symmetric problem (Horn 1983, sections
//! "A semicircle" to "Six arcs and more"): curves from `(1, 0)` with a
//! vertical tangent to the top `(0, H)` with a horizontal one, i.e. one
//! quadrant of a curve from `(−1, 0)` to `(1, 0)`, width 1. Each is given
//! with Horn's quadrant energy `E = ∫κ² ds`, length `L` and height `H`, and
//! a polyline for drawing.
//!
//! Also, for any data, the families users compare the elastica with: the
//! least-energy biarc, the G¹ clothoid and the least-energy cubic.
//!
//! Written here: these are Horn's own constructions (no library has them);
//! the root finding is plain bisection, run to the last bit.

use std::convert::Infallible;
use std::f64::consts::{FRAC_PI_2, PI};
use truespline_core::{golden_min, wrap_angle, ChordFrame, Error, Pose};

/// A comparison curve (one quadrant, width 1).
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Which curve.
    pub name: String,
    /// `∫κ² ds` over the quadrant.
    pub energy: f64,
    /// Arc length of the quadrant.
    pub length: f64,
    /// Height at the top.
    pub height: f64,
    /// The curve's own parameter: θ (two arcs), e (ellipse), c (n arcs), 0 otherwise.
    pub parameter: f64,
    /// Points from `(1, 0)` to `(0, H)`.
    pub points: Vec<[f64; 2]>,
}

/// Points per arc (or curve) in [`Comparison::points`].
const DRAW: usize = 64;
/// Bisection steps: 2^-200 of the bracket, i.e. to the last bit.
const BISECT: usize = 200;

/// Root of `f` in `[a, b]` (`f(a)`, `f(b)` of opposite signs) by bisection.
fn bisect(a: f64, b: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    bracket(a, b, f).map(|(a, b)| 0.5 * (a + b))
}

/// The final bracket `(a, b)` of bisection for a sign change of `f`, `a` on
/// the side of the original `a` (to the last bit).
fn bracket(mut a: f64, mut b: f64, f: impl Fn(f64) -> f64) -> Option<(f64, f64)> {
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

/// Circular arcs with radii `r[i]` turning the tangent from `alpha[i]` to
/// `alpha[i+1]` (measured from vertical; the normal points to the centre at
/// angle α from the x-axis), starting at `(x0, 0)`: the points and (W', H').
fn arcs(r: &[f64], alpha: &[f64], x0: f64) -> (Vec<[f64; 2]>, f64, f64) {
    let (mut x, mut y) = (x0, 0.0);
    let mut pts = vec![[x, y]];
    for (i, &ri) in r.iter().enumerate() {
        let (a0, a1) = (alpha[i], alpha[i + 1]);
        let (cx, cy) = (x - ri * a0.cos(), y - ri * a0.sin());
        for k in 1..=DRAW {
            let a = a0 + (a1 - a0) * k as f64 / DRAW as f64;
            pts.push([cx + ri * a.cos(), cy + ri * a.sin()]);
        }
        (x, y) = (cx + ri * a1.cos(), cy + ri * a1.sin());
    }
    (pts, x0 - x, y)
}

/// The semicircle: `E = L = π/2`, `H = 1`.
pub fn semicircle() -> Comparison {
    let (points, _, _) = arcs(&[1.0], &[0.0, FRAC_PI_2], 1.0);
    Comparison { name: "semicircle".into(), energy: FRAC_PI_2, length: FRAC_PI_2, height: 1.0, parameter: 0.0, points }
}

/// Horn's best two-arc curve: radius R over the turn θ, then r over
/// `π/2 − θ`, with `(R − r) cos θ = R − 1` (width 1); `E = θ/R + (π/2 − θ)/r`
/// minimised over (R, θ) by solving `∂E/∂R = ∂E/∂θ = 0` (nested bisection).
/// Horn: θ = 0.412868765, H = 1.2849161, E = 1.4789649, L = 1.8230795.
pub fn two_arc() -> Result<Comparison, Error> {
    let r_of = |big: f64, t: f64| big - (big - 1.0) / t.cos();
    // ∂E/∂R at fixed θ; its root R*(θ) lies in (1, 1/(1 − cos θ)) where r > 0.
    let de_dr = |big: f64, t: f64| {
        let r = r_of(big, t);
        -t / (big * big) - (FRAC_PI_2 - t) / (r * r) * (1.0 - 1.0 / t.cos())
    };
    let best_r = |t: f64| bisect(1.0, 1.0 / (1.0 - t.cos()) * (1.0 - 1e-12), |b| de_dr(b, t));
    // ∂E/∂θ at (R*(θ), θ) (the envelope theorem makes it dE*/dθ).
    let de_dt = |t: f64| {
        let Some(big) = best_r(t) else { return f64::NAN };
        let r = r_of(big, t);
        let dr_dt = -(big - 1.0) * t.tan() / t.cos();
        1.0 / big - 1.0 / r - (FRAC_PI_2 - t) / (r * r) * dr_dt
    };
    let fail = || Error::OutOfRange { name: "two_arc", value: f64::NAN, expected: "a two-arc optimum (internal)" };
    let t = bisect(0.05, 1.2, de_dt).ok_or_else(fail)?;
    let big = best_r(t).ok_or_else(fail)?;
    let r = r_of(big, t);
    let (points, _, height) = arcs(&[big, r], &[0.0, t, FRAC_PI_2], 1.0);
    Ok(Comparison {
        name: "two arcs".into(),
        energy: t / big + (FRAC_PI_2 - t) / r,
        length: big * t + r * (FRAC_PI_2 - t),
        height,
        parameter: t,
        points,
    })
}

/// `K(m)` and `E(m)` (parameter m = e²) by Carlson's R_F, R_D (`ellip`).
fn complete_ke(m: f64) -> Result<(f64, f64), Error> {
    let rf = ellip::elliprf(0.0, 1.0 - m, 1.0).map_err(Error::Special)?;
    let rd = ellip::elliprd(0.0, 1.0 - m, 1.0).map_err(Error::Special)?;
    Ok((rf, rf - m * rd / 3.0))
}

/// Quadrant energy of the ellipse `x = cos t, y = b sin t`:
/// `∫₀^{π/2} b² (sin²t + b² cos²t)^{−5/2} dt`, by the trapezoidal rule,
/// which converges geometrically for this smooth π-periodic even integrand.
fn ellipse_energy(b: f64) -> f64 {
    let n = 2048;
    let f = |t: f64| b * b * (t.sin().powi(2) + b * b * t.cos().powi(2)).powf(-2.5);
    let h = FRAC_PI_2 / n as f64;
    h * ((0.5 * (f(0.0) + f(FRAC_PI_2))) + (1..n).map(|i| f(i as f64 * h)).sum::<f64>())
}

/// Horn's best ellipse (semi-axes 1 and b = 1/sqrt(1 − e²)): e solves
/// `E(e)(4e⁴ − 5e² + 3) = K(e)(2e⁴ − 5e² + 3)` (Horn, "The best ellipse");
/// `H = b`, `L = b E(e)`. Horn: e = 0.6530018, H = 1.3203823,
/// E = 1.4674751, L = 1.8311202.
pub fn best_ellipse() -> Result<Comparison, Error> {
    let g = |e: f64| match complete_ke(e * e) {
        Ok((k, ee)) => ee * (4.0 * e.powi(4) - 5.0 * e * e + 3.0) - k * (2.0 * e.powi(4) - 5.0 * e * e + 3.0),
        Err(_) => f64::NAN,
    };
    let e = bisect(0.3, 0.9, g).ok_or(Error::OutOfRange {
        name: "ellipse",
        value: f64::NAN,
        expected: "a root of Horn's ellipse equation (internal)",
    })?;
    let b = 1.0 / (1.0 - e * e).sqrt();
    let (_, ee) = complete_ke(e * e)?;
    let points = (0..=DRAW).map(|i| {
        let t = FRAC_PI_2 * i as f64 / DRAW as f64;
        [t.cos(), b * t.sin()]
    });
    Ok(Comparison {
        name: "ellipse".into(),
        energy: ellipse_energy(b),
        length: b * ee,
        height: b,
        parameter: e,
        points: points.collect(),
    })
}

/// Horn's recursion for a given c: with `r0 = 1`, `α_{i+1}` from
/// `r_i²(cos α_i − cos α_{i+1})/(α_{i+1} − α_i) = c²` and
/// `r_{i+1} = c²/(r_i sin α_{i+1})`; returns the radii and angles
/// `α_0 … α_n` (α_n is π/2 when c is right), or `None` where a step has no
/// solution below π.
fn multi_arc_run(n: usize, c2: f64) -> Option<(Vec<f64>, Vec<f64>)> {
    let mut r = vec![1.0];
    let mut alpha = vec![0.0];
    for i in 0..n {
        let (ai, ri) = (alpha[i], r[i]);
        let target = c2 / (ri * ri);
        // The chord slope of −cos from α_i rises from sin α_i to a maximum and
        // falls again: α_{i+1} is its first crossing of the target in (α_i, π].
        let h = |a: f64| if a - ai <= 0.0 { ai.sin() - target } else { (ai.cos() - a.cos()) / (a - ai) - target };
        const GRID: usize = 512;
        let at = |k: usize| ai + (PI - ai) * k as f64 / GRID as f64;
        let k = (1..=GRID).find(|&k| h(at(k)) >= 0.0)?;
        let next = bisect(at(k - 1), at(k), h)?;
        alpha.push(next);
        if i + 1 < n {
            r.push(c2 / (ri * next.sin()));
        }
    }
    Some((r, alpha))
}

/// Most arcs of a Horn comparison curve ([`multi_arc`]).
pub const MAX_ARCS: usize = 4096;

/// Horn's optimum n-arc curve by his c-search: bisection on c for
/// `α_n(c) = π/2`, then `W', E', L', H'` scaled to width 1
/// (`E = E'W'`, `L = L'/W'`, `H = H'/W'`). n = 1 is the semicircle and n = 2
/// the best two-arc curve.
///
/// # Errors
/// [`Error::OutOfBounds`] for `n` outside `1..=`[`MAX_ARCS`].
pub fn multi_arc(n: usize) -> Result<Comparison, Error> {
    if !(1..=MAX_ARCS).contains(&n) {
        return Err(Error::OutOfBounds { name: "arcs", value: n as f64, lo: 1.0, hi: MAX_ARCS as f64 });
    }
    // α_n − π/2 as a function of c²; a failed run means c² was too large
    // (the optimum sits at the edge of the runs that succeed: just above it
    // the last step has no solution, so the bracket's lower end is used).
    let f = |c2: f64| multi_arc_run(n, c2).map_or(1.0, |(_, a)| a[n] - FRAC_PI_2);
    // c² lies between the last c² with α_n < π/2 and the first without.
    let mut lo = 1e-6;
    let mut hi = lo;
    while f(hi) < 0.0 && hi < 10.0 {
        lo = hi;
        hi *= 1.25;
    }
    let fail = Error::OutOfRange {
        name: "n",
        value: n as f64,
        expected: "a number of arcs for which Horn's c-search converges in double precision",
    };
    let (c2, _) = bracket(lo, hi, f).ok_or(fail.clone())?;
    let (r, alpha) = multi_arc_run(n, c2).ok_or(fail)?;
    let (mut w, mut e, mut l) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let d = alpha[i + 1] - alpha[i];
        w += r[i] * (alpha[i].cos() - alpha[i + 1].cos());
        e += d / r[i];
        l += d * r[i];
    }
    let (pts, _, h) = arcs(&r, &alpha, 1.0);
    // Scale to width 1 about the axis x = 0: the run starts at x = 1 with r0 = 1.
    let points = pts.iter().map(|p| [(p[0] - (1.0 - w)) / w, p[1] / w]).collect();
    Ok(Comparison {
        name: format!("{n} arcs"),
        energy: e * w,
        length: l / w,
        height: h / w,
        parameter: c2.sqrt(),
        points,
    })
}

/// Fresnel integrals `C(x) = ∫₀ˣ cos(πt²/2) dt`, `S(x) = ∫₀ˣ sin(πt²/2) dt`
/// by their power series (|x| ≤ 2; written here: a few terms suffice and no
/// well-kept crate offers them).
pub fn fresnel(x: f64) -> (f64, f64) {
    let z = FRAC_PI_2 * x * x;
    let (mut c, mut s) = (0.0, 0.0);
    // Σ (−1)^k z^{2k}/(2k)! · x/(4k+1) and Σ (−1)^k z^{2k+1}/(2k+1)! · x/(4k+3).
    let mut term = x; // (−1)^k z^j / j! · x
    for j in 0..60 {
        if j % 2 == 0 {
            c += term / (2 * j + 1) as f64;
        } else {
            s += term / (2 * j + 1) as f64;
        }
        term *= z / (j + 1) as f64 * if j % 2 == 1 { -1.0 } else { 1.0 };
        if term.abs() < 1e-18 * (c.abs() + s.abs()) {
            break;
        }
    }
    (c, s)
}

/// Horn's Cornu-spiral curve: `x = 1 − S(s)/S(1)`, `y = C(s)/S(1)`,
/// `s ∈ [0, 1]`, curvature linear in arc length; `H = C(1)/S(1)`,
/// `E = π²S(1)/3`, `L = 1/S(1)`. Horn: H = 1.779525, E = 1.441814,
/// L = 2.281755.
pub fn cornu() -> Comparison {
    let (c1, s1) = fresnel(1.0);
    let points = (0..=DRAW).map(|i| {
        let (c, s) = fresnel(i as f64 / DRAW as f64);
        [1.0 - s / s1, c / s1]
    });
    Comparison {
        name: "Cornu spiral".into(),
        energy: PI * PI * s1 / 3.0,
        length: 1.0 / s1,
        height: c1 / s1,
        parameter: 0.0,
        points: points.collect(),
    }
}

/// A comparison curve for arbitrary data (the families users compare the
/// elastica with): name, `∫κ² ds`, length, the family's parameters, and
/// points along it (for drawing and checking).
#[derive(Debug, Clone)]
pub struct FamilyCurve {
    /// "biarc", "clothoid" or "cubic".
    pub name: &'static str,
    /// Bending energy `∫κ² ds`.
    pub energy: f64,
    /// Arc length.
    pub length: f64,
    /// Family parameters: biarc `[k1, l1, k2, l2]`, clothoid `[κ0, κ', L]`,
    /// cubic `[α, β]` (the handle lengths).
    pub params: Vec<f64>,
    /// Points from the start to the end.
    pub points: Vec<[f64; 2]>,
}

/// `sin(x)/x`.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Checked data: finite, distinct end points; returns the chord vector.
fn chord_of(start: [f64; 3], end: [f64; 3]) -> Result<(f64, f64), Error> {
    ChordFrame::new(Pose::new(start[0], start[1], start[2]), Pose::new(end[0], end[1], end[2]))?;
    Ok((end[0] - start[0], end[1] - start[1]))
}

/// The biarc with junction tangent angle `tj`: arcs turning by
/// `Δ1 = wrap(tj − θ0)`, `Δ2 = wrap_angle(θ1 − tj)` whose chords `l·sinc(Δ/2)`
/// along the mean directions add up to the chord (a 2×2 linear system for
/// the lengths); `(energy, [k1, l1, k2, l2])`, `None` if a length is negative.
fn biarc_at(start: [f64; 3], end: [f64; 3], tj: f64) -> Option<(f64, [f64; 4])> {
    let (dx, dy) = (end[0] - start[0], end[1] - start[1]);
    let (d1, d2) = (wrap_angle(tj - start[2]), wrap_angle(end[2] - tj));
    let (m1, m2) = (start[2] + 0.5 * d1, tj + 0.5 * d2);
    let (u1, u2) = (
        [sinc(0.5 * d1) * m1.cos(), sinc(0.5 * d1) * m1.sin()],
        [sinc(0.5 * d2) * m2.cos(), sinc(0.5 * d2) * m2.sin()],
    );
    let det = u1[0] * u2[1] - u1[1] * u2[0];
    if det.abs() < 1e-14 {
        return None;
    }
    let l1 = (dx * u2[1] - dy * u2[0]) / det;
    let l2 = (u1[0] * dy - u1[1] * dx) / det;
    if !(l1 >= 0.0 && l2 >= 0.0) {
        return None;
    }
    let e = |d: f64, l: f64| {
        if d == 0.0 {
            0.0
        } else if l > 0.0 {
            d * d / l
        } else {
            f64::INFINITY
        }
    };
    let (k1, k2) = (if l1 > 0.0 { d1 / l1 } else { 0.0 }, if l2 > 0.0 { d2 / l2 } else { 0.0 });
    Some((e(d1, l1) + e(d2, l2), [k1, l1, k2, l2]))
}

/// Points along arcs given as `(curvature, length)` from `start`.
fn arc_points(start: [f64; 3], arcs: &[(f64, f64)]) -> Vec<[f64; 2]> {
    let (mut x, mut y, mut t) = (start[0], start[1], start[2]);
    let mut out = vec![[x, y]];
    for &(k, l) in arcs {
        let ds = l / DRAW as f64;
        for _ in 0..DRAW {
            // Exact step along a circle: chord ds·sinc(k·ds/2) at the mean angle.
            let m = t + 0.5 * k * ds;
            x += ds * sinc(0.5 * k * ds) * m.cos();
            y += ds * sinc(0.5 * k * ds) * m.sin();
            t += k * ds;
            out.push([x, y]);
        }
    }
    out
}

/// The biarc of least `∫κ²` between the poses: the junction tangent angle
/// scanned at 1440 points, the best feasible one refined by golden-section
/// search; turns of at most π per arc.
///
/// # Errors
/// NaN/inf data or coincident end points.
pub fn min_energy_biarc(start: [f64; 3], end: [f64; 3]) -> Result<FamilyCurve, Error> {
    chord_of(start, end)?;
    let n = 1440;
    let e = |t: f64| biarc_at(start, end, t).map_or(f64::INFINITY, |r| r.0);
    let best =
        (0..n).map(|i| -PI + 2.0 * PI * i as f64 / n as f64).min_by(|a, b| e(*a).total_cmp(&e(*b))).unwrap_or(0.0);
    let (dx, dy) = (end[0] - start[0], end[1] - start[1]);
    let phi = dy.atan2(dx);
    if wrap_angle(start[2] - phi).abs() < 1e-12 && wrap_angle(end[2] - phi).abs() < 1e-12 {
        // Straight-line data: the segment (both turns zero; the linear system is singular).
        let l = dx.hypot(dy);
        return Ok(FamilyCurve {
            name: "biarc",
            energy: 0.0,
            length: l,
            params: vec![0.0, 0.5 * l, 0.0, 0.5 * l],
            points: arc_points(start, &[(0.0, l)]),
        });
    }
    if !e(best).is_finite() {
        return Err(Error::NoCurve("no biarc with turns of at most pi per arc joins these poses"));
    }
    let h = 2.0 * PI / n as f64;
    let t = match golden_min(|t| Ok::<f64, Infallible>(e(t)), best - h, best + h, 80) {
        Ok((t, _)) => t,
        Err(never) => match never {},
    };
    let (energy, p) =
        biarc_at(start, end, t).or_else(|| biarc_at(start, end, best)).unwrap_or((f64::INFINITY, [0.0; 4]));
    let points = arc_points(start, &[(p[0], p[1]), (p[2], p[3])]);
    Ok(FamilyCurve { name: "biarc", energy, length: p[1] + p[3], params: p.to_vec(), points })
}

/// Weight of node `i` of composite Simpson on `n` panels (`n` even): 1, 4,
/// 2, …, 4, 1 (times h/3).
fn simpson_weight(i: usize, n: usize) -> f64 {
    if i == 0 || i == n {
        1.0
    } else if i % 2 == 1 {
        4.0
    } else {
        2.0
    }
}

/// `∫₀¹ (cos, sin)(φ0 + B t + A t²) dt` by composite Simpson (4000 panels;
/// the phase varies by at most a few tens of radians here).
fn clothoid_integrals(phi0: f64, b: f64, a: f64) -> (f64, f64) {
    let n = 4000;
    let h = 1.0 / n as f64;
    let (mut c, mut s) = (0.0, 0.0);
    for i in 0..=n {
        let t = i as f64 * h;
        let w = simpson_weight(i, n);
        let (sn, cs) = (phi0 + b * t + a * t * t).sin_cos();
        c += w * cs;
        s += w * sn;
    }
    (c * h / 3.0, s * h / 3.0)
}

/// The root A of `∫₀¹ sin(φ0 + (Δ − A)t + At²) dt = 0` with
/// `∫₀¹ cos(…) > 0` and the least |A| in |A| ≤ 8π (scan and bisection).
fn clothoid_root(phi0: f64, delta: f64) -> Option<f64> {
    let g = |a: f64| clothoid_integrals(phi0, delta - a, a).1;
    let (n, amax) = (800, 8.0 * PI);
    let mut roots: Vec<f64> = Vec::new();
    let mut prev = (-amax, g(-amax));
    for i in 1..=n {
        let a = -amax + 2.0 * amax * i as f64 / n as f64;
        let ga = g(a);
        if prev.1 == 0.0 || prev.1 * ga < 0.0 {
            roots.extend(bisect(prev.0, a, g));
        }
        prev = (a, ga);
    }
    roots.retain(|&a| clothoid_integrals(phi0, delta - a, a).0 > 0.0);
    roots.into_iter().min_by(|x, y| x.abs().total_cmp(&y.abs()))
}

/// The G¹ clothoid (Euler spiral, κ linear in s) between the poses, after
/// Bertolazzi & Frego's reduction: in the chord frame with unit chord,
/// `θ(t) = φ0 + (Δ − A)t + At²` (t = s/L, Δ the total turning), and A solves
/// `∫₀¹ sin θ = 0`; then `L = 1/∫₀¹ cos θ`. Of the roots with `L > 0` the
/// one of least |A| is taken (their fundamental solution), for the turning
/// `Δ = wrap(θ1 − θ0)` and `Δ ∓ 2π`, the cheapest kept. Energy
/// `∫κ² = L(κ0² + κ0κ'L + κ'²L²/3)`.
///
/// # Errors
/// NaN/inf data, coincident points, or no root (not expected).
pub fn clothoid_g1(start: [f64; 3], end: [f64; 3]) -> Result<FamilyCurve, Error> {
    let (dx, dy) = chord_of(start, end)?;
    let (d, phi) = (dx.hypot(dy), dy.atan2(dx));
    let phi0 = wrap_angle(start[2] - phi);
    // The turning: the wrapped one, or one turn less or more where that is
    // cheaper (at a turning of exactly ±π both directions are candidates).
    let base = wrap_angle(end[2] - start[2]);
    let (mut best, mut best_e): (Option<(f64, f64, f64)>, f64) = (None, f64::INFINITY);
    for delta in [base, base - 2.0 * PI, base + 2.0 * PI] {
        let Some(a) = clothoid_root(phi0, delta) else { continue };
        let (c, _) = clothoid_integrals(phi0, delta - a, a);
        let l = d / c;
        let (k0, dk) = ((delta - a) / l, 2.0 * a / (l * l));
        let e = l * (k0 * k0 + k0 * dk * l + dk * dk * l * l / 3.0);
        if e < best_e {
            (best, best_e) = (Some((k0, dk, l)), e);
        }
    }
    let (k0, dk, l) = best.ok_or(Error::NoCurve(
        "no clothoid with |A| <= 8 pi (curvature change times length squared over 2) joins these poses",
    ))?;
    let energy = best_e;
    // Points: θ(s) = θ0 + κ0 s + κ' s²/2, positions by Simpson on each step.
    let mut points = vec![[start[0], start[1]]];
    let (mut x, mut y) = (start[0], start[1]);
    let th = |s: f64| start[2] + k0 * s + 0.5 * dk * s * s;
    let steps = 4 * DRAW;
    for i in 0..steps {
        let (s0, s1) = (l * i as f64 / steps as f64, l * (i + 1) as f64 / steps as f64);
        let sm = 0.5 * (s0 + s1);
        let w = (s1 - s0) / 6.0;
        x += w * (th(s0).cos() + 4.0 * th(sm).cos() + th(s1).cos());
        y += w * (th(s0).sin() + 4.0 * th(sm).sin() + th(s1).sin());
        points.push([x, y]);
    }
    Ok(FamilyCurve { name: "clothoid", energy, length: l, params: vec![k0, dk, l], points })
}

/// `∫κ² ds` and the length of the cubic Bézier `P0, P0 + αT0, P1 − βT1, P1`
/// by composite Simpson in the parameter (2000 panels).
fn cubic_energy(start: [f64; 3], end: [f64; 3], al: f64, be: f64) -> (f64, f64) {
    let p = cubic_controls(start, end, al, be);
    let n = 2000;
    let (mut e, mut len) = (0.0, 0.0);
    for i in 0..=n {
        let t = i as f64 / n as f64;
        let w = simpson_weight(i, n);
        let mt = 1.0 - t;
        let d1: Vec<f64> = (0..2)
            .map(|k| {
                3.0 * (mt * mt * (p[1][k] - p[0][k]) + 2.0 * mt * t * (p[2][k] - p[1][k]) + t * t * (p[3][k] - p[2][k]))
            })
            .collect();
        let d2: Vec<f64> = (0..2)
            .map(|k| 6.0 * (mt * (p[2][k] - 2.0 * p[1][k] + p[0][k]) + t * (p[3][k] - 2.0 * p[2][k] + p[1][k])))
            .collect();
        let v = d1[0].hypot(d1[1]);
        let cross = d1[0] * d2[1] - d1[1] * d2[0];
        e += w * if v > 0.0 { cross * cross / v.powi(5) } else { f64::INFINITY };
        len += w * v;
    }
    (e / (3.0 * n as f64), len / (3.0 * n as f64))
}

fn cubic_controls(start: [f64; 3], end: [f64; 3], al: f64, be: f64) -> [[f64; 2]; 4] {
    let (t0, t1) = (start[2].sin_cos(), end[2].sin_cos());
    [
        [start[0], start[1]],
        [start[0] + al * t0.1, start[1] + al * t0.0],
        [end[0] - be * t1.1, end[1] - be * t1.0],
        [end[0], end[1]],
    ]
}

/// The cubic Hermite (Bézier) curve with the given end tangents and the
/// handle lengths α, β > 0 that minimise `∫κ² ds` (the extension
/// Bruckstein & Netravali propose in section 4): Nelder–Mead on
/// `(ln α, ln β)` from α = β = chord/3, 400 iterations at most, handles
/// within [10⁻³, 4] chords.
///
/// # Errors
/// NaN/inf data or coincident end points; no minimum inside the box.
pub fn cubic_min_energy(start: [f64; 3], end: [f64; 3]) -> Result<FamilyCurve, Error> {
    let (dx, dy) = chord_of(start, end)?;
    let d = dx.hypot(dy);
    // Handles between 1e-3 and 4 chords: beyond, ∫κ² can fall without bound
    // as the curve grows into a loop, and a minimum on the box edge is not one.
    let (lo, hi) = (1e-3f64.ln(), 4f64.ln());
    let f = |u: [f64; 2]| {
        if u.iter().any(|v| !(lo..=hi).contains(v)) {
            return f64::INFINITY;
        }
        let e = cubic_energy(start, end, d * u[0].exp(), d * u[1].exp()).0;
        if e.is_finite() {
            e
        } else {
            f64::INFINITY
        }
    };
    let u = nelder_mead(f, [(1.0f64 / 3.0).ln(); 2], 0.5, 400);
    if u.iter().any(|v| (v - lo).abs() < 1e-3 || (v - hi).abs() < 1e-3) {
        return Err(Error::NoCurve(
            "no energy-optimal handles: the cubic's energy keeps falling as its handles grow (no minimum with handles up to 4 chords)",
        ));
    }
    let (a, b) = (d * u[0].exp(), d * u[1].exp());
    let (energy, length) = cubic_energy(start, end, a, b);
    let p = cubic_controls(start, end, a, b);
    let points = (0..=4 * DRAW)
        .map(|i| {
            let t = i as f64 / (4 * DRAW) as f64;
            let mt = 1.0 - t;
            let w = [mt * mt * mt, 3.0 * mt * mt * t, 3.0 * mt * t * t, t * t * t];
            [(0..4).map(|j| w[j] * p[j][0]).sum(), (0..4).map(|j| w[j] * p[j][1]).sum()]
        })
        .collect();
    Ok(FamilyCurve { name: "cubic", energy, length, params: vec![a, b], points })
}

/// Nelder–Mead minimisation in two variables (written here: a few lines;
/// standard coefficients 1, 2, 1/2, 1/2), at most `iters` iterations.
fn nelder_mead(f: impl Fn([f64; 2]) -> f64, x0: [f64; 2], step: f64, iters: usize) -> [f64; 2] {
    let mut s = [x0, [x0[0] + step, x0[1]], [x0[0], x0[1] + step]];
    let mut v = s.map(&f);
    for _ in 0..iters {
        let mut idx = [0, 1, 2];
        idx.sort_by(|&i, &j| v[i].total_cmp(&v[j]));
        (s, v) = (idx.map(|i| s[i]), idx.map(|i| v[i]));
        if (v[2] - v[0]).abs() <= 1e-15 * v[0].abs().max(1e-300)
            && (s[2][0] - s[0][0]).abs() + (s[2][1] - s[0][1]).abs() < 1e-12
        {
            break;
        }
        let c = [(s[0][0] + s[1][0]) / 2.0, (s[0][1] + s[1][1]) / 2.0];
        let at = |t: f64| [c[0] + t * (s[2][0] - c[0]), c[1] + t * (s[2][1] - c[1])];
        let r = at(-1.0);
        let fr = f(r);
        if fr < v[0] {
            let e = at(-2.0);
            let fe = f(e);
            (s[2], v[2]) = if fe < fr { (e, fe) } else { (r, fr) };
        } else if fr < v[1] {
            (s[2], v[2]) = (r, fr);
        } else {
            let k = if fr < v[2] { at(-0.5) } else { at(0.5) };
            let fk = f(k);
            if fk < v[2].min(fr) {
                (s[2], v[2]) = (k, fk);
            } else {
                for i in 1..3 {
                    s[i] = [(s[0][0] + s[i][0]) / 2.0, (s[0][1] + s[i][1]) / 2.0];
                    v[i] = f(s[i]);
                }
            }
        }
    }
    let best = (0..3).min_by(|&i, &j| v[i].total_cmp(&v[j])).unwrap_or(0);
    s[best]
}
