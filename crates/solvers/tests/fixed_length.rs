//! Fixed-length stability: the O(N) inertia bisection against a dense
//! eigen-decomposition of the same reduced Hessian, and basic verdicts
//! (the direct checks against SciPy are in tests/test_length.py).

use nalgebra::DMatrix;
use std::f64::consts::PI;
use truespline_core::{Elastica, Pose};
use truespline_solvers::{fixed_length_lowest_mode, solve_length};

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
    for (a, b, l) in [((0.0, 0.0, 0.3), (1.0, 0.2, -0.5), 1.2), ((0.0, 0.0, 0.3), (1.0, 0.2, -0.5), 2.0), ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), 1.5), ((0.0, 0.0, 1.0), (1.0, 0.5, 2.0), 2.5)] {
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
