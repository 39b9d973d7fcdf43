//! The spline returned is a local minimum, checked by a second algorithm:
//! the energy reduced to the knot angles, `E(θ) = Σ E_i(θ_i, θ_{i+1})`,
//! each `E_i` the energy of Brunnett–Wendt's all-solutions Hermite search
//! (`solve_tension`, not the spline's Newton or descent) on the branch of
//! the spline's own segment. At the spline every segment is that curve, and
//! `E` rises along every coordinate and random direction of the angles
//! (`E(θ + h v) − E(θ) > 0` at `h = 1e-3`: second order, `≥ c h²`).

use truespline_core::{wrap_angle, Pose};
use truespline_solvers::{solve_spline, solve_tension, Model, Spline, SplineProblem, Status};

fn problem(knots: &[[f64; 2]], closed: bool, model: Model) -> SplineProblem {
    SplineProblem::new(knots.to_vec(), closed, vec![], &[], model).unwrap()
}

/// `E_i` by BW's search: the solution nearest the spline's segment `i` in
/// `(κ0, κ0', L)` for the start and end angles `a`, `b` (radians, unwrapped
/// as the segment's).
fn segment_energy(sp: &Spline, i: usize, a: f64, b: f64, sigma: f64) -> f64 {
    let seg = &sp.segments[i];
    let (p, q) = (seg.start(), seg.end());
    let r = solve_tension(Pose::new(p.x, p.y, a), Pose::new(q.x, q.y, b), sigma, 2).unwrap();
    let near = r
        .solutions
        .iter()
        .filter(|s| wrap_angle(s.curve.end().theta - b).abs() < 1e-8)
        .min_by(|x, y| {
            let d = |c: &truespline_core::Elastica| {
                (c.kappa0() - seg.kappa0()).abs()
                    + (c.dkappa0() - seg.dkappa0()).abs()
                    + (c.length() - seg.length()).abs()
            };
            d(&x.curve).total_cmp(&d(&y.curve))
        })
        .expect("BW finds the segment's branch");
    near.curve.bending_energy() + sigma * near.curve.length()
}

/// `E(θ)` for an open spline with natural ends (every knot angle free).
fn reduced(sp: &Spline, theta: &[f64], sigma: f64) -> f64 {
    (0..sp.segments.len()).map(|i| segment_energy(sp, i, theta[i], theta[i + 1], sigma)).sum()
}

/// The spline's knot angles, unwrapped along it.
fn angles(sp: &Spline) -> Vec<f64> {
    let mut t: Vec<f64> = sp.segments.iter().map(|s| s.start().theta).collect();
    t.push(sp.segments.last().unwrap().end().theta);
    t
}

/// The checks of the module doc, for an open tension spline.
fn assert_minimum(sp: &Spline, sigma: f64) {
    assert_eq!(sp.status, Status::Ok, "{}", sp.message());
    assert_eq!(sp.stable, Some(true), "{}", sp.message());
    let theta = angles(sp);
    let e0 = reduced(sp, &theta, sigma);
    // Each segment is BW's curve: the energies agree to the solvers' 1e-10.
    assert!((e0 - sp.energy()).abs() < 1e-9 * sp.energy(), "{e0} vs {}", sp.energy());
    let h = 1e-3;
    let n = theta.len();
    let mut dirs: Vec<Vec<f64>> = (0..n).map(|k| (0..n).map(|j| (j == k) as u8 as f64).collect()).collect();
    let mut seed = 12345u64;
    for _ in 0..6 {
        dirs.push(
            (0..n)
                .map(|_| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                    (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
                })
                .collect(),
        );
    }
    for v in dirs {
        for sign in [-1.0, 1.0] {
            let t: Vec<f64> = theta.iter().zip(&v).map(|(a, d)| a + sign * h * d).collect();
            let rise = reduced(sp, &t, sigma) - e0;
            // Second order: the rise is ≥ 1e-9 (h² = 1e-6 times a curvature of
            // the energy ≥ 1e-3), far above the solvers' rounding (1e-12 E).
            assert!(rise > 1e-9, "E falls along {v:?}: {rise:e}");
        }
    }
}

