//! The spline through N knots in Python: `spline_raw` in, `Spline` out.

use crate::arrays::{map_values, points, shaped};
use crate::curve::{PyElastica, PySamples};
use crate::errors::{argument_error, count, py_err, size, Real, Tol, Xy};
use crate::fit::FitReport;
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use std::sync::Arc;
use truespline_core::CurveState;
use truespline_core::Error;
use truespline_geometry::{Cached, CurvatureBounds, StateCache};
use truespline_solvers::{solve_spline_from, Model, Spline, SplineProblem};

/// An elastic spline through knots (see :func:`truespline.spline`).
#[pyclass(frozen, eq, name = "Spline", module = "truespline")]
#[derive(Clone)]
pub(crate) struct PySpline {
    pub(crate) inner: Spline,
    /// States kept across this spline's geometry queries.
    states: StateCache,
    /// Bounds of |κ| and |κ'| over the segments.
    bounds: CurvatureBounds,
    /// The fit that made this spline (`truespline.fit`), if one did.
    pub(crate) fit: Option<Arc<FitReport>>,
}

impl From<Spline> for PySpline {
    fn from(inner: Spline) -> Self {
        let states = StateCache::for_pieces(inner.segments.len());
        let bounds = CurvatureBounds::of_elastica(&inner.segments);
        PySpline { inner, states, bounds, fit: None }
    }
}

impl PySpline {
    /// A fitted spline with its report.
    pub(crate) fn fitted(inner: Spline, report: Arc<FitReport>) -> Self {
        PySpline { fit: Some(report), ..inner.into() }
    }
}

impl PartialEq for PySpline {
    /// Splines are equal when they solve the same problem to the same curve.
    fn eq(&self, other: &Self) -> bool {
        self.inner == other.inner && self.fit == other.fit
    }
}

impl PySpline {
    /// The spline as the geometry queries read it (through its state
    /// cache), and the bounds of |κ| and |κ'| over its segments.
    pub(crate) fn query(&self) -> PyResult<(Cached<'_, Spline>, CurvatureBounds)> {
        if self.inner.segments.is_empty() {
            return Err(py_err(Error::NoCurve("no spline was found, so there is nothing to query")));
        }
        Ok((self.states.with(&self.inner), self.bounds))
    }
    fn column<'py>(&self, py: Python<'py>, j: usize) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.inner.knot_data().iter().map(|k| k[j]).collect();
        let n = v.len();
        shaped(py, v, &[n])
    }
    fn fit(&self, py: Python<'_>, tol: f64) -> PyResult<truespline_output::BezierPath> {
        let segs = &self.inner.segments;
        py.allow_threads(|| truespline_output::fit_bezier_chain(segs, tol)).map_err(py_err)
    }
}

impl PySpline {
    /// One field of the state at each arc length of ``s`` (same shape out).
    fn field<'py>(
        &self,
        py: Python<'py>,
        s: &Bound<'py, PyAny>,
        f: fn(&CurveState) -> f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let sp = self.inner.clone();
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = f(&sp.state(v)?);
            Ok(())
        })
    }
}

fn wrap(r: Result<Spline, Error>) -> PyResult<PySpline> {
    r.map(PySpline::from).map_err(py_err)
}

