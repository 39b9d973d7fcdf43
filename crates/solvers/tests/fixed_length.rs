//! Fixed-length stability: the O(N) inertia bisection against a dense
//! eigen-decomposition of the same reduced Hessian, and basic verdicts
//! (the direct checks against SciPy are in tests/test_length.py).

mod common;

use nalgebra::DMatrix;
use std::f64::consts::{PI, TAU};
use truespline_core::{Elastica, Pose};
use truespline_solvers::analysis::fixed_length_lowest_mode;
use truespline_solvers::solve_length;

/// The reduced Hessian's lowest eigenvalue, dense, in mode units (the
/// discretisation documented at `fixed_length_lowest_mode`).
fn dense_mode(c: &Elastica, links: usize) -> f64 {
    let h = c.length() / links as f64;
    let mut psi: Vec<f64> = (0..links).map(|i| c.state((i as f64 + 0.5) * h).unwrap().theta).collect();
    (psi[0], psi[links - 1]) = (c.start().theta, c.end().theta);
    let n = links - 2;
    let grad = nalgebra::DVector::from_fn(n, |j, _| -2.0 * (2.0 * psi[j + 1] - psi[j] - psi[j + 2]) / h);
    let a = DMatrix::from_fn(n, 2, |j, k| if k == 0 { -h * psi[j + 1].sin() } else { h * psi[j + 1].cos() });
    let mu = a.clone().svd(true, true).solve(&grad, 1e-14).unwrap();
    let hess = DMatrix::from_fn(n, n, |i, j| match (i as i64 - j as i64).abs() {
        0 => 4.0 / h - mu[0] * h * psi[i + 1].cos() - mu[1] * h * psi[i + 1].sin(),
        1 => -2.0 / h,
        _ => 0.0,
    });
    let q = a.qr().q();
    let p = DMatrix::<f64>::identity(n, n) - &q * q.transpose();
    let reduced = &p * hess * &p + &q * q.transpose() * 1e9;
    let low = reduced.symmetric_eigenvalues().iter().copied().fold(f64::INFINITY, f64::min);
    low / (2.0 / h * (PI / (links - 1) as f64).powi(2))
}

#[test]
fn inertia_bisection_matches_the_dense_reduced_hessian() {
    let mut checked = 0;
    for (a, b, l) in [
        ((0.0, 0.0, 0.3), (1.0, 0.2, -0.5), 1.2),
        ((0.0, 0.0, 0.3), (1.0, 0.2, -0.5), 2.0),
        ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), 1.5),
        ((0.0, 0.0, 1.0), (1.0, 0.5, 2.0), 2.5),
    ] {
        let r = solve_length(Pose::new(a.0, a.1, a.2), Pose::new(b.0, b.1, b.2), l, 1).unwrap();
        for s in &r.solutions {
            let c = &s.solution.curve;
            let (fast, dense) = (fixed_length_lowest_mode(c, 120).unwrap(), dense_mode(c, 120));
            assert!((fast - dense).abs() < 1e-3 * (1.0 + dense.abs()), "{fast} vs {dense}");
            checked += 1;
        }
    }
    assert!(checked >= 6);
}

/// Newton on the end conditions in (κ0, κ0', σ) at length `l`, RK4 shooting
/// with `per` steps per unit of ω·L: `None` unless it converges to `tol`.
fn shoot_newton(psi: [f64; 2], l: f64, mut u: [f64; 3], per: f64, iters: usize, tol: f64) -> Option<[f64; 3]> {
    for _ in 0..iters {
        let omega = u[0].abs() + u[1].abs().sqrt() + u[2].abs().sqrt() + 1.0;
        let steps = ((per * omega * l) as usize).clamp(100, 200_000);
        let (y, j) = common::shoot(psi[0], u[2], u[0], u[1], l, steps);
        let dth = y[2] - psi[1];
        let f = [y[0] - 1.0, y[1], dth - TAU * (dth / TAU).round()];
        if f.iter().all(|v| v.abs() < tol) {
            return Some(u);
        }
        let a = [0, 1, 2].map(|i| [j[i][0], j[i][1], j[i][2]]);
        let step = common::solve3(a, [-f[0], -f[1], -f[2]])?;
        // Damped to stay within the search region's scales.
        let size = step[0].abs() / 2.0 + step[1].abs() / 8.0 + step[2].abs() / 50.0;
        let damp = if size > 1.0 { 1.0 / size } else { 1.0 };
        for k in 0..3 {
            u[k] += damp * step[k];
        }
        if !u.iter().all(|v| v.is_finite()) || u[0].abs() > 200.0 || u[2].abs() > 1e5 {
            return None;
        }
    }
    None
}

