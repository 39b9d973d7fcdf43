//! Offsets of random curves in every regime (σ of both signs,
//! inflectional and not, up to several periods of κ; both sides, distances
//! below and above the radius of curvature): every Bézier sample lies
//! within the tolerance of the true parallel curve o(s) = x(s) + d n(s),
//! by dense sampling of o and a local projection, independent of the fit;
//! the pieces start and end on o at the cusps, and the cusps are the
//! zeros of 1 − dκ(s), checked against the sign changes on a grid.

#[path = "../../geometry/tests/support/mod.rs"]
mod support;

use std::collections::HashMap;
use support::{curve, Rng};
use truespline_core::{ArcLengthCurve, CurveState, Elastica};
use truespline_geometry::CurvatureBounds;
use truespline_output::offset;

/// Curves: the offset fit costs 0.05–0.5 s per curve here (10 to 35
/// cubics at TOL), so the campaign is smaller than the queries' 10,000:
/// 300 (100 in `make test`).
fn curves() -> usize {
    support::size(100, 300)
}
/// Samples of o per curve, and of 1 − dκ for the cusps.
const SAMPLES: usize = 4_000;
const TOL: f64 = 1e-4;

/// The point of the parallel curve at state `st`.
fn parallel(st: &CurveState, d: f64) -> [f64; 2] {
    let (sn, cs) = st.theta.sin_cos();
    [st.x - d * sn, st.y + d * cs]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The least |q − o(s)| near `s0` in `[lo, hi]`: Newton on
/// g(s) = (q − o(s))·t(s), g' = −(1 − dκ) + κ (q − o)·n (o' = (1 − dκ) t),
/// every iterate's distance counted.
fn project(c: &Elastica, d: f64, q: [f64; 2], (lo, hi): (f64, f64), s0: f64) -> f64 {
    let mut s = s0;
    let mut best = f64::INFINITY;
    for _ in 0..12 {
        let st = c.state_at(s).unwrap();
        let o = parallel(&st, d);
        let (sn, cs) = st.theta.sin_cos();
        let r = [q[0] - o[0], q[1] - o[1]];
        best = best.min(r[0].hypot(r[1]));
        let g = r[0] * cs + r[1] * sn;
        let gp = -(1.0 - d * st.kappa) + st.kappa * (-r[0] * sn + r[1] * cs);
        if gp == 0.0 {
            break;
        }
        let next = (s - g / gp).clamp(lo, hi);
        if (next - s).abs() <= 1e-15 * (1.0 + s.abs()) {
            break;
        }
        s = next;
    }
    best
}

#[test]
fn offsets_of_random_curves_lie_on_the_parallel_curve() {
    let mut rng = Rng(0x0ff5e7);
    let (mut with_cusps, mut samples) = (0usize, 0usize);
    for k in 0..curves() {
        let c = curve(&mut rng);
        let d = rng.range(0.05, 2.0) * if rng.next() < 0.5 { -1.0 } else { 1.0 };
        let b = CurvatureBounds::of_elastica([&c]);
        let off = offset(&c, d, b.dkappa, TOL).unwrap_or_else(|e| panic!("curve {k} {c:?}, d = {d}: {e}"));
        let len = c.length();
        let h = len / SAMPLES as f64;
        let states = c.sample(SAMPLES + 1).unwrap();

        // Cusps: 1 − dκ(cusp) = 0, and each grid cell holds an odd number
        // of cusps exactly where 1 − dκ changes sign across it.
        for &s in &off.cusps {
            let kappa = c.state_at(s).unwrap().kappa;
            assert!((1.0 - d * kappa).abs() <= 1e-9, "curve {k}: 1 − dκ = {} at cusp {s}", 1.0 - d * kappa);
        }
        for i in 0..SAMPLES {
            let (a, e) = (states[i].s, states[i + 1].s);
            let (ga, ge) = (1.0 - d * states[i].kappa, 1.0 - d * states[i + 1].kappa);
            let inside = off.cusps.iter().filter(|&&s| s > a && s <= e).count();
            assert_eq!(inside % 2 == 1, (ga > 0.0) != (ge > 0.0), "curve {k}: cusps in [{a}, {e}]: {inside}");
        }
        let interior = off.cusps.iter().filter(|&&s| s > 0.0 && s < len).count();
        assert_eq!(off.pieces.len(), interior + 1, "curve {k}: pieces and cusps");
        with_cusps += usize::from(interior > 0);

        // Piece ends: on o at the curve's ends and at the cusps.
        let mut ends = vec![0.0];
        ends.extend(off.cusps.iter().copied().filter(|&s| s > 0.0 && s < len));
        ends.push(len);
        for (p, w) in off.pieces.iter().zip(ends.windows(2)) {
            let (a, e) = (parallel(&c.state_at(w[0]).unwrap(), d), parallel(&c.state_at(w[1]).unwrap(), d));
            let last = p.segments.last().expect("a piece has segments").p[3];
            assert!(dist(p.start, a) <= TOL && dist(last, e) <= TOL, "curve {k}: piece ends off o");
        }

        // Every Bézier sample within TOL of o: the dense samples of o within
        // reach (an arc of o between samples is at most (1 + |d| κ_max) h
        // long), then a projection around each.
        let o: Vec<[f64; 2]> = states.iter().map(|st| parallel(st, d)).collect();
        let reach = TOL + (1.0 + d.abs() * b.kappa) * h;
        let cell = |p: [f64; 2]| ((p[0] / reach).floor() as i64, (p[1] / reach).floor() as i64);
        let mut grid: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (i, p) in o.iter().enumerate() {
            grid.entry(cell(*p)).or_default().push(i);
        }
        for p in &off.pieces {
            for seg in &p.segments {
                for j in 0..8 {
                    let q = seg.eval(j as f64 / 8.0);
                    samples += 1;
                    let (cx, cy) = cell(q);
                    let mut near: Vec<usize> = (-1..=1)
                        .flat_map(|dx| (-1..=1).map(move |dy| (cx + dx, cy + dy)))
                        .filter_map(|key| grid.get(&key))
                        .flatten()
                        .copied()
                        .filter(|&i| dist(q, o[i]) <= reach)
                        .collect();
                    near.sort_by(|&x, &y| dist(q, o[x]).total_cmp(&dist(q, o[y])));
                    let mut best = near.first().map_or(f64::INFINITY, |&i| dist(q, o[i]));
                    for &i in &near {
                        if best <= TOL {
                            break;
                        }
                        let span = (states[i.saturating_sub(1)].s, states[(i + 1).min(SAMPLES)].s);
                        best = best.min(project(&c, d, q, span, states[i].s));
                    }
                    assert!(best <= TOL * (1.0 + 1e-6), "curve {k} {c:?}, d = {d}: a Bézier point {best:.3e} from o");
                }
            }
        }
    }
    // The campaign reaches cusps and many samples.
    assert!(with_cusps >= curves() / 10, "{with_cusps} curves with cusps");
    assert!(samples >= 10 * curves(), "{samples} samples");
}
