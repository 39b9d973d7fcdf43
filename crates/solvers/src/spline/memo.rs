//! A memo of each segment's closed-form evaluations, keyed by the
//! segment's inputs (start angle, target, `κ0, κ0', L`, σ): Newton
//! re-evaluates only segments whose inputs moved, so a warm solve after
//! one knot moved costs what the change reaches (the correction decays
//! geometrically away from the knot), not the whole spline.

use super::segment::{rotated, Columns, SegLin};
use truespline_core::CurveState;

/// What a segment's end state and linearisation depend on.
pub(super) type Inputs = [f64; 8];

/// Inputs within this (relative) of the memo's are the same for Newton:
/// the end moves by about this much, far below the 1e-12 tolerance.
pub(super) const EVAL_EPS: f64 = 1e-14;
/// Inputs within this of the memo's reuse the linearisation in the
/// stability verdict (the signs of pivots do not move under such changes
/// away from degeneracy, [`DEGENERATE_PIVOT`](super::stability::DEGENERATE_PIVOT)).
pub(super) const STABILITY_EPS: f64 = 1e-12;
/// The conjugate-point count depends on the shape `(κ0, κ0', L, σ)` only
/// (the Jacobi determinant is invariant under rigid motions) and is reused
/// while the shape moved less than this fraction of the grid's margin (the
/// smallest `|D(s_j)|/s_j⁴` relative to the largest, see
/// [`segment_stability`](super::stability::segment_stability)): each grid
/// value moves by the change times its sensitivity, of order 1 relative in
/// the unit-mean-chord frame, so no sign on the grid changes.
pub(super) const COUNT_REUSE: f64 = 1e-3;

/// Whether `a` and `b` agree to `eps` relative.
pub(super) fn same(a: &[f64], b: &[f64], eps: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= eps * (1.0 + x.abs().max(y.abs())))
}

/// Newton reuses a segment's derivative columns while its shape `(κ0, κ0',
/// L, σ)` moved less than this (relative): the step is then exact to this
/// fraction of itself, so the convergence stays far faster than the
/// 1e-12 tolerance needs (each step multiplies the error by ~1e-6).
pub(super) const COLUMNS_REUSE: f64 = 1e-6;

/// One segment's memo.
#[derive(Debug, Clone, Default)]
pub(super) struct SegMemo {
    /// End state at these inputs.
    pub end: Option<(Inputs, CurveState)>,
    /// Linearisation at these inputs, with σ's column when the flag is set.
    pub lin: Option<(Inputs, bool, SegLin)>,
    /// Derivative columns at this shape, in the segment's start frame
    /// ([`rotated`] by −θ0), with σ's column when the flag is set.
    pub columns: Option<([f64; 4], bool, Columns)>,
    /// Conjugate points at this shape `(κ0, κ0', L, σ)`, and the grid's margin.
    pub conjugate: Option<([f64; 4], usize, f64)>,
}

impl SegMemo {
    /// The memoised end at `at`, if any.
    pub fn end_at(&self, at: &Inputs) -> Option<CurveState> {
        self.end.as_ref().filter(|(k, _)| same(k, at, EVAL_EPS)).map(|(_, e)| *e)
    }
    /// The memoised columns for the shape of `at` within [`COLUMNS_REUSE`],
    /// rotated to its start angle, with σ's column if `sigma`.
    pub fn columns_at(&self, at: &Inputs, sigma: bool) -> Option<Columns> {
        self.columns
            .as_ref()
            .filter(|(k, s, _)| (*s || !sigma) && same(k, &at[4..], COLUMNS_REUSE))
            .map(|(_, _, c)| rotated(c, at[0]))
    }
    /// Memoise `cols`, the columns at `at` in the caller's frame.
    pub fn keep_columns(&mut self, at: &Inputs, sigma: bool, cols: &Columns) {
        self.columns = Some(([at[4], at[5], at[6], at[7]], sigma, rotated(cols, -at[0])));
    }
    /// The memoised conjugate-point count at the shape of `at`, if it
    /// moved less than [`COUNT_REUSE`] of the margin.
    pub fn count_at(&self, at: &Inputs) -> Option<usize> {
        self.conjugate
            .filter(|(k, _, margin)| same(k, &at[4..], (COUNT_REUSE * margin).max(STABILITY_EPS)))
            .map(|(_, n, _)| n)
    }
    /// The memoised linearisation at `at` (within `eps`), with σ's column if `sigma`.
    pub fn lin_at(&self, at: &Inputs, sigma: bool, eps: f64) -> Option<SegLin> {
        self.lin.as_ref().filter(|(k, s, _)| (*s || !sigma) && same(k, at, eps)).map(|(_, _, l)| *l)
    }
}
