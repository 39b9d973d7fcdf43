//! Exceptions and argument conversion: every core error becomes one
//! exception class under `TruesplineError` (a `ValueError`); arguments of
//! the wrong kind raise `TypeError`. Values are checked in Rust, not here.

use pyo3::create_exception;
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyInt};
use truespline_core::{Error, Pose};

create_exception!(truespline, TruesplineError, PyValueError, "Base class of truespline's errors (a ValueError).");
create_exception!(truespline, NonFiniteError, TruesplineError, "An argument was NaN or infinite.");
create_exception!(truespline, OutOfRangeError, TruesplineError, "An argument was outside its domain.");
create_exception!(
    truespline,
    ArgumentError,
    TruesplineError,
    "An argument was missing, not applicable, of the wrong shape, or an unknown name."
);
create_exception!(
    truespline,
    SpecialFunctionError,
    TruesplineError,
    "A special function failed (a defect: please report)."
);

/// The exception for a core error, with its message.
pub(crate) fn py_err(e: Error) -> PyErr {
    let msg = e.to_string();
    match e {
        Error::NonFinite { .. } => NonFiniteError::new_err(msg),
        Error::OutOfRange { .. } | Error::OutOfBounds { .. } | Error::NoCurve(_) | Error::Overlap { .. } => {
            OutOfRangeError::new_err(msg)
        }
        Error::UnknownName { .. } | Error::Argument { .. } | Error::Knot { .. } => ArgumentError::new_err(msg),
        _ => SpecialFunctionError::new_err(msg),
    }
}

/// An [`OutOfRangeError`] with this message.
pub(crate) fn out_of_range(msg: String) -> PyErr {
    OutOfRangeError::new_err(msg)
}

/// An [`ArgumentError`] with this message (shapes and lengths of arrays).
pub(crate) fn argument_error(msg: String) -> PyErr {
    ArgumentError::new_err(msg)
}

/// An integer beyond the float range (about ±1.8e308) as the package's
/// error, not PyO3's `OverflowError`.
fn too_large(obj: &Bound<'_, PyAny>, name: &str) -> PyErr {
    let digits = obj.str().map(|s| s.to_string().len()).unwrap_or(0);
    OutOfRangeError::new_err(format!(
        "{name}: an integer of {digits} digits is out of range: expected a number within about ±1.8e308"
    ))
}

/// A real number (not a bool, not a string), else `TypeError` naming it;
/// an integer too large for a float is an [`OutOfRangeError`].
pub(crate) fn real(obj: &Bound<'_, PyAny>, name: &str, what: &str) -> PyResult<f64> {
    let wrong = || PyTypeError::new_err(format!("{name} must be {what}, got {obj}"));
    if obj.is_instance_of::<PyBool>() {
        return Err(wrong());
    }
    obj.extract::<f64>().map_err(|e| {
        if e.is_instance_of::<PyOverflowError>(obj.py()) {
            too_large(obj, name)
        } else {
            wrong()
        }
    })
}

/// A float argument of a method: as PyO3 converts it (ints, numpy
/// scalars, `__float__`), but an integer too large for a float raises
/// [`OutOfRangeError`] instead of `OverflowError`.
#[derive(Clone, Copy)]
pub(crate) struct Real(pub f64);

impl<'py> FromPyObject<'py> for Real {
    fn extract_bound(obj: &Bound<'py, PyAny>) -> PyResult<Self> {
        match obj.extract::<f64>() {
            Ok(v) => Ok(Real(v)),
            Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => Err(too_large(obj, "argument")),
            Err(e) => Err(e),
        }
    }
}

/// A point `(x, y)` from any sequence of two real numbers (not a string,
/// and not booleans): a `TypeError` naming the shape otherwise (pyo3 adds
/// the argument's name).
#[derive(Clone, Copy)]
pub(crate) struct Xy(pub (f64, f64));

