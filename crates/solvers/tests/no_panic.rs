//! Property tests: the solver entry points return `Ok` or a typed `Err` for
//! any f64 input (NaN, ±inf, −0.0, subnormals, 1e±300), never panic. The
//! number of cases is proptest's (`PROPTEST_CASES`, 256 by default; `make
//! fuzz` runs more).
use proptest::prelude::*;
use truespline_core::{Elastica, Pose};
use truespline_solvers::{solve, solve_spline, solve_trajectories, Cost, Model, Problem, SplineProblem, MAX_PERIODS};

/// Any f64, often a hard one.
fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -10.0..10.0f64,
        2 => prop::sample::select(vec![
            f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0, 5e-324, 1e-300, -1e-300,
            1e-12, 1e12, 1e300, -1e300, 1e6, 1e9,
        ]),
        1 => any::<f64>(),
    ]
}

fn pose() -> impl Strategy<Value = Pose> {
    (real(), real(), real()).prop_map(|(x, y, t)| Pose::new(x, y, t))
}

proptest! {
    #[test]
    fn elastica_never_panics(p in pose(), s in real(), k in real(), d in real(), l in real(), at in real()) {
        if let Ok(c) = Elastica::new(p, s, k, d, l) {
            let _ = c.state(at);
            let _ = c.reversed();
            let _ = c.scaled(at);
            let _ = c.split(at);
            let _ = c.bounding_box();
            let _ = c.inflection_points();
        }
    }

    #[test]
    fn two_pose_solvers_never_panic(
        a in pose(), b in pose(), sigma in real(), length in real(), model in 0..4usize, periods in 0..=3u32,
    ) {
        let model = match model {
            0 => Model::new(Model::TENSION, Some(sigma), None),
            1 => Model::new(Model::FREE, None, None),
            2 => Model::new(Model::LENGTH, None, Some(length)),
            _ => Model::new(Model::SCALE_INVARIANT, None, None),
        };
        if let Ok(problem) = model.and_then(|m| Problem::new(a, b, m, periods.min(MAX_PERIODS))) {
            if let Ok(solved) = solve(&problem) {
                for s in &solved.solutions {
                    prop_assert!(s.interpolant.curve.bending_energy() >= 0.0);
                }
            }
        }
    }

    #[test]
    fn trajectories_never_panic(links in 0..60usize, a in real(), b in real(), k in real(), m in real(), which in 0..4usize, fast: bool) {
        let cost = match which {
            0 => Cost::ScaleInvariant,
            1 => Cost::Length,
            2 => Cost::FixedLength { length: k },
            _ => Cost::Barrier { k, m },
        };
        let _ = solve_trajectories(links, a, b, &cost, fast);
    }

    #[test]
    fn splines_never_panic(
        knots in prop::collection::vec((real(), real()), 0..8), closed: bool, sigma in real(), model in 0..4usize,
    ) {
        let knots: Vec<[f64; 2]> = knots.into_iter().map(|(x, y)| [x, y]).collect();
        let model = match model {
            0 => Model::new(Model::TENSION, Some(sigma), None),
            1 => Model::new(Model::FREE, None, None),
            2 => Model::new(Model::LENGTH, None, Some(sigma.abs() * 10.0)),
            _ => Model::new(Model::SCALE_INVARIANT, None, None),
        };
        if let Ok(problem) = model.and_then(|m| SplineProblem::new(knots, closed, vec![], &[], m)) {
            let _ = solve_spline(&problem);
        }
    }
}
