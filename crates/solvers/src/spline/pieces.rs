//! A spline with corners, under an energy that is a sum over its pieces
//! (tension with σ given, free length): the open splines between
//! consecutive corners share nothing (each end at a corner is natural, κ =
//! 0, and no multiplier couples them), so each is solved on its own, in
//! parallel, and the segments are joined. The scale-invariant energy `L·B`
//! and a fixed total length couple every piece and are solved whole; so is
//! a free-length spline with a piece that has no minimum (its answer is the
//! whole spline's scale-invariant alternative).
//!
//! Solved whole, one hard piece held the global Newton and the descents of
//! every other piece back: 10,000 random-walk knots with 100 corners took
//! 30 s (400 iterations); apart, each piece converges in its own few.

use super::{solve_spline, Spline, SplineProblem};
use crate::model::{Model, Status};
use rayon::prelude::*;

/// The pieces between corners, each with the index of its first knot
/// (segment `first + j` of the whole is segment `j` of the piece, mod n);
/// `None` where the energy couples the pieces or there is no corner.
fn pieces(p: &SplineProblem) -> Option<Vec<(usize, SplineProblem)>> {
    if !matches!(p.model, Model::Tension { .. } | Model::Free) {
        return None;
    }
    let n = p.knots.len();
    let corners: Vec<usize> = (0..n).filter(|&k| p.corners[k]).collect();
    let first = *corners.first()?;
    // Piece ends: open, from knot 0 through each corner to the last knot;
    // closed, from corner to corner around the loop (one corner: all of it).
    let ends: Vec<(usize, usize)> = if p.closed {
        (0..corners.len()).map(|i| (corners[i], corners.get(i + 1).copied().unwrap_or(first + n))).collect()
    } else {
        std::iter::once(0).chain(corners.iter().copied()).zip(corners.iter().copied().chain([n - 1])).collect()
    };
    ends.into_iter()
        .map(|(a, b)| {
            let idx = (a..=b).map(|k| k % n);
            let knots = idx.clone().map(|k| p.knots[k]).collect();
            let tangents = idx.map(|k| p.tangents[k]).collect();
            SplineProblem::new(knots, false, tangents, &[], p.model).ok().map(|q| (a, q))
        })
        .collect()
}

/// The spline of `p` solved piece by piece (see the module text), or
/// `None` where it must be solved whole (including where a piece was not
/// found: the whole search has other starts).
pub(super) fn solve_by_pieces(p: &SplineProblem) -> Option<Spline> {
    let parts = pieces(p)?;
    let solved: Vec<(usize, Spline)> = parts.into_par_iter().map(|(a, q)| (a, solve_spline(&q))).collect();
    // A piece not found is tried again whole (the coupled search has other
    // starts); so is a free-length piece without a minimum.
    let fails = |s: &Spline| s.status == Status::NoSolution || (p.model == Model::Free && s.status != Status::Ok);
    if solved.iter().any(|(_, s)| fails(s)) {
        return None;
    }
    let n = p.knots.len();
    let mut placed = vec![None; if p.closed { n } else { n - 1 }];
    for (a, s) in &solved {
        for (j, seg) in s.segments.iter().enumerate() {
            placed[(a + j) % n] = Some(*seg);
        }
    }
    let segments = placed.into_iter().collect::<Option<Vec<_>>>()?;
    let stable = if solved.iter().all(|(_, s)| s.stable == Some(true)) {
        Some(true)
    } else if solved.iter().any(|(_, s)| s.stable == Some(false)) {
        Some(false)
    } else {
        None
    };
    let status = if solved.iter().any(|(_, s)| s.status == Status::NoStableMinimizer) {
        Status::NoStableMinimizer
    } else {
        Status::Ok
    };
    Some(Spline {
        problem: p.clone(),
        sigma: solved[0].1.sigma,
        segments,
        stable,
        status,
        iterations: solved.iter().map(|(_, s)| s.iterations).sum(),
        residual: solved.iter().map(|(_, s)| s.residual).fold(0.0, f64::max),
        switched: false,
        alternative: None,
        budget_spent: solved.iter().any(|(_, s)| s.budget_spent),
        warm: Default::default(),
        index: Default::default(),
    })
}
