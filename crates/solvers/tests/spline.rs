//! The spline against facts independent of its solver: circles through
//! co-circular knots, lines through collinear ones, mirror symmetry,
//! extensionality, and every segment's end conditions.

use std::f64::consts::{PI, TAU};
use truespline_solvers::{solve_spline, Model, Spline, SplineProblem, Status};

fn polygon(n: usize, r: f64, closed: bool) -> Vec<[f64; 2]> {
    let m = if closed { n } else { n - 1 };
    (0..n)
        .map(|i| {
            let t = 0.3 + 1.7 * PI * i as f64 / m as f64 * if closed { 2.0 / 1.7 } else { 1.0 };
            [3.0 + r * t.cos(), -1.0 + r * t.sin()]
        })
        .collect()
}

fn problem(knots: Vec<[f64; 2]>, closed: bool, model: Model) -> SplineProblem {
    SplineProblem::new(knots, closed, vec![], &[], model).unwrap()
}

/// Largest deviation of the curve from the circle of radius r about (3, −1).
fn circle_error(s: &truespline_solvers::Spline, r: f64) -> f64 {
    let mut worst = 0.0f64;
    for c in &s.segments {
        for p in c.sample(50).unwrap() {
            worst = worst.max(((p.x - 3.0).hypot(p.y + 1.0) - r).abs()).max((p.kappa - 1.0 / r).abs() * r);
        }
    }
    worst
}

#[test]
fn scale_invariant_spline_of_cocircular_knots_is_the_circle() {
    for closed in [false, true] {
        let s = solve_spline(&problem(polygon(7, 2.0, closed), closed, Model::ScaleInvariant));
        assert_eq!(s.status, Status::Ok, "{}", s.message());
        // Open ends are natural (κ = 0), so only a closed circle is exact.
        if closed {
            assert!(circle_error(&s, 2.0) < 1e-12, "closed: {}", circle_error(&s, 2.0));
            assert!((s.sigma - 0.25).abs() < 1e-12);
        }
    }
}

#[test]
fn tension_spline_with_sigma_kappa_squared_is_the_circle() {
    let s = solve_spline(&problem(polygon(6, 2.0, true), true, Model::Tension { sigma: 0.25 }));
    assert_eq!(s.status, Status::Ok, "{}", s.message());
    assert!(circle_error(&s, 2.0) < 1e-12, "{}", circle_error(&s, 2.0));
    assert_eq!(s.stable, Some(true));
}

#[test]
fn collinear_knots_give_the_line() {
    let knots = vec![[0.0, 0.0], [1.0, 0.5], [3.0, 1.5], [3.5, 1.75]];
    for model in [Model::Tension { sigma: 2.0 }, Model::Free, Model::ScaleInvariant] {
        let s = solve_spline(&problem(knots.clone(), false, model));
        assert_eq!(s.status, Status::Ok, "{model:?}: {}", s.message());
        assert!(s.bending_energy() < 1e-20, "{model:?}: {}", s.bending_energy());
    }
}

#[test]
fn open_spline_meets_every_knot_g2() {
    let knots = vec![[0.0, 0.0], [1.0, 1.0], [2.5, 0.2], [4.0, 1.3], [5.0, -0.5]];
    for model in [Model::Tension { sigma: 0.5 }, Model::Free, Model::ScaleInvariant, Model::FixedLength { length: 9.0 }]
    {
        let s = solve_spline(&problem(knots.clone(), false, model));
        assert_ne!(s.status, Status::NoSolution, "{model:?}: {}", s.message());
        for (i, c) in s.segments.iter().enumerate() {
            let e = c.end();
            assert!((e.x - knots[i + 1][0]).hypot(e.y - knots[i + 1][1]) < 1e-10);
            if i + 1 < s.segments.len() {
                let n = &s.segments[i + 1];
                assert!((e.kappa - n.kappa0()).abs() < 1e-9, "{model:?} knot {}", i + 1);
                assert!((e.theta - n.start().theta).abs() < 1e-10);
            }
        }
        assert!(s.segments[0].kappa0().abs() < 1e-9 && s.segments[3].end().kappa.abs() < 1e-9);
        if let Model::FixedLength { length } = model {
            assert!((s.length() - length).abs() < 1e-10 * length);
        }
        println!("{model:?}: sigma {} E {} stable {:?} it {}", s.sigma, s.bending_energy(), s.stable, s.iterations);
    }
    let _ = TAU;
}

