//! Python bindings: the private module `truespline._core`.
//!
//! Thin frozen wrappers over the Rust types. Array arguments take anything
//! numpy can turn into float64 and keep their shape (scalar in, scalar out);
//! evaluation runs with the GIL released, in parallel for large arrays.
//! Every core error maps to one exception class under `TruesplineError`,
//! which subclasses `ValueError`.

use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{IntoPyArray, PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use rayon::prelude::*;
use truespline_core::{CurveState, Elastica, Error, JacobiParam, Pose};

create_exception!(truespline, TruesplineError, PyValueError, "Base class of truespline's errors (a ValueError).");
create_exception!(truespline, NonFiniteError, TruesplineError, "An argument was NaN or infinite.");
create_exception!(truespline, OutOfRangeError, TruesplineError, "An argument was outside its domain.");
create_exception!(
    truespline,
    SpecialFunctionError,
    TruesplineError,
    "A special function failed (a defect: please report)."
);

fn py_err(e: Error) -> PyErr {
    let msg = e.to_string();
    match e {
        Error::NonFinite { .. } => NonFiniteError::new_err(msg),
        Error::OutOfRange { .. } | Error::NoCurve(_) => OutOfRangeError::new_err(msg),
        _ => SpecialFunctionError::new_err(msg),
    }
}

/// Arrays at least this long are evaluated on all cores.
const PARALLEL_MIN: usize = 8192;

/// `s` as a float64 array (copy) and its shape, or a scalar.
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

/// Apply `f` to every element of `s`, writing `width` outputs each; GIL released.
fn map_values<'py, F>(
    py: Python<'py>,
    s: &Bound<'py, PyAny>,
    name: &str,
    width: usize,
    f: F,
) -> PyResult<Bound<'py, PyAny>>
where
    F: Fn(f64, &mut [f64]) -> Result<(), Error> + Sync + Send,
{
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
            let arr = ArrayD::from_shape_vec(IxDyn(&shape), out).expect("shape matches length");
            Ok(arr.into_pyarray(py).into_any())
        }
    }
}

/// One plane elastic curve segment with tension σ, in closed form.
///
/// ``Elastica(sigma, kappa0, dkappa0, length, x0=0, y0=0, theta0=0)``: the
/// curve with ``κ'' + κ³/2 − σκ/2 = 0`` (Brunnett–Wendt eq. 3), start point
/// ``(x0, y0)``, start tangent angle ``theta0`` (radians), ``κ(0) = kappa0``,
/// ``κ'(0) = dkappa0`` and arc length ``length ≥ 0``.
#[pyclass(frozen, name = "Elastica", module = "truespline")]
#[derive(Clone)]
struct PyElastica {
    inner: Elastica,
}

fn wrap(r: Result<Elastica, Error>) -> PyResult<PyElastica> {
    r.map(|inner| PyElastica { inner }).map_err(py_err)
}

/// Uniform arc-length samples of a curve: arrays ``s, x, y, theta, kappa,
/// dkappa, energy`` and ``points`` (n × 2).
#[pyclass(frozen, name = "Samples", module = "truespline")]
struct PySamples {
    states: Vec<CurveState>,
}

