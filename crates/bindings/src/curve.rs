//! The curve: `Elastica` (one segment in closed form), its `Samples`, and
//! the Jacobi elliptic functions and complete integrals it is built on.

use crate::arrays::{map_values, points, shaped, PARALLEL_MIN};
use crate::errors::{py_err, size, Real, Tol, Xy};
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use rayon::prelude::*;
use truespline_core::{CurveState, Elastica, Error, JacobiParam, Pose, MAX_SAMPLES};
use truespline_geometry::{Cached, CurvatureBounds, StateCache, SEGMENT_LEVELS};

/// A hash of floats that agrees with `==`: `-0.0` hashes as `0.0` (NaN
/// never compares equal, so its hash is free). FNV-1a over the bits.
pub(crate) fn hash_f64s(values: &[f64]) -> u64 {
    values.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, v| {
        let v = if *v == 0.0 { 0.0 } else { *v };
        (h ^ v.to_bits()).wrapping_mul(0x0100_0000_01b3)
    })
}

/// One plane elastic curve segment with tension σ, in closed form.
///
/// ``Elastica(sigma, kappa0, dkappa0, length, x0=0, y0=0, theta0=0)``: the
/// curve with ``κ'' + κ³/2 − σκ/2 = 0`` (Brunnett–Wendt eq. 3), start point
/// ``(x0, y0)``, start tangent angle ``theta0`` (radians), ``κ(0) = kappa0``,
/// ``κ'(0) = dkappa0`` and arc length ``length ≥ 0``.
#[pyclass(frozen, name = "Elastica", module = "truespline")]
#[derive(Clone)]
pub(crate) struct PyElastica {
    pub(crate) inner: Elastica,
    /// States kept across this curve's geometry queries.
    states: StateCache,
}

impl From<Elastica> for PyElastica {
    fn from(inner: Elastica) -> Self {
        PyElastica { inner, states: StateCache::new(SEGMENT_LEVELS) }
    }
}

impl PyElastica {
    /// The curve as the geometry queries read it (through its state
    /// cache), and its curvature bounds.
    pub(crate) fn query(&self) -> (Cached<'_, Elastica>, CurvatureBounds) {
        (self.states.with(&self.inner), CurvatureBounds::of_elastica([&self.inner]))
    }
}

/// `truespline.render.plot(curve, ax, **style)`: matplotlib lives in Python.
pub(crate) fn plot<'py>(
    curve: &Bound<'py, PyAny>,
    ax: Option<&Bound<'py, PyAny>>,
    style: Option<&Bound<'py, pyo3::types::PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = curve.py().import("truespline.render")?.getattr("plot")?;
    f.call((curve, ax), style)
}

fn wrap(r: Result<Elastica, Error>) -> PyResult<PyElastica> {
    r.map(PyElastica::from).map_err(py_err)
}

/// Uniform arc-length samples of a curve: arrays ``s, x, y, theta, kappa,
/// dkappa, energy`` and ``points`` (n × 2).
#[pyclass(frozen, name = "Samples", module = "truespline")]
pub(crate) struct PySamples {
    pub(crate) states: Vec<CurveState>,
}

impl PySamples {
    fn field<'py>(&self, py: Python<'py>, f: fn(&CurveState) -> f64) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.states.iter().map(f).collect();
        let n = v.len();
        shaped(py, v, &[n])
    }
}

#[pymethods]
impl PySamples {
    #[getter]
    fn s<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.s)
    }
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.x)
    }
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.y)
    }
    #[getter]
    fn theta<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.theta)
    }
    #[getter]
    fn kappa<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.kappa)
    }
    #[getter]
    fn dkappa<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.dkappa)
    }
    #[getter]
    fn energy<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        self.field(py, |c| c.energy)
    }
    /// Points as an (n, 2) array.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.states.iter().flat_map(|c| [c.x, c.y]).collect();
        shaped(py, v, &[self.states.len(), 2])
    }
    fn __len__(&self) -> usize {
        self.states.len()
    }
    fn __repr__(&self) -> String {
        format!("Samples(n={})", self.states.len())
    }
}

