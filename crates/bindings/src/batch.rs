//! The two-pose contract over a batch: n problems of one model solved on
//! all cores with the GIL released, flat numpy arrays out (a bad problem
//! is reported in its row and does not stop the batch).

use crate::arrays::shaped;
use crate::errors::{argument_error, count, py_err};
use numpy::PyReadonlyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use truespline_core::Pose;
use truespline_solvers::{Model, Problem, Solved, MAX_PERIODS};

/// `n` values of a batch argument: an (n,) array, or `None` when absent.
fn column(a: Option<PyReadonlyArrayDyn<'_, f64>>, name: &str, n: usize) -> PyResult<Option<Vec<f64>>> {
    let Some(a) = a else { return Ok(None) };
    let v = a.as_array();
    if v.shape() != [n] {
        return Err(argument_error(format!("{name} must have shape ({n},), one per problem; got {:?}", v.shape())));
    }
    Ok(Some(v.iter().copied().collect()))
}

/// Batch solve over ``n`` problems of one model, parallel on all cores with
/// the GIL released. ``starts``, ``ends``: (n, 3) arrays (radians);
/// ``sigma`` (tension) or ``length`` (fixed length): (n,) arrays. Returns
/// flat arrays, one row per solution: ``problem`` (its index), ``sigma,
/// kappa0, dkappa0, length, bending_energy, total_energy, periods,
/// end_error, scale_invariant_energy, inflectional, minimizer``,
/// ``objective``, ``regime`` (lists of str), ``stable`` (1 true, 0 false,
/// −1 undecided or not asked); per problem ``count`` (solutions, −1 on
/// error), ``error`` (message, empty if none), ``status`` (``"error"`` for
/// bad input) and ``message``. A bad problem does not stop the batch.
#[pyfunction]
#[pyo3(signature = (model, starts, ends, sigma = None, length = None, periods = None))]
pub(crate) fn solve_many_raw<'py>(
    py: Python<'py>,
    model: &str,
    starts: PyReadonlyArrayDyn<'py, f64>,
    ends: PyReadonlyArrayDyn<'py, f64>,
    sigma: Option<PyReadonlyArrayDyn<'py, f64>>,
    length: Option<PyReadonlyArrayDyn<'py, f64>>,
    periods: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (sa, ea) = (starts.as_array(), ends.as_array());
    let n = sa.shape().first().copied().unwrap_or(0);
    if sa.shape() != [n, 3] || ea.shape() != [n, 3] {
        return Err(argument_error(format!(
            "starts and ends must both have shape (n, 3); got {:?} and {:?}",
            sa.shape(),
            ea.shape()
        )));
    }
    let (sigma, length) = (column(sigma, "sigma", n)?, column(length, "length", n)?);
    // The model's name and parameters, once for the batch.
    Model::new(model, sigma.as_ref().map(|_| 0.0), length.as_ref().map(|_| 0.0)).map_err(py_err)?;
    let periods = match periods {
        Some(p) => count(p, "periods", 1, MAX_PERIODS.into())? as u32,
        None => 1,
    };
    let at = |a: &numpy::ndarray::ArrayViewD<'_, f64>, i: usize| Pose::new(a[[i, 0]], a[[i, 1]], a[[i, 2]]);
    let rows: Vec<(Pose, Pose, Option<f64>, Option<f64>)> =
        (0..n).map(|i| (at(&sa, i), at(&ea, i), sigma.as_ref().map(|v| v[i]), length.as_ref().map(|v| v[i]))).collect();
    let results: Vec<Result<Solved, String>> = py.allow_threads(|| {
        rows.par_iter()
            .map(|&(a, b, s, l)| {
                let problem = Model::new(model, s, l).and_then(|m| Problem::new(a, b, m, periods));
                problem.and_then(|p| truespline_solvers::solve(&p)).map_err(|e| e.to_string())
            })
            .collect()
    });
    batch_dict(py, &results)
}

/// The flat arrays of [`solve_many_raw`].
fn batch_dict<'py>(py: Python<'py>, results: &[Result<Solved, String>]) -> PyResult<Bound<'py, PyDict>> {
    const COLUMNS: [&str; 9] = [
        "sigma",
        "kappa0",
        "dkappa0",
        "length",
        "bending_energy",
        "total_energy",
        "periods",
        "end_error",
        "scale_invariant_energy",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); COLUMNS.len()];
    let (mut index, mut infl, mut stable, mut minimizer) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut objective, mut regime) = (Vec::new(), Vec::new());
    let (mut counts, mut errors, mut status, mut message) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, r) in results.iter().enumerate() {
        match r {
            Ok(solved) => {
                counts.push(solved.solutions.len() as i64);
                errors.push(String::new());
                status.push(solved.status.name());
                message.push(solved.message());
                for (k, s) in solved.solutions.iter().enumerate() {
                    let c = s.interpolant.curve;
                    index.push(i as i64);
                    infl.push(c.is_inflectional());
                    stable.push(s.stable.map_or(-1i8, i8::from));
                    minimizer.push(solved.minimizer == Some(k));
                    objective.push(s.interpolant.origin.name());
                    regime.push(c.regime().name());
                    let values = [
                        c.sigma(),
                        c.kappa0(),
                        c.dkappa0(),
                        c.length(),
                        c.bending_energy(),
                        c.total_energy(),
                        c.periods(),
                        s.interpolant.end_error,
                        c.length() * c.bending_energy(),
                    ];
                    for (col, v) in cols.iter_mut().zip(values) {
                        col.push(v);
                    }
                }
            }
            Err(e) => {
                counts.push(-1);
                errors.push(e.clone());
                status.push("error");
                message.push(e.clone());
            }
        }
    }
    let out = PyDict::new(py);
    for (name, col) in COLUMNS.iter().zip(cols) {
        let n = col.len();
        out.set_item(*name, shaped(py, col, &[n]))?;
    }
    let rows = index.len();
    out.set_item("problem", shaped(py, index, &[rows]))?;
    out.set_item("inflectional", shaped(py, infl, &[rows]))?;
    out.set_item("stable", shaped(py, stable, &[rows]))?;
    out.set_item("minimizer", shaped(py, minimizer, &[rows]))?;
    out.set_item("objective", objective)?;
    out.set_item("regime", regime)?;
    let problems = counts.len();
    out.set_item("count", shaped(py, counts, &[problems]))?;
    out.set_item("error", errors)?;
    out.set_item("status", status)?;
    out.set_item("message", message)?;
    Ok(out)
}
