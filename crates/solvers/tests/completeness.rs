//! Completeness of the tension solver against an independent brute force:
//! multi-start Newton shooting on (κ0, κ0', L) with a fixed-step RK4
//! integration of the elastica ODE and its variational equations. On 200
//! random problems (50 in `make test`) (σ from 0 to 100, all end directions, end points all
//! around the start) every shooting solution of length ≤ one period must be
//! among the solver's solutions.

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use truespline_core::{Elastica, Pose};
use truespline_solvers::analysis::{kappa_m_bound, solve_tension_sampled, CELLS};
use truespline_solvers::solve_tension;

mod common;
use common::{shoot, size, solve3, Rng};

/// Newton on F(κ0, κ0', L) = (x − P¹, y − P², θ − θ1 mod 2π) from one
/// start, then again with 16 times the integration steps: near-singular
/// problems let a coarse integration "converge" to points that are not
/// solutions, and the fine pass either moves them onto one or drops them.
fn newton(sigma: f64, p: [f64; 2], theta1: f64, u: [f64; 3], bound: f64) -> Option<[f64; 3]> {
    let u = newton_at(sigma, p, theta1, u, bound, 40.0, 4000, 40)?;
    newton_at(sigma, p, theta1, u, bound, 640.0, 64000, 12)
}

fn newton_at(
    sigma: f64,
    p: [f64; 2],
    theta1: f64,
    mut u: [f64; 3],
    bound: f64,
    per: f64,
    max_steps: usize,
    iters: usize,
) -> Option<[f64; 3]> {
    for _ in 0..iters {
        let omega = u[0].abs() + u[1].abs().sqrt() + sigma.sqrt() + 1.0;
        let steps = ((per * omega * u[2]) as usize).clamp(200, max_steps);
        let (y, j) = shoot(FRAC_PI_2, sigma, u[0], u[1], u[2], steps);
        let dth = y[2] - theta1;
        let f = [y[0] - p[0], y[1] - p[1], dth - TAU * (dth / TAU).round()];
        let norm = f.iter().map(|v| v.abs()).fold(0.0, f64::max);
        if norm < 1e-11 {
            return Some(u);
        }
        let a = [0, 1, 2].map(|i| [j[i][0], j[i][1], j[i][3]]);
        let step = solve3(a, [-f[0], -f[1], -f[2]])?;
        // Damped: limit the step to keep the iteration inside the search box.
        let scale = step.iter().zip([bound, bound * bound, 1.0]).map(|(s, b)| s.abs() / b).fold(0.0, f64::max);
        let damp = if scale > 0.5 { 0.5 / scale } else { 1.0 };
        for k in 0..3 {
            u[k] += damp * step[k];
        }
        if !(u[2] > 0.0) || u[2] > 40.0 || u[0].abs() > 3.0 * bound || !u.iter().all(|v| v.is_finite()) {
            return None;
        }
    }
    None
}

/// One random problem: (σ, P, θ1); every 10th has σ = 0.
fn problem(i: u64) -> (f64, [f64; 2], f64) {
    let mut rng = Rng(0xC0FFEE1234567 ^ (i.wrapping_mul(0x9E3779B97F4A7C15)));
    let sigma = if i % 10 == 0 { 0.0 } else { 100.0 * rng.next() };
    let phi = TAU * rng.next();
    (sigma, [phi.cos(), phi.sin()], TAU * rng.next() - PI)
}

/// Shooting solutions of length ≤ one period that the solver does not list,
/// and the number of shooting solutions checked.
fn check(i: u64) -> (Vec<String>, usize) {
    let (sigma, p, theta1) = problem(i);
    check_problem(sigma, p, theta1, &format!("problem {i}"))
}

