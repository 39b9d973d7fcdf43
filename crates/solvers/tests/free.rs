//! Free-length stationary curves and their stability verdicts (the direct
//! perturbation checks of the verdicts are in tests/test_free.py).

use std::f64::consts::FRAC_PI_2;
use truespline_core::Pose;
use truespline_solvers::analysis::{free_length_fold, free_length_lowest_mode};
use truespline_solvers::{solve_free, Instability, DEGENERATE};

#[test]
fn verdicts_at_a_minimum_a_saddle_and_horns_fold() {
    let r = solve_free(Pose::new(0.0, 0.0, 0.3), Pose::new(1.0, 0.2, -0.5), 1).unwrap();
    assert_eq!(r.solutions.iter().map(|s| s.stable).collect::<Vec<_>>(), vec![Some(true), Some(false)]);
    assert_eq!(r.minimizer, Some(0));
    // The lowest mode converges (O(1/N)) to an O(1) value for a minimum ...
    let m: Vec<f64> =
        [400, 800, 1600].iter().map(|&n| free_length_lowest_mode(&r.solutions[0].solution.curve, n).unwrap()).collect();
    assert!((m[2] - m[1]).abs() < 1e-3 && m[2] > 1.0, "{m:?}");
    // ... and to zero at Horn's symmetric data, where the cubic term along
    // the null mode is O(1) and converges: a fold, not a minimum.
    let h = solve_free(Pose::new(-1.0, 0.0, FRAC_PI_2), Pose::new(1.0, 0.0, -FRAC_PI_2), 1).unwrap();
    assert_eq!(h.solutions.len(), 1);
    let s = &h.solutions[0];
    assert!(s.stable == Some(false) && s.instability == Some(Instability::Fold) && h.minimizer.is_none());
    assert!(s.lowest_mode.abs() < DEGENERATE);
    let c: Vec<f64> = [400, 800].iter().map(|&n| free_length_fold(&s.solution.curve, n).unwrap().abs()).collect();
    assert!((c[0] - c[1]).abs() < 0.05 * c[1] && c[1] > 1.0, "{c:?}");
    // Away from the fold the verdicts are saddles and minima.
    assert_eq!(r.solutions[1].instability, Some(Instability::Saddle));
    assert_eq!(r.solutions[0].instability, None);
    // Straight-line data: the segment, E = 0, a minimum.
    let l = solve_free(Pose::new(0.0, 0.0, 0.4), Pose::new(0.4f64.cos(), 0.4f64.sin(), 0.4), 1).unwrap();
    assert_eq!(l.minimizer, Some(0));
    assert!(l.solutions[0].solution.curve.bending_energy() == 0.0);
}

#[test]
fn quick_verdicts_agree_with_the_extrapolated_mode() {
    // 150 random problems: wherever the quick inertia test decided, the
    // Richardson-extrapolated lowest mode has the same sign.
    let mut seed = 99u64;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut checked = 0;
    for _ in 0..150 {
        let (a, b) = ((next() - 0.5) * 3.0, (next() - 0.5) * 3.0);
        let r = solve_free(Pose::new(0.0, 0.0, a), Pose::new(1.0, 0.0, b), 1).unwrap();
        for s in &r.solutions {
            let c = &s.solution.curve;
            let full = 2.0 * free_length_lowest_mode(c, 400).unwrap() - free_length_lowest_mode(c, 200).unwrap();
            if full.abs() > DEGENERATE {
                assert_eq!(s.stable, Some(full > 0.0), "data ({a}, {b}): mode {full}");
                checked += 1;
            }
        }
    }
    assert!(checked > 150, "{checked}");
}
