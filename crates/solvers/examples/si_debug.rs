use truespline_core::Pose;
use truespline_solvers::solve_scale_invariant;
fn main() {
    let r = solve_scale_invariant(Pose::new(1.0, 2.0, 0.3), Pose::new(1.0 + 3.0 * 0.3f64.cos(), 2.0 + 3.0 * 0.3f64.sin(), 0.3), 1).unwrap();
    for s in &r.solutions { let c = s.curve; println!("{:?} L {} E {} k0 {} dk0 {} sig {} err {}", s.objective, c.length(), c.bending_energy(), c.kappa0(), c.dkappa0(), c.sigma(), s.end_error); }
    let psi = 1.0f64;
    let r = solve_scale_invariant(Pose::new(0.0, 0.0, psi), Pose::new(1.0, 0.0, -psi), 1).unwrap();
    println!("evals {}", r.evaluations);
    for s in &r.solutions { let c = s.curve; println!("{:?} L {} E {} C* {} k0 {} dk0 {} sig {} err {}", s.objective, c.length(), c.bending_energy(), c.length()*c.bending_energy(), c.kappa0(), c.dkappa0(), c.sigma(), s.end_error); }
}