impl PySamples {
    fn field<'py>(&self, py: Python<'py>, f: fn(&CurveState) -> f64) -> Bound<'py, PyArrayDyn<f64>> {
        let v: Vec<f64> = self.states.iter().map(f).collect();
        ArrayD::from_shape_vec(IxDyn(&[v.len()]), v).expect("1-d").into_pyarray(py)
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
        ArrayD::from_shape_vec(IxDyn(&[self.states.len(), 2]), v).expect("n x 2").into_pyarray(py)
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
    #[pyo3(signature = (sigma, kappa0, dkappa0, length, x0 = 0.0, y0 = 0.0, theta0 = 0.0))]
    fn new(sigma: f64, kappa0: f64, dkappa0: f64, length: f64, x0: f64, y0: f64, theta0: f64) -> PyResult<Self> {
        wrap(Elastica::new(Pose::new(x0, y0, theta0), sigma, kappa0, dkappa0, length))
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
        map_values(py, s, "s", 1, move |v, o| Ok(o[0] = c.state(v)?.kappa))
    }
    /// κ'(s).
    fn dkappa<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| Ok(o[0] = c.state(v)?.dkappa))
    }
    /// Tangent angle θ(s) = θ0 + ψ(s), radians, continuous.
    fn theta<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| Ok(o[0] = c.state(v)?.theta))
    }
    /// Turning angle ψ(s) = ∫₀ˢ κ = θ(s) − θ0.
    fn psi<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        let t0 = c.start().theta;
        map_values(py, s, "s", 1, move |v, o| Ok(o[0] = c.state(v)?.theta - t0))
    }
    /// Energy function E(s) = ∫₀ˢ κ².
    fn energy<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let c = self.inner;
        map_values(py, s, "s", 1, move |v, o| Ok(o[0] = c.state(v)?.energy))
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
    fn sample(&self, py: Python<'_>, n: usize) -> PyResult<PySamples> {
        let c = self.inner;
        let states = py
            .allow_threads(|| -> Result<Vec<CurveState>, Error> {
                if n < PARALLEL_MIN {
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
    fn translated(&self, dx: f64, dy: f64) -> PyResult<Self> {
        wrap(self.inner.translated(dx, dy))
    }
    /// Rotated by ``angle`` radians about ``center``.
    #[pyo3(signature = (angle, center = (0.0, 0.0)))]
    fn rotated(&self, angle: f64, center: (f64, f64)) -> PyResult<Self> {
        wrap(self.inner.rotated(angle, center.0, center.1))
    }
    /// Scaled by ``factor > 0`` about the origin (σ → σ/factor²).
    fn scaled(&self, factor: f64) -> PyResult<Self> {
        wrap(self.inner.scaled(factor))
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
    fn subsegment(&self, a: f64, b: f64) -> PyResult<Self> {
        wrap(self.inner.subsegment(a, b))
    }
    /// Split at arc length ``s`` into two segments.
    fn split(&self, s: f64) -> PyResult<(Self, Self)> {
        let (a, b) = self.inner.split(s).map_err(py_err)?;
        Ok((PyElastica { inner: a }, PyElastica { inner: b }))
    }

    /// Cubic Bézier control points, shape (n, 4, 2), within distance ``tol``.
    #[pyo3(signature = (tol = 1e-6))]
    fn to_bezier<'py>(&self, py: Python<'py>, tol: f64) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let c = self.inner;
        let path = py.allow_threads(|| truespline_output::fit_bezier(&c, tol)).map_err(py_err)?;
        let v: Vec<f64> = path.segments.iter().flat_map(|b| b.p.into_iter().flatten()).collect();
        Ok(ArrayD::from_shape_vec(IxDyn(&[path.segments.len(), 4, 2]), v).expect("n x 4 x 2").into_pyarray(py))
    }
    /// SVG path data (``M … C …``) of the Bézier fit within ``tol``, in the
    /// curve's coordinates (y up).
    #[pyo3(signature = (tol = 1e-6))]
    fn to_svg_path(&self, py: Python<'_>, tol: f64) -> PyResult<String> {
        let c = self.inner;
        let path = py.allow_threads(|| truespline_output::fit_bezier(&c, tol)).map_err(py_err)?;
        Ok(truespline_output::svg_path_data(&path))
    }
    /// ``n ≥ 2`` points at equal arc-length spacing, shape (n, 2).
    fn to_polyline<'py>(&self, py: Python<'py>, n: usize) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
        let pts = truespline_output::polyline(&self.inner, n).map_err(py_err)?;
        let v: Vec<f64> = pts.into_iter().flatten().collect();
        Ok(ArrayD::from_shape_vec(IxDyn(&[n, 2]), v).expect("n x 2").into_pyarray(py))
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
        [c.sigma(), c.kappa0(), c.dkappa0(), c.length(), p.x, p.y, p.theta]
            .iter()
            .fold(0xcbf29ce484222325u64, |h, v| (h ^ v.to_bits()).wrapping_mul(0x100000001b3))
    }
    fn __repr__(&self) -> String {
        let c = self.inner;
        let p = c.start();
        format!(
            "Elastica(sigma={}, kappa0={}, dkappa0={}, length={}, x0={}, y0={}, theta0={})",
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
fn jacobi<'py>(py: Python<'py>, u: &Bound<'py, PyAny>, m: f64, mc: Option<f64>) -> PyResult<Bound<'py, PyTuple>> {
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

/// Complete integrals ``(K(m), D(m))`` with ``D = (K − E)/m``; ``E = K − m D``.
#[pyfunction]
#[pyo3(signature = (m, mc = None))]
fn complete_integrals(m: f64, mc: Option<f64>) -> PyResult<(f64, f64)> {
    let p = JacobiParam::new(m, mc.unwrap_or(1.0 - m)).map_err(py_err)?;
    Ok((p.quarter_period(), p.complete_d()))
}

/// One interpolating elastica of a solve: the curve (``.curve``, an
/// :class:`Elastica` in the caller's coordinates) and how it was found.
#[pyclass(frozen, name = "Solution", module = "truespline")]
#[derive(Clone)]
struct PySolution {
    inner: truespline_solvers::TensionSolution,
    /// Free-length stability (None: not asked, or undecided).
    stable: Option<bool>,
}

#[pymethods]
impl PySolution {
    /// The curve, in the caller's coordinates.
    #[getter]
    fn curve(&self) -> PyElastica {
        PyElastica { inner: self.inner.curve }
    }
    #[getter]
    fn sigma(&self) -> f64 {
        self.inner.curve.sigma()
    }
    #[getter]
    fn kappa0(&self) -> f64 {
        self.inner.curve.kappa0()
    }
    #[getter]
    fn dkappa0(&self) -> f64 {
        self.inner.curve.dkappa0()
    }
    #[getter]
    fn length(&self) -> f64 {
        self.inner.curve.length()
    }
    /// ``∫κ² ds``.
    #[getter]
    fn bending_energy(&self) -> f64 {
        self.inner.curve.bending_energy()
    }
    /// ``∫(κ² + σ) ds``; solutions are sorted by it.
    #[getter]
    fn total_energy(&self) -> f64 {
        self.inner.curve.total_energy()
    }
    #[getter]
    fn inflectional(&self) -> bool {
        self.inner.curve.is_inflectional()
    }
    /// Length in periods of κ, L/T.
    #[getter]
    fn periods(&self) -> f64 {
        self.inner.curve.periods()
    }
    /// For free-length solutions (``solve_free``): whether the curve is a
    /// strict local minimum of ``∫κ²`` with the ends clamped and the length
    /// free; ``None`` where undecided (a degenerate second variation) and
    /// for the other models.
    #[getter]
    fn stable(&self) -> Option<bool> {
        self.stable
    }
    /// Bruckstein–Netravali's scale-invariant energy ``C* = L·∫κ² ds`` (eq. 2.8).
    #[getter]
    fn scale_invariant_energy(&self) -> f64 {
        self.inner.curve.length() * self.inner.curve.bending_energy()
    }
    /// ``max(|x(L) − P|/chord, |θ(L) − θ1|)`` by the closed form.
    #[getter]
    fn end_error(&self) -> f64 {
        self.inner.end_error
    }
    /// Which objective function of Brunnett–Wendt section 4 it is a zero of:
    /// ``"case1_plus"``, ``"case1_minus"``, ``"case2"``, ``"case3_<i>"`` or ``"constant"``.
    #[getter]
    fn objective(&self) -> String {
        use truespline_solvers::Objective as O;
        match self.inner.objective {
            O::Case1Plus => "case1_plus".into(),
            O::Case1Minus => "case1_minus".into(),
            O::Case2 => "case2".into(),
            O::Case3(i) => format!("case3_{i}"),
            O::Constant => "constant".into(),
            O::ScaleInvariant => "scale_invariant".into(),
            O::FixedLength => "fixed_length".into(),
        }
    }
    fn __repr__(&self) -> String {
        let c = self.inner.curve;
        format!(
            "Solution(kappa0={}, dkappa0={}, length={}, total_energy={}, {}, end_error={:.2e})",
            c.kappa0(),
            c.dkappa0(),
            c.length(),
            c.total_energy(),
            c.regime().name(),
            self.inner.end_error
        )
    }
}

/// Why there is no solution, in words.
fn no_solution_message(r: &truespline_solvers::TensionResult, sigma: f64, periods: u32) -> String {
    let n = &r.normalized;
    if n.sigma > truespline_solvers::RESOLVABLE_TENSION {
        return format!(
            "no solution found, and none can be represented: at tension*chord^2 = {} (above {}) an interpolating \
             elastica runs so close to the borderline kappa_m^2 = 2*sigma that its curvature data differ from it by less than \
             double-precision rounding (the curvature decays like exp(-sqrt(sigma/2)*s)); solutions may exist but cannot be resolved",
            n.sigma,
            truespline_solvers::RESOLVABLE_TENSION
        );
    }
    format!(
        "no elastic curve with tension {sigma} and length of at most {periods} period(s) of its curvature joins these poses: \
         every objective function of Brunnett-Wendt case {} (normalised end point ({:.6}, {:.6}), tension {:.6} at unit chord) \
         was searched over the whole interval allowed by the kappa_m bound and inequality (18) without a zero that meets the end conditions",
        r.case, n.p[0], n.p[1], n.sigma
    )
}

/// Every elastic curve with tension ``sigma ≥ 0`` from ``start = (x, y, θ)``
/// to ``end = (x, y, θ)`` (angles in radians) of length at most ``periods``
/// periods of its curvature (Brunnett & Wendt 1994), sorted by total energy
/// ``∫(κ² + σ)``; the first is the minimiser. Returns
/// ``(solutions, status, message, case)``; status ``"ok"`` or ``"no_solution"``.
#[pyfunction]
#[pyo3(signature = (start, end, sigma, periods = 1))]
fn solve_tension_raw(
    py: Python<'_>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    sigma: f64,
    periods: u32,
) -> PyResult<(Vec<PySolution>, &'static str, String, u8)> {
    let (a, b) = (Pose::new(start.0, start.1, start.2), Pose::new(end.0, end.1, end.2));
    let r = py.allow_threads(|| truespline_solvers::solve_tension(a, b, sigma, periods)).map_err(py_err)?;
    let sols: Vec<PySolution> = r.solutions.iter().map(|s| PySolution { inner: *s, stable: None }).collect();
    if sols.is_empty() {
        Ok((sols, "no_solution", no_solution_message(&r, sigma, periods), r.case))
    } else {
        let msg = format!("{} solution(s); the first is the minimiser of the total energy", sols.len());
        Ok((sols, "ok", msg, r.case))
    }
}

/// Every stationary curve of the scale-invariant energy ``C* = L·∫κ²``
/// (Bruckstein & Netravali 1990, eqs. 2.8–2.12) from ``start`` to ``end``
/// with free length, of at most ``periods`` periods of κ, sorted by C*; the
/// first is the minimiser. Returns ``(solutions, status, message)``.
#[pyfunction]
#[pyo3(signature = (start, end, periods = 1))]
fn solve_scale_invariant_raw(
    py: Python<'_>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    periods: u32,
) -> PyResult<(Vec<PySolution>, &'static str, String)> {
    let (a, b) = (Pose::new(start.0, start.1, start.2), Pose::new(end.0, end.1, end.2));
    let r = py.allow_threads(|| truespline_solvers::solve_scale_invariant(a, b, periods)).map_err(py_err)?;
    let sols: Vec<PySolution> = r.solutions.iter().map(|s| PySolution { inner: *s, stable: None }).collect();
    if sols.is_empty() {
        let msg = format!(
            "no curve of stationary scale-invariant energy L*int(kappa^2) and length of at most {periods} period(s) of its curvature              joins these poses (tangent angles {:.6} and {:.6} rad relative to the chord): the univariate objective y(L) was searched              over the whole parameter circle without a zero that meets the end conditions",
            r.psi[0], r.psi[1]
        );
        Ok((sols, "no_solution", msg))
    } else {
        let msg = format!("{} solution(s); the first is the minimiser of C* = L*int(kappa^2)", sols.len());
        Ok((sols, "ok", msg))
    }
}

/// Every stationary curve of Horn's free-length problem (``∫κ²`` with the
/// length free: the σ = 0 elastica) from ``start`` to ``end`` of at most
/// ``periods`` periods of κ, sorted by bending energy, each with its
/// stability. Returns ``(solutions, status, message, minimizer index or
/// None)``; status ``"ok"``, ``"no_solution"`` or ``"no_stable_minimizer"``.
#[pyfunction]
#[pyo3(signature = (start, end, periods = 1))]
fn solve_free_raw(
    py: Python<'_>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    periods: u32,
) -> PyResult<(Vec<PySolution>, &'static str, String, Option<usize>)> {
    let (a, b) = (Pose::new(start.0, start.1, start.2), Pose::new(end.0, end.1, end.2));
    let r = py.allow_threads(|| truespline_solvers::solve_free(a, b, periods)).map_err(py_err)?;
    let none = format!(
        "no stationary curve of the free-length energy int(kappa^2) (a sigma = 0 elastica) of at most {periods} period(s) of its \
         curvature joins these poses, so there is no curve of least energy among such curves"
    );
    // With the length free the infimum of int(kappa^2) is 0 (a curve of
    // length L turning by a bounded angle can have energy O(1/L)), attained
    // only by straight data: without a local minimum the energy falls as the
    // curve grows.
    Ok(stationary_out(&r, none, String::new(), "; the energy decreases as the curve grows without bound"))
}

/// Kallay's fixed-length problem: the stationary curves of ``∫κ²`` among
/// curves of length ``length`` from ``start`` to ``end`` (σ is the
/// multiplier, any sign), of at most ``periods`` periods of κ, sorted by
/// energy, each with its stability. Returns ``(solutions, status, message,
/// minimizer index or None)``.
#[pyfunction]
#[pyo3(signature = (start, end, length, periods = 1))]
fn solve_length_raw(
    py: Python<'_>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    length: f64,
    periods: u32,
) -> PyResult<(Vec<PySolution>, &'static str, String, Option<usize>)> {
    let (a, b) = (Pose::new(start.0, start.1, start.2), Pose::new(end.0, end.1, end.2));
    let r = py.allow_threads(|| truespline_solvers::solve_length(a, b, length, periods)).map_err(py_err)?;
    let mut none = format!("no stationary curve of length {length} and at most {periods} period(s) of its curvature was found between these poses");
    if let Some(t) =
        truespline_solvers::end_layer_tension(a, b, length).filter(|t| *t > truespline_solvers::RESOLVABLE_TENSION)
    {
        none += &format!(
            "; this length is so near the chord that such curves turn at the ends in layers of tension about {t:.3e}/chord^2, above the {} that double precision resolves, so curves may exist that cannot be computed",
            truespline_solvers::RESOLVABLE_TENSION
        );
    }
    Ok(stationary_out(&r, none, format!(" of length {length}"), ""))
}

/// Solutions, status, message and minimiser of a free- or fixed-length
/// result: `none` is the message when there is no curve, `what` qualifies
/// "stationary curve(s)", `unstable` ends the no-stable-minimiser message.
fn stationary_out(
    r: &truespline_solvers::StationaryResult,
    none: String,
    what: String,
    unstable: &str,
) -> (Vec<PySolution>, &'static str, String, Option<usize>) {
    let sols: Vec<PySolution> =
        r.solutions.iter().map(|s| PySolution { inner: s.solution, stable: s.stable }).collect();
    let undecided = r.solutions.iter().filter(|s| s.stable.is_none()).count();
    let (status, msg) = match (sols.len(), r.minimizer) {
        (0, _) => ("no_solution", none),
        (n, None) => (
            "no_stable_minimizer",
            format!("no stable minimiser: none of the {n} stationary curve(s){what} is a strict local minimum ({undecided} with a degenerate second variation, the rest unstable){unstable}"),
        ),
        (n, Some(i)) => ("ok", format!("{n} stationary curve(s){what}; solution {i} is the minimiser: the stable one of least energy")),
    };
    (sols, status, msg, r.minimizer)
}

/// Horn's comparison curves for his symmetric problem (one quadrant, width
/// 1: from (1, 0) vertical to the top (0, H)): the semicircle, best two
/// arcs, best ellipse, Cornu spiral and the optimum ``n``-arc curves for
/// each n in ``arcs``. A list of dicts ``name, energy, length, height,
/// parameter, points`` ((k, 2) array).
#[pyfunction]
#[pyo3(signature = (arcs = vec![3, 4, 5, 6, 8, 16, 32, 64]))]
fn horn_comparisons<'py>(py: Python<'py>, arcs: Vec<usize>) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
    use truespline_solvers as s;
    let mut curves =
        vec![s::semicircle(), s::two_arc().map_err(py_err)?, s::best_ellipse().map_err(py_err)?, s::cornu()];
    for n in arcs {
        curves.push(s::multi_arc(n).map_err(py_err)?);
    }
    curves
        .iter()
        .map(|c| {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("name", &c.name)?;
            d.set_item("energy", c.energy)?;
            d.set_item("length", c.length)?;
            d.set_item("height", c.height)?;
            d.set_item("parameter", c.parameter)?;
            let flat: Vec<f64> = c.points.iter().flat_map(|p| [p[0], p[1]]).collect();
            d.set_item(
                "points",
                numpy::PyArrayMethods::reshape(&numpy::PyArray1::from_vec(py, flat), [c.points.len(), 2])?,
            )?;
            Ok(d)
        })
        .collect()
}

/// The comparison families between two poses: the least-energy biarc, the
/// G¹ clothoid and the least-energy cubic Bézier. A list of dicts ``name``
/// and either ``energy, length, params, points`` or ``error`` (a family
/// that cannot join the data says why).
#[pyfunction]
fn compare_families<'py>(
    py: Python<'py>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
    use truespline_solvers as s;
    let (a, b) = ([start.0, start.1, start.2], [end.0, end.1, end.2]);
    // Bad data (NaN, coincident points) is the caller's error, not a family's.
    s::Normalized::new(Pose::new(a[0], a[1], a[2]), Pose::new(b[0], b[1], b[2]), 0.0).map_err(py_err)?;
    let results = py.allow_threads(|| {
        [("biarc", s::min_energy_biarc(a, b)), ("clothoid", s::clothoid_g1(a, b)), ("cubic", s::cubic_min_energy(a, b))]
    });
    results
        .into_iter()
        .map(|(name, r)| {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("name", name)?;
            match r {
                Ok(c) => {
                    d.set_item("energy", c.energy)?;
                    d.set_item("length", c.length)?;
                    d.set_item("params", c.params.clone())?;
                    let flat: Vec<f64> = c.points.iter().flat_map(|p| [p[0], p[1]]).collect();
                    d.set_item(
                        "points",
                        numpy::PyArrayMethods::reshape(&numpy::PyArray1::from_vec(py, flat), [c.points.len(), 2])?,
                    )?;
                }
                Err(e) => d.set_item("error", e.to_string())?,
            }
            Ok(d)
        })
        .collect()
}

/// Solutions of one batch problem (with a stability verdict for the free-
/// and fixed-length models), or its error message.
type BatchRow = Result<Vec<(truespline_solvers::TensionSolution, Option<bool>)>, String>;

/// The (n, 3) pose arrays of a batch call as poses, with `n` checked.
fn batch_poses(
    starts: &PyReadonlyArrayDyn<'_, f64>,
    ends: &PyReadonlyArrayDyn<'_, f64>,
    n: usize,
) -> PyResult<Vec<(Pose, Pose)>> {
    let (sa, ea) = (starts.as_array(), ends.as_array());
    if sa.shape() != [n, 3] || ea.shape() != [n, 3] {
        return Err(PyValueError::new_err(format!(
            "starts and ends must have shape (n, 3) with n = {n}; got {:?} and {:?}",
            sa.shape(),
            ea.shape()
        )));
    }
    Ok((0..n)
        .map(|i| (Pose::new(sa[[i, 0]], sa[[i, 1]], sa[[i, 2]]), Pose::new(ea[[i, 0]], ea[[i, 1]], ea[[i, 2]])))
        .collect())
}

/// Flat arrays of a batch: one row per solution (``problem`` index, σ, κ0,
/// κ0', length, energies, periods, end error, inflectional, ``stable`` as
/// 1/0/−1 for true/false/undecided-or-not-asked) and per problem ``count``
/// (−1 on error) and ``error``.
fn batch_dict<'py>(py: Python<'py>, results: &[BatchRow]) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let out = pyo3::types::PyDict::new(py);
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); 8];
    let (mut index, mut infl, mut stable, mut counts, mut errors) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, r) in results.iter().enumerate() {
        match r {
            Ok(sols) => {
                counts.push(sols.len() as i64);
                errors.push(String::new());
                for (s, st) in sols {
                    let c = s.curve;
                    index.push(i as i64);
                    infl.push(c.is_inflectional());
                    stable.push(st.map_or(-1i8, i8::from));
                    for (col, v) in cols.iter_mut().zip([
                        c.sigma(),
                        c.kappa0(),
                        c.dkappa0(),
                        c.length(),
                        c.bending_energy(),
                        c.total_energy(),
                        c.periods(),
                        s.end_error,
                    ]) {
                        col.push(v);
                    }
                }
            }
            Err(e) => {
                counts.push(-1);
                errors.push(e.clone());
            }
        }
    }
    for (name, col) in
        ["sigma", "kappa0", "dkappa0", "length", "bending_energy", "total_energy", "periods", "end_error"]
            .iter()
            .zip(cols)
    {
        out.set_item(*name, numpy::PyArray1::from_vec(py, col))?;
    }
    out.set_item("problem", numpy::PyArray1::from_vec(py, index))?;
    out.set_item("inflectional", numpy::PyArray1::from_vec(py, infl))?;
    out.set_item("stable", numpy::PyArray1::from_vec(py, stable))?;
    out.set_item("count", numpy::PyArray1::from_vec(py, counts))?;
    out.set_item("error", errors)?;
    Ok(out)
}

