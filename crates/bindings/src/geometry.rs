//! Geometry queries in Python: nearest points, distances, intersections,
//! combs and offsets of any `ArcLengthCurve`, converted to Python values
//! (the `Curve` methods call these).

use crate::arrays::{shaped, PARALLEL_MIN};
use crate::errors::{argument_error, py_err};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use truespline_core::{ArcLengthCurve, Error};
use truespline_geometry::{nearest, CurvatureBounds};

/// Default tolerance of a nearest-point query, relative to the size of
/// the problem (the curve's length and the point's distance from the origin).
pub(crate) const NEAREST_TOL: f64 = 1e-12;
/// Default tolerance of intersections, relative to the curves' length.
pub(crate) const MEET_TOL: f64 = 1e-10;
/// Default distance within which `s_at_point` takes a point as on the
/// curve, relative to its length.
pub(crate) const ON_CURVE_TOL: f64 = 1e-9;
/// Default number of teeth of a curvature comb.
pub(crate) const COMB_SAMPLES: usize = 200;

/// The default tolerance of a query: [`NEAREST_TOL`] of the size of the problem.
fn tolerance<C: ArcLengthCurve>(curve: &C, p: [f64; 2], tol: Option<f64>) -> f64 {
    tol.unwrap_or_else(|| NEAREST_TOL * curve.length().max(p[0].hypot(p[1])).max(1.0))
}

/// `(s, distance, (x, y))` of the nearest point of `curve` to `point`.
pub(crate) fn nearest_point<C: ArcLengthCurve + Sync>(
    py: Python<'_>,
    curve: &C,
    bounds: CurvatureBounds,
    point: (f64, f64),
    tol: Option<f64>,
) -> PyResult<(f64, f64, (f64, f64))> {
    let p = [point.0, point.1];
    let n = py.allow_threads(|| nearest(curve, p, bounds, tolerance(curve, p, tol))).map_err(py_err)?;
    Ok((n.s, n.distance, (n.point[0], n.point[1])))
}

/// Distances of the points of an `(n, 2)` array (or one `(2,)` point) to
/// `curve`, in parallel for large arrays: shape `(n,)`.
pub(crate) fn distances<'py, C: ArcLengthCurve + Sync>(
    py: Python<'py>,
    curve: &C,
    bounds: CurvatureBounds,
    points: &Bound<'py, PyAny>,
    tol: Option<f64>,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let np = py.import("numpy")?;
    let raw = np.call_method1("asarray", (points,));
    if raw.and_then(|a| a.getattr("dtype")?.getattr("kind")?.extract::<String>()).is_ok_and(|k| k == "b") {
        return Err(pyo3::exceptions::PyTypeError::new_err("points must be numbers, got booleans"));
    }
    let arr = np
        .call_method1("asarray", (points, "float64"))
        .map_err(|_| pyo3::exceptions::PyTypeError::new_err("points must be an (n, 2) array of numbers"))?;
    let arr: PyReadonlyArrayDyn<f64> = arr.extract()?;
    let shape = arr.shape().to_vec();
    let pts: Vec<[f64; 2]> = match shape.as_slice() {
        [_, 2] | [2] => arr.as_array().iter().copied().collect::<Vec<f64>>().chunks(2).map(|c| [c[0], c[1]]).collect(),
        _ => return Err(argument_error(format!("points must have shape (n, 2), got shape {shape:?}"))),
    };
    let out = py
        .allow_threads(|| {
            let one = |p: &[f64; 2]| nearest(curve, *p, bounds, tolerance(curve, *p, tol)).map(|n| n.distance);
            if pts.len() >= PARALLEL_MIN / 64 {
                pts.par_iter().map(one).collect::<Result<Vec<f64>, _>>()
            } else {
                pts.iter().map(one).collect::<Result<Vec<f64>, _>>()
            }
        })
        .map_err(py_err)?;
    let n = out.len();
    Ok(shaped(py, out, &[n]))
}

/// Hits as `(s, t, (x, y))` tuples.
pub(crate) type Hits = Vec<(f64, f64, (f64, f64))>;

fn hits(v: Vec<truespline_geometry::Hit>) -> Hits {
    v.into_iter().map(|h| (h.s, h.t, (h.point[0], h.point[1]))).collect()
}

/// The default tolerance of intersections: [`MEET_TOL`] of the curves' size.
fn meet_tol(size: f64, tol: Option<f64>) -> f64 {
    tol.unwrap_or(MEET_TOL * size.max(1.0))
}