fn check_problem(sigma: f64, p: [f64; 2], theta1: f64, label: &str) -> (Vec<String>, usize) {
    let start = Pose::new(0.0, 0.0, FRAC_PI_2);
    let end = Pose::new(p[0], p[1], theta1);
    let res = solve_tension(start, end, sigma, 1).unwrap();
    let bound = kappa_m_bound(sigma).unwrap().kappa_m;
    let dk_max = 0.5 * (bound * bound - sigma).max(1.0);
    let mut shot: Vec<[f64; 3]> = Vec::new();
    for a in 0..7 {
        for b in 0..5 {
            for &l in &[1.2, 2.2, 3.8] {
                let k0 = bound * (a as f64 / 3.0 - 1.0) * 0.9;
                let dk0 = dk_max * (b as f64 / 2.0 - 1.0) * 0.5;
                if let Some(u) = newton(sigma, p, theta1, [k0, dk0, l], bound) {
                    if !shot
                        .iter()
                        .any(|v| (v[0] - u[0]).abs() < 1e-6 * (1.0 + u[0].abs()) && (v[2] - u[2]).abs() < 1e-6 * u[2])
                    {
                        shot.push(u);
                    }
                }
            }
        }
    }
    let (mut missed, mut checked) = (Vec::new(), 0);
    for u in shot {
        let c = Elastica::new(start, sigma, u[0], u[1], u[2]).unwrap();
        let t = c.period();
        if t.is_finite() && u[2] > t * (1.0 + 1e-6) {
            continue; // longer than one period: outside the problem
        }
        checked += 1;
        // Same solution: L and κ0' to 1e-6, κ0 to 1e-3. At a tangential (double)
        // solution the end residual grows only quadratically in κ0 (met in case 3
        // with σ = 0), so shooting to a residual of 1e-11 fixes κ0 to ~1e-4 only,
        // while L and κ0' stay sharp; distinct solutions never share those.
        let hit = res.solutions.iter().any(|s| {
            let c = &s.curve;
            (c.length() - u[2]).abs() < 1e-6 * u[2]
                && (c.dkappa0() - u[1]).abs() < 1e-6 * (1.0 + u[1].abs())
                && (c.kappa0() - u[0]).abs() < 1e-3 * (1.0 + u[0].abs())
        });
        if !hit {
            missed.push(format!(
                "{label}: sigma={sigma}, P={p:?}, theta1={theta1}: shooting found kappa0={}, dkappa0={}, L={} (T={t}); solver has {:?}",
                u[0],
                u[1],
                u[2],
                res.solutions.iter().map(|s| (s.curve.kappa0(), s.curve.length())).collect::<Vec<_>>()
            ));
        }
    }
    (missed, checked)
}

#[test]
fn no_solution_of_at_most_one_period_is_missed() {
    use rayon::prelude::*;
    let n = size(50, 200);
    let results: Vec<(Vec<String>, usize)> = (0..n).into_par_iter().map(check).collect();
    let missed: Vec<&String> = results.iter().flat_map(|r| &r.0).collect();
    let checked: usize = results.iter().map(|r| r.1).sum();
    assert!(
        missed.is_empty(),
        "{} missed:\n{}",
        missed.len(),
        missed.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
    );
    assert!(checked as u64 > n, "shooting found only {checked} solutions of at most one period");
    println!("{checked} shooting solutions on {n} problems, all found by the solver");
}

