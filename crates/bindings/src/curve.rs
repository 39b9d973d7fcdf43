//! The curve classes: `Curve`, the base of `Elastica` and `Spline`, holds
//! the shape (one segment or a spline's chain), its state cache and
//! curvature bounds. Its methods, every query and output written once for
//! both, are in `queries.rs`; the subclasses' own in `elastica.rs` and
//! `spline.rs`.

use crate::errors::py_err;
use pyo3::prelude::*;
use pyo3::PyClassInitializer;
use std::sync::Arc;
use truespline_core::{Elastica, Error};
use truespline_fit::PieceError;
use truespline_geometry::{CurvatureBounds, StateCache, SEGMENT_LEVELS};
use truespline_solvers::Spline;

/// What a curve is made of.
#[derive(Clone)]
// One per Python object, never in bulk: boxing the segment would only add
// an indirection to every query.
#[allow(clippy::large_enum_variant)]
pub(crate) enum Shape {
    /// One closed-form segment (`Elastica`).
    Segment(Elastica),
    /// A spline through knots (`Spline`), shared with the `Spline` object.
    Spline(Arc<Spline>),
}

/// An arc-length parametrised plane curve: an :class:`Elastica` or a
/// :class:`Spline` (arc length ``s`` from the start, along the whole spline).
#[pyclass(subclass, frozen, name = "Curve", module = "truespline")]
pub(crate) struct PyCurve {
    pub(crate) shape: Shape,
    /// States kept across this curve's geometry queries.
    pub(crate) states: StateCache,
    /// Bounds of |κ| and |κ'| over the curve.
    pub(crate) bounds: CurvatureBounds,
}

impl From<Shape> for PyCurve {
    fn from(shape: Shape) -> Self {
        let (states, bounds) = match &shape {
            Shape::Segment(c) => (StateCache::new(SEGMENT_LEVELS), CurvatureBounds::of_elastica([c])),
            Shape::Spline(s) => (StateCache::for_pieces(s.segments.len()), CurvatureBounds::of_elastica(&s.segments)),
        };
        PyCurve { shape, states, bounds }
    }
}

/// One plane elastic curve segment with tension σ, in closed form.
///
/// ``Elastica(sigma, kappa0, dkappa0, length, x0=0, y0=0, theta0=0)``: the
/// curve with ``κ'' + κ³/2 − σκ/2 = 0`` (Brunnett–Wendt eq. 3), start point
/// ``(x0, y0)``, start tangent angle ``theta0`` (radians), ``κ(0) = kappa0``,
/// ``κ'(0) = dkappa0`` and arc length ``length ≥ 0``.
#[pyclass(frozen, extends = PyCurve, name = "Elastica", module = "truespline")]
pub(crate) struct PyElastica {
    /// The segment (a copy of the base's shape, for the segment's own methods).
    pub(crate) inner: Elastica,
}

/// An elastic spline through knots (see :func:`truespline.spline`).
#[pyclass(frozen, extends = PyCurve, name = "Spline", module = "truespline")]
pub(crate) struct PySpline {
    /// The spline (shared with the base's shape).
    pub(crate) inner: Arc<Spline>,
    /// The fit that made this spline (`truespline.fit`), if one did.
    pub(crate) fit: Option<Arc<FitReport>>,
}

/// What a fit adds to its spline: the certified deviation and, per piece,
/// the largest distance found and where.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FitReport {
    pub(crate) error: f64,
    pub(crate) pieces: Vec<PieceError>,
    pub(crate) source_pieces: usize,
    pub(crate) solves: usize,
}

/// A new Python `Elastica`.
pub(crate) fn new_elastica(py: Python<'_>, c: Elastica) -> PyResult<Py<PyElastica>> {
    Py::new(py, PyClassInitializer::from(PyCurve::from(Shape::Segment(c))).add_subclass(PyElastica { inner: c }))
}

/// A new Python `Spline` (with its fit report, for a fitted one).
pub(crate) fn new_spline(py: Python<'_>, s: Spline, fit: Option<Arc<FitReport>>) -> PyResult<Py<PySpline>> {
    let inner = Arc::new(s);
    let base = PyCurve::from(Shape::Spline(inner.clone()));
    Py::new(py, PyClassInitializer::from(base).add_subclass(PySpline { inner, fit }))
}

/// The Python object of a shape: an `Elastica` or a `Spline` (no fit report).
pub(crate) fn wrap(py: Python<'_>, r: Result<Shape, Error>) -> PyResult<PyObject> {
    Ok(match r.map_err(py_err)? {
        Shape::Segment(c) => new_elastica(py, c)?.into_any(),
        Shape::Spline(s) => new_spline(py, Arc::unwrap_or_clone(s), None)?.into_any(),
    })
}
