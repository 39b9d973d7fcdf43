//! `Problem`: one two-pose problem in Python, validated on construction
//! by the solvers' [`Problem::new`].

use crate::elastica::hash_f64s;
use crate::errors::{count, pose, py_err, real};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use truespline_core::Pose;
use truespline_solvers::{Model, Problem, MAX_PERIODS};

/// One two-pose problem (see :func:`truespline.solve`).
///
/// ``Problem(start, end, model="tension", sigma=None, length=None,
/// periods=1)``: from ``start = (x, y, θ)`` to ``end`` (radians) under
/// ``model`` (``truespline.MODELS``): ``"tension"`` needs ``sigma ≥ 0``,
/// ``"length"`` the total ``length``; solutions of at most ``periods``
/// periods of κ. Validated on construction.
#[pyclass(frozen, eq, name = "Problem", module = "truespline")]
#[derive(Clone, PartialEq)]
pub(crate) struct PyProblem {
    pub(crate) inner: Problem,
}

fn pose_tuple(p: Pose) -> (f64, f64, f64) {
    (p.x, p.y, p.theta)
}

#[pymethods]
impl PyProblem {
    #[new]
    #[pyo3(signature = (start, end, model = "tension", sigma = None, length = None, periods = None))]
    fn new(
        start: &Bound<'_, PyAny>,
        end: &Bound<'_, PyAny>,
        model: &str,
        sigma: Option<&Bound<'_, PyAny>>,
        length: Option<&Bound<'_, PyAny>>,
        periods: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let (a, b) = (pose(start, "start")?, pose(end, "end")?);
        let sigma = sigma.map(|v| real(v, "sigma", "a number >= 0")).transpose()?;
        let length = length.map(|v| real(v, "length", "a number >= the chord")).transpose()?;
        let periods = match periods {
            Some(p) => count(p, "periods", 1, MAX_PERIODS.into())? as u32,
            None => 1,
        };
        let model = Model::new(model, sigma, length).map_err(py_err)?;
        Problem::new(a, b, model, periods).map(|inner| PyProblem { inner }).map_err(py_err)
    }
    /// Start pose ``(x, y, theta)``.
    #[getter]
    fn start(&self) -> (f64, f64, f64) {
        pose_tuple(self.inner.start)
    }
    /// End pose ``(x, y, theta)``.
    #[getter]
    fn end(&self) -> (f64, f64, f64) {
        pose_tuple(self.inner.end)
    }
    /// The model's name, one of ``truespline.MODELS``.
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.model.name()
    }
    /// Tension σ (model ``"tension"``), else None.
    #[getter]
    fn sigma(&self) -> Option<f64> {
        match self.inner.model {
            Model::Tension { sigma } => Some(sigma),
            _ => None,
        }
    }
    /// Total length (model ``"length"``), else None.
    #[getter]
    fn length(&self) -> Option<f64> {
        match self.inner.model {
            Model::FixedLength { length } => Some(length),
            _ => None,
        }
    }
    /// Longest solution in periods of κ.
    #[getter]
    fn periods(&self) -> u32 {
        self.inner.periods
    }
    /// Whether its solutions carry a stability verdict (free and fixed length).
    #[getter]
    fn has_stability(&self) -> bool {
        self.inner.model.has_stability()
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let p = slf.get();
        let args = (p.start(), p.end(), p.model(), p.sigma(), p.length(), p.periods()).into_pyobject(slf.py())?;
        Ok((slf.get_type().into_any(), args))
    }
    pub(crate) fn __hash__(&self) -> u64 {
        let (a, b) = (self.inner.start, self.inner.end);
        let param = self.sigma().or(self.length()).unwrap_or(0.0);
        hash_f64s(&[a.x, a.y, a.theta, b.x, b.y, b.theta, param, self.inner.periods.into()])
            ^ (self.model().len() as u64)
    }
    fn __repr__(&self) -> String {
        let param = match self.inner.model {
            Model::Tension { sigma } => format!(", sigma={sigma:?}"),
            Model::FixedLength { length } => format!(", length={length:?}"),
            _ => String::new(),
        };
        format!(
            "Problem(start={:?}, end={:?}, model={:?}{param}, periods={})",
            self.start(),
            self.end(),
            self.model(),
            self.inner.periods
        )
    }
}