#[test]
fn degenerate_data_lose_no_solution() {
    use rayon::prelude::*;
    let h = FRAC_PI_2;
    let cases: Vec<(&str, f64, [f64; 2], f64)> = vec![
        ("case 2: end on the start normal", 3.0, [1.0, 0.0], 0.7),
        ("case 2, sigma 0", 0.0, [-1.0, 0.0], -2.0),
        ("case 3: parallel tangents, S", 2.0, [1.0, 0.0], h),
        ("case 3: anti-parallel tangents, U-turn", 5.0, [1.0, 0.0], -h),
        ("case 3, sigma 0", 0.0, [-1.0, 0.0], h),
        ("end on the start tangent line", 4.0, [0.0, 1.0], 0.3),
        ("straight-line data", 10.0, [0.0, 1.0], h),
        ("straight-line data, sigma 0", 0.0, [0.0, 1.0], h),
        ("symmetric data", 8.0, [0.6, 0.8], h + 2.0 * (0.8f64.atan2(0.6) - h)),
        ("large tension", 1e3, [0.3, -0.953939201416945], 1.0),
    ];
    let results: Vec<(Vec<String>, usize)> =
        cases.par_iter().map(|(l, s, p, t)| check_problem(*s, *p, *t, l)).collect();
    let missed: Vec<&String> = results.iter().flat_map(|r| &r.0).collect();
    assert!(missed.is_empty(), "{}", missed.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n"));
    assert!(results.iter().all(|r| r.1 > 0) || results.iter().filter(|r| r.1 > 0).count() >= 8);
}

/// The default sampling density against 8 times as dense a search on the
/// problems `data(i)` (σ, P, θ1) for i in `problems`, with `periods`: the
/// same solutions (κ0, κ0', L to 1e-7), none missed.
fn density_check(problems: std::ops::Range<u64>, data: impl Fn(u64) -> (f64, [f64; 2], f64) + Sync, periods: u32) {
    use rayon::prelude::*;
    let start = Pose::new(0.0, 0.0, FRAC_PI_2);
    let key = |s: &truespline_solvers::Interpolant| [s.curve.kappa0(), s.curve.dkappa0(), s.curve.length()];
    let same = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-7 * (1.0 + x.abs()));
    let diffs: Vec<String> = problems
        .into_par_iter()
        .flat_map_iter(|i| {
            let (sigma, p, theta1) = data(i);
            let end = Pose::new(p[0], p[1], theta1);
            let fast: Vec<[f64; 3]> =
                solve_tension(start, end, sigma, periods).unwrap().solutions.iter().map(key).collect();
            let dense: Vec<[f64; 3]> = solve_tension_sampled(start, end, sigma, periods, 8 * CELLS)
                .unwrap()
                .solutions
                .iter()
                .map(key)
                .collect();
            let missed = dense
                .iter()
                .filter(|d| !fast.iter().any(|f| same(**d, *f)))
                .map(|d| format!("problem {i}: missed {d:?}"))
                .collect::<Vec<_>>();
            let extra = fast
                .iter()
                .filter(|f| !dense.iter().any(|d| same(**f, *d)))
                .map(|f| format!("problem {i}: only in default {f:?}"))
                .collect::<Vec<_>>();
            missed.into_iter().chain(extra)
        })
        .collect();
    assert!(diffs.is_empty(), "{}", diffs.join("\n"));
}

#[test]
fn default_density_finds_what_eight_times_denser_sampling_finds() {
    density_check(1000..3000, problem, 1);
}

/// σ = 0 (Horn's stationary curves), where f has a pole at κ0 = 0: 52 of
/// 15,912 solutions on 20,000 problems were lost before the search cut there.
#[test]
fn default_density_is_enough_at_zero_tension() {
    density_check(5000..7000, |i| (0.0, problem(i).1, problem(i).2), 1);
}

/// Two periods, where a further period's f has small amplitude (the
/// flank case in `solutions_once_lost_are_found` is from such a problem).
#[test]
fn default_density_is_enough_for_two_periods() {
    density_check(8000..9000, problem, 2);
}

/// Case 3 data (end on the start normal, parallel tangents: U-turns and
/// sideways shifts), where a quarter of the solutions were once lost.
#[test]
fn default_density_is_enough_for_case_3() {
    density_check(
        10000..10300,
        |i| {
            let (sigma, p, _) = problem(i);
            (sigma, [p[0].signum() * (0.2 + p[0].abs()), 0.0], FRAC_PI_2.copysign(p[1]))
        },
        1,
    );
}