#[pymethods]
impl PyElastica {
    #[new]
    #[pyo3(
        signature = (sigma, kappa0, dkappa0, length, x0 = Real(0.0), y0 = Real(0.0), theta0 = Real(0.0)),
        text_signature = "(sigma, kappa0, dkappa0, length, x0=0.0, y0=0.0, theta0=0.0)"
    )]
    fn new(sigma: Real, kappa0: Real, dkappa0: Real, length: Real, x0: Real, y0: Real, theta0: Real) -> PyResult<Self> {
        wrap(Elastica::new_checked(Pose::new(x0.0, y0.0, theta0.0), sigma.0, kappa0.0, dkappa0.0, length.0))
    }

    /// Tension σ.
    #[getter]
    fn sigma(&self) -> f64 {
        self.inner.sigma()
    }
    /// κ(0).
    #[getter]
    fn kappa0(&self) -> f64 {
        self.inner.kappa0()
    }
    /// κ'(0).
    #[getter]
    fn dkappa0(&self) -> f64 {
        self.inner.dkappa0()
    }
    /// Arc length L.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }
    /// Start pose ``(x0, y0, theta0)``, angle in radians.
    #[getter]
    fn start(&self) -> (f64, f64, f64) {
        let p = self.inner.start();
        (p.x, p.y, p.theta)
    }
    /// End pose ``(x, y, theta)`` at s = L.
    #[getter]
    fn end(&self) -> (f64, f64, f64) {
        let e = self.inner.end();
        (e.x, e.y, e.theta)
    }
    /// Euler class: ``"line"``, ``"circle"``, ``"non_inflectional"``,
    /// ``"borderline"`` or ``"inflectional"`` (BW Theorem 2).
    #[getter]
    fn regime(&self) -> &'static str {
        self.inner.regime().name()
    }
    /// Whether κ changes sign on the extended curve, ``κ_m² > 2σ``.
    #[getter]
    fn inflectional(&self) -> bool {
        self.inner.is_inflectional()
    }
    /// ``κ_m`` with ``κ_m² = σ + sqrt(4κ0'² + (κ0² − σ)²)`` (BW Thm 2, supplement to Thm 7).
    #[getter]
    fn kappa_m(&self) -> f64 {
        self.inner.kappa_m()
    }
    /// Jacobi parameter m: ``k²`` (BW eq. 5) or ``1/k²`` (BW eq. 6).
    #[getter]
    fn parameter(&self) -> f64 {
        self.inner.parameter()
    }
    /// Elliptic modulus ``sqrt(parameter)``.
    #[getter]
    fn modulus(&self) -> f64 {
        self.inner.modulus()
    }
    /// Period T of κ (BW appendix); ``inf`` for line and borderline.
    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }
    /// Length in periods, L/T.
    #[getter]
    fn periods(&self) -> f64 {
        self.inner.periods()
    }
    /// ``∫₀ᴸ κ² ds``.
    #[getter]
    fn bending_energy(&self) -> f64 {
        self.inner.bending_energy()
    }
    /// ``∫₀ᴸ (κ² + σ) ds`` (BW eq. 1).
    #[getter]
    fn total_energy(&self) -> f64 {
        self.inner.total_energy()
    }

    /// Curvature κ(s); ``s`` scalar or array, same shape out.
    fn kappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = c.state(v)?.kappa;
            Ok(())
        })
    }
    /// κ'(s).
    fn dkappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = c.state(v)?.dkappa;
            Ok(())
        })
    }
    /// Tangent angle θ(s) = θ0 + ψ(s), radians, continuous.
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = c.state(v)?.theta;
            Ok(())
        })
    }
    /// Turning angle ψ(s) = ∫₀ˢ κ = θ(s) − θ0.
    fn psi<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        let t0 = c.start().theta;
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = c.state(v)?.theta - t0;
            Ok(())
        })
    }
    /// Energy function E(s) = ∫₀ˢ κ².
    fn energy<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| {
            o[0] = c.state(v)?.energy;
            Ok(())
        })
    }
    /// Point x(s): shape ``s.shape + (2,)``.
    fn point<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 2, move |v, o| {
            let st = c.state(v)?;
            o[0] = st.x;
            o[1] = st.y;
            Ok(())
        })
    }
    /// All of it at once: shape ``s.shape + (6,)`` with columns
    /// ``x, y, theta, kappa, dkappa, energy``.
    fn evaluate<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 6, move |v, o| {
            let st = c.state(v)?;
            o.copy_from_slice(&[st.x, st.y, st.theta, st.kappa, st.dkappa, st.energy]);
            Ok(())
        })
    }

    /// ``n ≥ 2`` samples uniformly spaced in arc length.
    fn sample(&self, py: Python<'_>, n: &Bound<'_, PyAny>) -> PyResult<PySamples> {
        let n = size(n, "n")?;
        let c = self.inner;
        let states = py
            .allow_threads(|| -> Result<Vec<CurveState>, Error> {
                // Out-of-range n is the core's error, before any chunk is allocated.
                if !(PARALLEL_MIN..=MAX_SAMPLES).contains(&n) {
                    return c.sample(n);
                }
                let chunks: Vec<_> = (0..n).step_by(PARALLEL_MIN).map(|a| a..(a + PARALLEL_MIN).min(n)).collect();
                let parts: Result<Vec<_>, _> = chunks.into_par_iter().map(|r| c.sample_range(n, r)).collect();
                Ok(parts?.concat())
            })
            .map_err(py_err)?;
        Ok(PySamples { states })
    }
    /// Arc lengths of the inflection points in [0, L] (zeros of κ).
    fn inflection_points(&self) -> PyResult<Vec<f64>> {
        self.inner.inflection_points().map_err(py_err)
    }
    /// Curvature extrema in [0, L] as ``(s, kappa, is_max)`` tuples.
    fn curvature_extrema(&self) -> PyResult<Vec<(f64, f64, bool)>> {
        Ok(self.inner.curvature_extrema().map_err(py_err)?.into_iter().map(|e| (e.s, e.kappa, e.is_max)).collect())
    }
    /// Exact bounding box ``(x_min, y_min, x_max, y_max)``.
    fn bounding_box(&self) -> PyResult<(f64, f64, f64, f64)> {
        let b = self.inner.bounding_box().map_err(py_err)?;
        Ok((b.x_min, b.y_min, b.x_max, b.y_max))
    }

    /// Moved by ``(dx, dy)``.
    fn translated(&self, dx: Real, dy: Real) -> PyResult<Self> {
        wrap(self.inner.translated(dx.0, dy.0))
    }
    /// Rotated by ``angle`` radians about ``center``.
    #[pyo3(signature = (angle, center = Xy((0.0, 0.0))), text_signature = "($self, angle, center=(0.0, 0.0))")]
    fn rotated(&self, angle: Real, center: Xy) -> PyResult<Self> {
        wrap(self.inner.rotated(angle.0, center.0 .0, center.0 .1))
    }
    /// Scaled by ``factor > 0`` about the origin (σ → σ/factor²).
    fn scaled(&self, factor: Real) -> PyResult<Self> {
        wrap(self.inner.scaled(factor.0))
    }
    /// Mirror image in the x axis.
    fn mirrored(&self) -> PyResult<Self> {
        wrap(self.inner.mirrored())
    }
    /// Same point set traversed from the end.
    fn reversed(&self) -> PyResult<Self> {
        wrap(self.inner.reversed())
    }
    /// The part on ``[a, b]``.
    fn subsegment(&self, a: Real, b: Real) -> PyResult<Self> {
        wrap(self.inner.subsegment(a.0, b.0))
    }
    /// Split at arc length ``s`` into two segments.
    fn split(&self, s: Real) -> PyResult<(Self, Self)> {
        let (a, b) = self.inner.split(s.0).map_err(py_err)?;
        Ok((a.into(), b.into()))
    }

    /// Draw into matplotlib axes and return them: see
    /// :func:`truespline.render.plot`.
    #[pyo3(signature = (ax = None, **style))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        style: Option<&Bound<'py, pyo3::types::PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        plot(slf.as_any(), ax, style)
    }

    /// Cubic Bézier control points, shape (n, 4, 2), within distance ``tol``.
    #[pyo3(signature = (tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_bezier<'py>(&self, py: Python<'py>, tol: Real) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.inner;
        let path = py.allow_threads(|| truespline_output::fit_bezier(&c, tol.0)).map_err(py_err)?;
        let v: Vec<f64> = path.segments.iter().flat_map(|b| b.p.into_iter().flatten()).collect();
        Ok(shaped(py, v, &[path.segments.len(), 4, 2]))
    }
    /// SVG path data (``M … C …``) of the Bézier fit within ``tol``, in the
    /// curve's coordinates (y up).
    #[pyo3(signature = (tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, tol=1e-06)")]
    fn to_svg_path(&self, py: Python<'_>, tol: Real) -> PyResult<String> {
        let c = self.inner;
        let path = py.allow_threads(|| truespline_output::fit_bezier(&c, tol.0)).map_err(py_err)?;
        Ok(truespline_output::svg_path_data(&path))
    }
    /// The globally nearest point of the curve to ``point``: ``(s, distance,
    /// (x, y))``, within ``tol`` (default 1e-12 of the size of the problem)
    /// of the least distance (branch and bound on the 1-Lipschitz distance).
    #[pyo3(signature = (point, tol = None))]
    fn nearest(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<(f64, f64, (f64, f64))> {
        let (c, b) = self.query();
        crate::geometry::nearest_point(py, &c, b, point.0, tol.map(|t| t.0))
    }
    /// Distance of each point of an ``(n, 2)`` array to the curve: ``(n,)``.
    #[pyo3(signature = (points, tol = None))]
    fn distance<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        tol: Option<Tol>,
    ) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let (c, b) = self.query();
        crate::geometry::distances(py, &c, b, points, tol.map(|t| t.0))
    }
    /// Every point where the curve meets the line through ``point`` along
    /// ``direction``: ``[(s, t, (x, y))]`` sorted by ``s`` (``t`` the signed
    /// position along the line from ``point``), tangencies included.
    #[pyo3(signature = (point, direction, tol = None))]
    fn intersect_line(
        &self,
        py: Python<'_>,
        point: Xy,
        direction: Xy,
        tol: Option<Tol>,
    ) -> PyResult<crate::geometry::Hits> {
        let (c, b) = self.query();
        let (p, d) = (point.0, direction.0);
        crate::geometry::line_hits(py, &c, b, p, d, tol.map(|t| t.0))
    }
    /// Every intersection with ``other`` (an ``Elastica`` or a ``Spline``):
    /// ``[(s, t, (x, y))]``, ``s`` on this curve, ``t`` on ``other``.
    #[pyo3(signature = (other, tol = None))]
    fn intersections(
        &self,
        py: Python<'_>,
        other: &Bound<'_, PyAny>,
        tol: Option<Tol>,
    ) -> PyResult<crate::geometry::Hits> {
        let (c, b) = self.query();
        crate::geometry::intersections_with(py, &c, b, other, tol.map(|t| t.0))
    }
    /// The arc length of ``point``, a point on the curve (within ``tol``,
    /// default 1e-9 of its length; else :class:`OutOfRangeError`).
    #[pyo3(signature = (point, tol = None))]
    fn s_at_point(&self, py: Python<'_>, point: Xy, tol: Option<Tol>) -> PyResult<f64> {
        let (c, b) = self.query();
        crate::geometry::s_at(py, &c, b, point.0, tol.map(|t| t.0))
    }
    /// The curve split at ``points`` on it: the pieces between them, in order.
    #[pyo3(signature = (points, tol = None))]
    fn split_at_points(&self, py: Python<'_>, points: Vec<Xy>, tol: Option<Tol>) -> PyResult<Vec<Self>> {
        let (q, b) = self.query();
        let c = self.inner;
        let mut cuts = vec![0.0, c.length()];
        for p in points {
            cuts.push(crate::geometry::s_at(py, &q, b, p.0, tol.map(|t| t.0))?);
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|x, y| (*x - *y).abs() <= 1e-12 * c.length().max(1.0));
        cuts.windows(2).map(|w| wrap(c.subsegment(w[0], w[1]))).collect()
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
    #[pyo3(signature = (d, tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, d, tol=1e-06)")]
    fn offset<'py>(
        &self,
        py: Python<'py>,
        d: Real,
        tol: Real,
    ) -> PyResult<(Vec<Bound<'py, PyArrayDyn<f64>>>, crate::geometry::Hits1)> {
        let (dk, c) = (self.query().1.dkappa, &self.inner);
        crate::geometry::offset_of(py, c, d.0, || truespline_output::offset(c, d.0, dk, tol.0))
    }
    /// The points where the curve crosses itself: ``[(s, t, (x, y))]`` with ``s < t``.
    #[pyo3(signature = (tol = None))]
    fn self_intersections(&self, py: Python<'_>, tol: Option<Tol>) -> PyResult<crate::geometry::Hits> {
        let (c, b) = self.query();
        crate::geometry::curve_hits(py, &c, b, &c, b, Some(false), tol.map(|t| t.0))
    }
    /// Draw the Bézier fit within ``tol`` into a fontTools pen (``moveTo``,
    /// ``curveTo`` per piece, ``endPath``); the piece count depends only on
    /// the curve and ``tol``.
    #[pyo3(signature = (pen, tol = Real(truespline_output::BEZIER_TOL)), text_signature = "($self, pen, tol=1e-06)")]
    fn draw(&self, py: Python<'_>, pen: &Bound<'_, PyAny>, tol: Real) -> PyResult<()> {
        let c = self.inner;
        let path = py.allow_threads(|| truespline_output::fit_bezier(&c, tol.0)).map_err(py_err)?;
        crate::pen::draw(pen, &path, false)
    }
    /// ``n ≥ 2`` points at equal arc-length spacing, shape (n, 2).
    fn to_polyline<'py>(&self, py: Python<'py>, n: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let n = size(n, "n")?;
        let pts = truespline_output::polyline(&self.inner, n).map_err(py_err)?;
        Ok(points(py, &pts))
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let c = slf.get().inner;
        let p = c.start();
        let args = PyTuple::new(slf.py(), [c.sigma(), c.kappa0(), c.dkappa0(), c.length(), p.x, p.y, p.theta])?;
        Ok((slf.get_type().into_any(), args))
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.downcast::<PyElastica>().map(|o| o.get().inner == self.inner).unwrap_or(false)
    }
    fn __hash__(&self) -> u64 {
        let c = self.inner;
        let p = c.start();
        hash_f64s(&[c.sigma(), c.kappa0(), c.dkappa0(), c.length(), p.x, p.y, p.theta])
    }
    fn __repr__(&self) -> String {
        let c = self.inner;
        let p = c.start();
        format!(
            // `{:?}`: the shortest round-trip form, exponent for tiny and huge values.
            "Elastica(sigma={:?}, kappa0={:?}, dkappa0={:?}, length={:?}, x0={:?}, y0={:?}, theta0={:?})",
            c.sigma(),
            c.kappa0(),
            c.dkappa0(),
            c.length(),
            p.x,
            p.y,
            p.theta
        )
    }
}

