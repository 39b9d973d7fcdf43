//! Typed errors of the core. Every public constructor and evaluator returns
//! these instead of panicking; the message names the argument and the range
//! that would have been accepted.

use std::fmt;

/// What went wrong, with the offending argument named.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// An argument was NaN or infinite.
    NonFinite {
        /// The argument's name.
        name: &'static str,
    },
    /// An argument was finite but outside its domain.
    OutOfRange {
        /// The argument's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The accepted range, in words.
        expected: &'static str,
    },
    /// An argument was outside the closed range `[lo, hi]`.
    OutOfBounds {
        /// The argument's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// Smallest accepted value.
        lo: f64,
        /// Largest accepted value.
        hi: f64,
    },
    /// A name (a model, a branch) that is not one of those known.
    UnknownName {
        /// The argument's name.
        name: &'static str,
        /// The name given.
        given: String,
        /// The names accepted.
        known: &'static [&'static str],
    },
    /// An argument missing where it is needed, or given where it does not apply.
    Argument {
        /// The argument's name.
        name: &'static str,
        /// What was wrong and what would be right.
        why: &'static str,
    },
    /// A knot of a spline (by its index) that cannot be used as given.
    Knot {
        /// The knot's index.
        index: usize,
        /// What was wrong and what would be right.
        why: &'static str,
    },
    /// A special-function routine of the `ellip` crate refused its input
    /// (a defect here, since arguments are checked before the call).
    Special(&'static str),
    /// No curve of the asked-for kind joins the data; the text says why.
    NoCurve(&'static str),
    /// Two curves (or one with itself) coincide along an arc through `s`
    /// on the first and `t` on the second: infinitely many common points.
    Overlap {
        /// Arc length on the first curve.
        s: f64,
        /// Arc length on the second.
        t: f64,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { name } => write!(f, "{name} must be a finite number (got NaN or infinity)"),
            Error::OutOfRange { name, value, expected } => {
                write!(f, "{name} = {value} is out of range: expected {expected}")
            }
            Error::OutOfBounds { name, value, lo, hi } => {
                write!(f, "{name} = {value} is out of range: expected {lo} <= {name} <= {hi}")
            }
            Error::UnknownName { name, given, known } => {
                write!(f, "unknown {name} {given:?}; known: {}", known.join(", "))
            }
            Error::Argument { why, .. } => write!(f, "{why}"),
            Error::Knot { index, why } => write!(f, "knot {index}: {why}"),
            Error::Special(msg) => write!(f, "special function failed: {msg}"),
            Error::NoCurve(why) => write!(f, "{why}"),
            Error::Overlap { s, t } => write!(
                f,
                "the curves coincide along an arc through s = {s} on the first and t = {t} on the second: they \
                 have infinitely many common points (intersections are the isolated ones; split the curves where \
                 the overlap ends, or compare them as curves)"
            ),
        }
    }
}

impl std::error::Error for Error {}

/// Check that `value` is finite, naming it in the error.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, Error> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NonFinite { name })
    }
}
