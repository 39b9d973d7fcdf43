//! Entry points for the reproduction report and the comparison table:
//! Horn's comparison curves, the biarc/clothoid/cubic families, Brunnett–
//! Wendt's analysis of one problem, the κ_m bound, and Bruckstein–
//! Netravali's shooting functions.

use crate::arrays::points;
use crate::errors::{count, py_err};
use pyo3::prelude::*;
use truespline_core::Pose;

/// Horn's comparison curves for his symmetric problem (one quadrant, width
/// 1: from (1, 0) vertical to the top (0, H)): the semicircle, best two
/// arcs, best ellipse, Cornu spiral and the optimum ``n``-arc curves for
/// each n in ``arcs``. A list of dicts ``name, energy, length, height,
/// parameter, points`` ((k, 2) array).
#[pyfunction]
#[pyo3(signature = (arcs = None))]
pub(crate) fn horn_comparisons<'py>(
    py: Python<'py>,
    arcs: Option<Vec<Bound<'py, PyAny>>>,
) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
    use truespline_solvers::analysis as s;
    let arcs: Vec<usize> = match arcs {
        None => vec![3, 4, 5, 6, 8, 16, 32, 64],
        Some(a) => a.iter().map(|n| Ok(count(n, "arcs", 1, s::MAX_ARCS as u64)? as usize)).collect::<PyResult<_>>()?,
    };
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
            d.set_item("points", points(py, &c.points))?;
            Ok(d)
        })
        .collect()
}

/// The comparison families between two poses: the least-energy biarc, the
/// G¹ clothoid and the least-energy cubic Bézier. A list of dicts ``name``
/// and either ``energy, length, params, points`` or ``error`` (a family
/// that cannot join the data says why).
#[pyfunction]
pub(crate) fn compare_families<'py>(
    py: Python<'py>,
    start: (f64, f64, f64),
    end: (f64, f64, f64),
) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
    use truespline_solvers::analysis as s;
    let (a, b) = (Pose::new(start.0, start.1, start.2), Pose::new(end.0, end.1, end.2));
    // Bad data (NaN, coincident points) is the caller's error, not a family's.
    truespline_solvers::Normalized::new(a, b, 0.0).map_err(py_err)?;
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
                    d.set_item("points", points(py, &c.points))?;
                }
                Err(e) => d.set_item("error", e.to_string())?,
            }
            Ok(d)
        })
        .collect()
}

/// Brunnett–Wendt's analysis of one problem in its normalised frame, for
/// plots and reports: ``(case, P, V, sigma_n, intervals(bound), roots of (40)
/// grouped (plus, minus), special values (45))``.
#[pyfunction]
#[pyo3(signature = (start, end, sigma, bound = None))]
pub(crate) fn tension_analysis(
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
        None => truespline_solvers::analysis::kappa_m_bound(n.sigma).map_err(py_err)?.kappa_m,
    };
    Ok((
        (n.p[0], n.p[1]),
        (n.v[0], n.v[1]),
        n.sigma,
        b,
        truespline_solvers::analysis::search_intervals(&n, b),
        truespline_solvers::analysis::borderline_groups(&n),
        truespline_solvers::analysis::special_values(&n),
    ))
}

/// BW's objective (35) ``x¹(L) − P¹`` in the normalised frame for case 1,
/// ``branch`` ``"plus"`` or ``"minus"`` (the two roots κ1 of (17)), at the κ0
/// values ``t``; NaN where undefined.
#[pyfunction]
pub(crate) fn tension_objective(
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
    let obj = truespline_solvers::Objective::case1_branch(branch).map_err(py_err)?;
    Ok(t.iter().map(|&k| truespline_solvers::analysis::objective_value(&n, obj, 0, k).unwrap_or(f64::NAN)).collect())
}

/// Bound on ``|κ_m|`` for elastic curves with tension ``sigma ≥ 0``, chord 1
/// and length at most one period of κ (Brunnett–Wendt Theorem 9 /
/// Corollary 10, optimal ε; σ = 0 included). Returns ``(kappa_m, epsilon)``.
#[pyfunction]
pub(crate) fn kappa_m_bound(sigma: crate::errors::Real) -> PyResult<(f64, f64)> {
    let b = truespline_solvers::analysis::kappa_m_bound(sigma.0).map_err(py_err)?;
    Ok((b.kappa_m, b.epsilon))
}

/// The paper's shooting functions (3.6) for the scale-invariant recursion
/// (3.5): for each `Ψ1` in `psi1`, run (3.5) from `(Ψ0, Ψ1, λ)` over
/// `links = N + 1` links and return `(ψ(Ψ1; λ) = ΨN, δ(Ψ1; λ) = Σ sin Ψi)`
/// as two numpy arrays (NaN where the recursion leaves the finite range).
#[pyfunction]
pub(crate) fn shoot_scale_invariant<'py>(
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