/// Shooting solutions of at most `periods` periods (borderline ones aside)
/// for the data (0, 0, ψ0) → (1, 0, ψ1), length `l`, that solve_length does
/// not list (κ0, κ0', σ to 1e-6), and the number checked. Multi-start Newton
/// on (κ0, κ0', σ): 5 × 5 × 13 starts with σ from −1000 to 1000, coarse
/// then fine.
fn brute_force_misses(psi: [f64; 2], l: f64, periods: u32, label: &str) -> (Vec<String>, usize) {
    let sigmas = [-1000.0, -300.0, -100.0, -30.0, -10.0, -3.0, 0.0, 3.0, 10.0, 30.0, 100.0, 300.0, 1000.0];
    let ours = solve_length(Pose::new(0.0, 0.0, psi[0]), Pose::new(1.0, 0.0, psi[1]), l, periods).unwrap();
    let mut shot: Vec<[f64; 3]> = Vec::new();
    for a in 0..5 {
        for b in 0..5 {
            for &s in &sigmas {
                let u0 = [4.0 * (a as f64 - 2.0), 15.0 * (b as f64 - 2.0), s];
                let Some(u) =
                    shoot_newton(psi, l, u0, 12.0, 40, 1e-7).and_then(|u| shoot_newton(psi, l, u, 400.0, 10, 1e-11))
                else {
                    continue;
                };
                if !shot.iter().any(|v| (0..3).all(|k| (v[k] - u[k]).abs() < 1e-6 * (1.0 + u[k].abs()))) {
                    shot.push(u);
                }
            }
        }
    }
    let (mut missed, mut checked) = (Vec::new(), 0);
    for u in shot {
        let c = Elastica::new(Pose::new(0.0, 0.0, psi[0]), u[2], u[0], u[1], l).unwrap();
        if c.periods() > periods as f64 - 1e-6 {
            continue; // beyond the periods asked for, or borderline
        }
        checked += 1;
        let hit = ours.solutions.iter().any(|s| {
            let c = &s.solution.curve;
            [c.kappa0(), c.dkappa0(), c.sigma()].iter().zip(u).all(|(x, y)| (x - y).abs() < 1e-6 * (1.0 + y.abs()))
        });
        if !hit {
            let have: Vec<[f64; 2]> =
                ours.solutions.iter().map(|s| [s.solution.curve.kappa0(), s.solution.curve.sigma()]).collect();
            missed.push(format!(
                "{label} (psi {psi:?}, L {l}): shooting found kappa0={}, dkappa0={}, sigma={}; solver has {have:?}",
                u[0], u[1], u[2]
            ));
        }
    }
    (missed, checked)
}

fn assert_none_missed(results: &[(Vec<String>, usize)], at_least: usize) {
    let missed: Vec<&String> = results.iter().flat_map(|r| &r.0).collect();
    let checked: usize = results.iter().map(|r| r.1).sum();
    assert!(
        missed.is_empty(),
        "{} missed:\n{}",
        missed.len(),
        missed.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
    );
    assert!(checked >= at_least, "shooting found only {checked} curves");
    println!("{checked} shooting solutions on {} problems, all found by solve_length", results.len());
}

/// Completeness against the brute force on 24 random problems (8 in `make
/// test`; all end directions, L/chord in [1.1, 3]). (Natural continuation in L, used
/// before, missed 2 of these 50 curves.)
#[test]
fn no_stationary_curve_found_by_multistart_shooting_is_missed() {
    let n = common::size(8, 24);
    assert_none_missed(&random_problems(0x5EED_F1ED, n, 1), (40 * n / 24) as usize);
}

/// The brute force on `n` random problems (end directions uniform, L/chord
/// uniform in [1.1, 3]) of at most `periods` periods, in parallel.
fn random_problems(seed: u64, n: u64, periods: u32) -> Vec<(Vec<String>, usize)> {
    use rayon::prelude::*;
    (0..n)
        .into_par_iter()
        .map(|i| {
            let mut rng = common::Rng(seed ^ i.wrapping_mul(0x9E3779B97F4A7C15));
            let psi = [TAU * rng.next() - PI, TAU * rng.next() - PI];
            brute_force_misses(psi, 1.1 + 1.9 * rng.next(), periods, &format!("problem {i}"))
        })
        .collect()
}

/// Problems with stationary curves at large tension (σ from 150 to 430 at
/// unit chord) that were lost by tracing with a forward-difference Jacobian
/// (there the end conditions depend on (κ0, κ0', σ) almost through one
/// combination) and, two of them, with seeds only up to σ = 300.
#[test]
fn large_tension_curves_are_not_missed() {
    use rayon::prelude::*;
    let cases = [
        [0.8404592323410889, -0.16527484391408565, 1.286646256217056],
        [1.149042149244712, -0.36550376267058615, 1.3040027221632577],
        [-0.8648186170220422, 0.6556210150317185, 1.4145105666253566],
        [-0.33154674857096456, -0.8030919838702743, 1.273394177994997],
        [0.7866422842241279, 0.43859980811473287, 1.4520906913732146],
        [-0.9796581032900081, -0.047008632202317546, 1.3995373406248974],
        [0.17476833915391832, 0.9770136157240763, 1.5330998817551564],
        [0.5573514030146085, 0.43189072203541623, 1.6105254380600946],
    ];
    let results: Vec<(Vec<String>, usize)> = cases
        .par_iter()
        .enumerate()
        .map(|(i, c)| brute_force_misses([c[0], c[1]], c[2], 1, &format!("case {i}")))
        .collect();
    assert_none_missed(&results, 12);
}

/// Up to two periods, 16 random problems (8 in `make test`). Problem 6 has two curves on a
/// branch that is a closed loop between σ = 3.5 and 5.7: seeds 3 and 10
/// apart lost them, seeds a factor 1.5 apart do not.
#[test]
fn two_periods_lose_no_curve() {
    let n = common::size(8, 16);
    assert_none_missed(&random_problems(0x77, n, 2), (60 * n / 16) as usize);
}
