//! The Jacobi elliptic functions and complete integrals the curves are
//! built on, for Python (tests and the report check them against mpmath).

use crate::arrays::map_values;
use crate::errors::{py_err, Real};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use truespline_core::JacobiParam;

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
