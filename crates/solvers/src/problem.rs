//! The one contract through which every two-pose solver is reached: a
//! [`Problem`] (two poses, a [`Model`], a period limit) goes into
//! [`solve`], a [`Solved`] comes out with its solutions, [`Status`], the
//! minimiser and, where there is none, the [`Reason`] as data. The prose of
//! every status message is rendered here, in [`Solved::message`].
//!
//! Adding a model: a solver module, a [`Model`] variant (its name in
//! [`Model::NAMES`], its parameters in [`Model::new`]) and its arm in
//! [`solve`] and [`Solved::message`].

use crate::fixed_length::{end_layer_tension, solve_length};
use crate::free::solve_free;
use crate::interpolant::Interpolant;
use crate::model::{check_periods, Model, Reason, Status};
use crate::scale_invariant::solve_scale_invariant;
use crate::stability::{Instability, StationaryResult};
use crate::tension::{layer_energy, solve_tension, Case, Normalized, TensionResult, LAYER_MARGIN, RESOLVABLE_TENSION};
use truespline_core::{ChordFrame, Error, Pose};

/// One two-pose problem: from `start` to `end` (positions and tangent
/// angles, radians), under `model`, solutions of at most `periods` periods
/// of their curvature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Problem {
    /// Start pose.
    pub start: Pose,
    /// End pose.
    pub end: Pose,
    /// Side condition and its data.
    pub model: Model,
    /// Longest solution, in periods of κ (1 ..= [`crate::MAX_PERIODS`]).
    pub periods: u32,
}

impl Problem {
    /// A validated problem: every check the solvers make on their data,
    /// made once here (finite poses, distinct points, periods in range,
    /// σ finite and ≥ 0, the length finite).
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] or [`Error::OutOfBounds`]
    /// naming the argument.
    pub fn new(start: Pose, end: Pose, model: Model, periods: u32) -> Result<Self, Error> {
        ChordFrame::new(start, end)?;
        check_periods(periods)?;
        match model {
            Model::Tension { sigma } => {
                Normalized::new(start, end, sigma)?;
            }
            Model::FixedLength { length } if !length.is_finite() => return Err(Error::NonFinite { name: "length" }),
            _ => {}
        }
        Ok(Problem { start, end, model, periods })
    }
}

/// One solution: the verified curve and, for the stationary problems, its
/// stability (`None`: undecided, or not asked).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// The curve and how it was found.
    pub interpolant: Interpolant,
    /// Strict local minimum (free and fixed length only).
    pub stable: Option<bool>,
    /// Why it is not a minimum, where it is not (free and fixed length only).
    pub instability: Option<Instability>,
}

/// The answer to a [`Problem`]: every solution, sorted by the model's
/// energy (total energy for tension, `∫κ²` for free and fixed length,
/// `L·∫κ²` for scale-invariant), the minimiser, the status and the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    /// The problem as given.
    pub problem: Problem,
    /// Solutions, sorted by the model's energy (ties by length).
    pub solutions: Vec<Solution>,
    /// Index of the minimiser: the first solution, or for the stationary
    /// problems the stable one of least energy.
    pub minimizer: Option<usize>,
    /// How the solve ended.
    pub status: Status,
    /// Why there is no (stable) solution; `None` when the status is ok.
    pub reason: Option<Reason>,
    /// Brunnett–Wendt's case of the data (tension only).
    pub case: Option<Case>,
}

