//! The contract: `solve(&Problem)` is each model's solver, with the status,
//! minimiser and reason its solutions imply, and one validation.
use std::f64::consts::FRAC_PI_2;
use truespline_core::{Error, Pose};
use truespline_solvers::{
    solve, solve_free, solve_length, solve_scale_invariant, solve_tension, Model, Problem, Reason, Status, MAX_PERIODS,
};

fn poses() -> (Pose, Pose) {
    (Pose::new(0.0, 0.0, 0.4), Pose::new(1.0, 0.2, -0.3))
}

#[test]
fn solve_reaches_every_solver() {
    let (a, b) = poses();
    let kappa0 = |v: Vec<f64>| v;
    for name in Model::NAMES {
        let sigma = (name == Model::TENSION).then_some(2.0);
        let length = (name == Model::LENGTH).then_some(1.6);
        let model = Model::new(name, sigma, length).unwrap();
        assert_eq!(model.name(), name);
        let solved = solve(&Problem::new(a, b, model, 1).unwrap()).unwrap();
        let direct: Vec<f64> = match model {
            Model::Tension { sigma } => {
                solve_tension(a, b, sigma, 1).unwrap().solutions.iter().map(|s| s.curve.kappa0()).collect()
            }
            Model::Free => solve_free(a, b, 1).unwrap().solutions.iter().map(|s| s.solution.curve.kappa0()).collect(),
            Model::FixedLength { length } => {
                solve_length(a, b, length, 1).unwrap().solutions.iter().map(|s| s.solution.curve.kappa0()).collect()
            }
            Model::ScaleInvariant => {
                solve_scale_invariant(a, b, 1).unwrap().solutions.iter().map(|s| s.curve.kappa0()).collect()
            }
            _ => unreachable!("every model is listed"),
        };
        let got: Vec<f64> = solved.solutions.iter().map(|s| s.interpolant.curve.kappa0()).collect();
        assert_eq!(got, kappa0(direct), "{name}");
        assert!(!got.is_empty() && solved.status == Status::Ok && solved.reason.is_none(), "{name}");
        let m = solved.minimizer.unwrap();
        if model.has_stability() {
            assert_eq!(solved.solutions[m].stable, Some(true));
            assert!(solved.solutions[..m].iter().all(|s| s.stable != Some(true)));
        } else {
            assert_eq!(m, 0);
        }
        assert!(solved.message().contains("minimiser"), "{}", solved.message());
    }
}

#[test]
fn no_solution_carries_its_reason() {
    // Chord 1 at σ·d² = 1e5: nothing is resolvable.
    let (a, b) = poses();
    let p = Problem::new(a, b, Model::Tension { sigma: 1e5 }, 1).unwrap();
    let s = solve(&p).unwrap();
    assert!(s.solutions.is_empty() && s.status == Status::NoSolution && s.minimizer.is_none());
    assert!(matches!(s.reason, Some(Reason::Unresolvable { tension }) if tension > 1e4));
    assert!(s.message().contains("cannot be resolved"));
    // Horn's symmetric data: one stationary curve, a fold.
    let h = Problem::new(Pose::new(-1.0, 0.0, FRAC_PI_2), Pose::new(1.0, 0.0, -FRAC_PI_2), Model::Free, 1);
    let s = solve(&h.unwrap()).unwrap();
    assert_eq!(s.status, Status::NoStableMinimizer);
    assert_eq!(s.reason, Some(Reason::NoneStable { undecided: 0, folds: 1 }));
    assert_eq!(s.solutions[0].stable, Some(false));
    assert!(s.message().starts_with("no stable minimiser"));
}

#[test]
fn one_validation_with_typed_errors() {
    let (a, b) = poses();
    let free = Model::Free;
    assert!(matches!(
        Problem::new(Pose::new(f64::NAN, 0.0, 0.0), b, free, 1),
        Err(Error::NonFinite { name: "start.x" })
    ));
    assert!(matches!(Problem::new(a, a, free, 1), Err(Error::OutOfRange { name: "end", .. })));
    assert!(matches!(Problem::new(a, b, free, 0), Err(Error::OutOfBounds { name: "periods", .. })));
    assert!(Problem::new(a, b, free, MAX_PERIODS).is_ok());
    assert!(matches!(Problem::new(a, b, free, MAX_PERIODS + 1), Err(Error::OutOfBounds { name: "periods", .. })));
    assert!(matches!(
        Problem::new(a, b, Model::Tension { sigma: -1.0 }, 1),
        Err(Error::OutOfRange { name: "sigma", .. })
    ));
    assert!(matches!(
        Problem::new(a, b, Model::FixedLength { length: f64::INFINITY }, 1),
        Err(Error::NonFinite { name: "length" })
    ));
    assert!(matches!(Model::new("spline", None, None), Err(Error::UnknownName { name: "model", .. })));
    assert!(matches!(Model::new("tension", None, None), Err(Error::Argument { name: "sigma", .. })));
    assert!(matches!(Model::new("length", None, None), Err(Error::Argument { name: "length", .. })));
    // A parameter the model cannot use is refused, not dropped.
    assert!(matches!(Model::new("length", Some(1.0), Some(2.0)), Err(Error::Argument { name: "sigma", .. })));
    assert!(matches!(Model::new("free", Some(2.0), None), Err(Error::Argument { name: "sigma", .. })));
    assert!(matches!(Model::new("scale_invariant", None, Some(2.0)), Err(Error::Argument { name: "length", .. })));
    assert!(matches!(Model::new("tension", Some(1.0), Some(2.0)), Err(Error::Argument { name: "length", .. })));
}