/// The six knots at the default σ = 1: the direct Newton ends on a
/// saddle with a hook (∫κ² = 56.3); the minimum has ∫κ² ≈ 14.08, below
/// libspiro's 15.3 on the same knots.
#[test]
fn six_plain_knots_give_the_minimum() {
    let knots = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.5], [3.0, 1.5], [4.0, 0.0], [5.0, 1.0]];
    let sp = solve_spline(&problem(&knots, false, Model::Tension { sigma: 1.0 }));
    assert_minimum(&sp, 1.0);
    assert!(sp.bending_energy() < 15.3, "{}", sp.bending_energy());
    // No loop: every segment shorter than twice its chord.
    for (c, w) in sp.segments.iter().zip(knots.windows(2)) {
        assert!(c.length() < 2.0 * (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    // Scale-invariant: a minimum, where the earlier solver found none.
    let si = solve_spline(&problem(&knots, false, Model::ScaleInvariant));
    assert_eq!((si.status, si.stable), (Status::Ok, Some(true)), "{}", si.message());
    // σ = B/L there, and its curve is the tension minimum at that σ.
    assert!((si.sigma - si.bending_energy() / si.length()).abs() < 1e-9 * si.sigma);
    assert_minimum(
        &Spline { problem: problem(&knots, false, Model::Tension { sigma: si.sigma }), ..si.clone() },
        si.sigma,
    );
    // Free length: no minimiser; the scale-invariant spline, named.
    let free = solve_spline(&problem(&knots, false, Model::Free));
    assert_eq!(free.status, Status::NoStableMinimizer, "{}", free.message());
    assert_eq!(free.alternative, Some(Model::ScaleInvariant));
    assert!(free.message().contains("scale_invariant spline"), "{}", free.message());
    assert!((free.bending_energy() - si.bending_energy()).abs() < 1e-9 * si.bending_energy());
}

/// Nine knots on a gentle arc with σ = 21.8 and natural ends: a minimum
/// without a loop (the earlier solver returned a saddle whose last segment
/// looped, 2.43 long on a chord of 1.21).
#[test]
fn gentle_arc_with_high_tension_is_a_minimum_without_loops() {
    let knots: Vec<[f64; 2]> = (0..9)
        .map(|i| {
            let t = 0.15 * i as f64;
            [4.0 * t.sin(), 4.0 * (1.0 - t.cos())]
        })
        .collect();
    let sp = solve_spline(&problem(&knots, false, Model::Tension { sigma: 21.8 }));
    assert_minimum(&sp, 21.8);
    for (c, w) in sp.segments.iter().zip(knots.windows(2)) {
        assert!(c.length() < 1.05 * (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]), "{}", c.length());
    }
}

/// Random open knot sets, gentle to zigzag, random spacing and σ: every
/// answer a minimum by the BW check, none a saddle.
#[test]
fn random_open_knots_give_minima() {
    let mut seed = 7u64;
    let mut next = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for case in 0..40 {
        let n = 3 + (next() * 6.0) as usize;
        let zig = next() * 1.5;
        let mut x = 0.0;
        let knots: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                x += 0.4 + 1.6 * next();
                [x, zig * (2.0 * next() - 1.0) + 0.3 * (i as f64).sin()]
            })
            .collect();
        let sigma = 10f64.powf(2.0 * next() - 1.0);
        let sp = solve_spline(&problem(&knots, false, Model::Tension { sigma }));
        assert_ne!(sp.stable, Some(false), "case {case}: a saddle returned");
        assert_minimum(&sp, sigma);
    }
}

mod common;

