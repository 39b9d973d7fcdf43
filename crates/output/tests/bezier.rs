//! Bézier fit: end conditions, continuity, error bound on a dense check.
use truespline_core::{ArcLengthCurve, Elastica, Pose};
use truespline_output::{fit_bezier, polyline, svg_path_data, MAX_SEGMENTS};

fn dist_to_curve_brute(c: &Elastica, q: [f64; 2], n: usize) -> f64 {
    // Dense sampling, then ternary search on |x(s) − q| around every local
    // minimum of the samples (a point near a self-crossing is near two branches).
    let l = c.length();
    let d = |s: f64| {
        let st = c.state_at(s).unwrap();
        (st.x - q[0]).hypot(st.y - q[1])
    };
    let v: Vec<f64> = (0..=n).map(|i| d(l * i as f64 / n as f64)).collect();
    let mut best = f64::INFINITY;
    for i in 0..=n {
        let left = if i > 0 { v[i - 1] } else { f64::INFINITY };
        let right = if i < n { v[i + 1] } else { f64::INFINITY };
        if v[i] > left || v[i] > right {
            continue;
        }
        let (mut lo, mut hi) =
            ((i as f64 - 1.0).max(0.0) * l / n as f64, ((i + 1) as f64).min(n as f64) * l / n as f64);
        for _ in 0..100 {
            let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
            if d(m1) < d(m2) {
                hi = m2
            } else {
                lo = m1
            }
        }
        best = best.min(v[i]).min(d(0.5 * (lo + hi)));
    }
    best
}

#[test]
fn fit_meets_tolerance_and_end_conditions() {
    for (sig, k0, dk0, l) in [(0.0, 0.0, 1.0, 4.0), (5.0, 1.0, 3.0, 6.0), (-3.0, 1.0, 2.0, 5.0), (4.0, 2.0, 0.0, 3.0)] {
        let c = Elastica::new(Pose::new(1.0, -2.0, 0.3), sig, k0, dk0, l).unwrap();
        for tol in [1e-2, 1e-5] {
            let p = fit_bezier(&c, tol).unwrap();
            assert!(p.max_error <= tol);
            let (a, b) = (c.state_at(0.0).unwrap(), c.end());
            assert_eq!(p.segments[0].p[0], [a.x, a.y]);
            assert_eq!(p.segments.last().unwrap().p[3], [b.x, b.y]);
            for w in p.segments.windows(2) {
                assert_eq!(w[0].p[3], w[1].p[0]);
            }
            for seg in &p.segments {
                for j in 0..=20 {
                    let q = seg.eval(j as f64 / 20.0);
                    let e = dist_to_curve_brute(&c, q, 4000);
                    assert!(e <= tol * (1.0 + 1e-9), "{sig} {k0} {dk0} {l} tol {tol}: {e:e}");
                }
            }
        }
    }
}

#[test]
fn svg_and_polyline() {
    let c = Elastica::new(Pose::default(), 1.0, 1.0, 0.0, 1.0).unwrap();
    let p = fit_bezier(&c, 1e-4).unwrap();
    let d = svg_path_data(&p);
    assert!(d.starts_with("M 0 0 C ") && d.matches('C').count() == p.segments.len());
    let pts = polyline(&c, 5).unwrap();
    assert_eq!(pts.len(), 5);
    assert!(fit_bezier(&c, 0.0).is_err() && fit_bezier(&c, f64::NAN).is_err() && polyline(&c, 1).is_err());
}

/// A curve of many periods is fitted once per period and repeated: the
/// count is (copies × one period) + the rest, every piece stays within the
/// tolerance of the curve (checked on copies far from the start), and a
/// count beyond the budget is refused at once.
#[test]
fn periodic_curves_repeat_one_period() {
    let c = Elastica::new(Pose::new(0.5, 1.0, 0.2), 2.0, 1.5, 0.7, 1.0).unwrap();
    let t = c.translation_period().unwrap();
    let long = c.with_length(40.3 * t).unwrap();
    let tol = 1e-5;
    let one = fit_bezier(&c.with_length(t).unwrap(), tol).unwrap().segments.len();
    let rest = fit_bezier(&c.with_length(0.3 * t).unwrap(), tol).unwrap().segments.len();
    let p = fit_bezier(&long, tol).unwrap();
    assert_eq!(p.segments.len(), 40 * one + rest);
    let b = long.end();
    assert_eq!(p.segments.last().unwrap().p[3], [b.x, b.y]);
    for w in p.segments.windows(2) {
        assert_eq!(w[0].p[3], w[1].p[0]);
    }
    for seg in p.segments.iter().skip(37 * one) {
        for j in 0..=10 {
            let q = seg.eval(j as f64 / 10.0);
            // The nearest point lies within a period of the piece.
            let e = dist_to_curve_brute(&long, q, 40_000);
            assert!(e <= tol * (1.0 + 1e-6), "{e:e}");
        }
    }
    // 10^6 periods at this tolerance need more than MAX_SEGMENTS pieces.
    let huge = c.with_length(1e6 * t).unwrap();
    let clock = std::time::Instant::now();
    assert!(fit_bezier(&huge, tol).is_err() && one * 1_000_000 > MAX_SEGMENTS);
    assert!(clock.elapsed().as_secs_f64() < 1.0, "refused without fitting");
}
