//! Python bindings: the private module `truespline._core`.
//!
//! Conversion only, split by concern: `errors` (exception classes and
//! argument conversion), `arrays` (numpy in and out), `curve` (the
//! `Elastica` segment), `pen` (fontTools pens), `geometry` (nearest point, distances), `solve` (the two-pose contract), `batch` (its batch),
//! `spline` (the spline through N knots), `spline_problem` (its problem from arguments and from a pickle), `trajectory` (discrete trajectories), `report` (entry points for the
//! report and the comparison table). Validation, dispatch on names, limits
//! and status messages live in the Rust crates.

mod arrays;
mod batch;
mod curve;
mod elastica;
mod errors;
mod fit;
mod geometry;
mod pen;
mod problem;
mod queries;
mod report;
mod samples;
mod solve;
mod special;
mod spline;
mod spline_problem;
mod trajectory;

use pyo3::prelude::*;
use pyo3::types::PyDict;
use truespline_solvers::{Cost, Model, MAX_BARRIER_EXPONENT, MAX_LINKS, MAX_PERIODS};

/// The limits every front end (Python, CLI, server, editor) takes from here.
fn limits(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("max_periods", MAX_PERIODS)?;
    d.set_item("max_links", MAX_LINKS)?;
    d.set_item("max_samples", truespline_core::MAX_SAMPLES)?;
    d.set_item("max_barrier_exponent", MAX_BARRIER_EXPONENT)?;
    d.set_item("max_knots", truespline_solvers::MAX_KNOTS)?;
    d.set_item("spline_work", truespline_solvers::SPLINE_WORK)?;
    d.set_item("max_fit_points", truespline_fit::MAX_TRACK_POINTS)?;
    Ok(d)
}

/// The defaults a caller may leave out, by name (Python `DEFAULTS`).
fn defaults(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("spline_sigma", truespline_solvers::SPLINE_SIGMA)?;
    d.set_item("bezier_tol", truespline_output::BEZIER_TOL)?;
    d.set_item("nearest_tol", geometry::NEAREST_TOL)?;
    d.set_item("intersection_tol", geometry::MEET_TOL)?;
    d.set_item("on_curve_tol", geometry::ON_CURVE_TOL)?;
    d.set_item("comb_samples", geometry::COMB_SAMPLES)?;
    Ok(d)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<curve::PyCurve>()?;
    m.add_class::<curve::PyElastica>()?;
    m.add_class::<samples::PySamples>()?;
    m.add_function(wrap_pyfunction!(special::jacobi, m)?)?;
    m.add_function(wrap_pyfunction!(special::complete_integrals, m)?)?;
    m.add_class::<problem::PyProblem>()?;
    m.add_class::<solve::PySolution>()?;
    m.add_class::<solve::PySolved>()?;
    m.add_function(wrap_pyfunction!(solve::solve, m)?)?;
    m.add_function(wrap_pyfunction!(batch::solve_many_raw, m)?)?;
    m.add_class::<curve::PySpline>()?;
    m.add_function(wrap_pyfunction!(spline_problem::spline_raw, m)?)?;
    m.add_function(wrap_pyfunction!(spline_problem::spline_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(fit::fit_raw, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::trajectory_raw, m)?)?;
    m.add_function(wrap_pyfunction!(trajectory::trajectory_many_raw, m)?)?;
    m.add_function(wrap_pyfunction!(report::kappa_m_bound, m)?)?;
    m.add_function(wrap_pyfunction!(report::horn_comparisons, m)?)?;
    m.add_function(wrap_pyfunction!(report::compare_families, m)?)?;
    m.add_function(wrap_pyfunction!(report::shoot_scale_invariant, m)?)?;
    m.add_function(wrap_pyfunction!(report::tension_analysis, m)?)?;
    m.add_function(wrap_pyfunction!(report::tension_objective, m)?)?;
    m.add("MODELS", Model::NAMES.to_vec())?;
    m.add("COSTS", Cost::NAMES.to_vec())?;
    m.add("LIMITS", limits(py)?)?;
    m.add("DEFAULTS", defaults(py)?)?;
    errors::register(m)?;
    Ok(())
}
