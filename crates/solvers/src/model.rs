//! The floor every solver stands on: the side conditions ([`Model`]), how a
//! solve ends ([`Status`], [`Reason`]) and the limits every solver shares
//! ([`MAX_PERIODS`]). Nothing here imports a solver.

use truespline_core::Error;

/// At most this many periods of κ may be asked for (every solver's limit).
pub const MAX_PERIODS: u32 = 64;

/// `periods` in `1..=MAX_PERIODS`.
///
/// # Errors
/// [`Error::OutOfBounds`] naming `periods`.
pub(crate) fn check_periods(periods: u32) -> Result<(), Error> {
    if (1..=MAX_PERIODS).contains(&periods) {
        Ok(())
    } else {
        Err(Error::OutOfBounds { name: "periods", value: periods as f64, lo: 1.0, hi: MAX_PERIODS as f64 })
    }
}

/// The side condition, with its data: which energy the curve minimises.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Model {
    /// Brunnett & Wendt 1994: `∫(κ² + σ) ds` with `σ ≥ 0` given; every
    /// solution, sorted by it.
    Tension {
        /// Tension σ ≥ 0.
        sigma: f64,
    },
    /// Horn 1983: `∫κ² ds` with the length free (σ = 0); stationary curves
    /// with a stability verdict, sorted by energy.
    Free,
    /// Kallay 1986 (Bruckstein & Netravali eqs. 2.5–2.7): `∫κ² ds` at
    /// length `L`; σ is the multiplier.
    FixedLength {
        /// Total length L ≥ the chord.
        length: f64,
    },
    /// Bruckstein & Netravali 1990 eq. 2.8: `L·∫κ² ds`, length free.
    ScaleInvariant,
}

impl Model {
    /// The API names of the models, in this order: tension, free length,
    /// fixed length, scale-invariant.
    pub const NAMES: [&'static str; 4] = [Self::TENSION, Self::FREE, Self::LENGTH, Self::SCALE_INVARIANT];
    /// API name of [`Model::Tension`].
    pub const TENSION: &'static str = "tension";
    /// API name of [`Model::Free`].
    pub const FREE: &'static str = "free";
    /// API name of [`Model::FixedLength`].
    pub const LENGTH: &'static str = "length";
    /// API name of [`Model::ScaleInvariant`].
    pub const SCALE_INVARIANT: &'static str = "scale_invariant";

    /// The model called `name` (one of [`Model::NAMES`]) with its
    /// parameter: `sigma` for `"tension"`, `length` for `"length"`; a
    /// parameter the model does not take is ignored (a request may carry
    /// both).
    ///
    /// # Errors
    /// [`Error::UnknownName`] for another name; [`Error::Argument`] for a
    /// missing parameter, or one the model cannot use (σ is the tension
    /// model's, the length the fixed-length model's: given elsewhere it
    /// would be silently dropped).
    pub fn new(name: &str, sigma: Option<f64>, length: Option<f64>) -> Result<Model, Error> {
        if sigma.is_some() && name != Self::TENSION && Model::NAMES.contains(&name) {
            return Err(Error::Argument {
                name: "sigma",
                why: "only model 'tension' takes sigma (the free and fixed-length models find their own, the \
                      scale-invariant has none): leave sigma out or choose 'tension'",
            });
        }
        if length.is_some() && name != Self::LENGTH && Model::NAMES.contains(&name) {
            return Err(Error::Argument {
                name: "length",
                why: "only model 'length' takes a length (the others find their own): leave the length out or \
                      choose 'length'",
            });
        }
        Ok(match name {
            Self::TENSION => Model::Tension {
                sigma: sigma.ok_or(Error::Argument {
                    name: "sigma",
                    why: "sigma must be a number: model 'tension' needs sigma >= 0",
                })?,
            },
            Self::LENGTH => Model::FixedLength {
                length: length.ok_or(Error::Argument {
                    name: "length",
                    why: "length must be a number: model 'length' needs length, the total length of the curve",
                })?,
            },
            Self::FREE => Model::Free,
            Self::SCALE_INVARIANT => Model::ScaleInvariant,
            _ => return Err(Error::UnknownName { name: "model", given: name.into(), known: &Model::NAMES }),
        })
    }

    /// Its name, one of [`Model::NAMES`].
    pub fn name(&self) -> &'static str {
        match self {
            Model::Tension { .. } => Self::TENSION,
            Model::Free => Self::FREE,
            Model::FixedLength { .. } => Self::LENGTH,
            Model::ScaleInvariant => Self::SCALE_INVARIANT,
        }
    }

    /// Whether its solutions carry a stability verdict (the stationary
    /// problems, free and fixed length).
    pub fn has_stability(&self) -> bool {
        matches!(self, Model::Free | Model::FixedLength { .. })
    }
}

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Status {
    /// Solutions found; the minimiser is named.
    Ok,
    /// No solution in the range searched.
    NoSolution,
    /// Stationary curves found, none a strict local minimum.
    NoStableMinimizer,
}

impl Status {
    /// Its API name: `"ok"`, `"no_solution"`, `"no_stable_minimizer"`.
    pub fn name(&self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::NoSolution => "no_solution",
            Status::NoStableMinimizer => "no_stable_minimizer",
        }
    }

    /// The status called `name` (one of the names of [`Status::name`]).
    pub fn from_name(name: &str) -> Option<Status> {
        [Status::Ok, Status::NoSolution, Status::NoStableMinimizer].into_iter().find(|s| s.name() == name)
    }
}

/// Why there is no solution, or no stable one, as data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reason {
    /// Every branch of the model's equations was searched over its whole
    /// range without a root that meets the end conditions.
    Exhausted,
    /// None found, and solutions, if any, would need a normalised tension
    /// `σd²` of about `tension`, above [`crate::RESOLVABLE_TENSION`]: they cannot
    /// be resolved in double precision.
    Unresolvable {
        /// The normalised tension σd².
        tension: f64,
    },
    /// Stationary curves exist but none is a strict local minimum;
    /// `folds` of them are folds, `undecided` have a degenerate second
    /// variation that the cubic term does not decide, the rest are saddles.
    NoneStable {
        /// Curves whose verdict is undecided.
        undecided: usize,
        /// Curves at a fold ([`crate::Instability::Fold`]).
        folds: usize,
    },
}