/// Every intersection of `curve` with the line through `point` along `direction`.
pub(crate) fn line_hits<C: ArcLengthCurve + Sync>(
    py: Python<'_>,
    curve: &C,
    b: CurvatureBounds,
    point: (f64, f64),
    direction: (f64, f64),
    tol: Option<f64>,
) -> PyResult<Hits> {
    let tol = meet_tol(curve.length(), tol);
    let q = [point.0, point.1];
    let d = [direction.0, direction.1];
    Ok(hits(py.allow_threads(|| truespline_geometry::intersect_line(curve, b, q, d, tol)).map_err(py_err)?))
}

/// Every intersection of two curves (`same`: of one curve with itself, and
/// whether it is closed).
pub(crate) fn curve_hits<A: ArcLengthCurve + Sync, B: ArcLengthCurve + Sync>(
    py: Python<'_>,
    c1: &A,
    b1: CurvatureBounds,
    c2: &B,
    b2: CurvatureBounds,
    same: Option<bool>,
    tol: Option<f64>,
) -> PyResult<Hits> {
    let tol = meet_tol(c1.length() + c2.length(), tol);
    let (same, closed) = (same.is_some(), same.unwrap_or(false));
    let found = py.allow_threads(|| truespline_geometry::intersect_curves(c1, b1, c2, b2, same, closed, tol));
    Ok(hits(found.map_err(py_err)?))
}

/// The arc length of `point`, which must lie on `curve` within `tol`.
pub(crate) fn s_at<C: ArcLengthCurve + Sync>(
    py: Python<'_>,
    curve: &C,
    b: CurvatureBounds,
    point: (f64, f64),
    tol: Option<f64>,
) -> PyResult<f64> {
    let (s, d, _) = nearest_point(py, curve, b, point, None)?;
    let tol = tol.unwrap_or(ON_CURVE_TOL * curve.length().max(1.0));
    if d > tol {
        return Err(crate::errors::out_of_range(format!(
            "point ({}, {}) is {d:.3e} from the curve: expected a point on it (within tol = {tol:.3e})",
            point.0, point.1
        )));
    }
    Ok(s)
}

/// The curvature comb of `n` samples: base points and tips `x − scale·κ·n`
/// (the teeth stand on the convex side), both `(n, 2)`; `scale` finite.
pub(crate) fn comb<'py>(
    py: Python<'py>,
    states: &[truespline_core::CurveState],
    scale: f64,
) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<f64>>)> {
    if !scale.is_finite() {
        return Err(crate::errors::out_of_range(format!(
            "scale = {scale} is out of range: expected a finite scale of the teeth"
        )));
    }
    let n = states.len();
    let base: Vec<f64> = states.iter().flat_map(|st| [st.x, st.y]).collect();
    let tips: Vec<f64> = states
        .iter()
        .flat_map(|st| {
            let (sn, cs) = st.theta.sin_cos();
            [st.x + scale * st.kappa * sn, st.y - scale * st.kappa * cs]
        })
        .collect();
    Ok((shaped(py, base, &[n, 2]), shaped(py, tips, &[n, 2])))
}

/// The offset of `curve` at signed distance `d` computed by `make` (GIL
/// released): the Bézier pieces between cusps (`(m, 4, 2)` arrays) and
/// the cusps `(s, (x, y))`.
pub(crate) fn offset_of<'py, C: ArcLengthCurve + Sync>(
    py: Python<'py>,
    curve: &C,
    d: f64,
    make: impl FnOnce() -> Result<truespline_output::Offset, Error> + Send,
) -> PyResult<(Vec<Bound<'py, PyArrayDyn<f64>>>, Hits1)> {
    let off = py.allow_threads(make).map_err(py_err)?;
    let pieces = off
        .pieces
        .iter()
        .map(|p| {
            let v: Vec<f64> = p.segments.iter().flat_map(|c| c.p.into_iter().flatten()).collect();
            shaped(py, v, &[p.segments.len(), 4, 2])
        })
        .collect();
    let cusps = off
        .cusps
        .iter()
        .map(|&s| {
            let st = curve.state_at(s).map_err(py_err)?;
            let (sn, cs) = st.theta.sin_cos();
            Ok((s, (st.x - d * sn, st.y + d * cs)))
        })
        .collect::<PyResult<_>>()?;
    Ok((pieces, cusps))
}

/// Cusps as `(s, (x, y))`.
pub(crate) type Hits1 = Vec<(f64, (f64, f64))>;
