//! Campaigns of 10,000 random curves in every regime (σ of both signs,
//! inflectional and not, up to several periods of κ): the global nearest
//! point and the curve–line intersections against brute force, sampling
//! plus local refinement, independent of the branch and bound.

mod support;

use support::{curve, Rng};
use truespline_core::{golden_min, Elastica};
use truespline_geometry::{intersect_curves, intersect_line, nearest, CurvatureBounds};

const CURVES: usize = 10_000;
/// Samples per curve of the brute force.
const SAMPLES: usize = 2_000;

fn bounds(c: &Elastica) -> CurvatureBounds {
    CurvatureBounds::of_elastica([c])
}

fn point(c: &Elastica, s: f64) -> [f64; 2] {
    let (x, y) = c.point(s).unwrap();
    [x, y]
}

/// The least distance by sampling, then a golden-section polish of every
/// sampled local minimum within `h` of the best (|d'| ≤ 1, so the true
/// minimum of any basin is within `h` of its best sample).
fn brute_distance(c: &Elastica, p: [f64; 2]) -> f64 {
    let d = |s: f64| {
        let q = point(c, s);
        (q[0] - p[0]).hypot(q[1] - p[1])
    };
    let h = c.length() / SAMPLES as f64;
    let v: Vec<f64> = (0..=SAMPLES).map(|i| d(i as f64 * h)).collect();
    let best = v.iter().copied().fold(f64::INFINITY, f64::min);
    let mut out = best;
    for i in 0..=SAMPLES {
        let local = (i == 0 || v[i] <= v[i - 1]) && (i == SAMPLES || v[i] <= v[i + 1]);
        if local && v[i] <= best + h {
            let (lo, hi) = (((i as f64 - 1.0) * h).max(0.0), ((i as f64 + 1.0) * h).min(c.length()));
            let (_, m) = golden_min(|s| Ok::<_, ()>(d(s)), lo, hi, 120).unwrap();
            out = out.min(m);
        }
    }
    out
}

#[test]
fn nearest_on_ten_thousand_curves_matches_brute_force() {
    let mut rng = Rng(1);
    for k in 0..CURVES {
        let c = curve(&mut rng);
        let at = point(&c, rng.range(0.0, c.length()));
        let p = if k % 4 == 0 {
            // A centre of curvature: many points at nearly the same distance.
            let st = c.state(rng.range(0.0, c.length())).unwrap();
            let r = 1.0 / st.kappa.abs().max(0.05);
            let side = st.kappa.signum();
            [st.x - side * r * st.theta.sin(), st.y + side * r * st.theta.cos()]
        } else {
            [at[0] + rng.range(-2.0, 2.0), at[1] + rng.range(-2.0, 2.0)]
        };
        let got = nearest(&c, p, bounds(&c), 1e-12).unwrap();
        let want = brute_distance(&c, p);
        // Ours is certified within 1e-12 of the least distance; the brute
        // force's polish ends within rounding of a local minimum.
        assert!(got.distance <= want + 1e-12, "curve {k}: {} > {want}", got.distance);
        assert!(want - got.distance < 1e-9, "curve {k}: {} vs {want}", got.distance);
        let q = point(&c, got.s);
        assert!((q[0] - p[0]).hypot(q[1] - p[1]) - got.distance < 1e-12, "curve {k}: foot point");
    }
}

