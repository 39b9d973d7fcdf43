//! The nearest point against dense sampling (10⁵ points per curve plus a
//! golden-section polish around the best sample) on curves of every
//! regime, points near, far and at a centre of curvature.

use truespline_core::{golden_min, ArcLengthCurve, Elastica, Pose};
use truespline_geometry::{nearest, CurvatureBounds};

fn bounds(c: &Elastica) -> CurvatureBounds {
    CurvatureBounds::of_elastica([c])
}

fn brute(c: &Elastica, p: [f64; 2]) -> f64 {
    let n = 100_000;
    let d = |s: f64| {
        let st = c.state_at(s).unwrap();
        (st.x - p[0]).hypot(st.y - p[1])
    };
    let h = c.length() / n as f64;
    let best = (0..=n).map(|i| i as f64 * h).min_by(|a, b| d(*a).total_cmp(&d(*b))).unwrap();
    let (lo, hi) = ((best - h).max(0.0), (best + h).min(c.length()));
    let (_, v) = golden_min(|s| Ok::<_, ()>(d(s)), lo, hi, 200).unwrap();
    v.min(d(best))
}

#[test]
fn nearest_matches_dense_sampling() {
    let curves = [
        (0.0, 0.0, 1.0, 6.0),
        (5.0, 1.0, 3.0, 4.0),
        (4.0, 1.9, 0.3, 5.0),
        (2.0, 2.0 - 1e-9, 0.0, 8.0),
        (-3.0, 1.0, 2.0, 7.0),
        (1.0, 1.0, 0.0, 6.0), // the unit circle: its centre is equidistant
    ];
    for (sigma, k0, dk0, len) in curves {
        let c = Elastica::new(Pose::new(0.3, -0.2, 0.4), sigma, k0, dk0, len).unwrap();
        let mid = c.state_at(len / 2.0).unwrap();
        let centre = if mid.kappa.abs() > 1e-6 {
            [mid.x - mid.theta.sin() / mid.kappa, mid.y + mid.theta.cos() / mid.kappa]
        } else {
            [mid.x, mid.y + 1.0]
        };
        for p in [[0.1, 0.2], [5.0, -4.0], centre, [mid.x + 0.01, mid.y]] {
            let got = nearest(&c, p, bounds(&c), 1e-12).unwrap();
            let want = brute(&c, p);
            assert!(got.distance <= want + 1e-12, "{sigma} {k0} {dk0}: {} > {want}", got.distance);
            // The brute force's own error: h²κ/8 with h = L/1e5 before the polish.
            assert!(want - got.distance < 1e-9, "{sigma} {k0} {dk0}: {} vs {want}", got.distance);
        }
    }
}
