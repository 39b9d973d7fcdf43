//! # truespline-solvers
//!
//! Boundary-value solvers built on the exact elastic curve of
//! `truespline-core`. So far: the curvature bound of Brunnett & Wendt
//! (Theorem 9, Corollary 10) that makes their univariate search for *all*
//! Hermite-interpolating elastica finite.

mod bounds;
mod supplement;
mod tension;

pub use bounds::{kappa_m_bound, KappaBound};
pub use supplement::supplement_length;
pub use tension::{
    borderline_groups, borderline_polynomial, borderline_roots, objective_value, search_intervals, solve_tension, solve_tension_sampled, special_values, CELLS, Normalized, Objective, TensionResult,
    TensionSolution, ACCEPT, MAX_PERIODS, RESOLVABLE_TENSION,
};
