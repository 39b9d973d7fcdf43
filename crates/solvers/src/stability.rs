//! The stability verdict shared by the free- and fixed-length solvers: the
//! sign of the lowest mode of the discretised second variation, decided by
//! two inertia counts where it is clearly away from zero, else extrapolated
//! to the continuum from two resolutions (Richardson; the discretisation
//! error is O(1/N)).

use crate::interpolant::Interpolant;
use truespline_core::Elastica;

/// An extrapolated lowest mode within this of zero counts as degenerate.
/// Stable curves away from a fold have modes of order 1 (2.8 and 3.9 in the
/// tests' examples); at Horn's symmetric data, a fold where a stable and an
/// unstable branch meet, the mode is 0 (measured: 1.3e-1, 6.5e-2, 3.2e-2,
/// 1.6e-2, 8.1e-3 on 100 … 1600 links).
pub const DEGENERATE: f64 = 1e-2;

/// Quick verdicts: a mode this far from zero (in mode units) at the base
/// resolution, unpolished, decides without extrapolation (the
/// discretisation moves it by about 0.07 at 200 links at Horn's fold, the
/// worst case seen).
const CLEAR_MODE: f64 = 0.5;

/// Why a stationary curve is not a local minimum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Instability {
    /// The second variation has a negative mode: a saddle.
    Saddle,
    /// The second variation is degenerate (its lowest mode is zero) and the
    /// energy changes at third order along the null mode, so it falls on
    /// one side: a fold, where a stable and an unstable branch meet.
    Fold,
}

impl Instability {
    /// Its API name: `"saddle"` or `"fold"`.
    pub fn name(self) -> &'static str {
        match self {
            Instability::Saddle => "saddle",
            Instability::Fold => "fold",
        }
    }
}

/// `(stable, mode)`: `Some(true)` for a strict local minimum, `Some(false)`
/// for a saddle, `None` where the extrapolated mode `μ = 2m(2N) − m(N)` is
/// within [`DEGENERATE`] of zero or cannot be computed.
///
/// `mode_below(t)` says whether the lowest mode at `links` links lies below
/// `t` mode units (an inertia count; `None` where the discretisation is
/// unavailable); `lowest_mode(n)` is the lowest mode at `n` links in mode
/// units. `mode` is NaN where the quick test decided.
pub(crate) fn verdict(
    mode_below: impl Fn(f64) -> Option<bool>,
    lowest_mode: impl Fn(usize) -> Option<f64>,
    links: usize,
) -> (Option<bool>, f64) {
    if mode_below(CLEAR_MODE) == Some(false) {
        return (Some(true), f64::NAN);
    }
    if mode_below(-CLEAR_MODE) == Some(true) {
        return (Some(false), f64::NAN);
    }
    let (Some(m1), Some(m2)) = (lowest_mode(links), lowest_mode(2 * links)) else {
        return (None, f64::NAN);
    };
    let mu = 2.0 * m2 - m1;
    ((mu.abs() > DEGENERATE).then_some(mu > 0.0), mu)
}

/// One stationary curve of a variational problem with a stability verdict
/// (free length in [`crate::solve_free`], fixed length in [`crate::solve_length`]).
#[derive(Debug, Clone, Copy)]
pub struct StationaryCurve {
    /// The elastica and how it was found.
    pub solution: Interpolant,
    /// Strict local minimum under admissible perturbations (`None`: undecided).
    pub stable: Option<bool>,
    /// Why it is not a minimum (`None` where it is one or undecided).
    pub instability: Option<Instability>,
    /// The extrapolated lowest mode of the second variation (scaled; see
    /// [`crate::analysis::free_length_lowest_mode`]): positive for a minimum; NaN where a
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
    pub(crate) fn classify(
        found: Vec<Interpolant>,
        stability: impl Fn(&Elastica) -> (Option<bool>, f64, Option<Instability>),
    ) -> Self {
        let solutions: Vec<StationaryCurve> = found
            .into_iter()
            .map(|s| {
                let (stable, lowest_mode, instability) = stability(&s.curve);
                StationaryCurve { solution: s, stable, instability, lowest_mode }
            })
            .collect();
        let minimizer = solutions.iter().position(|s| s.stable == Some(true));
        StationaryResult { solutions, minimizer }
    }
}
