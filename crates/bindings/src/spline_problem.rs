//! The spline problem from Python arguments (`spline_raw`) and from a
//! pickled state (`_spline_from_state`).

use crate::curve::{new_spline, FitReport, PySpline};
use crate::errors::{argument_error, count, py_err, real};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::sync::Arc;
use truespline_core::{Elastica, Error, Pose};
use truespline_fit::PieceError;
use truespline_solvers::{solve_spline, Model, Spline, SplineProblem, Status, MAX_KNOTS};

/// `obj` as an (n, 2) float array.
pub(crate) fn knot_array(obj: &Bound<'_, PyAny>) -> PyResult<Vec<[f64; 2]>> {
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj, "float64")).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err("points must be an (n, 2) array of numbers (x, y per knot)")
    })?;
    let arr: PyReadonlyArrayDyn<f64> = arr.extract()?;
    let shape = arr.shape().to_vec();
    if shape.len() != 2 || shape[1] != 2 {
        return Err(argument_error(format!("points must have shape (n, 2), got shape {shape:?}")));
    }
    Ok(arr
        .as_array()
        .as_slice()
        .map_or_else(|| arr.as_array().iter().copied().collect::<Vec<f64>>(), |s| s.to_vec())
        .chunks(2)
        .map(|c| [c[0], c[1]])
        .collect())
}

/// Given tangents: NaN is free (`None`); any other value is kept for the
/// core to check.
fn tangent_array(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<Option<f64>>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else { return Ok(Vec::new()) };
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj, "float64")).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err("tangents must be an array of angles in radians (NaN where free)")
    })?;
    let arr: PyReadonlyArrayDyn<f64> = arr.extract()?;
    if arr.shape().len() != 1 {
        return Err(argument_error(format!("tangents must be one-dimensional, got shape {:?}", arr.shape())));
    }
    Ok(arr.as_array().iter().map(|t| (!t.is_nan()).then_some(*t)).collect())
}

fn corner_list(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<usize>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else { return Ok(Vec::new()) };
    obj.try_iter()
        .map_err(|_| pyo3::exceptions::PyTypeError::new_err("corners must be a sequence of knot indices"))?
        .map(|i| Ok(count(&i?, "corner", 0, MAX_KNOTS as u64)? as usize))
        .collect()
}

/// The spline's energy by name, with its σ (tension: `SPLINE_SIGMA` where
/// not given) or total length.
pub(crate) fn model(
    energy: &str,
    sigma: Option<&Bound<'_, PyAny>>,
    total_length: Option<&Bound<'_, PyAny>>,
) -> PyResult<Model> {
    let sigma = sigma.filter(|v| !v.is_none()).map(|v| real(v, "sigma", "a number >= 0")).transpose()?;
    let length = total_length
        .filter(|v| !v.is_none())
        .map(|v| real(v, "total_length", "a number above the polygon's length"))
        .transpose()?;
    let sigma = if energy == Model::TENSION { sigma.or(Some(truespline_solvers::SPLINE_SIGMA)) } else { sigma };
    Model::new(energy, sigma, length).map_err(py_err)
}

fn problem(
    points: &Bound<'_, PyAny>,
    closed: bool,
    tangents: Option<&Bound<'_, PyAny>>,
    corners: Option<&Bound<'_, PyAny>>,
    energy: &str,
    sigma: Option<&Bound<'_, PyAny>>,
    total_length: Option<&Bound<'_, PyAny>>,
) -> PyResult<SplineProblem> {
    let model = model(energy, sigma, total_length)?;
    SplineProblem::new(knot_array(points)?, closed, tangent_array(tangents)?, &corner_list(corners)?, model)
        .map_err(py_err)
}

/// The spline through ``points`` (``truespline.spline`` spells the defaults).
#[pyfunction]
#[pyo3(signature = (points, closed, tangents, corners, energy, sigma, total_length))]
pub(crate) fn spline_raw(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    closed: bool,
    tangents: Option<&Bound<'_, PyAny>>,
    corners: Option<&Bound<'_, PyAny>>,
    energy: &str,
    sigma: Option<&Bound<'_, PyAny>>,
    total_length: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PySpline>> {
    let p = problem(points, closed, tangents, corners, energy, sigma, total_length)?;
    new_spline(py, py.allow_threads(|| solve_spline(&p)), None)
}

/// The arguments of [`spline_raw`] after `py`, as pickled.
type ProblemArgs<'py> = (
    Bound<'py, PyAny>,
    bool,
    Option<Bound<'py, PyAny>>,
    Option<Bound<'py, PyAny>>,
    String,
    Option<Bound<'py, PyAny>>,
    Option<Bound<'py, PyAny>>,
);

/// A spline from its pickled state: the problem, each segment as
/// `(x0, y0, theta0, kappa0, dkappa0, length)`, σ, the verdict, status,
/// iterations, residual, whether it switched minimum and the alternative
/// model it holds.
#[pyfunction]
#[pyo3(name = "_spline_from_state", signature = (args, segments, sigma, stable, status, iterations, residual, switched = false, alternative = None, fit = None, budget_spent = false))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn spline_from_state(
    py: Python<'_>,
    args: ProblemArgs<'_>,
    segments: Vec<[f64; 6]>,
    sigma: f64,
    stable: Option<bool>,
    status: &str,
    iterations: usize,
    residual: f64,
    switched: bool,
    alternative: Option<&str>,
    fit: Option<(f64, Vec<(f64, f64, f64)>, usize, usize)>,
    budget_spent: bool,
) -> PyResult<Py<PySpline>> {
    let (points, closed, tangents, corners, energy, sigma_given, total_length) = args;
    let problem = problem(
        &points,
        closed,
        tangents.as_ref(),
        corners.as_ref(),
        &energy,
        sigma_given.as_ref(),
        total_length.as_ref(),
    )?;
    let segments = segments
        .iter()
        .map(|s| Elastica::new_checked(Pose::new(s[0], s[1], s[2]), sigma, s[3], s[4], s[5]))
        .collect::<Result<Vec<_>, Error>>()
        .map_err(py_err)?;
    let status = Status::from_name(status).ok_or_else(|| argument_error(format!("unknown status {status:?}")))?;
    let alternative = match alternative {
        None => None,
        Some("scale_invariant") => Some(Model::ScaleInvariant),
        Some(other) => return Err(argument_error(format!("unknown alternative model {other:?}"))),
    };
    let sp = Spline {
        problem,
        segments,
        sigma,
        stable,
        status,
        iterations,
        residual,
        switched,
        alternative,
        budget_spent,
        warm: Default::default(),
        index: Default::default(),
    };
    let fit = fit.map(|(error, pieces, source_pieces, solves)| {
        let pieces = pieces.into_iter().map(|(d, x, y)| PieceError { distance: d, point: [x, y] }).collect();
        Arc::new(FitReport { error, pieces, source_pieces, solves })
    });
    new_spline(py, sp, fit)
}