/// Batch version over ``n`` problems, parallel on all cores with the GIL
/// released. ``starts``, ``ends``: (n, 3) arrays; ``sigma``: (n,) array.
/// Returns flat arrays (one row per solution) and per-problem counts and
/// errors (a failing problem does not stop the batch).
#[pyfunction]
#[pyo3(signature = (starts, ends, sigma, periods = 1))]
fn solve_tension_many_raw<'py>(
    py: Python<'py>,
    starts: PyReadonlyArrayDyn<'py, f64>,
    ends: PyReadonlyArrayDyn<'py, f64>,
    sigma: PyReadonlyArrayDyn<'py, f64>,
    periods: u32,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let ga = sigma.as_array();
    let probs = batch_poses(&starts, &ends, ga.len())?;
    let sig: Vec<f64> = ga.iter().copied().collect();
    let results: Vec<BatchRow> = py.allow_threads(|| {
        probs
            .par_iter()
            .zip(sig.par_iter())
            .map(|((a, b), s)| {
                truespline_solvers::solve_tension(*a, *b, *s, periods)
                    .map(|r| r.solutions.into_iter().map(|s| (s, None)).collect())
                    .map_err(|e| e.to_string())
            })
            .collect()
    });
    batch_dict(py, &results)
}

/// Batch versions of ``solve_free`` (``model="free"``), ``solve_length``
/// (``model="length"``, ``length``: (n,) array) and
/// ``solve_scale_invariant`` (``model="scale_invariant"``) over (n, 3)
/// arrays, parallel on all cores with the GIL released; the same flat
/// arrays as ``solve_tension_many_raw`` with ``stable`` filled in.
#[pyfunction]
#[pyo3(signature = (model, starts, ends, length = None, periods = 1))]
fn solve_many_raw<'py>(
    py: Python<'py>,
    model: &str,
    starts: PyReadonlyArrayDyn<'py, f64>,
    ends: PyReadonlyArrayDyn<'py, f64>,
    length: Option<PyReadonlyArrayDyn<'py, f64>>,
    periods: u32,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let n = starts.as_array().shape().first().copied().unwrap_or(0);
    let probs = batch_poses(&starts, &ends, n)?;
    let lengths: Vec<f64> = match (model, &length) {
        ("length", Some(l)) if l.as_array().len() == n => l.as_array().iter().copied().collect(),
        ("length", _) => {
            return Err(PyValueError::new_err(format!("model 'length' needs length, an array of n = {n} lengths")))
        }
        ("free" | "scale_invariant", None) => vec![0.0; n],
        ("free" | "scale_invariant", Some(_)) => {
            return Err(PyValueError::new_err("length applies to model 'length' only"))
        }
        (other, _) => {
            return Err(PyValueError::new_err(format!(
                "model must be 'free', 'length' or 'scale_invariant', got {other:?}"
            )))
        }
    };
    let stationary = |r: truespline_solvers::StationaryResult| {
        r.solutions.into_iter().map(|s| (s.solution, s.stable)).collect::<Vec<_>>()
    };
    let results: Vec<BatchRow> = py.allow_threads(|| {
        probs
            .par_iter()
            .zip(lengths.par_iter())
            .map(|((a, b), l)| {
                let r = match model {
                    "free" => truespline_solvers::solve_free(*a, *b, periods).map(stationary),
                    "length" => truespline_solvers::solve_length(*a, *b, *l, periods).map(stationary),
                    _ => truespline_solvers::solve_scale_invariant(*a, *b, periods)
                        .map(|r| r.solutions.into_iter().map(|s| (s, None)).collect()),
                };
                r.map_err(|e| e.to_string())
            })
            .collect()
    });
    batch_dict(py, &results)
}

