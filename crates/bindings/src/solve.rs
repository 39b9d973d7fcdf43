//! The two-pose contract in Python: `Problem` in, `Solved` (a sequence of
//! `Solution`) out.

use crate::curve::{new_elastica, PyElastica};
use crate::elastica::hash_f64s;
use crate::errors::{argument_error, py_err};
use crate::problem::PyProblem;
use pyo3::exceptions::{PyIndexError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PySlice, PyTuple};
use truespline_core::Elastica;
use truespline_solvers::{Case, Instability, Interpolant, Origin, Solution, Solved};

/// One solution of a solve: the curve (``.curve``, an :class:`Elastica`
/// in the caller's coordinates), how it was found and, for free and fixed
/// length, its stability.
#[pyclass(frozen, eq, name = "Solution", module = "truespline")]
#[derive(Clone, PartialEq)]
pub(crate) struct PySolution {
    inner: Solution,
}

impl PySolution {
    fn curve_ref(&self) -> &Elastica {
        &self.inner.interpolant.curve
    }
}

#[pymethods]
impl PySolution {
    /// The curve, in the caller's coordinates.
    #[getter]
    fn curve(&self, py: Python<'_>) -> PyResult<Py<PyElastica>> {
        new_elastica(py, *self.curve_ref())
    }
    /// Tension σ (for fixed length the multiplier of the length).
    #[getter]
    fn sigma(&self) -> f64 {
        self.curve_ref().sigma()
    }
    /// κ(0).
    #[getter]
    fn kappa0(&self) -> f64 {
        self.curve_ref().kappa0()
    }
    /// κ'(0).
    #[getter]
    fn dkappa0(&self) -> f64 {
        self.curve_ref().dkappa0()
    }
    /// Arc length L.
    #[getter]
    fn length(&self) -> f64 {
        self.curve_ref().length()
    }
    /// ``∫κ² ds``.
    #[getter]
    fn bending_energy(&self) -> f64 {
        self.curve_ref().bending_energy()
    }
    /// ``∫(κ² + σ) ds`` (BW eq. 1).
    #[getter]
    fn total_energy(&self) -> f64 {
        self.curve_ref().total_energy()
    }
    /// Whether κ changes sign on the extended curve.
    #[getter]
    fn inflectional(&self) -> bool {
        self.curve_ref().is_inflectional()
    }
    /// Length in periods of κ, L/T.
    #[getter]
    fn periods(&self) -> f64 {
        self.curve_ref().periods()
    }
    /// For free and fixed length: whether the curve is a strict local
    /// minimum of ``∫κ²`` with the ends clamped (and the length free or
    /// fixed); ``None`` where undecided (a degenerate second variation)
    /// and for the other models.
    #[getter]
    fn stable(&self) -> Option<bool> {
        self.inner.stable
    }
    /// Why it is not a minimum, where ``stable`` is ``False``: ``"saddle"``
    /// (a negative mode of the second variation) or ``"fold"`` (a zero mode
    /// with a cubic energy change along it); ``None`` otherwise.
    #[getter]
    fn instability(&self) -> Option<&'static str> {
        self.inner.instability.map(Instability::name)
    }
    /// Bruckstein–Netravali's scale-invariant energy ``C* = L·∫κ² ds`` (eq. 2.8).
    #[getter]
    fn scale_invariant_energy(&self) -> f64 {
        self.curve_ref().length() * self.curve_ref().bending_energy()
    }
    /// ``max(|x(L) − P|/chord, |θ(L) − θ1|)`` by the closed form.
    #[getter]
    fn end_error(&self) -> f64 {
        self.inner.interpolant.end_error
    }
    /// Which equation it is a root of: Brunnett–Wendt's objective
    /// functions (section 4) ``"case1_plus"``, ``"case1_minus"``,
    /// ``"case2"``, ``"case3_<i>"``; ``"constant"`` (a circle or the line,
    /// checked directly); ``"scale_invariant"`` (Bruckstein–Netravali's
    /// y(L) = 0); ``"fixed_length"`` (Kallay's problem, by continuation).
    #[getter]
    fn objective(&self) -> String {
        self.inner.interpolant.origin.name()
    }
    /// Rebuilds a solution from :meth:`__reduce__`'s state.
    #[classmethod]
    #[pyo3(signature = (curve, objective, extra_periods, end_error, stable = None, instability = None))]
    fn _from_state(
        _cls: &Bound<'_, pyo3::types::PyType>,
        curve: PyRef<'_, PyElastica>,
        objective: &str,
        extra_periods: u32,
        end_error: f64,
        stable: Option<bool>,
        instability: Option<&str>,
    ) -> PyResult<Self> {
        let origin = Origin::from_name(objective)
            .ok_or_else(|| argument_error(format!("unknown solution objective {objective:?}")))?;
        let instability = match instability {
            None => None,
            Some(name) => Some(
                [Instability::Saddle, Instability::Fold]
                    .into_iter()
                    .find(|i| i.name() == name)
                    .ok_or_else(|| argument_error(format!("unknown instability {name:?}")))?,
            ),
        };
        let interpolant = Interpolant { curve: curve.inner, origin, extra_periods, end_error };
        Ok(PySolution { inner: Solution { interpolant, stable, instability } })
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let s = slf.get();
        let i = &s.inner.interpolant;
        let args = (s.curve(slf.py())?, s.objective(), i.extra_periods, i.end_error, s.inner.stable, s.instability())
            .into_pyobject(slf.py())?;
        Ok((slf.get_type().getattr("_from_state")?, args))
    }
    fn __hash__(&self) -> u64 {
        let c = self.curve_ref();
        let p = c.start();
        hash_f64s(&[c.sigma(), c.kappa0(), c.dkappa0(), c.length(), p.x, p.y, p.theta])
    }
    fn __repr__(&self) -> String {
        let c = self.curve_ref();
        format!(
            "Solution(kappa0={}, dkappa0={}, length={}, total_energy={}, {}, end_error={:.2e})",
            c.kappa0(),
            c.dkappa0(),
            c.length(),
            c.total_energy(),
            c.regime().name(),
            self.inner.interpolant.end_error
        )
    }
}

