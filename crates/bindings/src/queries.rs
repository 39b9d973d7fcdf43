//! The `Curve` methods: every query and output of an `Elastica` or a
//! `Spline`, written once on the shape.

use crate::arrays::{map_values, points, shaped};
use crate::curve::{wrap, PyCurve, Shape};
use crate::errors::{py_err, size, Real, Tol, Xy};
use crate::geometry::{self as g, Hits, Hits1};
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use std::sync::Arc;
use truespline_core::{ArcLengthCurve, CurveState, Elastica, Error};
use truespline_output::{BezierPath, BEZIER_TOL};
use truespline_solvers::Spline;

/// `$body` with `$c` bound to the shape's curve (`&Elastica` or `&Spline`):
/// both are `ArcLengthCurve`s, so one body serves both.
macro_rules! on_shape {
    ($shape:expr, $c:ident => $body:expr) => {
        match $shape {
            Shape::Segment($c) => $body,
            Shape::Spline($c) => {
                let $c: &Spline = $c;
                $body
            }
        }
    };
}

/// `$body` with `$q` the curve as the geometry queries read it (through
/// the state cache) and `$b` its curvature bounds; a failed spline (no
/// segments) is an error.
macro_rules! queried {
    ($curve:expr, $q:ident, $b:ident => $body:expr) => {{
        let curve: &PyCurve = $curve;
        curve.check()?;
        let $b = curve.bounds;
        on_shape!(&curve.shape, c => {
            let $q = curve.states.with(c);
            $body
        })
    }};
}

impl PyCurve {
    /// A curve to query: refuses a failed spline.
    fn check(&self) -> PyResult<()> {
        match &self.shape {
            Shape::Spline(s) if s.segments.is_empty() => {
                Err(py_err(Error::NoCurve("no spline was found, so there is nothing to query")))
            }
            _ => Ok(()),
        }
    }
    /// Whether it is a closed spline.
    fn closed(&self) -> bool {
        matches!(&self.shape, Shape::Spline(s) if s.problem.closed)
    }
    /// The Bézier fit within `tol` (a spline's knots are piece ends).
    pub(crate) fn fit(&self, py: Python<'_>, tol: f64) -> PyResult<BezierPath> {
        py.allow_threads(|| match &self.shape {
            Shape::Segment(c) => truespline_output::fit_bezier(c, tol),
            Shape::Spline(s) => truespline_output::fit_bezier_chain(&s.segments, tol),
        })
        .map_err(py_err)
    }
    /// One field of the state at each arc length of ``s`` (same shape out).
    fn field<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
        f: fn(&CurveState) -> f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        on_shape!(&self.shape, c => map_values(py, s, "s", 1, move |v, o| {
            o[0] = f(&c.state_at(v)?);
            Ok(())
        }))
    }
    /// The same kind of curve transformed by `f` (segment) or `g` (spline).
    fn mapped(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&Elastica) -> Result<Elastica, Error>,
        g: impl FnOnce(&Spline) -> Result<Spline, Error>,
    ) -> PyResult<PyObject> {
        wrap(
            py,
            match &self.shape {
                Shape::Segment(c) => f(c).map(Shape::Segment),
                Shape::Spline(s) => g(s).map(|s| Shape::Spline(Arc::new(s))),
            },
        )
    }
}

