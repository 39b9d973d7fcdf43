//! Brunnett–Wendt tension solver: the paper's worked example, end
//! conditions, degenerate data.
use truespline_core::Pose;
use truespline_solvers::{solve_tension, Objective};

fn paper_example() -> (Pose, Pose, f64) {
    // BW section 5: P = (0.868, −0.497), V = (−0.917, −0.398), σ = 10.99, in
    // the normalised frame (start at 0 with tangent (0, 1)).
    (Pose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2), Pose::new(0.868, -0.497, (-0.398f64).atan2(-0.917)), 10.99)
}

#[test]
fn worked_example() {
    let (a, b, s) = paper_example();
    let r = solve_tension(a, b, s, 1).unwrap();
    assert_eq!(r.case, 1);
    for sol in &r.solutions {
        println!("{:?} k0={:.6} dk0={:.6} L={:.6} E={:.6} err={:e} regime={:?}", sol.objective, sol.curve.kappa0(), sol.curve.dkappa0(), sol.curve.length(), sol.total_energy(), sol.end_error, sol.curve.regime());
    }
    println!("evaluations {}", r.evaluations);
    // The paper's solution of f2 (κ0 = −4.852 in its normalisation, |P| = 1.00022 here).
    let d = r.normalized.chord;
    assert!(r.solutions.iter().any(|s| s.objective == Objective::Case1Minus || s.objective == Objective::Case1Plus));
    assert!(r.solutions.iter().any(|s| (s.curve.kappa0() * d + 4.852).abs() < 5e-3), "kappa0 = -4.852 found");
}