#[test]
fn line_intersections_on_ten_thousand_curves_match_sign_changes() {
    let mut rng = Rng(2);
    let mut crossings = 0;
    for k in 0..CURVES {
        let c = curve(&mut rng);
        let q = point(&c, rng.range(0.0, c.length()));
        let a = rng.range(0.0, std::f64::consts::PI);
        let dir = [a.cos(), a.sin()];
        let f = |s: f64| {
            let x = point(&c, s);
            dir[0] * (x[1] - q[1]) - dir[1] * (x[0] - q[0])
        };
        let hits = intersect_line(&c, bounds(&c), q, dir, 1e-12).unwrap();
        // Every hit is on the line.
        for h in &hits {
            assert!(f(h.s).abs() < 1e-9, "curve {k}: hit at s = {} is {} off the line", h.s, f(h.s));
        }
        // Every sign change of the sampled distance is a hit (bisection to
        // 1e-13 in s brackets the root).
        let h = c.length() / SAMPLES as f64;
        let mut prev = f(0.0);
        for i in 1..=SAMPLES {
            let (mut lo, mut hi) = ((i - 1) as f64 * h, i as f64 * h);
            let fi = f(hi);
            if (prev > 0.0) != (fi > 0.0) && prev != 0.0 && fi != 0.0 {
                let flo = prev;
                for _ in 0..200 {
                    if hi - lo < 1e-13 {
                        break;
                    }
                    let mid = 0.5 * (lo + hi);
                    if (f(mid) > 0.0) == (flo > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                crossings += 1;
                let root = 0.5 * (lo + hi);
                assert!(
                    hits.iter().any(|x| (x.s - root).abs() < 1e-9),
                    "curve {k}: crossing at s = {root} missing from {:?}",
                    hits.iter().map(|x| x.s).collect::<Vec<_>>()
                );
            }
            prev = fi;
        }
    }
    // The campaign is not vacuous: every line passes through a curve point.
    assert!(crossings >= CURVES, "{crossings} crossings");
}

/// Polyline vertices of `c`, `n + 1` of them.
fn polyline(c: &Elastica, n: usize) -> Vec<[f64; 2]> {
    (0..=n).map(|i| point(c, c.length() * i as f64 / n as f64)).collect()
}

/// `x1(s) = x2(t)` by Newton from `(s, t)`: `Some` where it converges
/// inside both curves.
fn refine(a: &Elastica, b: &Elastica, mut s: f64, mut t: f64) -> Option<(f64, f64)> {
    for _ in 0..50 {
        let (p, q) = (a.state(s).ok()?, b.state(t).ok()?);
        let (rx, ry) = (p.x - q.x, p.y - q.y);
        if rx.hypot(ry) < 1e-14 {
            return Some((s, t));
        }
        // J = [T1, −T2]; solve J (ds, dt) = −r.
        let (c1, s1, c2, s2) = (p.theta.cos(), p.theta.sin(), q.theta.cos(), q.theta.sin());
        let det = -c1 * s2 + s1 * c2;
        if det.abs() < 1e-12 {
            return None;
        }
        s += (rx * s2 - ry * c2) / det;
        t += (s1 * rx - c1 * ry) / det;
        if !(0.0..=a.length()).contains(&s) || !(0.0..=b.length()).contains(&t) {
            return None;
        }
    }
    None
}

/// Where the segments `p` and `q` cross transversally: the fractions
/// `(u, v)` along each, by orientation tests.
fn crossing(p: [[f64; 2]; 2], q: [[f64; 2]; 2]) -> Option<(f64, f64)> {
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    let (d1, d2) = (cross(q[0], q[1], p[0]), cross(q[0], q[1], p[1]));
    let (d3, d4) = (cross(p[0], p[1], q[0]), cross(p[0], p[1], q[1]));
    if (d1 > 0.0) == (d2 > 0.0) || (d3 > 0.0) == (d4 > 0.0) {
        return None;
    }
    Some((d1 / (d1 - d2), d3 / (d3 - d4)))
}

/// Curve pairs (the second started on the first with another direction):
/// every transversal crossing of the two dense polylines, refined by
/// Newton, is among the intersections found, and each intersection found
/// is a common point.
#[test]
fn curve_intersections_on_ten_thousand_pairs_match_polylines() {
    let mut rng = Rng(3);
    let n = 256;
    let mut crossings = 0;
    for k in 0..CURVES {
        let a = curve(&mut rng);
        let b0 = curve(&mut rng);
        let at = point(&a, rng.range(0.0, a.length()));
        let s0 = b0.start();
        let b = b0.translated(at[0] - s0.x, at[1] - s0.y).unwrap();
        let hits = intersect_curves(&a, bounds(&a), &b, bounds(&b), false, false, 1e-12).unwrap();
        for h in &hits {
            let (p, q) = (point(&a, h.s), point(&b, h.t));
            assert!((p[0] - q[0]).hypot(p[1] - q[1]) < 1e-9, "pair {k}: hit ({}, {}) is not common", h.s, h.t);
        }
        let (pa, pb) = (polyline(&a, n), polyline(&b, n));
        let (ha, hb) = (a.length() / n as f64, b.length() / n as f64);
        for i in 0..n {
            for j in 0..n {
                let Some((u, v)) = crossing([pa[i], pa[i + 1]], [pb[j], pb[j + 1]]) else { continue };
                let Some((s, t)) = refine(&a, &b, (i as f64 + u) * ha, (j as f64 + v) * hb) else { continue };
                crossings += 1;
                assert!(
                    hits.iter().any(|h| (h.s - s).abs() < 1e-8 && (h.t - t).abs() < 1e-8),
                    "pair {k}: crossing ({s}, {t}) missing from {:?}",
                    hits.iter().map(|h| (h.s, h.t)).collect::<Vec<_>>()
                );
            }
        }
    }
    // Not vacuous: about half the pairs cross away from their common point.
    assert!(crossings >= CURVES / 2, "{crossings} crossings");
}

/// Self-intersections: every transversal crossing of the curve's dense
/// polyline with itself (segments not adjacent), refined by Newton to two
/// distinct arc lengths, is among the self-intersections found, and each
/// one found is a double point.
#[test]
fn self_intersections_on_ten_thousand_curves_match_polylines() {
    let mut rng = Rng(4);
    let n = 256;
    let mut crossings = 0;
    for k in 0..CURVES {
        // Three times as long, so that many curves loop.
        let c0 = curve(&mut rng);
        let c = c0.with_length(3.0 * c0.length()).unwrap();
        let b = bounds(&c);
        let hits = intersect_curves(&c, b, &c, b, true, false, 1e-12).unwrap();
        for h in &hits {
            let (p, q) = (point(&c, h.s), point(&c, h.t));
            assert!(h.s < h.t && (p[0] - q[0]).hypot(p[1] - q[1]) < 1e-9, "curve {k}: ({}, {})", h.s, h.t);
        }
        let pl = polyline(&c, n);
        let step = c.length() / n as f64;
        for i in 0..n {
            for j in i + 2..n {
                let Some((u, v)) = crossing([pl[i], pl[i + 1]], [pl[j], pl[j + 1]]) else { continue };
                let Some((s, t)) = refine(&c, &c, (i as f64 + u) * step, (j as f64 + v) * step) else { continue };
                if t - s < 1e-6 {
                    continue;
                }
                crossings += 1;
                assert!(
                    hits.iter().any(|h| (h.s - s).abs() < 1e-8 && (h.t - t).abs() < 1e-8),
                    "curve {k}: double point ({s}, {t}) missing from {:?}",
                    hits.iter().map(|h| (h.s, h.t)).collect::<Vec<_>>()
                );
            }
        }
    }
    // Not vacuous: curves of several periods loop.
    assert!(crossings >= CURVES / 2, "{crossings} double points");
}
