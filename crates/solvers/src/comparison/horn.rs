//! Horn's comparison curves for his symmetric problem (Horn 1983, sections
//! "A semicircle" to "Six arcs and more"): curves from `(1, 0)` with a
//! vertical tangent to the top `(0, H)` with a horizontal one, i.e. one
//! quadrant of a curve from `(−1, 0)` to `(1, 0)`, width 1. Each is given
//! with Horn's quadrant energy `E = ∫κ² ds`, length `L` and height `H`, and
//! a polyline for drawing.
//!
//! Written here: these are Horn's own constructions (no library has them);
//! the root finding is [`crate::roots::bisect`], run to the last bit.

use super::DRAW;
use crate::roots::{bisect, bracket};
use std::f64::consts::{FRAC_PI_2, PI};
use truespline_core::{Error, JacobiParam};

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

/// `K(m)` and `E(m) = K(m) − m·D(m)` (parameter m = e²), from the core's
/// complete integrals (Carlson's R_F, R_D through `ellip`).
fn complete_ke(m: f64) -> Result<(f64, f64), Error> {
    let (k, d) = JacobiParam::new(m, 1.0 - m)?.complete_integrals()?;
    Ok((k, k - m * d))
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