/// A warm solve after one knot moved (from the predecessor's memo) is the
/// warm solve without the memo (from the predecessor's segments), and for
/// tension and scale-invariant the cold solve, for open and closed
/// splines. (With a fixed total length the spline can have several stable
/// shapes, one per way of taking up the slack, so a cold start may find
/// another one.)
#[test]
fn warm_solve_after_a_move_equals_the_cold_solve() {
    use truespline_solvers::{solve_spline_from, WarmStart};
    for closed in [false, true] {
        let knots: Vec<[f64; 2]> = if closed {
            polygon(9, 2.0, true).iter().enumerate().map(|(i, p)| [p[0] + 0.1 * (i % 3) as f64, p[1]]).collect()
        } else {
            (0..9).map(|i| [i as f64 * 0.7, 0.5 * (1.1 * i as f64).sin()]).collect()
        };
        let polygon_length = problem(knots.clone(), closed, Model::Free).polygon_length();
        for model in
            [Model::Tension { sigma: 0.7 }, Model::ScaleInvariant, Model::FixedLength { length: 1.05 * polygon_length }]
        {
            let first = solve_spline(&problem(knots.clone(), closed, model));
            assert_eq!(first.status, Status::Ok, "{model:?}: {}", first.message());
            let mut moved = knots.clone();
            moved[4][0] += 0.03;
            moved[4][1] -= 0.02;
            let p = problem(moved, closed, model);
            let warm = solve_spline_from(&p, &first);
            let plain = solve_spline_from(&p, &Spline { warm: WarmStart::default(), ..first.clone() });
            let cold = solve_spline(&p);
            assert_eq!(warm.status, Status::Ok, "{model:?}: {}", warm.message());
            let close = |a: &Spline, b: &Spline| (a.energy() - b.energy()).abs() < 1e-10 * b.energy();
            assert!(close(&warm, &plain), "{model:?}: {} vs {}", warm.energy(), plain.energy());
            assert_eq!(warm.stable, plain.stable);
            if !matches!(model, Model::FixedLength { .. }) {
                assert!(close(&warm, &cold), "{model:?}: {} vs {}", warm.energy(), cold.energy());
            }
            // A second move from the warm result: the memo carries over.
            let mut again = p.knots.clone();
            again[2][1] += 0.05;
            let q = problem(again, closed, model);
            let w2 = solve_spline_from(&q, &warm);
            let p2 = solve_spline_from(&q, &Spline { warm: WarmStart::default(), ..warm.clone() });
            assert!(close(&w2, &p2), "{model:?} second move");
        }
    }
}

/// A drag (40 small moves of one knot, each warm-started from the last):
/// every warm result has the energy and the stability verdict of the solve
/// without the memo (which evaluates every conjugate-point count afresh).
#[test]
fn drag_keeps_the_verdicts_of_fresh_solves() {
    use truespline_solvers::{solve_spline_from, WarmStart};
    let knots: Vec<[f64; 2]> = (0..12).map(|i| [i as f64 * 0.6, 0.8 * (0.9 * i as f64).sin()]).collect();
    for model in [Model::Tension { sigma: 0.3 }, Model::ScaleInvariant, Model::Free] {
        let mut pts = knots.clone();
        let mut last = solve_spline(&problem(pts.clone(), false, model));
        for step in 0..40 {
            pts[5][1] += 0.02;
            pts[5][0] -= 0.01 * (step % 3) as f64;
            let p = problem(pts.clone(), false, model);
            let warm = solve_spline_from(&p, &last);
            let plain = solve_spline_from(&p, &Spline { warm: WarmStart::default(), ..last.clone() });
            assert_eq!(warm.status, plain.status, "{model:?} step {step}");
            assert_eq!(warm.stable, plain.stable, "{model:?} step {step}");
            assert!((warm.energy() - plain.energy()).abs() <= 1e-10 * plain.energy(), "{model:?} step {step}");
            last = warm;
        }
    }
}

/// `solve_spline_near` from a spline of the same curve through other knots
/// (here: one knot fewer, one more) reaches the minimum a cold solve finds,
/// in far fewer iterations.
#[test]
fn near_start_from_another_knot_set_reaches_the_cold_minimum() {
    use truespline_solvers::solve_spline_near;
    let knots: Vec<[f64; 2]> = (0..24)
        .map(|i| {
            let a = i as f64 / 24.0 * std::f64::consts::TAU;
            [a.cos() * (1.0 + 0.3 * (3.0 * a).cos()), a.sin()]
        })
        .collect();
    for (closed, corners) in [(true, vec![]), (true, vec![0, 10]), (false, vec![7])] {
        for model in [Model::ScaleInvariant, Model::Tension { sigma: 0.7 }] {
            let p = SplineProblem::new(knots.clone(), closed, vec![], &corners, model).unwrap();
            let guide = solve_spline(&p);
            assert_eq!(guide.stable, Some(true), "{}", guide.message());
            let mut at = vec![0.0];
            for c in &guide.segments {
                at.push(at.last().unwrap() + c.length());
            }
            // One knot fewer (knot 5; corners renumbered), and the guide's own knots.
            let mut k2 = knots.clone();
            k2.remove(5);
            let mut a2 = at[..knots.len()].to_vec();
            a2.remove(5);
            let c2: Vec<usize> = corners.iter().map(|&c| if c > 5 { c - 1 } else { c }).collect();
            let p2 = SplineProblem::new(k2, closed, vec![], &c2, model).unwrap();
            for (problem, at) in [(&p, &at[..knots.len()]), (&p2, &a2[..])] {
                let near = solve_spline_near(problem, &guide, at);
                let cold = solve_spline(problem);
                assert_eq!((near.status, near.stable), (Status::Ok, Some(true)), "{}", near.message());
                assert!(
                    (near.energy() - cold.energy()).abs() <= 1e-9 * cold.energy(),
                    "{} vs {}",
                    near.energy(),
                    cold.energy()
                );
                assert!(near.iterations < cold.iterations.max(12), "{} vs {}", near.iterations, cold.iterations);
            }
        }
    }
}