/// Brunnett–Wendt's analysis of one problem in its normalised frame, for
/// plots and reports: ``(case, P, V, sigma_n, intervals(bound), roots of (40)
/// grouped (plus, minus), special values (45))``.
#[pyfunction]
#[pyo3(signature = (start, end, sigma, bound = None))]
fn tension_analysis(
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    sigma: f64,
    bound: Option<f64>,
) -> PyResult<((f64, f64), (f64, f64), f64, f64, Vec<(f64, f64)>, (Vec<f64>, Vec<f64>), Vec<f64>)> {
    let n = truespline_solvers::Normalized::new(
        Pose::new(start.0, start.1, start.2),
        Pose::new(end.0, end.1, end.2),
        sigma,
    )
    .map_err(py_err)?;
    let b = match bound {
        Some(b) => b,
        None => truespline_solvers::kappa_m_bound(n.sigma).map_err(py_err)?.kappa_m,
    };
    Ok((
        (n.p[0], n.p[1]),
        (n.v[0], n.v[1]),
        n.sigma,
        b,
        truespline_solvers::search_intervals(&n, b),
        truespline_solvers::borderline_groups(&n),
        truespline_solvers::special_values(&n),
    ))
}

/// BW's objective (35) ``x¹(L) − P¹`` in the normalised frame for case 1,
/// ``branch`` ``"plus"`` or ``"minus"`` (the two roots κ1 of (17)), at the κ0
/// values ``t``; NaN where undefined.
#[pyfunction]
fn tension_objective(
    start: (f64, f64, f64),
    end: (f64, f64, f64),
    sigma: f64,
    branch: &str,
    t: Vec<f64>,
) -> PyResult<Vec<f64>> {
    let n = truespline_solvers::Normalized::new(
        Pose::new(start.0, start.1, start.2),
        Pose::new(end.0, end.1, end.2),
        sigma,
    )
    .map_err(py_err)?;
    let obj = match branch {
        "plus" => truespline_solvers::Objective::Case1Plus,
        "minus" => truespline_solvers::Objective::Case1Minus,
        other => return Err(PyValueError::new_err(format!("branch must be 'plus' or 'minus', got {other:?}"))),
    };
    Ok(t.iter().map(|&k| truespline_solvers::objective_value(&n, obj, 0, k).unwrap_or(f64::NAN)).collect())
}

