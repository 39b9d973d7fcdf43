//! Horn's comparison curves against his printed digits. Horn sometimes
//! rounds and sometimes truncates, so agreement is to one unit of his last
//! printed digit. His n-arc energies for n ≥ 6 are above ours: his c-search
//! had not converged (a direct minimisation over all 2(n − 1) parameters in
//! tests/test_horn.py finds ours), and ours converge to the exact curve's
//! energy at O(1/n²).

use std::f64::consts::FRAC_PI_2;
use truespline_solvers::analysis::{best_ellipse, cornu, fresnel, multi_arc, semicircle, two_arc};

/// `x` agrees with Horn's printed `digits` to one unit of the last digit.
fn printed(x: f64, digits: &str) -> bool {
    let p: f64 = digits.parse().unwrap();
    let unit = 10f64.powi(-(digits.split('.').nth(1).unwrap().len() as i32));
    (x - p).abs() <= unit
}

#[test]
fn semicircle_two_arcs_ellipse_and_cornu_reproduce_horn() {
    let s = semicircle();
    assert!(s.energy == FRAC_PI_2 && s.length == FRAC_PI_2 && s.height == 1.0);
    let t = two_arc().unwrap();
    for (x, d) in [
        (t.parameter, "0.412868765"),
        (t.height, "1.2849161"),
        (t.energy, "1.4789649"),
        (t.length, "1.8230795"),
        (t.energy / FRAC_PI_2, "0.94153834"),
        (t.length / FRAC_PI_2, "1.1606084"),
    ] {
        assert!(printed(x, d), "two arcs: {x} vs {d}");
    }
    let e = best_ellipse().unwrap();
    for (x, d) in [
        (e.parameter, "0.6530018"),
        (e.height, "1.3203823"),
        (e.energy, "1.4674751"),
        (e.length, "1.8311202"),
        (e.height * e.height, "1.7434096"),
        (1.0 / e.height, "0.75735636"),
    ] {
        assert!(printed(x, d), "ellipse: {x} vs {d}");
    }
    // Horn's ratio 0.93422368 is his rounded E = 1.4674751 over π/2; ours is 0.934223701.
    assert!((e.energy / FRAC_PI_2 - 0.93422368).abs() < 3e-8);
    // The root of Horn's ellipse equation is where dE/db = 0 (central difference, independent of the equation).
    let de =
        (energy_of_ellipse(e.height * (1.0 + 1e-5)) - energy_of_ellipse(e.height * (1.0 - 1e-5))) / (2e-5 * e.height);
    assert!(de.abs() < 1e-8, "dE/db = {de}");
    let (c1, s1) = fresnel(1.0);
    assert!(printed(c1, "0.7798934") && printed(s1, "0.4382591"));
    let c = cornu();
    for (x, d) in
        [(c.height, "1.779525"), (c.energy, "1.441814"), (c.length, "2.281755"), (c.length / FRAC_PI_2, "1.452610")]
    {
        assert!(printed(x, d), "Cornu: {x} vs {d}");
    }
    // Horn's 0.9178877 is again his rounded E over π/2 (ours 0.91788781).
    assert!((c.energy / FRAC_PI_2 - 0.9178877).abs() < 2e-7);
    // The drawn points start at (1, 0) and end at the top (0, H).
    for cv in [s, t, e, c] {
        let (a, b) = (cv.points[0], *cv.points.last().unwrap());
        assert!(
            (a[0] - 1.0).abs() < 1e-12 && a[1].abs() < 1e-12 && b[0].abs() < 1e-9 && (b[1] - cv.height).abs() < 1e-9,
            "{}",
            cv.name
        );
    }
}

/// Quadrant energy of x = cos t, y = b sin t by composite Simpson (2·10⁴ panels).
fn energy_of_ellipse(b: f64) -> f64 {
    let n = 20000;
    let h = FRAC_PI_2 / n as f64;
    let f = |t: f64| b * b * (t.sin().powi(2) + b * b * t.cos().powi(2)).powf(-2.5);
    h / 3.0
        * (1..n)
            .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h))
            .chain([f(0.0), f(FRAC_PI_2)])
            .sum::<f64>()
}

#[test]
fn multi_arc_curves_reproduce_horn_and_converge_to_the_exact_curve() {
    assert!((multi_arc(1).unwrap().energy - FRAC_PI_2).abs() < 1e-15);
    let two = (multi_arc(2).unwrap(), two_arc().unwrap());
    assert!((two.0.energy - two.1.energy).abs() < 1e-12 && (two.0.height - two.1.height).abs() < 1e-9);
    for (n, e, ratio) in [(3, "1.456879", "0.9274780"), (4, "1.448212", "0.9219604"), (5, "1.443930", "0.9192345")] {
        let c = multi_arc(n).unwrap();
        assert!(printed(c.energy, e) && printed(c.energy / FRAC_PI_2, ratio), "{n} arcs: {}", c.energy);
    }
    // Horn's larger n: his values exceed ours (his c-search was not converged).
    let exact = 1.0 / (GAMMA_QUARTER.powi(2) / (2.0 * std::f64::consts::PI).powf(1.5)).powi(2);
    let mut prev = f64::INFINITY;
    for (n, horn) in [(6, 0.9176931), (8, 0.916097), (16, 0.914532), (32, 0.914285), (64, 0.913953)] {
        let c = multi_arc(n).unwrap();
        let r = c.energy / FRAC_PI_2;
        assert!(r < horn && r > exact / FRAC_PI_2 && c.energy < prev, "{n} arcs: {r} vs Horn {horn}");
        prev = c.energy;
    }
    // O(1/n²): the error drops by about 4 when n doubles.
    let err: Vec<f64> = [16, 32, 64].iter().map(|&n| multi_arc(n).unwrap().energy - exact).collect();
    for w in err.windows(2) {
        assert!((w[0] / w[1] - 4.0).abs() < 0.2, "{err:?}");
    }
}

/// Γ(1/4) to double precision (Horn quotes 3.6256099082…): the exact curve's
/// quadrant energy is 1/c², c = Γ(1/4)²/(2π)^{3/2}.
const GAMMA_QUARTER: f64 = 3.625_609_908_221_908;
