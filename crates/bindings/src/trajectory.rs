//! Bruckstein & Netravali's discrete trajectories (sections 3–4): every
//! stationary polygon of one problem, or the fast path over a batch.

use crate::arrays::{points, shaped};
use crate::errors::{argument_error, count, py_err, real, Real};
use numpy::PyReadonlyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use truespline_solvers::{Cost, Trajectory, MAX_LINKS};

/// The cost and link count from their Python form, checked.
fn cost_of(
    links: &Bound<'_, PyAny>,
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
    total_length: Option<Real>,
) -> PyResult<(usize, Cost)> {
    let links = count(links, "links", 2, MAX_LINKS as u64)? as usize;
    Ok((links, Cost::new(cost, weights, barrier, total_length.map(|l| l.0)).map_err(py_err)?))
}

/// One trajectory as a dict: ``psi``, ``points`` ((links + 1, 2), scaled to
/// ΔX = 1), ``lambda``, ``cost``, ``residual``, ``stable``, ``delta_x``; for
/// a total length also ``lambda_x``, ``lambda_y`` (the multipliers of ΔX
/// and ΔY).
fn trajectory_dict<'py>(py: Python<'py>, t: &Trajectory) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("psi", numpy::PyArray1::from_slice(py, &t.psi))?;
    d.set_item("points", points(py, &t.points()))?;
    d.set_item("lambda", t.lambda)?;
    d.set_item("cost", t.cost)?;
    d.set_item("residual", t.residual)?;
    d.set_item("stable", t.stable)?;
    d.set_item("delta_x", t.delta_x)?;
    if let Some([lx, ly]) = t.multipliers {
        d.set_item("lambda_x", lx)?;
        d.set_item("lambda_y", ly)?;
    }
    Ok(d)
}

/// Every stationary discrete trajectory (or, ``fast``, the first minimum
/// Newton reaches): ``(status, message, minimiser index or None,
/// solutions)``, the solutions dicts (see ``trajectory_dict``) sorted by
/// cost. ``cost`` is ``"scale_invariant"``, ``"length"`` or
/// ``"free_length"``; ``weights`` (4.2) or ``barrier = (K, m)`` (4.7) select
/// the variants, ``total_length`` the fixed-length problem of ``"length"``.
#[pyfunction]
#[pyo3(signature = (links, psi0, psi_n, cost = "scale_invariant", weights = None, barrier = None, fast = false, total_length = None))]
pub(crate) fn trajectory_raw<'py>(
    py: Python<'py>,
    links: &Bound<'py, PyAny>,
    psi0: &Bound<'py, PyAny>,
    psi_n: &Bound<'py, PyAny>,
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
    fast: bool,
    total_length: Option<Real>,
) -> PyResult<(&'static str, String, Option<usize>, Vec<Bound<'py, PyDict>>)> {
    let (psi0, psi_n) = (real(psi0, "psi0", "a number (radians)")?, real(psi_n, "psiN", "a number (radians)")?);
    let (links, c) = cost_of(links, cost, weights, barrier, total_length)?;
    let set =
        py.allow_threads(|| truespline_solvers::solve_trajectories(links, psi0, psi_n, &c, fast)).map_err(py_err)?;
    let dicts = set.solutions.iter().map(|t| trajectory_dict(py, t)).collect::<PyResult<_>>()?;
    Ok((set.status.name(), set.message(), set.minimizer, dicts))
}

/// Batch fast path over n problems with the same link count and cost:
/// the first minimum for each ``(psi0[i], psi_n[i])``, parallel on all
/// cores with the GIL released. Returns a dict of arrays: ``psi`` (n,
/// links; NaN rows where none was found), ``lambda``, ``cost``,
/// ``residual``, ``found`` (bool); and ``error`` (one message per problem,
/// empty if none).
#[pyfunction]
#[pyo3(signature = (links, psi0, psi_n, cost = "scale_invariant", weights = None, barrier = None))]
pub(crate) fn trajectory_many_raw<'py>(
    py: Python<'py>,
    links: &Bound<'py, PyAny>,
    psi0: PyReadonlyArrayDyn<'py, f64>,
    psi_n: PyReadonlyArrayDyn<'py, f64>,
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
) -> PyResult<Bound<'py, PyDict>> {
    let (links, c) = cost_of(links, cost, weights, barrier, None)?;
    let (a, z) = (psi0.as_array(), psi_n.as_array());
    if a.ndim() != 1 || a.shape() != z.shape() {
        return Err(argument_error(format!(
            "psi0 and psiN must be 1-d arrays of one length; got shapes {:?} and {:?}",
            a.shape(),
            z.shape()
        )));
    }
    let pairs: Vec<(f64, f64)> = a.iter().zip(z.iter()).map(|(p, q)| (*p, *q)).collect();
    let results: Vec<Result<Option<Trajectory>, String>> = py.allow_threads(|| {
        pairs
            .par_iter()
            .map(|&(p, q)| truespline_solvers::first_minimizer(links, p, q, &c).map_err(|e| e.to_string()))
            .collect()
    });
    let n = pairs.len();
    let mut psi = vec![f64::NAN; n * links];
    let (mut lam, mut cst, mut res) = (vec![f64::NAN; n], vec![f64::NAN; n], vec![f64::NAN; n]);
    let (mut found, mut errors) = (vec![false; n], vec![String::new(); n]);
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(Some(t)) => {
                psi[i * links..(i + 1) * links].copy_from_slice(&t.psi);
                (lam[i], cst[i], res[i], found[i]) = (t.lambda, t.cost, t.residual, true);
            }
            Ok(None) => {}
            Err(e) => errors[i] = e,
        }
    }
    let out = PyDict::new(py);
    out.set_item("psi", shaped(py, psi, &[n, links]))?;
    out.set_item("lambda", shaped(py, lam, &[n]))?;
    out.set_item("cost", shaped(py, cst, &[n]))?;
    out.set_item("residual", shaped(py, res, &[n]))?;
    out.set_item("found", shaped(py, found, &[n]))?;
    out.set_item("error", errors)?;
    Ok(out)
}
