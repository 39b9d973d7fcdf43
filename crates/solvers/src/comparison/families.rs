//! The families users compare the elastica with, for any two poses: the
//! least-energy biarc, the G¹ clothoid (Bertolazzi & Frego's reduction) and
//! the least-energy cubic Bézier (Bruckstein & Netravali section 4's
//! extension), each with its `∫κ² ds`.

use super::DRAW;
use crate::roots::bisect;
use std::convert::Infallible;
use std::f64::consts::PI;
use truespline_core::{golden_min, wrap_angle, ChordFrame, Error, Pose};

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
fn chord_of(start: Pose, end: Pose) -> Result<(f64, f64), Error> {
    ChordFrame::new(start, end)?;
    Ok((end.x - start.x, end.y - start.y))
}

/// The biarc with junction tangent angle `tj`: arcs turning by
/// `Δ1 = wrap(tj − θ0)`, `Δ2 = wrap_angle(θ1 − tj)` whose chords `l·sinc(Δ/2)`
/// along the mean directions add up to the chord (a 2×2 linear system for
/// the lengths); `(energy, [k1, l1, k2, l2])`, `None` if a length is negative.
fn biarc_at(start: Pose, end: Pose, tj: f64) -> Option<(f64, [f64; 4])> {
    let (dx, dy) = (end.x - start.x, end.y - start.y);
    let (d1, d2) = (wrap_angle(tj - start.theta), wrap_angle(end.theta - tj));
    let (m1, m2) = (start.theta + 0.5 * d1, tj + 0.5 * d2);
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
fn arc_points(start: Pose, arcs: &[(f64, f64)]) -> Vec<[f64; 2]> {
    let (mut x, mut y, mut t) = (start.x, start.y, start.theta);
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
pub fn min_energy_biarc(start: Pose, end: Pose) -> Result<FamilyCurve, Error> {
    chord_of(start, end)?;
    let n = 1440;
    let e = |t: f64| biarc_at(start, end, t).map_or(f64::INFINITY, |r| r.0);
    let best =
        (0..n).map(|i| -PI + 2.0 * PI * i as f64 / n as f64).min_by(|a, b| e(*a).total_cmp(&e(*b))).unwrap_or(0.0);
    let (dx, dy) = (end.x - start.x, end.y - start.y);
    let phi = dy.atan2(dx);
    if wrap_angle(start.theta - phi).abs() < 1e-12 && wrap_angle(end.theta - phi).abs() < 1e-12 {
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
pub fn clothoid_g1(start: Pose, end: Pose) -> Result<FamilyCurve, Error> {
    let (dx, dy) = chord_of(start, end)?;
    let (d, phi) = (dx.hypot(dy), dy.atan2(dx));
    let phi0 = wrap_angle(start.theta - phi);
    // The turning: the wrapped one, or one turn less or more where that is
    // cheaper (at a turning of exactly ±π both directions are candidates).
    let base = wrap_angle(end.theta - start.theta);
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
    let mut points = vec![[start.x, start.y]];
    let (mut x, mut y) = (start.x, start.y);
    let th = |s: f64| start.theta + k0 * s + 0.5 * dk * s * s;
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
fn cubic_energy(start: Pose, end: Pose, al: f64, be: f64) -> (f64, f64) {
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

fn cubic_controls(start: Pose, end: Pose, al: f64, be: f64) -> [[f64; 2]; 4] {
    let (t0, t1) = (start.theta.sin_cos(), end.theta.sin_cos());
    [
        [start.x, start.y],
        [start.x + al * t0.1, start.y + al * t0.0],
        [end.x - be * t1.1, end.y - be * t1.0],
        [end.x, end.y],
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
pub fn cubic_min_energy(start: Pose, end: Pose) -> Result<FamilyCurve, Error> {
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
