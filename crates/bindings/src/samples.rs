//! `Samples`: the states at many arc lengths of a curve, as numpy columns.

use crate::arrays::shaped;
use numpy::PyArrayDyn;
use pyo3::prelude::*;
use truespline_core::CurveState;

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