/// Bound on ``|κ_m|`` for elastic curves with tension ``sigma ≥ 0``, chord 1
/// and length at most one period of κ (Brunnett–Wendt Theorem 9 /
/// Corollary 10, optimal ε; σ = 0 included). Returns ``(kappa_m, epsilon)``.
#[pyfunction]
fn kappa_m_bound(sigma: f64) -> PyResult<(f64, f64)> {
    let b = truespline_solvers::kappa_m_bound(sigma).map_err(py_err)?;
    Ok((b.kappa_m, b.epsilon))
}

/// The discrete cost from its Python description.
fn parse_cost(
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
) -> PyResult<truespline_solvers::Cost> {
    use truespline_solvers::Cost;
    Ok(match (cost, weights, barrier) {
        (_, Some(_), Some(_)) => return Err(PyValueError::new_err("give weights or barrier, not both")),
        ("scale_invariant", Some(w), None) => Cost::Weighted(w),
        ("scale_invariant", None, Some((k, m))) => Cost::Barrier { k, m },
        ("scale_invariant", None, None) => Cost::ScaleInvariant,
        ("length", None, None) => Cost::Length,
        ("length", _, _) => {
            return Err(PyValueError::new_err(
                "weights and barrier apply to the scale-invariant cost, not cost='length'",
            ))
        }
        (other, _, _) => {
            return Err(PyValueError::new_err(format!("cost must be 'scale_invariant' or 'length', got {other:?}")))
        }
    })
}