impl<'py> FromPyObject<'py> for Xy {
    fn extract_bound(obj: &Bound<'py, PyAny>) -> PyResult<Self> {
        let wrong = || PyTypeError::new_err(format!("expected a point (x, y): a sequence of two numbers, got {obj}"));
        if obj.is_instance_of::<pyo3::types::PyString>() {
            return Err(wrong());
        }
        let items: Vec<Bound<'_, PyAny>> =
            obj.try_iter().map_err(|_| wrong())?.collect::<PyResult<_>>().map_err(|_| wrong())?;
        let [x, y] = items.as_slice() else { return Err(wrong()) };
        if x.is_instance_of::<PyBool>() || y.is_instance_of::<PyBool>() {
            return Err(wrong());
        }
        Ok(Xy((x.extract::<Real>()?.0, y.extract::<Real>()?.0)))
    }
}

/// A query tolerance: a finite number > 0 (`inf`, NaN and `-0.0` would
/// accept anything or nothing), else `OutOfRangeError`.
#[derive(Clone, Copy)]
pub(crate) struct Tol(pub f64);

impl<'py> FromPyObject<'py> for Tol {
    fn extract_bound(obj: &Bound<'py, PyAny>) -> PyResult<Self> {
        let v = obj.extract::<Real>()?.0;
        if v.is_finite() && v > 0.0 {
            Ok(Tol(v))
        } else {
            Err(out_of_range(format!("tol = {v} is out of range: expected a finite tol > 0")))
        }
    }
}

/// A pose `(x, y, theta)` from any sequence of three real numbers (radians);
/// finiteness is checked by the core.
pub(crate) fn pose(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Pose> {
    let wrong = || PyTypeError::new_err(format!("{name} must be three numbers (x, y, theta in radians), got {obj}"));
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(wrong());
    }
    let items: Vec<Bound<'_, PyAny>> =
        obj.try_iter().map_err(|_| wrong())?.collect::<PyResult<_>>().map_err(|_| wrong())?;
    let [x, y, t] = items.as_slice() else { return Err(wrong()) };
    let v = |o: &Bound<'_, PyAny>| real(o, name, "three numbers (x, y, theta in radians)");
    Ok(Pose::new(v(x)?, v(y)?, v(t)?))
}

/// An integer count in `lo..=hi` (not a bool): `TypeError` for another
/// kind, [`OutOfRangeError`] outside the range (however large).
pub(crate) fn count(obj: &Bound<'_, PyAny>, name: &'static str, lo: u64, hi: u64) -> PyResult<u64> {
    if obj.is_instance_of::<PyBool>() || !obj.is_instance_of::<PyInt>() {
        return Err(PyTypeError::new_err(format!("{name} must be an integer from {lo} to {hi}, got {}", obj.repr()?)));
    }
    match obj.extract::<i128>() {
        Ok(v) if (lo as i128..=hi as i128).contains(&v) => Ok(v as u64),
        _ => Err(py_err(Error::OutOfBounds {
            name,
            value: obj.extract::<f64>().unwrap_or(f64::INFINITY),
            lo: lo as f64,
            hi: hi as f64,
        })),
    }
}

/// A size argument (a count of samples or points) for the core to check:
/// `TypeError` for a non-integer or a bool, [`OutOfRangeError`] for a
/// negative one; one beyond `usize` becomes `usize::MAX`, which the core
/// refuses with its own limit.
pub(crate) fn size(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<usize> {
    if obj.is_instance_of::<PyBool>() || !obj.is_instance_of::<PyInt>() {
        return Err(PyTypeError::new_err(format!("{name} must be an integer, got {}", obj.repr()?)));
    }
    match obj.extract::<i128>() {
        Ok(v) if v < 0 => Err(OutOfRangeError::new_err(format!("{name} = {v} is out of range: expected a count >= 0"))),
        Ok(v) => Ok(usize::try_from(v).unwrap_or(usize::MAX)),
        Err(_) if obj.lt(0)? => Err(OutOfRangeError::new_err(format!("{name} is out of range: expected a count >= 0"))),
        Err(_) => Ok(usize::MAX),
    }
}

/// Adds the exception classes to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("TruesplineError", py.get_type::<TruesplineError>())?;
    m.add("NonFiniteError", py.get_type::<NonFiniteError>())?;
    m.add("OutOfRangeError", py.get_type::<OutOfRangeError>())?;
    m.add("ArgumentError", py.get_type::<ArgumentError>())?;
    m.add("SpecialFunctionError", py.get_type::<SpecialFunctionError>())?;
    Ok(())
}