/// Every solution of `problem`, by the model's solver.
///
/// # Errors
/// As [`Problem::new`], and the model's own refusals (a fixed length
/// shorter than the chord).
pub fn solve(problem: &Problem) -> Result<Solved, Error> {
    let Problem { start, end, model, periods } = *problem;
    let plain = |v: Vec<Interpolant>| -> Vec<Solution> {
        v.into_iter().map(|interpolant| Solution { interpolant, stable: None, instability: None }).collect()
    };
    let stationary = |r: StationaryResult| -> (Vec<Solution>, Option<usize>) {
        let s = r
            .solutions
            .iter()
            .map(|c| Solution { interpolant: c.solution, stable: c.stable, instability: c.instability })
            .collect();
        (s, r.minimizer)
    };
    let (solutions, minimizer, case) = match model {
        // The first is the minimiser (`Solved::new` drops it where there is none).
        Model::Tension { sigma } => {
            let r = solve_tension(start, end, sigma, periods)?;
            if let Some(t) = missed_layer_minimum(&r) {
                let reason = Some(Reason::Unresolvable { tension: t });
                let (solutions, case) = (plain(r.solutions), Some(r.case));
                return Ok(Solved {
                    problem: *problem,
                    solutions,
                    minimizer: None,
                    status: Status::NoSolution,
                    reason,
                    case,
                });
            }
            (plain(r.solutions), Some(0), Some(r.case))
        }
        Model::ScaleInvariant => (plain(solve_scale_invariant(start, end, periods)?.solutions), Some(0), None),
        Model::Free => {
            let (s, m) = stationary(solve_free(start, end, periods)?);
            (s, m, None)
        }
        Model::FixedLength { length } => {
            let (s, m) = stationary(solve_length(start, end, length, periods)?);
            (s, m, None)
        }
    };
    Ok(Solved::new(*problem, solutions, minimizer, case))
}

/// The normalised tension σd² where the search missed the minimiser: under
/// high tension it is the nearly straight curve of [`layer_energy`], whose
/// start data lie within ~exp(−sqrt(σd²/2)) of the borderline, so its end
/// is that sensitive to their rounding and it fails verification; the least
/// curve found is then well above the estimate (measured: from σd² ≈ 500).
fn missed_layer_minimum(r: &TensionResult) -> Option<f64> {
    let estimate = layer_energy(&r.normalized)?;
    let least = r.solutions.first().map_or(f64::INFINITY, |s| s.curve.total_energy() * r.normalized.chord);
    (least > estimate * (1.0 + LAYER_MARGIN)).then_some(r.normalized.sigma)
}

/// The normalised tension beyond [`RESOLVABLE_TENSION`] that solutions of
/// `p` would need, if that is why none can be found.
fn unresolvable(p: &Problem) -> Option<f64> {
    let t = match p.model {
        Model::Tension { sigma } => Normalized::new(p.start, p.end, sigma).ok()?.sigma,
        Model::FixedLength { length } => end_layer_tension(p.start, p.end, length)?,
        Model::Free | Model::ScaleInvariant => return None,
    };
    (t > RESOLVABLE_TENSION).then_some(t)
}

impl Solved {
    /// The answer from its parts, with the status and reason they imply:
    /// no solutions is [`Status::NoSolution`], solutions without a
    /// minimiser [`Status::NoStableMinimizer`].
    pub fn new(problem: Problem, solutions: Vec<Solution>, minimizer: Option<usize>, case: Option<Case>) -> Self {
        let minimizer = minimizer.filter(|i| *i < solutions.len());
        let (status, reason) = match (solutions.is_empty(), minimizer) {
            (true, _) => {
                let reason = unresolvable(&problem).map_or(Reason::Exhausted, |t| Reason::Unresolvable { tension: t });
                (Status::NoSolution, Some(reason))
            }
            (false, None) => {
                let undecided = solutions.iter().filter(|s| s.stable.is_none()).count();
                let folds = solutions.iter().filter(|s| s.instability == Some(Instability::Fold)).count();
                (Status::NoStableMinimizer, Some(Reason::NoneStable { undecided, folds }))
            }
            (false, Some(_)) => (Status::Ok, None),
        };
        Solved { problem, solutions, minimizer, status, reason, case }
    }

