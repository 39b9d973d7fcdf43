//! Brunnett–Wendt tension solver: the paper's worked example, end
//! conditions, degenerate data.
use truespline_core::Pose;
use truespline_solvers::{solve_tension, Objective, Origin};

fn paper_example() -> (Pose, Pose, f64) {
    // BW section 5: P = (0.868, −0.497), V = (−0.917, −0.398), σ = 10.99, in
    // the normalised frame (start at 0 with tangent (0, 1)).
    (Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), Pose::new(0.868, -0.497, (-0.398f64).atan2(-0.917)), 10.99)
}

#[test]
fn worked_example() {
    let (a, b, s) = paper_example();
    let r = solve_tension(a, b, s, 1).unwrap();
    assert_eq!(r.case.number(), 1);
    for sol in &r.solutions {
        println!(
            "{:?} k0={:.6} dk0={:.6} L={:.6} E={:.6} err={:e} regime={:?}",
            sol.origin,
            sol.curve.kappa0(),
            sol.curve.dkappa0(),
            sol.curve.length(),
            sol.curve.total_energy(),
            sol.end_error,
            sol.curve.regime()
        );
    }
    println!("evaluations {}", r.evaluations);
    // The paper's solution of f2 (κ0 = −4.852 in its normalisation, |P| = 1.00022 here).
    let d = r.normalized.chord;
    assert!(r.solutions.iter().any(
        |s| s.origin == Origin::Tension(Objective::Case1Minus) || s.origin == Origin::Tension(Objective::Case1Plus)
    ));
    assert!(r.solutions.iter().any(|s| (s.curve.kappa0() * d + 4.852).abs() < 5e-3), "kappa0 = -4.852 found");
}

/// The paper's normalised data as printed (3 digits: |P| = 1.00022), with V
/// scaled to unit length as the derivation of (40) assumes (printed |V| = 0.99965).
fn normalized_paper() -> truespline_solvers::Normalized {
    let h = (-0.917f64).hypot(-0.398);
    truespline_solvers::Normalized { chord: 1.0, p: [0.868, -0.497], v: [-0.917 / h, -0.398 / h], sigma: 10.99 }
}

#[test]
// The paper's printed roots include −2.718, a root of (40), not e.
#[allow(clippy::approx_constant)]
fn worked_example_intermediate_numbers() {
    let n = normalized_paper();
    // Î with the paper's bound 11.5: [−11.5, −2.71] ∪ [−0.356, 11.5] (BW prints
    // 3 digits; the corrected (18) reproduces them, the printed one gives no cut).
    let iv = truespline_solvers::analysis::search_intervals(&n, 11.5);
    println!("intervals {iv:?}");
    assert_eq!(iv.len(), 2);
    assert!((iv[0].1 + 2.71).abs() < 3e-3 && (iv[1].0 + 0.356).abs() < 3e-3, "{iv:?}");
    // Special values (45): −3.315, 3.315, 0.675, −5.283.
    let mut sv = truespline_solvers::analysis::special_values(&n);
    sv.sort_by(f64::total_cmp);
    println!("special {sv:?}");
    for (got, want) in sv.iter().zip([-5.283, -3.315, 0.675, 3.315]) {
        assert!((got - want).abs() < 1.5e-3, "{sv:?}");
    }
    // Roots of (40), R1 (f1) = {−4.006, 0.478, 1.079}, R2 (f2) = {−4.375,
    // −3.777, −2.718, 2.299, 4.076}. The paper's data are rounded to 3 digits,
    // which moves these roots by up to 2.3e-3 (−2.7157 here).
    let r = truespline_solvers::analysis::borderline_roots(&n);
    println!("roots {r:?}");
    assert_eq!(r.len(), 8);
    let (r1, r2) = truespline_solvers::analysis::borderline_groups(&n);
    assert_eq!((r1.len(), r2.len()), (3, 5), "{r1:?} {r2:?}");
    for (got, want) in r1.iter().chain(&r2).zip([-4.006, 0.478, 1.079, -4.375, -3.777, -2.718, 2.299, 4.076]) {
        assert!((got - want).abs() < 3e-3, "{r1:?} {r2:?}");
    }
}

#[test]
fn horn_data_keep_the_half_period_curve_for_every_period_count() {
    // Case 3 with σ = 0: κ0 = 0 and f has a pole at κ0' = 0 (the line); the
    // interval is split there. Before, with periods ≥ 3 the sampling straddled
    // the pole and the 1/2-cycle curve (Horn's) was lost.
    use std::f64::consts::FRAC_PI_2;
    let (a, b) = (Pose::new(-1.0, 0.0, FRAC_PI_2), Pose::new(1.0, 0.0, -FRAC_PI_2));
    for periods in 1..=8u32 {
        let r = solve_tension(a, b, 0.0, periods).unwrap();
        let cycles: Vec<f64> = r.solutions.iter().map(|s| (s.curve.periods() * 2.0).round() / 2.0).collect();
        let want: Vec<f64> = (0..periods).map(|k| k as f64 + 0.5).collect();
        assert_eq!(cycles, want, "periods {periods}");
    }
    // Case 3's objectives are not plotted: objective_value gives None there.
    let n = truespline_solvers::Normalized::new(a, b, 0.0).unwrap();
    assert!(truespline_solvers::analysis::objective_value(&n, Objective::Case3(0), 0, 1.0).is_none());
}

/// Under high tension the minimiser is the nearly straight curve with a
/// boundary layer at each end: `layer_energy` (its asymptotic energy) is
/// matched by the minimiser found to within LAYER_MARGIN while the search
/// resolves it (σd² up to about 500 on these data), and beyond, where the
/// search misses it, `solve` says so (no minimiser) instead of naming a
/// curve of higher energy.
#[test]
fn high_tension_minimiser_found_or_the_miss_reported() {
    use truespline_solvers::analysis::{layer_energy, LAYER_MARGIN};
    use truespline_solvers::{solve, Model, Normalized, Problem, Reason, Status};
    let cases = [(0.5, -0.5), (0.3, 0.9), (-1.2, 0.4), (1.1, 1.1), (-0.2, -1.3)];
    for &(a, b) in &cases {
        let (start, end) = (Pose::new(0.0, 0.0, a), Pose::new(1.0, 0.0, b));
        for sigma in [201.0, 300.0, 450.0] {
            let r = solve_tension(start, end, sigma, 1).unwrap();
            let est = layer_energy(&Normalized::new(start, end, sigma).unwrap()).unwrap();
            let found = r.solutions[0].curve.total_energy();
            assert!(((found - est) / est).abs() < LAYER_MARGIN, "{a} {b} {sigma}: {found} vs {est}");
        }
    }
    let (start, end) = (Pose::new(0.0, 0.0, 0.5), Pose::new(1.0, 0.0, -0.5));
    let p = Problem::new(start, end, Model::Tension { sigma: 1000.0 }, 1).unwrap();
    let s = solve(&p).unwrap();
    let est = layer_energy(&Normalized::new(start, end, 1000.0).unwrap()).unwrap();
    assert_eq!(s.status, Status::NoSolution);
    assert_eq!(s.minimizer, None);
    assert!(matches!(s.reason, Some(Reason::Unresolvable { .. })));
    assert!(!s.solutions.is_empty(), "the curves found are still listed");
    assert!(s.solutions.iter().all(|x| x.interpolant.curve.total_energy() > 1.1 * est));
    assert!(s.message().starts_with("the minimiser was not found (1 curve(s) of higher energy were)"));
}
