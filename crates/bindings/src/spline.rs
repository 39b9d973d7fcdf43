//! `Spline`: the spline through N knots, a `Curve` with the problem it
//! solves (knots, tangents, corners, model), how the solve ended, a fit's
//! report, the warm drag (`moved`) and its pickled form.

use crate::arrays::{points, shaped};
use crate::curve::{new_elastica, new_spline, PyElastica, PySpline};
use crate::errors::{argument_error, count, py_err, size, Real, Tol};
use crate::samples::PySamples;
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use truespline_solvers::{solve_spline_from, Model, SplineProblem};

impl PySpline {
    fn column<'py>(&self, py: Python<'py>, j: usize) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.inner.knot_data().iter().map(|k| k[j]).collect();
        let n = v.len();
        shaped(py, v, &[n])
    }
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
    fn segments(&self, py: Python<'_>) -> PyResult<Vec<Py<PyElastica>>> {
        self.inner.segments.iter().map(|&c| new_elastica(py, c)).collect()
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
    /// The spline with knot ``i`` moved to ``(x, y)``, solved warm from
    /// this one (the editor's drag).
    fn moved(&self, py: Python<'_>, i: &Bound<'_, PyAny>, x: Real, y: Real) -> PyResult<Py<PySpline>> {
        let p = &self.inner.problem;
        let i = count(i, "i", 0, (p.knots.len() - 1) as u64)? as usize;
        let mut knots = p.knots.clone();
        knots[i] = [x.0, y.0];
        let corners: Vec<usize> = (0..knots.len()).filter(|&k| p.corners[k]).collect();
        let q = SplineProblem::new(knots, p.closed, p.tangents.clone(), &corners, p.model).map_err(py_err)?;
        let prev = &self.inner;
        new_spline(py, py.allow_threads(|| solve_spline_from(&q, prev)), None)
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
            s.budget_spent,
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
    /// Splines are equal when they solve the same problem to the same curve.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.downcast::<PySpline>().is_ok_and(|o| *o.get().inner == *self.inner && o.get().fit == self.fit)
    }
}
