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
//! (`discrete`, on the KKT engine of `polygon`), and their continuous
//! scale-invariant curves (`scale_invariant`).
//!
//! Floors, bottom up (no module imports one above it; tests/test_layers.py
//! checks there is no circle): `model` (names, statuses, limits),
//! `roots`, `bounds`, `interpolant`, `stability`, `polygon`; the solvers
//! `tension`, `scale_invariant`, `free`, `fixed_length`, `discrete`,
//! `spline`; `problem`, the one contract. What only the report reads is in
//! [`analysis`].

mod bounds;
mod comparison;
mod discrete;
mod fixed_length;
mod free;
mod interpolant;
mod model;
mod polygon;
mod problem;
mod roots;
mod scale_invariant;
mod spline;
mod stability;
mod supplement;
mod tension;

pub use discrete::{
    first_minimizer, shoot, solve_trajectories, trajectories, TrajectorySet, MAX_BARRIER_EXPONENT, MAX_LINKS,
};
pub use fixed_length::solve_length;
pub use free::solve_free;
pub use interpolant::{Interpolant, Objective, Origin, ACCEPT};
pub use model::{Model, Reason, Status, MAX_PERIODS};
pub use polygon::{trajectory_cost, Cost, Trajectory, TRAJECTORY_TOL};
pub use problem::{solve, Problem, Solution, Solved};
pub use scale_invariant::{solve_scale_invariant, ScaleInvariantResult};
pub use spline::{
    solve_spline, solve_spline_from, solve_spline_near, ArcIndex, Spline, SplineProblem, WarmStart, MAX_KNOTS,
    MAX_NEWTON, SPLINE_SIGMA, SPLINE_TOL, SPLINE_WORK,
};
pub use stability::{Instability, StationaryCurve, StationaryResult, DEGENERATE};
pub use tension::{solve_tension, Case, Normalized, TensionResult, RESOLVABLE_TENSION};

/// What the reproduction report, the comparison table and the tests read
/// beside the solutions: Brunnett & Wendt's bound (Theorem 9), their
/// search intervals, borderline roots (40) and special values (45), the
/// supplement's length formula, the stability modes of the free- and
/// fixed-length curves, Horn's comparison curves and the other families.
/// Nothing here is needed to solve a problem.
pub mod analysis {
    pub use crate::bounds::{kappa_m_bound, KappaBound};
    pub use crate::comparison::{
        best_ellipse, clothoid_g1, cornu, cubic_min_energy, fresnel, min_energy_biarc, multi_arc, semicircle, two_arc,
        Comparison, FamilyCurve, MAX_ARCS,
    };
    pub use crate::fixed_length::{
        end_layer_tension, fixed_length_lowest_mode, fixed_length_stability, LENGTH_STABILITY_LINKS,
    };
    pub use crate::free::{
        free_length_fold, free_length_lowest_mode, free_length_stability, SAME_CURVE, STABILITY_LINKS,
    };
    pub use crate::supplement::supplement_length;
    pub use crate::tension::{
        borderline_groups, borderline_polynomial, borderline_roots, layer_energy, objective_value, search_intervals,
        solve_tension_sampled, special_values, CELLS, LAYER_MARGIN, LAYER_TENSION,
    };
}
