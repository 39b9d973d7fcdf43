//! Scale-invariant curves (Bruckstein & Netravali eqs. 2.8–2.12): identities
//! every stationary curve must satisfy, checked on random data. Independent
//! ODE checks of the end conditions and a brute-force completeness search
//! are in tests/test_scale_invariant.py (SciPy).

use std::f64::consts::{PI, TAU};
use truespline_core::{Elastica, Pose};
use truespline_solvers::{solve_scale_invariant, solve_tension, Origin};

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Total turning `∫κ ds = θ(L) − θ(0)` (unwrapped), by sampling κ's sign
/// changes is not needed: the closed form gives θ(L) unwrapped.
fn turning(c: &Elastica) -> f64 {
    c.end().theta - c.start().theta
}

#[test]
fn symmetric_data_give_the_circular_arc_with_c_star_equal_to_turning_squared() {
    let mut r = Lcg(7);
    for _ in 0..200 {
        let (x0, y0) = (r.next() * 10.0 - 5.0, r.next() * 10.0 - 5.0);
        let (phi, d) = (r.next() * TAU, 0.1 + r.next() * 5.0);
        // Ψ0 in (−π, π) relative to the chord, Ψ1 = −Ψ0.
        let psi = (r.next() * 2.0 - 1.0) * (PI - 1e-3);
        let start = Pose::new(x0, y0, phi + psi);
        let end = Pose::new(x0 + d * phi.cos(), y0 + d * phi.sin(), phi - psi);
        let res = solve_scale_invariant(start, end, 1).unwrap();
        let best = &res.solutions[0];
        let c = best.curve;
        let c_star = c.length() * c.bending_energy();
        // Closed forms (arc length, ∫κ²) agree to rounding: 1e-12 relative.
        assert!((c_star - 4.0 * psi * psi).abs() <= 1e-12 * (1.0 + 4.0 * psi * psi), "psi {psi}: C* {c_star}");
        assert!(c.dkappa0() == 0.0, "minimiser is not a circle: {c:?}");
        for s in &res.solutions {
            let cs = s.curve.length() * s.curve.bending_energy();
            assert!(cs >= c_star * (1.0 - 1e-12));
        }
    }
}

#[test]
fn every_stationary_curve_satisfies_its_identities() {
    let mut r = Lcg(11);
    let (mut total, mut problems_with_solutions) = (0, 0);
    for _ in 0..300 {
        let start = Pose::new(r.next() * 4.0 - 2.0, r.next() * 4.0 - 2.0, r.next() * TAU - PI);
        let (phi, d) = (r.next() * TAU, 0.01 + r.next() * 10.0);
        let end = Pose::new(start.x + d * phi.cos(), start.y + d * phi.sin(), r.next() * TAU - PI);
        let res = solve_scale_invariant(start, end, 1).unwrap();
        problems_with_solutions += usize::from(!res.solutions.is_empty());
        let mut prev = 0.0;
        for s in &res.solutions {
            total += 1;
            let c = s.curve;
            let (l, e) = (c.length(), c.bending_energy());
            let c_star = l * e;
            // Sorted by C*.
            assert!(c_star >= prev);
            prev = c_star;
            // (2.12): C* ≥ (ΔΨ)², ΔΨ the total turning.
            let t = turning(&c);
            assert!(c_star >= t * t * (1.0 - 1e-10), "C* {c_star} < turning² {}", t * t);
            // Stationarity: force ⟂ chord ⇔ σL = ∫κ² (1e-9: the end error accepted).
            assert!((c.sigma() * l - e).abs() <= 1e-8 * e.max(1e-300) + 1e-12, "sigma L {} vs E {e}", c.sigma() * l);
            // End conditions (closed form; the ODE check is in Python).
            assert!(s.end_error <= 1e-9);
            assert!(c.length() <= c.period() * (1.0 + 1e-9) || c.dkappa0() == 0.0);
            // It is a tension elastica through the data: the BW solver with that σ finds it.
            let tension = solve_tension(start, end, c.sigma(), 1).unwrap();
            let same = tension.solutions.iter().any(|t| {
                (t.curve.length() - l).abs() <= 1e-6 * l
                    && (t.curve.kappa0() - c.kappa0()).abs() <= 1e-6 * (1.0 + c.kappa0().abs()) * (1.0 + 1.0 / d)
            });
            assert!(
                same || s.origin == Origin::Constant,
                "not found by the tension solver at sigma {}: {c:?}",
                c.sigma()
            );
        }
    }
    assert!(
        total > 300 && problems_with_solutions > 250,
        "{total} solutions, {problems_with_solutions} problems solved"
    );
}

#[test]
fn straight_line_data_give_the_segment_and_bad_input_is_rejected() {
    let res = solve_scale_invariant(
        Pose::new(1.0, 2.0, 0.3),
        Pose::new(1.0 + 3.0 * 0.3f64.cos(), 2.0 + 3.0 * 0.3f64.sin(), 0.3),
        1,
    )
    .unwrap();
    let c = res.solutions[0].curve;
    assert!((c.length() - 3.0).abs() < 1e-12 && c.bending_energy() == 0.0);
    assert!(solve_scale_invariant(Pose::new(0.0, 0.0, 0.0), Pose::new(0.0, 0.0, 1.0), 1).is_err());
    assert!(solve_scale_invariant(Pose::new(f64::NAN, 0.0, 0.0), Pose::new(1.0, 0.0, 1.0), 1).is_err());
    assert!(solve_scale_invariant(Pose::new(0.0, 0.0, 0.0), Pose::new(1.0, 0.0, 1.0), 0).is_err());
    assert!(solve_scale_invariant(Pose::new(0.0, 0.0, 0.0), Pose::new(1.0, 0.0, 1.0), 65).is_err());
}