/// The answer to one :class:`Problem`: a sequence of :class:`Solution`
/// sorted by the model's energy (total energy ``∫(κ² + σ)`` for tension,
/// ``∫κ²`` for free and fixed length, ``C* = L·∫κ²`` for scale-invariant),
/// the ``minimizer`` (the first, or for free and fixed length the stable
/// one of least energy), ``status`` (``"ok"``, ``"no_solution"``,
/// ``"no_stable_minimizer"``), a ``message`` saying why, the ``problem``
/// and Brunnett–Wendt's ``case`` (1, 2 or 3; None for other models).
#[pyclass(frozen, name = "SolveResult", module = "truespline")]
pub(crate) struct PySolved {
    inner: Solved,
    /// The solutions as Python objects, made once: `result[0] is
    /// result.minimizer`.
    items: Vec<Py<PySolution>>,
}

impl PySolved {
    fn new(py: Python<'_>, inner: Solved) -> PyResult<Self> {
        let items = inner.solutions.iter().map(|s| Py::new(py, PySolution { inner: *s })).collect::<PyResult<_>>()?;
        Ok(PySolved { inner, items })
    }
    fn solution(&self, py: Python<'_>, i: usize) -> Py<PySolution> {
        self.items[i].clone_ref(py)
    }
}

#[pymethods]
impl PySolved {
    /// The solutions, a list of :class:`Solution`.
    #[getter]
    fn solutions(&self, py: Python<'_>) -> Vec<Py<PySolution>> {
        (0..self.items.len()).map(|i| self.solution(py, i)).collect()
    }
    /// ``"ok"``, ``"no_solution"`` or ``"no_stable_minimizer"``.
    #[getter]
    fn status(&self) -> &'static str {
        self.inner.status.name()
    }
    /// The status in words: the minimiser, or why there is none.
    #[getter]
    fn message(&self) -> String {
        self.inner.message()
    }
    /// The problem solved.
    #[getter]
    fn problem(&self) -> PyProblem {
        PyProblem { inner: self.inner.problem }
    }
    /// Brunnett–Wendt's case of the normalised data (1, 2 or 3; tension only).
    #[getter]
    fn case(&self) -> Option<u8> {
        self.inner.case.map(Case::number)
    }
    /// Index of the minimiser in the solutions, or None.
    #[getter]
    fn minimizer_index(&self) -> Option<usize> {
        self.inner.minimizer
    }
    /// The minimiser (see the class doc), or None.
    #[getter]
    fn minimizer(&self, py: Python<'_>) -> Option<Py<PySolution>> {
        self.inner.minimizer.map(|i| self.solution(py, i))
    }
    /// The minimiser; where there is none, raises
    /// :class:`TruesplineError` saying why (the status message), so that
    /// ``res.best.curve`` never ends in an AttributeError on None.
    #[getter]
    fn best(&self, py: Python<'_>) -> PyResult<Py<PySolution>> {
        match self.inner.minimizer {
            Some(i) => Ok(self.solution(py, i)),
            None => Err(crate::errors::TruesplineError::new_err(format!(
                "no minimiser ({}): {}",
                self.inner.status.name(),
                self.inner.message()
            ))),
        }
    }
    fn __len__(&self) -> usize {
        self.inner.solutions.len()
    }
    fn __getitem__<'py>(&self, py: Python<'py>, index: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.inner.solutions.len();
        if let Ok(slice) = index.downcast::<PySlice>() {
            let idx = slice.indices(n as isize)?;
            let picked: Vec<Py<PySolution>> =
                (0..idx.slicelength).map(|k| self.solution(py, (idx.start + k as isize * idx.step) as usize)).collect();
            return Ok(picked.into_pyobject(py)?.into_any());
        }
        let i: isize =
            index.extract().map_err(|_| PyTypeError::new_err("solution indices must be integers or slices"))?;
        let j = if i < 0 { i + n as isize } else { i };
        if !(0..n as isize).contains(&j) {
            return Err(PyIndexError::new_err(format!("solution index {i} out of range for {n} solution(s)")));
        }
        Ok(self.solution(py, j as usize).into_bound(py).into_any())
    }
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pyo3::types::PyList::new(py, self.solutions(py))?.as_any().try_iter()?.into_any())
    }
    /// The JSON form shared by the CLI and the server (radians), from
    /// ``truespline.schema``.
    fn to_json<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        slf.py().import("truespline.schema")?.call_method1("solve_json", (slf,))
    }
    /// Rebuilds a result from :meth:`__reduce__`'s state.
    #[classmethod]
    #[pyo3(signature = (problem, solutions, minimizer = None, case = None))]
    fn _from_state(
        cls: &Bound<'_, pyo3::types::PyType>,
        problem: PyProblem,
        solutions: Vec<PySolution>,
        minimizer: Option<usize>,
        case: Option<u8>,
    ) -> PyResult<Self> {
        let solutions = solutions.into_iter().map(|s| s.inner).collect();
        let case = case.and_then(Case::from_number);
        PySolved::new(cls.py(), Solved::new(problem.inner, solutions, minimizer, case))
    }
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let (s, py) = (slf.get(), slf.py());
        let args = (s.problem(), s.solutions(py), s.inner.minimizer, s.case()).into_pyobject(py)?;
        Ok((slf.get_type().getattr("_from_state")?, args))
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.downcast::<PySolved>().is_ok_and(|o| o.get().inner == self.inner)
    }
    fn __hash__(&self) -> u64 {
        let h = self.problem().__hash__();
        self.inner.solutions.iter().fold(h, |h, s| h.rotate_left(5) ^ PySolution { inner: *s }.__hash__())
    }
    fn __repr__(&self) -> String {
        format!("SolveResult(status={:?}, solutions={})", self.status(), self.inner.solutions.len())
    }
}

/// Every solution of ``problem`` (a :class:`Problem`), GIL released.
#[pyfunction]
pub(crate) fn solve(py: Python<'_>, problem: PyProblem) -> PyResult<PySolved> {
    let p = problem.inner;
    let inner = py.allow_threads(|| truespline_solvers::solve(&p)).map_err(py_err)?;
    PySolved::new(py, inner)
}