/// Jacobi elliptic functions for parameter ``m ∈ [0, 1]`` (pass ``mc = 1 − m``
/// for precision near 1): returns ``(sn, cn, dn, am, d)`` where
/// ``d = D(am u | m) = ∫₀ᵘ sn²`` (DLMF 19.2.6). ``u`` scalar or array.
#[pyfunction]
#[pyo3(signature = (u, m, mc = None))]
pub(crate) fn jacobi<'py>(
    py: Python<'py>,
    u: &Bound<'py, PyAny>,
    m: Real,
    mc: Option<Real>,
) -> PyResult<Bound<'py, PyTuple>> {
    let (m, mc) = (m.0, mc.map(|v| v.0));
    let p = JacobiParam::new(m, mc.unwrap_or(1.0 - m)).map_err(py_err)?;
    let all = map_values(py, u, "u", 5, move |v, o| {
        let j = p.eval(v)?;
        o.copy_from_slice(&[j.sn, j.cn, j.dn, j.am, j.d]);
        Ok(())
    })?;
    let np = py.import("numpy")?;
    let parts = np.call_method1("moveaxis", (all, -1, 0))?;
    let list: Vec<Bound<'py, PyAny>> = (0..5).map(|i| parts.get_item(i)).collect::<PyResult<_>>()?;
    let list = if u.extract::<f64>().is_ok() {
        list.into_iter().map(|a| a.call_method0("item")).collect::<PyResult<Vec<_>>>()?
    } else {
        list
    };
    PyTuple::new(py, list)
}

/// Complete integrals ``(K(m), D(m))`` with ``D = (K − E)/m``; ``E = K − m D``;
/// ``m < 1`` (both are infinite at ``m = 1``, ``mc = 0``: refused).
#[pyfunction]
#[pyo3(signature = (m, mc = None))]
pub(crate) fn complete_integrals(m: Real, mc: Option<Real>) -> PyResult<(f64, f64)> {
    let (m, mc) = (m.0, mc.map(|v| v.0));
    JacobiParam::new(m, mc.unwrap_or(1.0 - m)).and_then(|p| p.complete_integrals()).map_err(py_err)
}