    /// The status in words: how many solutions and which is the minimiser,
    /// or why there is none (from [`Solved::reason`]).
    pub fn message(&self) -> String {
        let Problem { start, end, model, periods } = self.problem;
        let n = self.solutions.len();
        match (self.status, self.reason) {
            (Status::Ok, _) => {
                let what = match model {
                    Model::Tension { .. } => "the first is the minimiser of the total energy".to_string(),
                    Model::ScaleInvariant => "the first is the minimiser of C* = L*int(kappa^2)".to_string(),
                    Model::Free | Model::FixedLength { .. } => format!(
                        "solution {} is the minimiser: the stable one of least energy",
                        self.minimizer.unwrap_or(0)
                    ),
                };
                match model {
                    Model::Tension { .. } | Model::ScaleInvariant => format!("{n} solution(s); {what}"),
                    Model::Free => format!("{n} stationary curve(s); {what}"),
                    Model::FixedLength { length } => format!("{n} stationary curve(s) of length {length}; {what}"),
                }
            }
            (_, Some(Reason::NoneStable { undecided, folds })) => {
                let (what, tail) = match model {
                    Model::FixedLength { length } => (format!(" of length {length}"), ""),
                    // With the length free the infimum of ∫κ² is 0 (a curve of
                    // length L turning by a bounded angle can have energy
                    // O(1/L)), attained only by straight data: without a local
                    // minimum the energy falls as the curve grows.
                    _ => (String::new(), "; the energy decreases as the curve grows without bound"),
                };
                format!(
                    "no stable minimiser: none of the {n} stationary curve(s){what} is a strict local minimum \
                     ({folds} at a fold, where the energy falls along a null mode of the second variation; \
                     {undecided} undecided; the rest saddles){tail}"
                )
            }
            (_, reason) => no_solution_message(model, start, end, periods, reason, self.case, n),
        }
    }
}

/// Why no curve of `model` joins the poses, in words.
fn no_solution_message(
    model: Model,
    start: Pose,
    end: Pose,
    periods: u32,
    reason: Option<Reason>,
    case: Option<Case>,
    found: usize,
) -> String {
    let unresolvable = match reason {
        Some(Reason::Unresolvable { tension }) => Some(tension),
        _ => None,
    };
    match model {
        Model::Tension { sigma } => match (unresolvable, Normalized::new(start, end, sigma)) {
            (Some(t), _) if t <= RESOLVABLE_TENSION || found > 0 => format!(
                "the minimiser was not found ({found} curve(s) of higher energy were): at tension*chord^2 = {t} \
                 the least-energy curve is nearly straight, \
                 turning at each end in a layer of width sqrt(2/sigma), and its curvature data lie within about \
                 exp(-sqrt(sigma/2)) of the borderline kappa_m^2 = 2*sigma, so rounding them moves its end by more \
                 than the 1e-9 verification allows (a lower tension, or points closer together, resolves it)"
            ),
            (Some(t), _) => format!(
                "no solution found, and none can be represented: at tension*chord^2 = {t} (above {RESOLVABLE_TENSION}) \
                 an interpolating elastica runs so close to the borderline kappa_m^2 = 2*sigma that its curvature data \
                 differ from it by less than double-precision rounding (the curvature decays like \
                 exp(-sqrt(sigma/2)*s)); solutions may exist but cannot be resolved"
            ),
            (None, Ok(n)) => format!(
                "no elastic curve with tension {sigma} and length of at most {periods} period(s) of its curvature \
                 joins these poses: every objective function of Brunnett-Wendt case {} (normalised end point \
                 ({:.6}, {:.6}), tension {:.6} at unit chord) was searched over the whole interval allowed by the \
                 kappa_m bound and inequality (18) without a zero that meets the end conditions",
                case.map_or(0, Case::number),
                n.p[0],
                n.p[1],
                n.sigma
            ),
            (None, Err(e)) => e.to_string(),
        },
        Model::ScaleInvariant => {
            let (psi0, psi1) = ChordFrame::new(start, end).map_or((f64::NAN, f64::NAN), |f| (f.psi0, f.psi1));
            format!(
                "no curve of stationary scale-invariant energy L*int(kappa^2) and length of at most {periods} \
                 period(s) of its curvature joins these poses (tangent angles {psi0:.6} and {psi1:.6} rad relative \
                 to the chord): the univariate objective y(L) was searched over the whole parameter circle without a \
                 zero that meets the end conditions"
            )
        }
        Model::Free => format!(
            "no stationary curve of the free-length energy int(kappa^2) (a sigma = 0 elastica) of at most {periods} \
             period(s) of its curvature joins these poses, so there is no curve of least energy among such curves"
        ),
        Model::FixedLength { length } => {
            let mut m = format!(
                "no stationary curve of length {length} and at most {periods} period(s) of its curvature was found \
                 between these poses"
            );
            if let Some(t) = unresolvable {
                m += &format!(
                    "; this length is so near the chord that such curves turn at the ends in layers of tension about \
                     {t:.3e}/chord^2, above the {RESOLVABLE_TENSION} that double precision resolves, so curves may \
                     exist that cannot be computed"
                );
            }
            m
        }
    }
}