/// `E(θ)` with every segment the least-energy curve between its two poses
/// without a loop (BW's all-solutions search, at most one period; turning
/// by at most a half-turn and shorter than twice its chord): the energy
/// reduced to the knot angles, each segment globally minimised. (At low
/// tension a curve with a loop or a long excursion can have less energy,
/// about `4π√σ` for a loop: the spline does not seek those, so neither does
/// this check.)
fn least_reduced(knots: &[[f64; 2]], theta: &[f64], sigma: f64) -> f64 {
    knots
        .windows(2)
        .zip(theta.windows(2))
        .map(|(k, t)| {
            let (a, b) = (Pose::new(k[0][0], k[0][1], t[0]), Pose::new(k[1][0], k[1][1], t[1]));
            solve_tension(a, b, sigma, 1).map_or(f64::INFINITY, |r| {
                r.solutions
                    .iter()
                    .filter(|s| {
                        let chord = (b.x - a.x).hypot(b.y - a.y);
                        (s.curve.end().theta - s.curve.start().theta).abs() <= std::f64::consts::PI
                            && s.curve.length() < 2.0 * chord
                    })
                    .map(|s| s.curve.bending_energy() + sigma * s.curve.length())
                    .fold(f64::INFINITY, f64::min)
            })
        })
        .sum()
}

/// Compass search (coordinate steps halved from 0.5 rad to 1e-6, at most
/// `budget` evaluations): a derivative-free local minimiser written here,
/// independent of the spline's Newton and descent.
fn compass(f: &dyn Fn(&[f64]) -> f64, mut x: Vec<f64>, budget: usize) -> (f64, Vec<f64>) {
    let mut fx = f(&x);
    let (mut step, mut used) = (0.5, 1);
    while step > 1e-6 && used < budget {
        let mut moved = false;
        for k in 0..x.len() {
            for sign in [1.0, -1.0] {
                x[k] += sign * step;
                let v = f(&x);
                used += 1;
                if v < fx {
                    fx = v;
                    moved = true;
                    break;
                }
                x[k] -= sign * step;
            }
        }
        if !moved {
            step *= 0.5;
        }
    }
    (fx, x)
}

/// Random open knot sets under tension: the spline's energy is at or below
/// every minimum that an independent search of the reduced energy finds
/// from 8 starts (the chord angles and random turns of them), to 1e-6.
#[test]
fn no_independent_search_finds_a_lower_spline() {
    let mut rng = common::Rng(0x5eed_2024);
    for case in 0..common::size(4, 40) {
        let n = 3 + (rng.next() * 5.0) as usize;
        let zig = rng.next() * 1.5;
        let mut x = 0.0;
        let knots: Vec<[f64; 2]> = (0..n)
            .map(|_| {
                x += 0.4 + 1.6 * rng.next();
                [x, zig * (2.0 * rng.next() - 1.0)]
            })
            .collect();
        let sigma = 10f64.powf(2.0 * rng.next() - 1.0);
        let sp = solve_spline(&problem(&knots, false, Model::Tension { sigma }));
        assert_eq!((sp.status, sp.stable), (Status::Ok, Some(true)), "case {case}: {}", sp.message());
        let chords: Vec<f64> = (0..n)
            .map(|k| {
                let (a, b) = if k + 1 < n { (knots[k], knots[k + 1]) } else { (knots[k - 1], knots[k]) };
                (b[1] - a[1]).atan2(b[0] - a[0])
            })
            .collect();
        let f = |t: &[f64]| least_reduced(&knots, t, sigma);
        let best = (0..8)
            .map(|s| {
                let start: Vec<f64> =
                    chords.iter().map(|c| c + if s == 0 { 0.0 } else { 2.0 * rng.next() - 1.0 }).collect();
                compass(&f, start, 4000)
            })
            .fold((f64::INFINITY, vec![]), |a, b| if b.0 < a.0 { b } else { a });
        let (best, at) = best;
        assert!(
            sp.energy() <= best + 1e-6 * best.max(1.0),
            "case {case}: spline {} above a minimum {best} at {at:?}; knots {knots:?} sigma {sigma}; spline angles {:?}",
            sp.energy(),
            angles(&sp)
        );
    }
}
