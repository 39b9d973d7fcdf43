//! # truespline-solvers
//!
//! One contract reaches every two-pose solver: a [`Problem`] (poses,
//! [`Model`], period limit) goes into [`solve`], a [`Solved`] (solutions,
//! [`Status`], minimiser, [`Reason`]) comes out. Each side condition keeps
//! its own module and entry point:
//!
//! Boundary-value solvers built on the exact elastic curve of
//! `truespline-core`: Horn's free-length curves with their stability
//! (`free`), Kallay's fixed-length curves (`fixed_length`), Brunnett & Wendt's Hermite interpolation by elastica
//! with tension, every solution (`tension`, with the κ_m bound of Theorem 9
//! in `bounds` and the length formula of their supplement in `supplement`),
//! and Bruckstein & Netravali's discrete minimal-energy trajectories
//! (`discrete`), and their continuous scale-invariant curves
//! (`scale_invariant`).

mod bounds;
mod comparison;
mod discrete;
mod fixed_length;
mod free;
mod interpolant;
mod problem;
mod roots;
mod scale_invariant;
mod spline;
mod stability;
mod supplement;
mod tension;

pub use bounds::{kappa_m_bound, KappaBound};
pub use comparison::{
    best_ellipse, clothoid_g1, cornu, cubic_min_energy, fresnel, min_energy_biarc, multi_arc, semicircle, two_arc,
    Comparison, FamilyCurve, MAX_ARCS,
};
pub use discrete::{
    first_minimizer, shoot, solve_trajectories, trajectories, trajectory_cost, Cost, Trajectory, TrajectorySet,
    MAX_BARRIER_EXPONENT, MAX_LINKS, TRAJECTORY_TOL,
};
pub use fixed_length::{
    end_layer_tension, fixed_length_lowest_mode, fixed_length_stability, solve_length, LENGTH_STABILITY_LINKS,
};
pub use free::{
    free_length_fold, free_length_lowest_mode, free_length_stability, solve_free, StationaryCurve, StationaryResult,
    SAME_CURVE, STABILITY_LINKS,
};
pub use interpolant::{Interpolant, Origin, ACCEPT};
pub use problem::{solve, Model, Problem, Reason, Solution, Solved, Status, MAX_PERIODS};
pub use scale_invariant::{solve_scale_invariant, ScaleInvariantResult};
pub use spline::{
    solve_spline, solve_spline_from, solve_spline_near, ArcIndex, Spline, SplineProblem, WarmStart, MAX_KNOTS,
    MAX_NEWTON, SPLINE_SIGMA, SPLINE_TOL,
};
pub use stability::{Instability, DEGENERATE};
pub use supplement::supplement_length;
pub use tension::{
    borderline_groups, borderline_polynomial, borderline_roots, layer_energy, objective_value, search_intervals,
    solve_tension, solve_tension_sampled, special_values, Case, Normalized, Objective, TensionResult, CELLS,
    LAYER_MARGIN, LAYER_TENSION, RESOLVABLE_TENSION,
};