/// Batch fast path over n problems with the same link count and cost:
/// ``first_minimizer`` for each ``(psi0[i], psi_n[i])``, parallel on all
/// cores with the GIL released. Returns a dict of arrays: ``psi`` (n, links;
/// NaN rows where none was found), ``lambda``, ``cost``, ``residual``,
/// ``found`` (bool); and ``error`` (one message per problem, empty if none).
#[pyfunction]
#[pyo3(signature = (links, psi0, psi_n, cost = "scale_invariant", weights = None, barrier = None))]
fn trajectory_many_raw<'py>(
    py: Python<'py>,
    links: usize,
    psi0: PyReadonlyArrayDyn<'py, f64>,
    psi_n: PyReadonlyArrayDyn<'py, f64>,
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let c = parse_cost(cost, weights, barrier)?;
    let (a, z) = (psi0.as_array(), psi_n.as_array());
    if a.ndim() != 1 || a.shape() != z.shape() {
        return Err(PyValueError::new_err(format!(
            "psi0 and psiN must be 1-d arrays of one length; got shapes {:?} and {:?}",
            a.shape(),
            z.shape()
        )));
    }
    if !(2..=truespline_solvers::MAX_LINKS).contains(&links) {
        return Err(PyValueError::new_err(format!(
            "links must be from 2 to {}, got {links}",
            truespline_solvers::MAX_LINKS
        )));
    }
    let pairs: Vec<(f64, f64)> = a.iter().zip(z.iter()).map(|(p, q)| (*p, *q)).collect();
    let results: Vec<Result<Option<truespline_solvers::Trajectory>, String>> = py.allow_threads(|| {
        pairs
            .par_iter()
            .map(|&(p, q)| truespline_solvers::first_minimizer(links, p, q, &c).map_err(|e| e.to_string()))
            .collect()
    });
    let n = pairs.len();
    let mut psi = vec![f64::NAN; n * links];
    let (mut lam, mut cst, mut res) = (vec![f64::NAN; n], vec![f64::NAN; n], vec![f64::NAN; n]);
    let (mut found, mut errors) = (vec![false; n], vec![String::new(); n]);
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(Some(t)) => {
                psi[i * links..(i + 1) * links].copy_from_slice(&t.psi);
                (lam[i], cst[i], res[i], found[i]) = (t.lambda, t.cost, t.residual, true);
            }
            Ok(None) => {}
            Err(e) => errors[i] = e,
        }
    }
    let out = pyo3::types::PyDict::new(py);
    out.set_item("psi", numpy::PyArrayMethods::reshape(&numpy::PyArray1::from_vec(py, psi), [n, links])?)?;
    out.set_item("lambda", numpy::PyArray1::from_vec(py, lam))?;
    out.set_item("cost", numpy::PyArray1::from_vec(py, cst))?;
    out.set_item("residual", numpy::PyArray1::from_vec(py, res))?;
    out.set_item("found", numpy::PyArray1::from_vec(py, found))?;
    out.set_item("error", errors)?;
    Ok(out)
}

