//! numpy in and out: scalar-or-array arguments evaluated element-wise with
//! the GIL released (in parallel for large arrays), and flat buffers
//! returned as shaped arrays.

use crate::errors::py_err;
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use rayon::prelude::*;
use truespline_core::Error;

/// Arrays at least this long are evaluated on all cores.
pub(crate) const PARALLEL_MIN: usize = 8192;

/// An argument as a float64 array (copy) and its shape, or a scalar.
enum Arg {
    Scalar(f64),
    Array(Vec<f64>, Vec<usize>),
}

fn arg(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Arg> {
    if let Ok(v) = obj.extract::<f64>() {
        return Ok(Arg::Scalar(v));
    }
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj, "float64")).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!("{name} must be a number or an array of numbers"))
    })?;
    let arr: PyReadonlyArrayDyn<f64> = arr.extract()?;
    Ok(Arg::Array(arr.as_array().iter().copied().collect(), arr.shape().to_vec()))
}

/// Apply `f` to every element of `s`, writing `width` outputs each; GIL
/// released. Scalar in, scalar (`width` 1) or 1-d array out; an array of
/// shape `S` gives shape `S` (`width` 1) or `S + (width,)`. An argument
/// whose result is not finite (the analytic extension of a curve far past
/// its end overflows) is refused, never returned as NaN or inf.
pub(crate) fn map_values<'py, F>(
    py: Python<'py>,
    s: &Bound<'py, PyAny>,
    name: &'static str,
    width: usize,
    f: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(f64, &mut [f64]) -> Result<(), Error> + Sync + Send,
{
    let f = move |v: f64, o: &mut [f64]| -> Result<(), Error> {
        f(v, o)?;
        if o.iter().all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(Error::OutOfRange {
                name,
                value: v,
                expected: "a value where the result is finite in double precision",
            })
        }
    };
    match arg(s, name)? {
        Arg::Scalar(v) => {
            let mut out = vec![0.0; width];
            f(v, &mut out).map_err(py_err)?;
            if width == 1 {
                Ok(out[0].into_pyobject(py)?.into_any())
            } else {
                Ok(out.into_pyarray(py).into_any())
            }
        }
        Arg::Array(vals, mut shape) => {
            let out = py
                .allow_threads(|| {
                    let mut out = vec![0.0; vals.len() * width];
                    let run = |(v, o): (&f64, &mut [f64])| f(*v, o);
                    if vals.len() >= PARALLEL_MIN {
                        vals.par_iter().zip(out.par_chunks_mut(width)).try_for_each(run)?;
                    } else {
                        vals.iter().zip(out.chunks_mut(width)).try_for_each(run)?;
                    }
                    Ok(out)
                })
                .map_err(py_err)?;
            if width > 1 {
                shape.push(width);
            }
            Ok(shaped(py, out, &shape).into_any())
        }
    }
}

/// `values` (row-major) as an array of `shape`.
pub(crate) fn shaped<'py, T: numpy::Element>(
    py: Python<'py>,
    values: Vec<T>,
    shape: &[usize],
) -> Bound<'py, PyArrayDyn<T>> {
    ArrayD::from_shape_vec(IxDyn(shape), values).expect("the caller sizes values to the shape").into_pyarray(py)
}

/// Points as an (n, 2) array.
pub(crate) fn points<'py>(py: Python<'py>, pts: &[[f64; 2]]) -> Bound<'py, PyArrayDyn<f64>> {
    shaped(py, pts.iter().flatten().copied().collect(), &[pts.len(), 2])
}
