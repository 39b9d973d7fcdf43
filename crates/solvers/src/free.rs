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

use crate::discrete::{
    least_squares_lambda, link_angles, lowest_reduced_eigenvalue, reduced_mode_below, solve_from, Cost,
};
use crate::interpolant::Interpolant;
use crate::stability::verdict;
use crate::tension::solve_tension;
use truespline_core::{Elastica, Error, Pose};

/// Links of the discretisation that decides stability.
pub const STABILITY_LINKS: usize = 200;
/// Largest difference (radians) between the polished discrete angles and the
/// curve's tangent angles at the link midpoints for the polish to count.
pub const SAME_CURVE: f64 = 0.05;

/// One stationary curve of a variational problem with a stability verdict
/// (free length here, fixed length in [`crate::solve_length`]).
#[derive(Debug, Clone, Copy)]
pub struct StationaryCurve {
    /// The elastica and how it was found.
    pub solution: Interpolant,
    /// Strict local minimum under admissible perturbations (`None`: undecided).
    pub stable: Option<bool>,
    /// The extrapolated lowest mode of the second variation (scaled; see
    /// [`free_length_lowest_mode`]): positive for a minimum; NaN where a
    /// quick verdict (a mode beyond ±0.5) made it unnecessary.
    pub lowest_mode: f64,
}

/// All stationary curves, sorted by bending energy, and the minimiser: the
/// stable one of least energy (`None` where no curve is stable: then the
/// energy has no minimiser near these curves).
#[derive(Debug, Clone)]
pub struct StationaryResult {
    /// Stationary curves, sorted by ∫κ².
    pub solutions: Vec<StationaryCurve>,
    /// Index of the minimiser in `solutions`.
    pub minimizer: Option<usize>,
}

impl StationaryResult {
    /// Each curve with its verdict from `stability`, and the minimiser.
    pub(crate) fn classify(found: Vec<Interpolant>, stability: impl Fn(&Elastica) -> (Option<bool>, f64)) -> Self {
        let solutions: Vec<StationaryCurve> = found
            .into_iter()
            .map(|s| {
                let (stable, lowest_mode) = stability(&s.curve);
                StationaryCurve { solution: s, stable, lowest_mode }
            })
            .collect();
        let minimizer = solutions.iter().position(|s| s.stable == Some(true));
        StationaryResult { solutions, minimizer }
    }
}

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

/// Whether `curve` (a stationary curve of the free-length problem) is a
/// strict local minimum of `∫κ²` under perturbations that keep its end
/// points and end tangents: the sign of the lowest mode
/// ([`free_length_lowest_mode`]) extrapolated to infinitely many links from
/// `links` and `2·links` (Richardson, the discretisation error is O(1/N));
/// `None` where it is within [`crate::DEGENERATE`] of zero (the second variation
/// is degenerate: the test is undecided) or cannot be computed. Also
/// returns the extrapolated mode.
pub fn free_length_stability(curve: &Elastica, links: usize) -> (Option<bool>, f64) {
    let base = discretised(curve, links, false);
    let below = |t: f64| {
        let (at, lam, unit) = base.as_ref()?;
        reduced_mode_below(at, *lam, &Cost::Length, t * unit)
    };
    verdict(below, |n| free_length_lowest_mode(curve, n), links)
}
