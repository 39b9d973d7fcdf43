//! Discrete trajectories (Bruckstein & Netravali sections 3–4): KKT
//! stationarity, the paper's recursions by shooting, the discrete
//! Cauchy–Schwarz bound, symmetric data, bad input.

use truespline_solvers::{shoot, trajectories, trajectory_cost, Cost, TRAJECTORY_TOL};

fn costs(links: usize) -> Vec<Cost> {
    let n = links - 1;
    let w: Vec<f64> = (1..=n).map(|i| if 3 * i >= n && 3 * i <= 2 * n { 10.0 } else { 1.0 }).collect();
    vec![
        Cost::ScaleInvariant,
        Cost::Length,
        Cost::Weighted(w),
        Cost::Barrier { k: 0.5, m: 4.0 },
        Cost::Barrier { k: 0.3, m: 3.0 },
    ]
}

#[test]
fn symmetric_data_give_the_regular_polygon_arc() {
    // Ψ0 = −ΨN: equal turns (the discrete circle) meet ΔY = 0 by symmetry and
    // reach the Cauchy–Schwarz bound (ΨN − Ψ0)²/N, so they are the minimum.
    for links in [3, 10, 100, 1000] {
        let (a, b) = (0.9, -0.9);
        let sols = trajectories(links, a, b, &Cost::ScaleInvariant).unwrap();
        let best = &sols[0];
        let n = (links - 1) as f64;
        for (i, p) in best.psi.iter().enumerate() {
            assert!((p - (a + (b - a) * i as f64 / n)).abs() < 1e-12, "links {links}: psi[{i}] = {p}");
        }
        assert!((best.cost - (b - a) * (b - a) / n).abs() < 1e-12 * best.cost);
        assert!(best.stable);
    }
}

#[test]
// Test data: -1.5707963 is an angle near -pi/2 on purpose, not the constant.
#[allow(clippy::approx_constant)]
fn every_solution_is_a_kkt_point_above_the_bound_and_shooting_reproduces_it() {
    let mut count = 0;
    for links in [4, 10, 30, 100] {
        for &(a, b) in &[(0.0, 1.0), (-0.785, 0.3), (-1.5707963, 0.0), (0.4, -1.2), (1.0, 2.5)] {
            for cost in costs(links) {
                for t in trajectories(links, a, b, &cost).unwrap() {
                    count += 1;
                    assert!(t.residual <= TRAJECTORY_TOL && t.delta_x > 0.0);
                    let dy: f64 = t.psi.iter().map(|p| p.sin()).sum();
                    assert!(dy.abs() <= 1e-10, "ΔY = {dy}");
                    assert_eq!((t.psi[0], *t.psi.last().unwrap()), (a, b));
                    assert!((trajectory_cost(&t.psi, &cost) - t.cost).abs() <= 1e-14 * t.cost.max(1.0));
                    if let Cost::ScaleInvariant = cost {
                        // Σ Δi² ≥ (Σ Δi)²/N (Cauchy–Schwarz): the discrete (2.12).
                        assert!(t.cost >= (b - a) * (b - a) / (links - 1) as f64 * (1.0 - 1e-12));
                    }
                    if cost != Cost::Length && links <= 30 {
                        // The paper's recursion (3.5)/(4.3)/corrected barrier from (Ψ1, λ).
                        let s = shoot(links, a, t.psi[1], t.lambda, &cost).unwrap().unwrap();
                        for (p, q) in s.iter().zip(&t.psi) {
                            assert!((p - q).abs() < 1e-6, "{cost:?} links {links}: shoot {p} vs {q}");
                        }
                    }
                }
            }
        }
    }
    assert!(count > 80, "only {count} solutions");
}

#[test]
fn the_printed_barrier_recursion_is_for_exponent_2m() {
    // Printed: Ψi+1 = Ψi + (Δi^(2m−1) + λK^(2m)/(2m)·cos Ψi)^(1/(2m−1)). It
    // is the corrected recursion for ρ = |k/K|^(2m), not for (4.6)'s |k/K|^m.
    let (k, m, lam, p0, p1): (f64, f64, f64, f64, f64) = (0.7, 2.0, 0.05, 0.1, 0.3);
    let printed = {
        let d = p1 - p0;
        let u: f64 = d.powf(2.0 * m - 1.0) + lam * k.powf(2.0 * m) / (2.0 * m) * p1.cos();
        p1 + u.signum() * u.abs().powf(1.0 / (2.0 * m - 1.0))
    };
    let ours_2m = shoot(3, p0, p1, lam, &Cost::Barrier { k, m: 2.0 * m }).unwrap().unwrap()[2];
    let ours_m = shoot(3, p0, p1, lam, &Cost::Barrier { k, m }).unwrap().unwrap()[2];
    assert!((printed - ours_2m).abs() < 1e-14, "{printed} vs {ours_2m}");
    assert!((printed - ours_m).abs() > 1e-3);
}

#[test]
fn large_n_is_solved() {
    let sols = trajectories(10_000, 0.0, 1.0, &Cost::ScaleInvariant).unwrap();
    assert!(!sols.is_empty() && sols[0].stable && sols[0].residual <= TRAJECTORY_TOL);
}

#[test]
fn bad_input_is_refused() {
    assert!(trajectories(1, 0.0, 1.0, &Cost::ScaleInvariant).is_err());
    assert!(trajectories(10, f64::NAN, 1.0, &Cost::ScaleInvariant).is_err());
    assert!(trajectories(10, 0.0, f64::INFINITY, &Cost::ScaleInvariant).is_err());
    assert!(trajectories(10, 0.0, 1.0, &Cost::Weighted(vec![1.0; 8])).is_err());
    assert!(trajectories(10, 0.0, 1.0, &Cost::Weighted(vec![0.0; 9])).is_err());
    assert!(trajectories(10, 0.0, 1.0, &Cost::Barrier { k: 0.0, m: 4.0 }).is_err());
    assert!(trajectories(10, 0.0, 1.0, &Cost::Barrier { k: 1.0, m: 1.0 }).is_err());
    // Two links: no free angle; ΔY = 0 holds only for Ψ1 = −Ψ0.
    assert_eq!(trajectories(2, 0.3, -0.3, &Cost::ScaleInvariant).unwrap().len(), 1);
    assert!(trajectories(2, 0.3, 0.2, &Cost::ScaleInvariant).unwrap().is_empty());
}
