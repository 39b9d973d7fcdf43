//! Horn's free-length problem for any data: every stationary curve of the
//! bending energy `∫κ² ds` with the length free, and whether each is a
//! strict local minimum (Horn 1983; Bruckstein & Netravali eqs. 2.3–2.4).
//!
//! With the length free, the first variation adds the transversality
//! condition that the Hamiltonian vanishes, which is σ = 0 in BW's eq. 3:
//! the stationary curves are the σ = 0 elastica through the data, found by
//! [`solve_tension`] at σ = 0 (its κ_m bound for σ = 0 is Corollary 10's
//! limit, see `bounds`).
//!
//! Stability (a strict local minimum among curves with the same end points
//! and tangents, any length): the second variation has no closed form we
//! can rely on here, so it is read from the discretised problem, Bruckstein
//! & Netravali's `C_D` (3.1–3.2): the polygon of the curve's tangent angles
//! at the link midpoints is polished by KKT Newton to the discrete
//! stationary point next to it, and the lowest eigenvalue of the reduced
//! Hessian there is found by bisection on the inertia of the shifted KKT
//! matrix; two resolutions extrapolate it to the continuum. Its sign is the
//! verdict; near zero (a fold of the solution set, e.g. Horn's symmetric
//! data) the verdict is `None`. Where two inertia counts already show the
//! mode far from zero the extrapolation is skipped. tests/test_free.py checks the verdicts by
//! perturbing the continuous curves directly.

use crate::polygon::{
    least_squares_lambda, link_angles, lowest_reduced_eigenvalue, lowest_reduced_mode, reduced_mode_below, solve_from,
    trajectory_cost, Cost,
};
use crate::stability::{verdict, Instability, StationaryResult};
use crate::tension::solve_tension;
use truespline_core::{Elastica, Error, Pose};

/// Links of the discretisation that decides stability.
pub const STABILITY_LINKS: usize = 200;
/// Largest difference (radians) between the polished discrete angles and the
/// curve's tangent angles at the link midpoints for the polish to count.
pub const SAME_CURVE: f64 = 0.05;

/// Every stationary curve of `∫κ² ds` with free length from `start` to
/// `end` (positions and tangent directions) of at most `periods` periods of
/// κ, each with its stability; see the module doc.
///
/// # Errors
/// As [`solve_tension`] (NaN/inf, coincident points, `periods` outside 1..=64).
pub fn solve_free(start: Pose, end: Pose, periods: u32) -> Result<StationaryResult, Error> {
    let r = solve_tension(start, end, 0.0, periods)?;
    Ok(StationaryResult::classify(r.solutions, |c| free_length_stability(c, STABILITY_LINKS)))
}

/// The lowest eigenvalue of the second variation of `∫κ²` (free length,
/// ends clamped) at `curve`, from the discretised problem on `links` links:
/// the lowest eigenvalue of the reduced Hessian of `C_D` at the polished
/// (or, where Newton does not settle next to the curve, the sampled)
/// polygon, in units of the lowest eigenvalue `2C(π/N)²` of its bending
/// part (C = Σ cos Ψi), so that it has a limit as `links` grows.
pub fn free_length_lowest_mode(curve: &Elastica, links: usize) -> Option<f64> {
    let (at, lam, unit) = discretised(curve, links, true)?;
    Some(lowest_reduced_eigenvalue(&at, lam, &Cost::Length, unit, 1e-4)? / unit)
}

/// The curve's polygon on `links` links (tangent angles relative to the
/// chord at the link midpoints, ends exact), polished to the discrete
/// stationary point next to it when `polish` (and Newton settles within
/// [`SAME_CURVE`]), with its multiplier λ and the mode unit `2C(π/N)²`.
fn discretised(curve: &Elastica, links: usize, polish: bool) -> Option<(Vec<f64>, f64, f64)> {
    let a = curve.start();
    let b = curve.end();
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if !(dx.hypot(dy) > 0.0) || links < 3 {
        return None;
    }
    let phi = dy.atan2(dx);
    let mut psi: Vec<f64> = link_angles(curve, links)?.iter().map(|t| t - phi).collect();
    let (psi0, psi_n) = (a.theta - phi, b.theta - phi);
    let polished = if polish {
        solve_from(psi.clone(), psi0, psi_n, &Cost::Length)
            .filter(|t| !t.psi.iter().zip(&psi).skip(1).take(links - 2).any(|(p, q)| (p - q).abs() > SAME_CURVE))
    } else {
        None
    };
    let (at, lam) = match polished {
        Some(t) => (t.psi, t.lambda),
        None => {
            (psi[0], psi[links - 1]) = (psi0, psi_n);
            let lam = least_squares_lambda(&psi, &Cost::Length);
            (psi, lam)
        }
    };
    let c: f64 = at.iter().map(|p| p.cos()).sum();
    Some((at, lam, 2.0 * c * (std::f64::consts::PI / (links - 1) as f64).powi(2)))
}