/// Every stationary discrete trajectory (Bruckstein & Netravali sections
/// 3–4), sorted by cost: a list of dicts with `psi`, `points`, `lambda`,
/// `cost`, `residual`, `stable`, `delta_x` (numpy arrays for the sequences).
/// `cost` is "scale_invariant" or "length"; `weights` or `barrier` (K, m)
/// select the weighted (4.2) or barrier (4.7) costs. With `fast`, only the
/// first local minimum Newton reaches from the linear start (or its
/// detours), no sweep: zero or one dicts.
#[pyfunction]
#[pyo3(signature = (links, psi0, psi_n, cost = "scale_invariant", weights = None, barrier = None, fast = false))]
#[allow(clippy::too_many_arguments)]
fn trajectory_raw<'py>(
    py: Python<'py>,
    links: usize,
    psi0: f64,
    psi_n: f64,
    cost: &str,
    weights: Option<Vec<f64>>,
    barrier: Option<(f64, f64)>,
    fast: bool,
) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
    let c = parse_cost(cost, weights, barrier)?;
    let sols = py
        .allow_threads(|| {
            if fast {
                truespline_solvers::first_minimizer(links, psi0, psi_n, &c).map(|t| t.into_iter().collect())
            } else {
                truespline_solvers::trajectories(links, psi0, psi_n, &c)
            }
        })
        .map_err(py_err)?;
    sols.iter()
        .map(|s| {
            let d = pyo3::types::PyDict::new(py);
            d.set_item("psi", numpy::PyArray1::from_slice(py, &s.psi))?;
            let pts = s.points();
            let flat: Vec<f64> = pts.iter().flat_map(|p| [p[0], p[1]]).collect();
            d.set_item(
                "points",
                numpy::PyArrayMethods::reshape(&numpy::PyArray1::from_vec(py, flat), [pts.len(), 2])?,
            )?;
            d.set_item("lambda", s.lambda)?;
            d.set_item("cost", s.cost)?;
            d.set_item("residual", s.residual)?;
            d.set_item("stable", s.stable)?;
            d.set_item("delta_x", s.delta_x)?;
            Ok(d)
        })
        .collect()
}

