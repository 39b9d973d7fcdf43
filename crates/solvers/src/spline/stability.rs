//! The stability verdict of the module doc: conjugate points of each
//! segment, the inertia of the reduced Hessian, and the criteria on dL/dσ
//! for fixed length and scale-invariant.

use super::layout::{Layout, Side, State};
use super::linear::Inertia;
use super::memo::{SegMemo, STABILITY_EPS};
use super::newton::assemble;
use super::segment::{self, SegLin, Variation};
use crate::model::Model;
use truespline_core::{CurveState, Elastica};

/// A reduced-Hessian pivot or stability criterion within this (relative)
/// of zero is degenerate: the verdict is undecided.
pub(super) const DEGENERATE_PIVOT: f64 = 1e-9;

/// Grid cells per period of κ of the sign test for conjugate points: a
/// pair of conjugate points closer than a cell would be missed.
pub(super) const CONJUGATE_CELLS: usize = 16;

/// At least this many grid cells per segment.
pub(super) const MIN_CONJUGATE_GRID: usize = 4;

/// At most this many grid points per segment.
pub(super) const MAX_CONJUGATE_GRID: usize = 4096;

/// Segment `i`'s conjugate points and its linearisation, from one set of
/// curves: zeros in `(0, L]` of the free-length Jacobi determinant
/// `D(s) = det ∂(x, y, θ)(s)/∂(κ0, κ0', s)` on a grid, by the
/// derivatives of [`Variation`] (the grid's last points give the
/// linearisation), with the grid's margin `min |D̂_j| / max |D̂_j|`,
/// `D̂_j = D(s_j)/(s_j/L)⁴`.
/// `None` where `D(L)` is numerically 0 (a conjugate point at the end:
/// degenerate) or an evaluation fails.
pub(super) fn segment_stability(lay: &Layout, st: &State, i: usize, with_sigma: bool) -> Option<(usize, f64, SegLin)> {
    let (start, target, sigma) = (st.start(lay, i), st.target(lay, i), st.sigma);
    let [k0, dk0, len] = st.u[i];
    let base = Elastica::new(start, sigma, k0, dk0, len).ok()?;
    let n = ((CONJUGATE_CELLS as f64 * base.periods().min(1e6)).ceil() as usize)
        .clamp(MIN_CONJUGATE_GRID, MAX_CONJUGATE_GRID);
    let var = Variation::new(start, sigma, k0, dk0);
    let a = base.sample(n + 1).ok()?;
    let fd: Vec<Vec<CurveState>> = var
        .perturbed()
        .iter()
        .map(|d| Elastica::new(start, sigma, k0 + d[0], dk0 + d[1], len).ok()?.sample(n + 1).ok())
        .collect::<Option<_>>()?;
    let columns = |j: usize| {
        let mut at = [CurveState::default(); 2];
        for (t, f) in at.iter_mut().zip(&fd) {
            *t = f[j];
        }
        var.columns(&a[j], &at[..fd.len()])
    };
    let det = |j: usize| {
        let p = a[j];
        let [col1, col2] = columns(j);
        let col3 = [p.theta.cos(), p.theta.sin(), p.kappa];
        col1[0] * (col2[1] * col3[2] - col2[2] * col3[1]) - col1[1] * (col2[0] * col3[2] - col2[2] * col3[0])
            + col1[2] * (col2[0] * col3[1] - col2[1] * col3[0])
    };
    let d: Vec<f64> = (1..=n).map(det).collect();
    let big = d.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // D(s) = s⁴/12 + O(s⁵) for every curve (from the first terms of x, y,
    // θ in κ0, κ0'), so the margin is taken of D(s_j)/s_j⁴, bounded and
    // smooth: its smallest value relative to its largest.
    let scaled: Vec<f64> = d.iter().enumerate().map(|(j, v)| (v / ((j + 1) as f64 / n as f64).powi(4)).abs()).collect();
    let (top, small) = scaled.iter().fold((0.0f64, f64::INFINITY), |(b, s), v| (b.max(*v), s.min(*v)));
    if !(big > 0.0) || d[n - 1].abs() <= 1e-7 * big {
        return None;
    }
    let count = d.windows(2).filter(|w| (w[0] > 0.0) != (w[1] > 0.0)).count();
    let [d0, d1] = columns(n);
    let ds = if with_sigma { segment::sigma_column(start, sigma, st.u[i], &a[n])? } else { [0.0; 5] };
    let lin = SegLin::from_columns(start, target, st.u[i], &a[n], [d0, d1, ds])?;
    Some((count, small / top, lin))
}

/// The stability verdict of the module doc, at the converged state; each
/// segment's count and linearisation from `memo` where its inputs did not
/// move.
pub(super) fn stability(lay: &Layout, st: &State, model: Model, memo: &mut [SegMemo]) -> Option<bool> {
    let with_sigma = matches!(model, Model::FixedLength { .. } | Model::ScaleInvariant);
    let mut conjugate = 0;
    let mut lins = Vec::with_capacity(lay.segs.len());
    for (i, m) in memo.iter_mut().enumerate() {
        let at = st.inputs(lay, i);
        let (count, lin) = match (m.count_at(&at), m.lin_at(&at, with_sigma, STABILITY_EPS)) {
            (Some(n), Some(l)) => (n, l),
            (Some(n), None) => {
                let end = m.end_at(&at).or_else(|| st.end(lay, i))?;
                let l = SegLin::new(st.start(lay, i), st.target(lay, i), st.sigma, st.u[i], &end, with_sigma)?;
                m.lin = Some((at, with_sigma, l));
                (n, l)
            }
            _ => {
                let (n, margin, l) = segment_stability(lay, st, i, with_sigma)?;
                let shape = [at[4], at[5], at[6], at[7]];
                (m.conjugate, m.lin) = (Some((shape, n, margin)), Some((at, with_sigma, l)));
                (n, l)
            }
        };
        conjugate += count;
        lins.push(lin);
    }
    let sys = assemble(lay, st, &lins, Side::Given);
    let Inertia { negative, degenerate } = sys.symmetric_inertia(DEGENERATE_PIVOT);
    if degenerate {
        return None;
    }
    let index = conjugate + negative;
    let dl_dsigma = || -> Option<f64> {
        let dtheta = sys.solve_sigma_column()?;
        Some(
            lins.iter()
                .enumerate()
                .map(|(i, l)| {
                    let [_, _, a, b] = lay.segs[i];
                    l.len.sig + l.len.s * dtheta[a] + l.len.e * dtheta[b]
                })
                .sum(),
        )
    };
    match model {
        Model::Tension { .. } | Model::Free => Some(index == 0),
        Model::FixedLength { .. } => {
            let d = dl_dsigma()?;
            let len = st.length();
            if d.abs() * st.sigma.abs().max(1.0) < DEGENERATE_PIVOT * len {
                return None;
            }
            Some((index == 0 && d < 0.0) || (index == 1 && d > 0.0))
        }
        Model::ScaleInvariant => {
            if index > 0 {
                return Some(false);
            }
            let len = st.length();
            let crit = 1.0 + 2.0 * st.sigma / len * dl_dsigma()?;
            if crit.abs() < DEGENERATE_PIVOT {
                return None;
            }
            Some(crit > 0.0)
        }
    }
}
