//! The verified two-pose elastica every solver returns, and the one
//! de-duplication and ordering they share.

use std::f64::consts::TAU;
use truespline_core::{Elastica, Error, Pose, Regime};

/// A candidate is a solution when its end point misses by at most this
/// (relative to the chord) and its end tangent by at most this (radians).
pub const ACCEPT: f64 = 1e-9;

/// Which equation a solution is a root of: how it was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Origin {
    /// A zero of one of Brunnett–Wendt's objective functions (section 4).
    Tension(Objective),
    /// A circle `κ ≡ ±sqrt(σ)` or the line, checked directly (Theorem 7
    /// leaves their length undetermined).
    Constant,
    /// A zero of the scale-invariant solver's `y(L)` (Bruckstein–Netravali
    /// eq. 2.10, see [`crate::solve_scale_invariant`]).
    ScaleInvariant,
    /// Continued in length to Kallay's fixed-length problem (see
    /// [`crate::solve_length`]).
    FixedLength,
}

impl Origin {
    /// Its name in the API: `"case1_plus"`, `"case1_minus"`, `"case2"`,
    /// `"case3_<i>"`, `"constant"`, `"scale_invariant"` or `"fixed_length"`.
    pub fn name(&self) -> String {
        match self {
            Origin::Tension(Objective::Case1Plus) => "case1_plus".into(),
            Origin::Tension(Objective::Case1Minus) => "case1_minus".into(),
            Origin::Tension(Objective::Case2) => "case2".into(),
            Origin::Tension(Objective::Case3(i)) => format!("case3_{i}"),
            Origin::Constant => "constant".into(),
            Origin::ScaleInvariant => "scale_invariant".into(),
            Origin::FixedLength => "fixed_length".into(),
        }
    }

    /// The origin called `name` (as [`Origin::name`] writes it).
    pub fn from_name(name: &str) -> Option<Origin> {
        Some(match name {
            "case1_plus" => Origin::Tension(Objective::Case1Plus),
            "case1_minus" => Origin::Tension(Objective::Case1Minus),
            "case2" => Origin::Tension(Objective::Case2),
            "constant" => Origin::Constant,
            "scale_invariant" => Origin::ScaleInvariant,
            "fixed_length" => Origin::FixedLength,
            _ => Origin::Tension(Objective::Case3(name.strip_prefix("case3_")?.parse().ok()?)),
        })
    }
}

/// Which of the objective functions of BW section 4 a solution is a zero of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Objective {
    /// Case 1 (P² ≠ 0), root `κ1 = (−V¹ + sqrt(·))/P²` of (17).
    Case1Plus,
    /// Case 1, root `κ1 = (−V¹ − sqrt(·))/P²` of (17).
    Case1Minus,
    /// Case 2 (P² = 0, V¹ ≠ 0): `κ1 = C` (21).
    Case2,
    /// Case 3 (P² = V¹ = 0), parameter κ0', with κ0 the given root of (24).
    Case3(usize),
}

impl Objective {
    /// Case 1's objective for the root of (17) called `branch`: `"plus"`
    /// or `"minus"`.
    ///
    /// # Errors
    /// [`Error::UnknownName`] for another name.
    pub fn case1_branch(branch: &str) -> Result<Objective, Error> {
        match branch {
            "plus" => Ok(Objective::Case1Plus),
            "minus" => Ok(Objective::Case1Minus),
            _ => Err(Error::UnknownName { name: "branch", given: branch.into(), known: &["plus", "minus"] }),
        }
    }
}

/// An elastic curve verified to join two poses: `x(0), θ(0)` are the start
/// pose by construction and `x(L), θ(L)` meet the end pose to [`ACCEPT`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interpolant {
    /// The curve in the caller's frame.
    pub curve: Elastica,
    /// How it was found.
    pub origin: Origin,
    /// Further whole periods added to Theorem 7's L (0 for the first).
    pub extra_periods: u32,
    /// `max(|x(L) − P|/d, |θ(L) − θ1| wrapped to (−π, π])`.
    pub end_error: f64,
}

impl Interpolant {
    /// `curve` as a solution for the end pose `end` (chord `chord`), if its
    /// end misses by at most [`ACCEPT`]: the one verification every solver
    /// applies in the caller's frame.
    pub(crate) fn verified(curve: Elastica, end: Pose, chord: f64, origin: Origin, extra_periods: u32) -> Option<Self> {
        let e = curve.end();
        let dpos = (e.x - end.x).hypot(e.y - end.y) / chord;
        let dang = e.theta - end.theta;
        let end_error = dpos.max((dang - TAU * (dang / TAU).round()).abs());
        (end_error <= ACCEPT).then_some(Interpolant { curve, origin, extra_periods, end_error })
    }
}

/// Remove repeats (the same curve found from two objectives or twice), drop
/// curves longer than `periods` periods, sort by `energy` (ties by length).
pub(crate) fn dedupe_and_sort(found: &mut Vec<Interpolant>, periods: u32, energy: impl Fn(&Interpolant) -> f64) {
    found.retain(|s| {
        let t = s.curve.period();
        let limit = if t.is_finite() { periods as f64 * t * (1.0 + 1e-9) } else { f64::INFINITY };
        s.curve.length() <= limit || matches!(s.curve.regime(), Regime::Circle | Regime::Line)
    });
    found.sort_by(|a, b| energy(a).total_cmp(&energy(b)).then(a.curve.length().total_cmp(&b.curve.length())));
    let mut out: Vec<Interpolant> = Vec::new();
    for s in found.drain(..) {
        let same = |o: &Interpolant| {
            let (c, d) = (&s.curve, &o.curve);
            // Solutions are verified to 1e-9; two within 1e-7 are one curve
            // found twice. Compared scale-free (κ0·L, κ0'·L², L relative), so
            // the set of solutions scales with the data.
            let l = c.length();
            let (k, dk) = (c.kappa0() * l, c.dkappa0() * l * l);
            (k - d.kappa0() * l).abs() <= 1e-7 * (1.0 + k.abs())
                && (dk - d.dkappa0() * l * l).abs() <= 1e-7 * (1.0 + dk.abs() + k * k)
                && (l - d.length()).abs() <= 1e-7 * l
        };
        // Keep the exact circle or line where a search also converged to it.
        match out.iter().position(same) {
            None => out.push(s),
            Some(k) if s.origin == Origin::Constant => out[k] = s,
            Some(_) => {}
        }
    }
    *found = out;
}
