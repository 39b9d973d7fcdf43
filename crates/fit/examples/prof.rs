use std::time::Instant;
use truespline_fit::*;
use truespline_solvers::*;
fn main() {
    let k = vec![[0.0,0.0],[1.0,1.0],[2.0,0.5],[3.0,1.5],[4.0,0.0],[5.0,1.0]];
    let sp = solve_spline(&SplineProblem::new(k, false, vec![], &[], Model::ScaleInvariant).unwrap());
    let pts: Vec<[f64;2]> = sp.sample(1000).unwrap().iter().map(|s| [s.x, s.y]).collect();
    let tr = Track::from_points(&pts, None, Some(0.17), 1e-4).unwrap();
    let t = Instant::now();
    let f = fit(&tr, FitOptions { tol: 1e-4, continuity: Continuity::G2, model: Model::ScaleInvariant }).unwrap();
    println!("{:?} {} {}", t.elapsed(), f.spline.segments.len(), f.solves);
}