#[pymethods]
impl PySpline {
    /// ``"ok"``, ``"no_solution"`` or (free and fixed length)
    /// ``"no_stable_minimizer"``.
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.name()
    }
    /// The status in words.
    #[getter]
    fn message(&self) -> String {
        self.inner.message()
    }
    /// Whether this spline, warm-started by :meth:`moved`, is another
    /// minimum than its predecessor's (that one ceased to be a minimum).
    #[getter]
    fn switched(&self) -> bool {
        self.inner.switched
    }
    /// The model whose spline is returned where the requested energy has
    /// no minimiser through these knots (``"scale_invariant"`` for the free
    /// length), else None.
    #[getter]
    fn alternative(&self) -> Option<&'static str> {
        self.inner.alternative.map(|m| m.name())
    }
    /// The energy's name, one of ``truespline.MODELS``.
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.problem.model.name()
    }
    /// Whether the spline is closed.
    #[getter]
    fn closed(&self) -> bool {
        self.inner.problem.closed
    }
    /// The segments, knot ``i`` to knot ``i + 1`` (empty without a spline).
    #[getter]
    fn segments(&self) -> Vec<PyElastica> {
        self.inner.segments.iter().map(|&c| PyElastica::from(c)).collect()
    }
    /// Knot positions, shape (n, 2).
    #[getter]
    fn knots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        points(py, &self.inner.problem.knots)
    }
    /// Tangent angle at each knot (radians; leaving it, arriving at the
    /// last knot of an open spline).
    #[getter]
    fn tangents<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.column(py, 0)
    }
    /// The tangents given with the problem: an angle (radians) per knot,
    /// NaN where free.
    #[getter]
    fn given_tangents<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.inner.problem.tangents.iter().map(|t| t.unwrap_or(f64::NAN)).collect();
        let n = v.len();
        shaped(py, v, &[n])
    }
    /// The corner knots' indices.
    #[getter]
    fn corners(&self) -> Vec<usize> {
        let c = &self.inner.problem.corners;
        (0..c.len()).filter(|&k| c[k]).collect()
    }
    /// Curvature at each knot (of the segment leaving it).
    #[getter]
    fn curvatures<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.column(py, 1)
    }
    /// ``κ_left − κ_right`` at each knot: 0 to rounding at smooth knots.
    #[getter]
    fn kappa_jumps<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.column(py, 2)
    }
    /// Total arc length.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }
    /// ``Σ∫κ² ds``.
    #[getter]
    fn bending_energy(&self) -> f64 {
        self.inner.bending_energy()
    }
    /// ``Σ∫(κ² + σ) ds`` with the spline's σ.
    #[getter]
    fn total_energy(&self) -> f64 {
        self.inner.bending_energy() + self.inner.sigma * self.inner.length()
    }
    /// The energy the spline makes stationary: ``Σ∫(κ² + σ)`` (tension),
    /// ``∫κ²`` (free, fixed length), ``L·∫κ²`` (scale-invariant).
    #[getter]
    fn objective(&self) -> f64 {
        self.inner.energy()
    }
    /// The tension of every segment (the multiplier for fixed length and
    /// scale-invariant, ``B/L`` for the latter).
    #[getter]
    fn sigma(&self) -> f64 {
        self.inner.sigma
    }
    /// Strict local minimum through the same knots (None: undecided).
    #[getter]
    fn stable(&self) -> Option<bool> {
        self.inner.stable
    }
    /// Newton iterations used.
    #[getter]
    fn iterations(&self) -> usize {
        self.inner.iterations
    }
    /// The certified two-sided Hausdorff distance between the input and
    /// this spline, for a spline made by :func:`truespline.fit` (else None).
    #[getter]
    fn fit_error(&self) -> Option<f64> {
        self.fit.as_ref().map(|f| f.error)
    }
    /// A fitted spline's report (else None): ``fit_error``, ``pieces`` (the
    /// spline's segments), ``source_pieces`` (the input's: cubics, 1 for a
    /// trace), ``piece_errors`` (per segment: ``distance``, the largest found
    /// either way, and ``point``, where) and ``solves`` (splines solved).
    #[getter]
    fn fit_report<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, pyo3::types::PyDict>>> {
        let Some(f) = &self.fit else { return Ok(None) };
        let d = pyo3::types::PyDict::new(py);
        d.set_item("fit_error", f.error)?;
        d.set_item("pieces", self.inner.segments.len())?;
        d.set_item("source_pieces", f.source_pieces)?;
        let per = pyo3::types::PyList::empty(py);
        for p in &f.pieces {
            let e = pyo3::types::PyDict::new(py);
            e.set_item("distance", p.distance)?;
            e.set_item("point", p.point.to_vec())?;
            per.append(e)?;
        }
        d.set_item("piece_errors", per)?;
        d.set_item("solves", f.solves)?;
        Ok(Some(d))
    }
    /// Largest residual at the end (unit mean chord).
    #[getter]
    fn residual(&self) -> f64 {
        self.inner.residual
    }
    /// Point at arc length ``s`` along the whole spline: ``s.shape + (2,)``.
    fn point<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let sp = self.inner.clone();
        map_values(py, s, "s", 2, move |v, o| {
            let st = sp.state(v)?;
            o.copy_from_slice(&[st.x, st.y]);
            Ok(())
        })
    }
    /// ``s.shape + (6,)`` with columns ``x, y, theta, kappa, dkappa, energy``
    /// along the whole spline.
    fn evaluate<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let sp = self.inner.clone();
        map_values(py, s, "s", 6, move |v, o| {
            let st = sp.state(v)?;
            o.copy_from_slice(&[st.x, st.y, st.theta, st.kappa, st.dkappa, st.energy]);
            Ok(())
        })
    }
    /// Samples over the whole spline: ``n ≥ 2`` uniformly spaced in arc
    /// length, or (``tol``) every knot and enough states between that the
    /// polyline through them is within ``tol`` of the curve (chord
    /// deviation ``≤ K h²/8`` for ``|κ| ≤ K``).
    #[pyo3(signature = (n = None, *, tol = None))]
    fn sample(&self, py: Python<'_>, n: Option<&Bound<'_, PyAny>>, tol: Option<Tol>) -> PyResult<PySamples> {
        let sp = &self.inner;
        let states = match (n, tol) {
            (Some(n), None) => {
                let n = size(n, "n")?;
                py.allow_threads(|| sp.sample(n))
            }
            (None, Some(t)) => py.allow_threads(|| sp.sample_within(t.0)),
            _ => {
                return Err(argument_error(
                    "give either n (a sample count) or tol (a distance), not both or neither".into(),
                ))
            }
        };
        Ok(PySamples { states: states.map_err(py_err)? })
    }
    /// Cubic Bézier control points of every segment, shape (m, 4, 2),
    /// within ``tol`` of the curve; knots are Bézier end points.
    #[pyo3(signature = (tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_bezier<'py>(&self, py: Python<'py>, tol: Real) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let path = self.fit(py, tol.0)?;
        let v: Vec<f64> = path.segments.iter().flat_map(|b| b.p.into_iter().flatten()).collect();
        Ok(shaped(py, v, &[path.segments.len(), 4, 2]))
    }
    /// SVG path data of the Bézier fit within ``tol`` (closed: ends in ``Z``).
    #[pyo3(signature = (tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_svg_path(&self, py: Python<'_>, tol: Real) -> PyResult<String> {
        let path = self.fit(py, tol.0)?;
        let d = truespline_output::svg_path_data(&path);
        Ok(if self.inner.problem.closed { d + " Z" } else { d })
    }
    /// The globally nearest point of the whole spline to ``point``: ``(s,
    /// distance, (x, y))`` with ``s`` along the whole spline.
    #[pyo3(signature = (point, tol = None))]
    fn nearest(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<(f64, f64, (f64, f64))> {
        let (c, b) = self.query()?;
        crate::geometry::nearest_point(py, &c, b, point.0, tol.map(|t| t.0))
    }
    /// Distance of each point of an ``(n, 2)`` array to the spline: ``(n,)``.
    #[pyo3(signature = (points, tol = None))]
    fn distance<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        tol: Option<Tol>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let (c, b) = self.query()?;
        crate::geometry::distances(py, &c, b, points, tol.map(|t| t.0))
    }
    /// Every point where the spline meets the line through ``point`` along
    /// ``direction``: ``[(s, t, (x, y))]``, ``s`` along the whole spline.
    #[pyo3(signature = (point, direction, tol = None))]
    fn intersect_line(
        &self,
        py: Python<'_>,
        point: Xy,
        direction: Xy,
        tol: Option<Tol>,
    ) -> PyResult<crate::geometry::Hits> {
        let (p, d) = (point.0, direction.0);
        let (c, b) = self.query()?;
        crate::geometry::line_hits(py, &c, b, p, d, tol.map(|t| t.0))
    }
    /// Every intersection with ``other`` (an ``Elastica`` or a ``Spline``).
    #[pyo3(signature = (other, tol = None))]
    fn intersections(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        tol: Option<Tol>,
    ) -> PyResult<crate::geometry::Hits> {
        let (c, b) = self.query()?;
        crate::geometry::intersections_with(py, &c, b, other, tol.map(|t| t.0))
    }
    /// The arc length (along the whole spline) of ``point``, a point on it
    /// (within ``tol``, default 1e-9 of its length).
    #[pyo3(signature = (point, tol = None))]
    fn s_at_point(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<f64> {
        let (c, b) = self.query()?;
        crate::geometry::s_at(py, &c, b, point.0, tol.map(|t| t.0))
    }
    /// The curvature comb at ``n`` samples over the whole spline: ``(base,
    /// tips)``, each ``(n, 2)``, tips at ``x − scale·κ·n``.
    #[pyo3(signature = (n = None, scale = Real(1.0)), text_signature = "($self, n=200, scale=1.0)")]
    fn curvature_comb<'py>(
        &self,
        py: Python<'py>,
        n: Option<&Bound<'py, PyAny>>,
        scale: Real,
    ) -> PyResult<(Bound<'py, PyArrayDyn<f64>>, Bound<'py, PyArrayDyn<f64>>)> {
        let n = n.map_or(Ok(200), |n| size(n, "n"))?;
        let states = self.inner.sample(n).map_err(py_err)?;
        crate::geometry::comb(py, &states, scale.0)
    }
    /// Write a DXF file (``truespline[cad]``): a control-point B-spline equal
    /// to the Bézier fit within ``tol``, or an LWPOLYLINE (``polyline``);
    /// see :func:`truespline.formats.dxf.write`.
    #[pyo3(signature = (path, tol = Real(truespline_output::BEZIER_TOL), polyline = false), text_signature = "($self, path, tol=1e-06, polyline=False)")]
    fn to_dxf(slf: &Bound<'_, Self>, path: &Bound<'_, PyAny>, tol: Real, polyline: bool) -> PyResult<()> {
        let write = slf.py().import("truespline.formats.dxf")?.getattr("write")?;
        write.call1((slf, path, tol.0, polyline))?;
        Ok(())
    }
    /// The parallel curve at signed distance ``d`` (left of the direction
    /// of travel for ``d > 0``) within ``tol``: ``(pieces, cusps)``, the
    /// Bézier pieces between cusps (each an ``(m, 4, 2)`` array) and the
    /// cusps ``(s, (x, y))`` where the radius of curvature equals ``d``.
    /// At a corner the side where the offsets of its two segments open is
    /// joined by a circular arc of radius ``|d|`` about the knot; on the
    /// side where they cross, a new piece begins.
    #[pyo3(signature = (d, tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, d, tol=1e-06)")]
    fn offset<'py>(
        &self,
        py: Python<'py>,
        d: Real,
        tol: Real,
    ) -> PyResult<(Vec<Bound<'py, PyArrayDyn<f64>>>, crate::geometry::Hits1)> {
        // Segment by segment: a corner's round join (see offset_chain).
        let (dk, sp) = (self.query()?.1.dkappa, &self.inner);
        crate::geometry::offset_of(py, sp, d.0, || {
            truespline_output::offset_chain(&sp.segments, sp.problem.closed, d.0, dk, tol.0)
        })
    }
    /// The points where the spline crosses itself: ``[(s, t, (x, y))]``, ``s < t``.
    #[pyo3(signature = (tol = None))]
    fn self_intersections(&self, py: Python<'_>, tol: Option<Tol>) -> PyResult<crate::geometry::Hits> {
        let (c, b) = self.query()?;
        crate::geometry::curve_hits(py, &c, b, &c, b, Some(self.inner.problem.closed), tol.map(|t| t.0))
    }
    /// Draw the Bézier fit within ``tol`` into a fontTools pen: ``moveTo``
    /// the first knot, ``curveTo`` per piece (knots are piece ends), then
    /// ``closePath`` (closed) or ``endPath``.
    #[pyo3(signature = (pen, tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, pen, tol=1e-06)")]
    fn draw(&self, py: Python<'_>, pen: &Bound<'_, PyAny>, tol: Real) -> PyResult<()> {
        let path = self.fit(py, tol.0)?;
        crate::pen::draw(pen, &path, self.inner.problem.closed)
    }
    /// The spline with knot ``i`` moved to ``(x, y)``, solved warm from
    /// this one (the editor's drag).
    fn moved(&self, py: Python<'_>, i: &Bound<'_, PyAny>, x: Real, y: Real) -> PyResult<PySpline> {
        let p = &self.inner.problem;
        let i = count(i, "i", 0, (p.knots.len() - 1) as u64)? as usize;
        let mut knots = p.knots.clone();
        knots[i] = [x.0, y.0];
        let corners: Vec<usize> = (0..knots.len()).filter(|&k| p.corners[k]).collect();
        let q = SplineProblem::new(knots, p.closed, p.tangents.clone(), &corners, p.model).map_err(py_err)?;
        let prev = &self.inner;
        Ok(py.allow_threads(|| solve_spline_from(&q, prev)).into())
    }
    /// Tangent angle θ(s) along the whole spline (radians, continuous).
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.theta)
    }
    /// Curvature κ(s) along the whole spline (at a knot: the segment
    /// arriving there).
    fn kappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.kappa)
    }
    /// κ'(s) along the whole spline (it jumps at knots).
    fn dkappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.field(py, s, |c| c.dkappa)
    }
    /// Exact bounding box ``(x_min, y_min, x_max, y_max)``: the union of
    /// the segments' boxes.
    fn bounding_box(&self) -> PyResult<(f64, f64, f64, f64)> {
        let b = self.inner.bounding_box().map_err(py_err)?;
        Ok((b.x_min, b.y_min, b.x_max, b.y_max))
    }
    /// Moved by ``(dx, dy)``: the spline of the moved knots.
    fn translated(&self, dx: Real, dy: Real) -> PyResult<Self> {
        wrap(self.inner.translated(dx.0, dy.0))
    }
    /// Rotated by ``angle`` radians about ``center``.
    #[pyo3(signature = (angle, center = Xy((0.0, 0.0))), text_signature = "($self, angle, center=(0.0, 0.0))")]
    fn rotated(&self, angle: Real, center: Xy) -> PyResult<Self> {
        wrap(self.inner.rotated(angle.0, center.0 .0, center.0 .1))
    }
    /// Scaled by ``factor > 0`` about the origin: the spline of the scaled
    /// knots at tension ``σ/factor²`` (a fixed length × factor).
    fn scaled(&self, factor: Real) -> PyResult<Self> {
        wrap(self.inner.scaled(factor.0))
    }
    /// Mirror image in the x axis.
    fn mirrored(&self) -> PyResult<Self> {
        wrap(self.inner.mirrored())
    }
    /// The same curve traversed from its end (knots reversed; knot 0 stays
    /// first on a closed spline).
    fn reversed(&self) -> PyResult<Self> {
        wrap(self.inner.reversed())
    }
    /// The part on ``[a, b]`` (arc length from knot 0) as an open spline
    /// through ``x(a)``, the knots inside and ``x(b)``, its end tangents
    /// clamped, at the same σ (``model`` ``"tension"``; ``"free"`` and
    /// ``"length"`` stay): a minimum of that problem where this spline is one.
    fn subsegment(&self, a: Real, b: Real) -> PyResult<Self> {
        wrap(self.inner.subsegment(a.0, b.0))
    }
    /// The parts on ``[0, s]`` and ``[s, L]`` (see :meth:`subsegment`).
    fn split(&self, s: Real) -> PyResult<(Self, Self)> {
        let (a, b) = self.inner.split(s.0).map_err(py_err)?;
        Ok((a.into(), b.into()))
    }
    /// Draw into matplotlib axes and return them: see
    /// :func:`truespline.render.plot` (knots as dots, optional comb).
    #[pyo3(signature = (ax = None, **style))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        style: Option<&Bound<'py, pyo3::types::PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::curve::plot(slf.as_any(), ax, style)
    }
    fn __len__(&self) -> usize {
        self.inner.segments.len()
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let s = &slf.get().inner;
        let p = &s.problem;
        let tangents: Vec<f64> = p.tangents.iter().map(|t| t.unwrap_or(f64::NAN)).collect();
        let corners: Vec<usize> = (0..p.knots.len()).filter(|&k| p.corners[k]).collect();
        let (sigma_given, length) = match p.model {
            Model::Tension { sigma } => (Some(sigma), None),
            Model::FixedLength { length } => (None, Some(length)),
            _ => (None, None),
        };
        let segs: Vec<[f64; 6]> = s
            .segments
            .iter()
            .map(|c| {
                let a = c.start();
                [a.x, a.y, a.theta, c.kappa0(), c.dkappa0(), c.length()]
            })
            .collect();
        let f = py.import("truespline._core")?.getattr("_spline_from_state")?;
        let args = (
            (points(py, &p.knots), p.closed, tangents, corners, p.model.name(), sigma_given, length),
            segs,
            s.sigma,
            s.stable,
            s.status.name(),
            s.iterations,
            s.residual,
            s.switched,
            s.alternative.map(|m| m.name()),
            slf.get().fit.as_ref().map(|f| {
                let pieces: Vec<(f64, f64, f64)> =
                    f.pieces.iter().map(|p| (p.distance, p.point[0], p.point[1])).collect();
                (f.error, pieces, f.source_pieces, f.solves)
            }),
        )
            .into_pyobject(py)?;
        Ok((f, args))
    }
    fn __repr__(&self) -> String {
        let s = &self.inner;
        format!(
            "Spline({} knots, {}, model={:?}, status={:?}, sigma={:?}, length={:?}, bending_energy={:?}, stable={})",
            s.problem.knots.len(),
            if s.problem.closed { "closed" } else { "open" },
            s.problem.model.name(),
            s.status.name(),
            s.sigma,
            s.length(),
            s.bending_energy(),
            match s.stable {
                Some(true) => "True",
                Some(false) => "False",
                None => "None",
            }
        )
    }
}