/// Solutions the default search once lost and 8 times denser sampling
/// found (on 20,000 random problems each), checked to be solutions by RK4
/// integration of the ODE, independently of the closed form:
/// - two 0.06 apart in κ0 at σd² = 0.24, about 21 chords long, in a dip of
///   the second objective much narrower than the middle cells of its
///   interval [−10.5, 10.5] (found since the special values (45) split
///   every subinterval);
/// - two at σ = 0 on the flanks of the pole of f at κ0 = 0, between it and
///   the nearest coarse sample (found since σ = 0 cuts at κ0 = 0; 52 of
///   15,912 σ = 0 solutions were lost);
/// - two in the second period (σd² = 15.5), in a dip of f of depth 0.002
///   inside a wide cell beside narrow ones, taken for the flank of the next
///   zero because its step in f was like theirs (the flank rule now
///   compares slopes);
/// - two in case 3 (a U-turn, end on the start normal, σd² = 48.9) at
///   the edge of where f exists, next to a borderline crossing of the
///   κ0'-family: 2,132 of 17,550 case-3 solutions on 4,000 problems were
///   lost before the search cut at those crossings and refined cells with
///   one end undefined;
/// - one in case 3 (a sideways shift, σd² = 16.6) 0.36 from κ0' = 0, where
///   f vanishes without a solution (Theorem 8's exception): a sample there
///   at f = 2e-16 made the cell look bracketed, and Brent's method stopped
///   on that sample (an end at the rounding level now brackets nothing).
#[test]
fn solutions_once_lost_are_found() {
    let cases: [(u32, [f64; 7], &[[f64; 3]]); 5] = [
        (
            1,
            [
                0.0,
                0.0,
                0.060093772998975135,
                -0.6061909995268033,
                0.3033990573616796,
                5.8111269336725355,
                0.5307068355518085,
            ],
            &[
                [0.7903476048978119, -0.3950075116531223, 14.257270005715176],
                [0.8832650426158064, -0.3768206492704329, 14.33190816841532],
            ],
        ),
        (
            1,
            [0.0, 0.0, 1.0064930163305936, -0.6578402639429584, 0.5362494794151242, 3.8196873451700686, 0.0],
            &[
                [1.2263872862091119, 3.6396977514663793, 1.333056904186673],
                [-1.12930977274525, 4.24319959228753, 2.343103975694793],
            ],
        ),
        (
            1,
            [
                0.0,
                0.0,
                std::f64::consts::FRAC_PI_2,
                2.126655686544357,
                0.0,
                -std::f64::consts::FRAC_PI_2,
                10.807034785953928,
            ],
            &[
                [2.2095722065968038, 4.579351156008677, 3.8572215728847383],
                [-4.090459660691301, 4.579351156008675, 3.85722157288474],
            ],
        ),
        (
            1,
            [
                0.0,
                0.0,
                std::f64::consts::FRAC_PI_2,
                0.5771985686151837,
                0.0,
                std::f64::consts::FRAC_PI_2,
                49.87666810808027,
            ],
            &[[-11.331585433096045, -1.0735761627112093, 0.7384158251340186]],
        ),
        (
            2,
            [
                0.0,
                0.0,
                5.770244888152053,
                0.8267685890265719,
                1.7875368450275166,
                5.544587128144186,
                3.9989741504047216,
            ],
            &[
                [3.061143313565931, 3.535655258750375, 6.6384176730840885],
                [2.988111316613502, 4.701193805812962, 6.058302785538398],
            ],
        ),
    ];
    for (periods, q, known) in cases {
        let (start, end, sigma) = (Pose::new(q[0], q[1], q[2]), Pose::new(q[3], q[4], q[5]), q[6]);
        let res = solve_tension(start, end, sigma, periods).unwrap();
        for &k in known {
            let (y, _) = shoot(start.theta, sigma, k[0], k[1], k[2], 100_000);
            let dth = y[2] - end.theta;
            // RK4 with h ≤ 1.5e-4 on curvature below 5: error far below 1e-9.
            assert!(
                (y[0] - end.x).abs() < 1e-9
                    && (y[1] - end.y).abs() < 1e-9
                    && (dth - TAU * (dth / TAU).round()).abs() < 1e-9,
                "{y:?}"
            );
            let found = res.solutions.iter().any(|s| {
                let c = &s.curve;
                [c.kappa0(), c.dkappa0(), c.length()].iter().zip(k).all(|(x, y)| (x - y).abs() < 1e-7 * (1.0 + y.abs()))
            });
            assert!(found, "{k:?} not among {:?}", res.solutions.iter().map(|s| s.curve.kappa0()).collect::<Vec<_>>());
        }
    }
}
