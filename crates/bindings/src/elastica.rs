//! `Elastica`: one segment in closed form, a `Curve` with the segment's own
//! data (σ, κ0, κ0', its Euler class and period) and its pickled form.

use crate::arrays::{map_values, PARALLEL_MIN};
use crate::curve::{PyCurve, PyElastica, Shape};
use crate::errors::{py_err, size, Real};
use crate::samples::PySamples;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use rayon::prelude::*;
use truespline_core::{CurveState, Elastica, Error, Pose, MAX_SAMPLES};

/// A hash of floats that agrees with `==`: `-0.0` hashes as `0.0` (NaN
/// never compares equal, so its hash is free). FNV-1a over the bits.
pub(crate) fn hash_f64s(values: &[f64]) -> u64 {
    values.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, v| {
        let v = if *v == 0.0 { 0.0 } else { *v };
        (h ^ v.to_bits()).wrapping_mul(0x0100_0000_01b3)
    })
}

impl PyElastica {
    /// The seven numbers that make the curve, in the constructor's order.
    fn data(c: &Elastica) -> [f64; 7] {
        let p = c.start();
        [c.sigma(), c.kappa0(), c.dkappa0(), c.length(), p.x, p.y, p.theta]
    }
}

#[pymethods]
impl PyElastica {
    #[new]
    #[pyo3(
        signature = (sigma, kappa0, dkappa0, length, x0 = Real(0.0), y0 = Real(0.0), theta0 = Real(0.0)),
        text_signature = "(sigma, kappa0, dkappa0, length, x0=0.0, y0=0.0, theta0=0.0)"
    )]
    fn new(
        sigma: Real,
        kappa0: Real,
        dkappa0: Real,
        length: Real,
        x0: Real,
        y0: Real,
        theta0: Real,
    ) -> PyResult<(Self, PyCurve)> {
        let start = Pose::new(x0.0, y0.0, theta0.0);
        let c = Elastica::new_checked(start, sigma.0, kappa0.0, dkappa0.0, length.0).map_err(py_err)?;
        Ok((PyElastica { inner: c }, PyCurve::from(Shape::Segment(c))))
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
        let found = self.inner.curvature_extrema().map_err(py_err)?;
        Ok(found.into_iter().map(|e| (e.s, e.kappa, e.is_max)).collect())
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let args = PyTuple::new(slf.py(), Self::data(&slf.get().inner))?;
        Ok((slf.get_type().into_any(), args))
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.downcast::<PyElastica>().is_ok_and(|o| o.get().inner == self.inner)
    }
    fn __hash__(&self) -> u64 {
        hash_f64s(&Self::data(&self.inner))
    }
    fn __repr__(&self) -> String {
        let [sigma, kappa0, dkappa0, length, x0, y0, theta0] = Self::data(&self.inner);
        // `{:?}`: the shortest round-trip form, exponent for tiny and huge values.
        format!(
            "Elastica(sigma={sigma:?}, kappa0={kappa0:?}, dkappa0={dkappa0:?}, length={length:?}, x0={x0:?}, \
             y0={y0:?}, theta0={theta0:?})"
        )
    }
}