/// The paper's shooting functions (3.6) for the scale-invariant recursion
/// (3.5): for each `Ψ1` in `psi1`, run (3.5) from `(Ψ0, Ψ1, λ)` over
/// `links = N + 1` links and return `(ψ(Ψ1; λ) = ΨN, δ(Ψ1; λ) = Σ sin Ψi)`
/// as two numpy arrays (NaN where the recursion leaves the finite range).
#[pyfunction]
fn shoot_scale_invariant<'py>(
    py: Python<'py>,
    links: usize,
    psi0: f64,
    psi1: Vec<f64>,
    lam: f64,
) -> PyResult<(Bound<'py, numpy::PyArray1<f64>>, Bound<'py, numpy::PyArray1<f64>>)> {
    let c = truespline_solvers::Cost::ScaleInvariant;
    let (mut end, mut delta) = (Vec::with_capacity(psi1.len()), Vec::with_capacity(psi1.len()));
    for &p1 in &psi1 {
        match truespline_solvers::shoot(links, psi0, p1, lam, &c).map_err(py_err)? {
            Some(psi) => {
                end.push(psi[psi.len() - 1]);
                delta.push(psi.iter().map(|p| p.sin()).sum());
            }
            None => {
                end.push(f64::NAN);
                delta.push(f64::NAN);
            }
        }
    }
    Ok((numpy::PyArray1::from_vec(py, end), numpy::PyArray1::from_vec(py, delta)))
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PyElastica>()?;
    m.add_class::<PySamples>()?;
    m.add_function(wrap_pyfunction!(jacobi, m)?)?;
    m.add_function(wrap_pyfunction!(complete_integrals, m)?)?;
    m.add_function(wrap_pyfunction!(kappa_m_bound, m)?)?;
    m.add_class::<PySolution>()?;
    m.add_function(wrap_pyfunction!(solve_tension_raw, m)?)?;
    m.add_function(wrap_pyfunction!(solve_tension_many_raw, m)?)?;
    m.add_function(wrap_pyfunction!(solve_many_raw, m)?)?;
    m.add_function(wrap_pyfunction!(solve_scale_invariant_raw, m)?)?;
    m.add_function(wrap_pyfunction!(solve_free_raw, m)?)?;
    m.add_function(wrap_pyfunction!(solve_length_raw, m)?)?;
    m.add_function(wrap_pyfunction!(horn_comparisons, m)?)?;
    m.add_function(wrap_pyfunction!(compare_families, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory_raw, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory_many_raw, m)?)?;
    m.add_function(wrap_pyfunction!(shoot_scale_invariant, m)?)?;
    m.add_function(wrap_pyfunction!(tension_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(tension_objective, m)?)?;
    m.add("TruesplineError", py.get_type::<TruesplineError>())?;
    m.add("NonFiniteError", py.get_type::<NonFiniteError>())?;
    m.add("OutOfRangeError", py.get_type::<OutOfRangeError>())?;
    m.add("SpecialFunctionError", py.get_type::<SpecialFunctionError>())?;
    Ok(())
}
