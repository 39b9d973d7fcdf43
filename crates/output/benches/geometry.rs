//! Geometry queries in Rust, one thread: the nearest point per query and
//! the curve–line intersections per line on elastic segments, next to the
//! same queries on a kurbo cubic through the same end poses (the Hermite
//! cubic, control arms L/3: what a Rust user would otherwise hold), kurbo's
//! `ParamCurveNearest::nearest` and `PathSeg::intersect_line`; and our
//! curve–curve intersections per pair (kurbo has none for cubics); each
//! also through a `StateCache` per curve, as for repeated queries. Same
//! run, best of 5.
//! Run: `cargo bench -p truespline-output --bench geometry`.

use kurbo::{CubicBez, Line, ParamCurveNearest, PathSeg, Point};
use std::hint::black_box;
use std::time::Instant;
use truespline_core::{Elastica, Pose};
use truespline_geometry::{intersect_curves, intersect_line, nearest, CurvatureBounds, StateCache, SEGMENT_LEVELS};

/// Seconds per query: best of 5 runs of `f`, which makes `n` queries.
fn best(n: usize, f: &mut dyn FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() / n as f64
        })
        .fold(f64::INFINITY, f64::min)
}

/// A deterministic sequence in [0, 1) (an additive recurrence on the golden ratio).
fn uniform(i: usize, k: f64) -> f64 {
    (i as f64 * 0.618_033_988_749_895 * k).fract()
}

fn main() {
    // The curves of bench/bench_geometry.py: σ = 1, L = 2, κ0, κ0' ∈ [−1, 1].
    let curves: Vec<Elastica> = (0..50)
        .map(|i| {
            let theta = uniform(i, 1.0) - 0.5;
            Elastica::new(
                Pose::new(0.0, 0.0, theta),
                1.0,
                2.0 * uniform(i, 2.0) - 1.0,
                2.0 * uniform(i, 3.0) - 1.0,
                2.0,
            )
            .expect("a valid curve")
        })
        .collect();
    let cubics: Vec<CubicBez> = curves
        .iter()
        .map(|c| {
            let (a, e, h) = (c.start(), c.end(), c.length() / 3.0);
            CubicBez::new(
                (a.x, a.y),
                (a.x + h * a.theta.cos(), a.y + h * a.theta.sin()),
                (e.x - h * e.theta.cos(), e.y - h * e.theta.sin()),
                (e.x, e.y),
            )
        })
        .collect();
    let points: Vec<[f64; 2]> = (0..200).map(|i| [4.0 * uniform(i, 5.0) - 1.0, 4.0 * uniform(i, 7.0) - 1.0]).collect();
    let lines: Vec<([f64; 2], [f64; 2])> = (0..50)
        .map(|i| {
            let a = std::f64::consts::PI * uniform(i, 11.0);
            ([2.0 * uniform(i, 13.0), 2.0 * uniform(i, 17.0) - 1.0], [a.cos(), a.sin()])
        })
        .collect();
    let bounds: Vec<CurvatureBounds> = curves.iter().map(|c| CurvatureBounds::of_elastica([c])).collect();
    let tol = 1e-12;

    let n = curves.len() * points.len();
    let ours = best(n, &mut || {
        for (c, b) in curves.iter().zip(&bounds) {
            for p in &points {
                black_box(nearest(c, *p, *b, tol).expect("a nearest point"));
            }
        }
    });
    let theirs = best(n, &mut || {
        for k in &cubics {
            for p in &points {
                black_box(k.nearest(Point::new(p[0], p[1]), tol));
            }
        }
    });
    let m = curves.len() * lines.len();
    let ours_line = best(m, &mut || {
        for (c, b) in curves.iter().zip(&bounds) {
            for (q, d) in &lines {
                black_box(intersect_line(c, *b, *q, *d, tol).expect("intersections"));
            }
        }
    });
    let theirs_line = best(m, &mut || {
        for k in &cubics {
            for (q, d) in &lines {
                let l = Line::new((q[0] - 10.0 * d[0], q[1] - 10.0 * d[1]), (q[0] + 10.0 * d[0], q[1] + 10.0 * d[1]));
                black_box(PathSeg::Cubic(*k).intersect_line(l));
            }
        }
    });
    let pairs: Vec<(usize, Elastica)> =
        (0..curves.len()).map(|i| (i, curves[(i + 7) % 50].translated(0.3, -0.2).expect("a curve"))).collect();
    let ours_pair = best(pairs.len(), &mut || {
        for (i, b) in &pairs {
            let bb = CurvatureBounds::of_elastica([b]);
            black_box(intersect_curves(&curves[*i], bounds[*i], b, bb, false, false, tol).expect("intersections"));
        }
    });
    // The same queries through a per-curve StateCache (kept across the runs).
    let caches: Vec<StateCache> = (0..2 * curves.len()).map(|_| StateCache::new(SEGMENT_LEVELS)).collect();
    let cached_nearest = best(n, &mut || {
        for ((c, b), k) in curves.iter().zip(&bounds).zip(&caches) {
            for p in &points {
                black_box(nearest(&k.with(c), *p, *b, tol).expect("a nearest point"));
            }
        }
    });
    let cached_pair = best(pairs.len(), &mut || {
        for (i, b) in &pairs {
            let bb = CurvatureBounds::of_elastica([b]);
            let (k1, k2) = (caches[*i].with(&curves[*i]), caches[curves.len() + *i].with(b));
            black_box(intersect_curves(&k1, bounds[*i], &k2, bb, false, false, tol).expect("intersections"));
        }
    });
    println!("| query | truespline (exact elastica, global) | kurbo (cubic) | ratio |");
    println!("|---|---|---|---|");
    let row =
        |name: &str, a: f64, b: f64| println!("| {name} | {:.2} µs | {:.2} µs | {:.2} |", a * 1e6, b * 1e6, a / b);
    row("nearest point, per query", ours, theirs);
    row("curve–line intersections, per line", ours_line, theirs_line);
    row("nearest point, repeated on one curve (`StateCache`)", cached_nearest, theirs);
    println!("| curve–curve intersections, per pair | {:.2} µs | — | — |", ours_pair * 1e6);
    println!("| curve–curve intersections, repeated pair (`StateCache`) | {:.2} µs | — | — |", cached_pair * 1e6);
}
