//! Fitting in Python: `fit_raw` takes a track (points, or cubic Béziers)
//! and returns the fitted `Spline` carrying its report.

use crate::curve::{new_spline, FitReport, PySpline};
use crate::errors::{argument_error, py_err, Real};
use crate::spline_problem::{knot_array, model};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use std::sync::Arc;
use truespline_fit::{fit, Continuity, Cubic, FitOptions, Track};

/// `obj` as an (m, 4, 2) array of cubic control points.
fn cubic_array(obj: &Bound<'_, PyAny>) -> PyResult<Vec<Cubic>> {
    let np = obj.py().import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj, "float64"))
        .map_err(|_| pyo3::exceptions::PyTypeError::new_err("cubics must be an (m, 4, 2) array of control points"))?;
    let arr: PyReadonlyArrayDyn<f64> = arr.extract()?;
    let shape = arr.shape().to_vec();
    if shape.len() != 3 || shape[1] != 4 || shape[2] != 2 || shape[0] == 0 {
        return Err(argument_error(format!("cubics must have shape (m, 4, 2) with m >= 1, got shape {shape:?}")));
    }
    let v: Vec<f64> = arr.as_array().iter().copied().collect();
    Ok(v.chunks(8).map(|c| [[c[0], c[1]], [c[2], c[3]], [c[4], c[5]], [c[6], c[7]]]).collect())
}

/// The fewest-knots spline within ``tol`` of ``points`` (an (n, 2) trace)
/// or ``cubics`` (an (m, 4, 2) chain): ``truespline.fit`` spells the rest.
#[pyfunction]
#[pyo3(signature = (points, cubics, tol, closed, corner_angle, continuity, energy, sigma))]
pub(crate) fn fit_raw(
    py: Python<'_>,
    points: Option<&Bound<'_, PyAny>>,
    cubics: Option<&Bound<'_, PyAny>>,
    tol: Real,
    closed: Option<bool>,
    corner_angle: Option<Real>,
    continuity: &str,
    energy: &str,
    sigma: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PySpline>> {
    let continuity = match continuity {
        "G2" => Continuity::G2,
        "G1" => Continuity::G1,
        other => return Err(argument_error(format!("continuity must be \"G2\" or \"G1\", got {other:?}"))),
    };
    let model = model(energy, sigma, None)?;
    let corner = corner_angle.map(|a| a.0);
    if corner.is_some_and(|a| !(0.0..std::f64::consts::PI).contains(&a)) {
        return Err(crate::errors::out_of_range(format!(
            "corner_angle = {} is out of range: expected 0 <= corner_angle < 180 degrees",
            corner.unwrap_or(0.0).to_degrees()
        )));
    }
    let track = match (points, cubics) {
        (Some(p), None) => {
            let pts = knot_array(p)?;
            py.allow_threads(|| Track::from_points(&pts, closed, corner, tol.0))
        }
        (None, Some(c)) => {
            let cs = cubic_array(c)?;
            py.allow_threads(|| Track::from_cubics(&cs, closed, corner, tol.0))
        }
        _ => return Err(argument_error("give points or cubics, one of them".into())),
    }
    .map_err(py_err)?;
    let opts = FitOptions { tol: tol.0, continuity, model };
    let f = py.allow_threads(|| fit(&track, opts)).map_err(py_err)?;
    let report = FitReport { error: f.error, pieces: f.pieces, source_pieces: track.source_pieces, solves: f.solves };
    new_spline(py, f.spline, Some(Arc::new(report)))
}
