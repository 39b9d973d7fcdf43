//! Horn's comparison curves for his symmetric problem (Horn 1983, sections
//! "A semicircle" to "Six arcs and more"): curves from `(1, 0)` with a
//! vertical tangent to the top `(0, H)` with a horizontal one, i.e. one
//! quadrant of a curve from `(−1, 0)` to `(1, 0)`, width 1. Each is given
//! with Horn's quadrant energy `E = ∫κ² ds`, length `L` and height `H`, and
//! a polyline for drawing ([`horn`]); and, for any data, the families users compare the elastica
//! with: the least-energy biarc, the G¹ clothoid and the least-energy cubic
//! ([`families`]).

mod families;
mod horn;

pub use families::{clothoid_g1, cubic_min_energy, min_energy_biarc, FamilyCurve};
pub use horn::{best_ellipse, cornu, fresnel, multi_arc, semicircle, two_arc, Comparison, MAX_ARCS};

/// Points per arc (or curve) in [`Comparison::points`].
const DRAW: usize = 64;