/// Angle (radians, the largest turn of the mode) along the null mode at
/// which the cubic term of a fold is measured.
const FOLD_STEP: f64 = 0.02;

/// The odd part of `C_D` along the lowest mode of the discretised second
/// variation at `curve`, relative to `C_D`: `(C(ε) − C(−ε))/(2ε³C)` on the
/// constraint `ΔY = 0` (each point `Ψ + εv` moved back onto it along its
/// normal, `cos Ψi`), `ε` = 0.02 (`FOLD_STEP`), `v` the mode with `max |v_i| = 1`.
/// Where the lowest mode is zero (a degenerate second variation) a non-zero
/// cubic term means the curve is a fold: the energy falls on one side.
pub fn free_length_fold(curve: &Elastica, links: usize) -> Option<f64> {
    let (at, lam, unit) = discretised(curve, links, true)?;
    let mu = lowest_reduced_eigenvalue(&at, lam, &Cost::Length, unit, 1e-6)?;
    let v = lowest_reduced_mode(&at, lam, &Cost::Length, mu, 1e-3 * unit)?;
    let c0 = trajectory_cost(&at, &Cost::Length);
    let along = |e: f64| -> Option<f64> {
        let mut p = at.clone();
        for (pi, vi) in p[1..at.len() - 1].iter_mut().zip(&v) {
            *pi += e * vi;
        }
        // Back onto Σ sin Ψi = 0 along (cos Ψi) at the interior angles.
        let normal: Vec<f64> = at[1..at.len() - 1].iter().map(|a| a.cos()).collect();
        for _ in 0..50 {
            let g: f64 = p.iter().map(|a| a.sin()).sum();
            if g.abs() <= 1e-15 * at.len() as f64 {
                break;
            }
            let dg: f64 = p[1..at.len() - 1].iter().zip(&normal).map(|(a, u)| a.cos() * u).sum();
            let beta = -g / dg;
            for (pi, u) in p[1..at.len() - 1].iter_mut().zip(&normal) {
                *pi += beta * u;
            }
        }
        Some(trajectory_cost(&p, &Cost::Length))
    };
    let e = FOLD_STEP;
    Some((along(e)? - along(-e)?) / (2.0 * e.powi(3) * c0))
}

/// Whether `curve` (a stationary curve of the free-length problem) is a
/// strict local minimum of `∫κ²` under perturbations that keep its end
/// points and end tangents: the sign of the lowest mode
/// ([`free_length_lowest_mode`]) extrapolated to infinitely many links from
/// `links` and `2·links` (Richardson, the discretisation error is O(1/N));
/// Where it is within [`crate::DEGENERATE`] of zero (the second variation
/// is degenerate) the cubic term decides ([`free_length_fold`] at `links`
/// and `2·links`, the same size to 25 % and above 0.1, `FOLD_CUBIC`): a fold,
/// not a minimum; else `None` (undecided), as where it cannot be computed.
/// Also returns the extrapolated mode and why it is not a minimum.
pub fn free_length_stability(curve: &Elastica, links: usize) -> (Option<bool>, f64, Option<Instability>) {
    let base = discretised(curve, links, false);
    let below = |t: f64| {
        let (at, lam, unit) = base.as_ref()?;
        reduced_mode_below(at, *lam, &Cost::Length, t * unit)
    };
    let (stable, mode) = verdict(below, |n| free_length_lowest_mode(curve, n), links);
    match stable {
        Some(true) => (stable, mode, None),
        Some(false) => (stable, mode, Some(Instability::Saddle)),
        None => {
            let cubic = (free_length_fold(curve, links), free_length_fold(curve, 2 * links));
            match cubic {
                (Some(a), Some(b))
                    if a.abs().min(b.abs()) > FOLD_CUBIC && (a.abs() - b.abs()).abs() < 0.25 * b.abs() =>
                {
                    (Some(false), mode, Some(Instability::Fold))
                }
                _ => (None, mode, None),
            }
        }
    }
}

/// A relative cubic coefficient ([`free_length_fold`]) above this decides a
/// degenerate curve as a fold (Horn's symmetric curve: 2.4, 2.2, 2.1 on 200,
/// 400, 800 links; measured, not from a bound).
const FOLD_CUBIC: f64 = 0.1;