#[pymethods]
impl PyCurve {
    /// Total arc length L.
    #[getter]
    fn length(&self) -> f64 {
        on_shape!(&self.shape, c => ArcLengthCurve::length(c))
    }
    /// ``∫₀ᴸ κ² ds``.
    #[getter]
    fn bending_energy(&self) -> f64 {
        on_shape!(&self.shape, c => c.bending_energy())
    }
    /// ``∫₀ᴸ (κ² + σ) ds`` (BW eq. 1), with a spline's σ.
    #[getter]
    fn total_energy(&self) -> f64 {
        match &self.shape {
            Shape::Segment(c) => c.total_energy(),
            Shape::Spline(s) => s.bending_energy() + s.sigma * s.length(),
        }
    }
    /// Tangent angle θ(s) (radians, continuous); ``s`` scalar or array, same shape out.
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.theta)
    }
    /// Curvature κ(s) (at a spline's knot: of the segment arriving there).
    fn kappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.kappa)
    }
    /// κ'(s) (it jumps at a spline's knots).
    fn dkappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.dkappa)
    }
    /// Point x(s): shape ``s.shape + (2,)``.
    fn point<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        on_shape!(&self.shape, c => map_values(py, s, "s", 2, move |v, o| {
            let st = c.state_at(v)?;
            o.copy_from_slice(&[st.x, st.y]);
            Ok(())
        }))
    }
    /// All of it at once: shape ``s.shape + (6,)`` with columns
    /// ``x, y, theta, kappa, dkappa, energy``.
    fn evaluate<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        on_shape!(&self.shape, c => map_values(py, s, "s", 6, move |v, o| {
            let st = c.state_at(v)?;
            o.copy_from_slice(&[st.x, st.y, st.theta, st.kappa, st.dkappa, st.energy]);
            Ok(())
        }))
    }
    /// Exact bounding box ``(x_min, y_min, x_max, y_max)`` (a spline's: the
    /// union of its segments' boxes).
    fn bounding_box(&self) -> PyResult<(f64, f64, f64, f64)> {
        let b = on_shape!(&self.shape, c => c.bounding_box()).map_err(py_err)?;
        Ok((b.x_min, b.y_min, b.x_max, b.y_max))
    }

    /// Moved by ``(dx, dy)`` (a spline: the spline of the moved knots).
    fn translated(&self, py: Python<'_>, dx: Real, dy: Real) -> PyResult<PyObject> {
        self.mapped(py, |c| c.translated(dx.0, dy.0), |s| s.translated(dx.0, dy.0))
    }
    /// Rotated by ``angle`` radians about ``center``.
    #[pyo3(signature = (angle, center = Xy((0.0, 0.0))), text_signature = "($self, angle, center=(0.0, 0.0))")]
    fn rotated(&self, py: Python<'_>, angle: Real, center: Xy) -> PyResult<PyObject> {
        let (a, (x, y)) = (angle.0, center.0);
        self.mapped(py, |c| c.rotated(a, x, y), |s| s.rotated(a, x, y))
    }
    /// Scaled by ``factor > 0`` about the origin (σ → σ/factor²; a fixed
    /// length × factor).
    fn scaled(&self, py: Python<'_>, factor: Real) -> PyResult<PyObject> {
        self.mapped(py, |c| c.scaled(factor.0), |s| s.scaled(factor.0))
    }
    /// Mirror image in the x axis.
    fn mirrored(&self, py: Python<'_>) -> PyResult<PyObject> {
        self.mapped(py, Elastica::mirrored, Spline::mirrored)
    }
    /// The same point set traversed from the end (a closed spline's knot 0
    /// stays first).
    fn reversed(&self, py: Python<'_>) -> PyResult<PyObject> {
        self.mapped(py, Elastica::reversed, Spline::reversed)
    }
    /// The part on ``[a, b]``; of a spline, the open spline through
    /// ``x(a)``, the knots inside and ``x(b)``, its end tangents clamped, at
    /// the same σ: a minimum of that problem where this spline is one.
    fn subsegment(&self, py: Python<'_>, a: Real, b: Real) -> PyResult<PyObject> {
        self.mapped(py, |c| c.subsegment(a.0, b.0), |s| s.subsegment(a.0, b.0))
    }
    /// The parts on ``[0, s]`` and ``[s, L]`` (see :meth:`subsegment`).
    fn split(&self, py: Python<'_>, s: Real) -> PyResult<(PyObject, PyObject)> {
        let (a, b) = match &self.shape {
            Shape::Segment(c) => c.split(s.0).map(|(a, b)| (Shape::Segment(a), Shape::Segment(b))),
            Shape::Spline(sp) => sp.split(s.0).map(|(a, b)| (Shape::Spline(Arc::new(a)), Shape::Spline(Arc::new(b)))),
        }
        .map_err(py_err)?;
        Ok((wrap(py, Ok(a))?, wrap(py, Ok(b))?))
    }
    /// The curve split at ``points`` on it: the pieces between them, in order.
    #[pyo3(signature = (points, tol = None))]
    fn split_at_points(&self, py: Python<'_>, points: Vec<Xy>, tol: Option<Tol>) -> PyResult<Vec<PyObject>> {
        let length = self.length();
        let mut cuts = vec![0.0, length];
        for p in points {
            cuts.push(queried!(self, q, b => g::s_at(py, &q, b, p.0, tol.map(|t| t.0)))?);
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * length.max(1.0));
        cuts.windows(2).map(|w| self.subsegment(py, Real(w[0]), Real(w[1]))).collect()
    }

    /// Draw into matplotlib axes and return them: see
    /// :func:`truespline.render.plot` (a spline's knots as dots).
    #[pyo3(signature = (ax = None, **style))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        style: Option<&Bound<'py, pyo3::types::PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        slf.py().import("truespline.render")?.getattr("plot")?.call((slf, ax), style)
    }
    /// Cubic Bézier control points, shape (n, 4, 2), within distance ``tol``
    /// (a spline's knots are Bézier end points).
    #[pyo3(signature = (tol = Real(BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_bezier<'py>(&self, py: Python<'py>, tol: Real) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let path = self.fit(py, tol.0)?;
        let v: Vec<f64> = path.segments.iter().flat_map(|b| b.p.into_iter().flatten()).collect();
        Ok(shaped(py, v, &[path.segments.len(), 4, 2]))
    }
    /// SVG path data (``M … C …``, ``Z`` for a closed spline) of the Bézier
    /// fit within ``tol``, in the curve's coordinates (y up).
    #[pyo3(signature = (tol = Real(BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_svg_path(&self, py: Python<'_>, tol: Real) -> PyResult<String> {
        let d = truespline_output::svg_path_data(&self.fit(py, tol.0)?);
        Ok(if self.closed() { d + " Z" } else { d })
    }
    /// Draw the Bézier fit within ``tol`` into a fontTools pen: ``moveTo``,
    /// ``curveTo`` per piece, then ``closePath`` (closed spline) or
    /// ``endPath``; the piece count depends only on the curve and ``tol``.
    #[pyo3(signature = (pen, tol = Real(BEZIER_TOL)), text_signature = "($self, pen, tol=1e-06)")]
    fn draw(&self, py: Python<'_>, pen: &Bound<'_, PyAny>, tol: Real) -> PyResult<()> {
        crate::pen::draw(pen, &self.fit(py, tol.0)?, self.closed())
    }
    /// Write a DXF file (``truespline[cad]``): a control-point B-spline equal
    /// to the Bézier fit within ``tol``, or an LWPOLYLINE (``polyline``);
    /// see :func:`truespline.formats.dxf.write`.
    #[pyo3(signature = (path, tol = Real(BEZIER_TOL), polyline = false), text_signature = "($self, path, tol=1e-06, polyline=False)")]
    fn to_dxf(slf: &Bound<'_, Self>, path: &Bound<'_, PyAny>, tol: Real, polyline: bool) -> PyResult<()> {
        let write = slf.py().import("truespline.formats.dxf")?.getattr("write")?;
        write.call1((slf, path, tol.0, polyline))?;
        Ok(())
    }
    /// ``n ≥ 2`` points at equal arc-length spacing, shape (n, 2).
    fn to_polyline<'py>(&self, py: Python<'py>, n: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let n = size(n, "n")?;
        self.check()?;
        let pts = on_shape!(&self.shape, c => truespline_output::polyline(c, n)).map_err(py_err)?;
        Ok(points(py, &pts))
    }

    /// The globally nearest point of the curve to ``point``: ``(s, distance,
    /// (x, y))``, within ``tol`` (default 1e-12 of the size of the problem)
    /// of the least distance (branch and bound on the 1-Lipschitz distance).
    #[pyo3(signature = (point, tol = None))]
    fn nearest(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<(f64, f64, (f64, f64))> {
        queried!(self, q, b => g::nearest_point(py, &q, b, point.0, tol.map(|t| t.0)))
    }
    /// Distance of each point of an ``(n, 2)`` array to the curve: ``(n,)``.
    #[pyo3(signature = (points, tol = None))]
    fn distance<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        tol: Option<Tol>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        queried!(self, q, b => g::distances(py, &q, b, points, tol.map(|t| t.0)))
    }
    /// Every point where the curve meets the line through ``point`` along
    /// ``direction``: ``[(s, t, (x, y))]`` sorted by ``s`` (``t`` the signed
    /// position along the line from ``point``), tangencies included.
    #[pyo3(signature = (point, direction, tol = None))]
    fn intersect_line(&self, py: Python<'_>, point: Xy, direction: Xy, tol: Option<Tol>) -> PyResult<Hits> {
        queried!(self, q, b => g::line_hits(py, &q, b, point.0, direction.0, tol.map(|t| t.0)))
    }
    /// Every intersection with ``other`` (an ``Elastica`` or a ``Spline``):
    /// ``[(s, t, (x, y))]``, ``s`` on this curve, ``t`` on ``other``.
    #[pyo3(signature = (other, tol = None))]
    fn intersections(&self, py: Python<'_>, other: PyRef<'_, PyCurve>, tol: Option<Tol>) -> PyResult<Hits> {
        let tol = tol.map(|t| t.0);
        queried!(self, q1, b1 => queried!(&other, q2, b2 => g::curve_hits(py, &q1, b1, &q2, b2, None, tol)))
    }
    /// The points where the curve crosses itself: ``[(s, t, (x, y))]`` with ``s < t``.
    #[pyo3(signature = (tol = None))]
    fn self_intersections(&self, py: Python<'_>, tol: Option<Tol>) -> PyResult<Hits> {
        let closed = Some(self.closed());
        queried!(self, q, b => g::curve_hits(py, &q, b, &q, b, closed, tol.map(|t| t.0)))
    }
    /// The arc length of ``point``, a point on the curve (within ``tol``,
    /// default 1e-9 of its length; else :class:`OutOfRangeError`).
    #[pyo3(signature = (point, tol = None))]
    fn s_at_point(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<f64> {
        queried!(self, q, b => g::s_at(py, &q, b, point.0, tol.map(|t| t.0)))
    }
    /// The curvature comb at ``n`` samples: ``(base, tips)``, each ``(n, 2)``,
    /// tips at ``x − scale·κ·n`` (on the convex side).
    #[pyo3(signature = (n = None, scale = Real(1.0)), text_signature = "($self, n=200, scale=1.0)")]
    fn curvature_comb<'py>(
        &self,
        py: Python<'py>,
        n: Option<&Bound<'py, PyAny>>,
        scale: Real,
    ) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<f64>>)> {
        let n = n.map_or(Ok(g::COMB_SAMPLES), |n| size(n, "n"))?;
        let states = on_shape!(&self.shape, c => c.sample(n)).map_err(py_err)?;
        g::comb(py, &states, scale.0)
    }
    /// The parallel curve at signed distance ``d`` (left of the direction
    /// of travel for ``d > 0``) within ``tol``: ``(pieces, cusps)``, the
    /// Bézier pieces between cusps (each an ``(m, 4, 2)`` array) and the
    /// cusps ``(s, (x, y))`` where the radius of curvature equals ``d``.
    /// At a spline's corner the side where the offsets of its two segments
    /// open is joined by a circular arc of radius ``|d|`` about the knot; on
    /// the side where they cross, a new piece begins.
    #[pyo3(signature = (d, tol = Real(BEZIER_TOL)), text_signature = "($self, d, tol=1e-06)")]
    fn offset<'py>(&self, py: Python<'py>, d: Real, tol: Real) -> PyResult<(Vec<Bound<'py, PyArrayDyn<f64>>>, Hits1)> {
        self.check()?;
        let (d, dk, tol) = (d.0, self.bounds.dkappa, tol.0);
        match &self.shape {
            Shape::Segment(c) => g::offset_of(py, c, d, || truespline_output::offset(c, d, dk, tol)),
            Shape::Spline(s) => {
                g::offset_of(py, &**s, d, || truespline_output::offset_chain(&s.segments, s.problem.closed, d, dk, tol))
            }
        }
    }
}
