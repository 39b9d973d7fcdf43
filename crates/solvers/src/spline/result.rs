//! A solved spline: its segments, energies, knot data, status message and
//! arc-length evaluation, and the warm start it carries.

use super::layout::State;
use super::memo::SegMemo;
use super::problem::SplineProblem;
use super::SPLINE_WORK;
use crate::model::{Model, Status};
use std::sync::{Arc, OnceLock};
use truespline_core::{check_sample_count, ArcLengthCurve, CurveState, Elastica, Error};

/// A solved spline: its segments (segment `i` from knot `i` to knot
/// `i + 1`, the last of a closed spline back to knot 0), σ, the status and
/// the stability verdict.
#[derive(Debug, Clone)]
pub struct Spline {
    /// The problem as given.
    pub problem: SplineProblem,
    /// The segments, verified; empty unless a spline was found.
    pub segments: Vec<Elastica>,
    /// The tension of every segment (given, 0, or the multiplier found).
    pub sigma: f64,
    /// Strict local minimum of the energy through the knots (`None`:
    /// undecided, or no spline).
    pub stable: Option<bool>,
    /// How the solve ended: ok, no spline found, or (free and fixed length)
    /// stationary but not a strict local minimum.
    pub status: Status,
    /// Newton iterations used (all stages together).
    pub iterations: usize,
    /// Largest residual at the end, in the unit-mean-chord frame.
    pub residual: f64,
    /// Warm-started: the minimum followed from the previous spline ceased
    /// to be one (or its Newton failed), and this is the minimum the
    /// descent from there reached.
    pub switched: bool,
    /// `Some(model)`: no minimiser of the problem's energy was found (the
    /// free length, where a segment lowers `∫κ²` by growing), and the
    /// segments are `model`'s spline through the same knots instead.
    pub alternative: Option<Model>,
    /// The search for the least-energy minimum stopped at its work budget
    /// ([`SPLINE_WORK`](super::SPLINE_WORK)) before every start was tried:
    /// the answer is the best found by then.
    pub budget_spent: bool,
    /// What [`solve_spline_from`](super::solve_spline_from) starts from (empty for a spline built
    /// from its parts; not part of its value: `==` ignores it).
    pub warm: WarmStart,
    /// The cumulative lengths and energies at the knots, built on the first
    /// evaluation (`Default` for a new spline; not part of its value).
    pub index: ArcIndex,
}

impl PartialEq for Spline {
    /// The same problem solved to the same curve; a float equals itself
    /// even where it is NaN (σ of a spline not found), so `s == s` always.
    fn eq(&self, o: &Self) -> bool {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || a == b;
        self.problem == o.problem
            && self.segments == o.segments
            && same(self.sigma, o.sigma)
            && self.stable == o.stable
            && self.status == o.status
            && self.iterations == o.iterations
            && same(self.residual, o.residual)
            && self.switched == o.switched
            && self.alternative == o.alternative
    }
}

/// `ends[i] = (Σ_{j<i} L_j, Σ_{j<i} E_j)` for `i = 0..=m`: arc length and
/// bending energy at knot `i`, so that a point is located by binary search,
/// `O(log m)`, rather than by a walk over the segments. Kept for the
/// segment list it was built from (its length and address); a clone starts
/// empty.
#[derive(Default)]
pub struct ArcIndex(OnceLock<(usize, usize, Box<[(f64, f64)]>)>);

impl ArcIndex {
    /// The index of `segments`, built on first use; `None` if it was built
    /// for another list.
    fn ends<'a>(&'a self, segments: &[Elastica]) -> Option<&'a [(f64, f64)]> {
        let key = (segments.len(), segments.as_ptr() as usize);
        let (n, at, ends) = self.0.get_or_init(|| (key.0, key.1, cumulative(segments)));
        ((*n, *at) == key).then_some(&ends[..])
    }
}

/// `(Σ_{j<i} L_j, Σ_{j<i} E_j)` for `i = 0..=m`, summed in order.
fn cumulative(segments: &[Elastica]) -> Box<[(f64, f64)]> {
    std::iter::once((0.0, 0.0))
        .chain(segments.iter().scan((0.0, 0.0), |acc, c| {
            *acc = (acc.0 + c.length(), acc.1 + c.bending_energy());
            Some(*acc)
        }))
        .collect()
}

impl Clone for ArcIndex {
    fn clone(&self) -> Self {
        ArcIndex::default()
    }
}

impl std::fmt::Debug for ArcIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ArcIndex(..)")
    }
}

/// The solver's state behind a solved spline: its frame, unknowns and
/// per-segment memo, so that [`solve_spline_from`](super::solve_spline_from) re-evaluates only what
/// a change reaches.
#[derive(Clone, Default)]
pub struct WarmStart(pub(super) Option<Arc<Warm>>);

pub(super) struct Warm {
    pub(super) origin: [f64; 2],
    pub(super) scale: f64,
    pub(super) state: State,
    pub(super) memo: Vec<SegMemo>,
    /// Each segment's end, evaluated in the caller's frame and verified.
    pub(super) ends: Vec<CurveState>,
}

impl PartialEq for WarmStart {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for WarmStart {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() { "WarmStart(..)" } else { "WarmStart(none)" })
    }
}

impl Spline {
    /// Total arc length `Σ L_i`.
    pub fn length(&self) -> f64 {
        self.ends()[self.segments.len()].0
    }
    /// Bending energy `Σ ∫κ²`.
    pub fn bending_energy(&self) -> f64 {
        self.ends()[self.segments.len()].1
    }

    /// The arc length and energy at each knot (see [`ArcIndex`]).
    fn ends(&self) -> std::borrow::Cow<'_, [(f64, f64)]> {
        match self.index.ends(&self.segments) {
            Some(e) => std::borrow::Cow::Borrowed(e),
            // Segments replaced after the index was built: summed afresh.
            None => std::borrow::Cow::Owned(cumulative(&self.segments).into_vec()),
        }
    }
    /// The model's energy at the spline: `Σ∫(κ² + σ)` for tension, `∫κ²`
    /// for free and fixed length, `L·∫κ²` for scale-invariant.
    pub fn energy(&self) -> f64 {
        match self.problem.model {
            Model::Tension { sigma } => self.bending_energy() + sigma * self.length(),
            Model::ScaleInvariant => self.bending_energy() * self.length(),
            _ => self.bending_energy(),
        }
    }

    /// Per knot `(θ, κ, κ jump)`: the tangent angle and curvature of the
    /// segment leaving it (arriving, at the last knot of an open spline) and
    /// `κ_left − κ_right` (0 where a knot has only one side). Empty without
    /// a spline.
    pub fn knot_data(&self) -> Vec<[f64; 3]> {
        let m = self.segments.len();
        if m == 0 {
            return Vec::new();
        }
        let n = self.problem.knots.len();
        (0..n)
            .map(|k| {
                let inc = if k > 0 {
                    Some(k - 1)
                } else if self.problem.closed {
                    Some(m - 1)
                } else {
                    None
                };
                let left = inc.map(|i| self.segments[i].end());
                match (k < m).then(|| &self.segments[k]) {
                    Some(out) => {
                        let jump = left.map_or(0.0, |e| e.kappa - out.kappa0());
                        [out.start().theta, out.kappa0(), jump]
                    }
                    None => {
                        let e = left.expect("an open spline's last knot has a segment before it");
                        [e.theta, e.kappa, 0.0]
                    }
                }
            })
            .collect()
    }

    /// The segment holding arc length `s` of the whole spline, `s` in it,
    /// and the energy before it (binary search over [`ArcIndex`]).
    pub(super) fn locate(&self, s: f64) -> Result<(usize, f64, f64), Error> {
        if !s.is_finite() {
            return Err(Error::NonFinite { name: "s" });
        }
        let m = self.segments.len();
        let ends = self.ends();
        let total = ends[m].0;
        if m == 0 || s < 0.0 || s > total * (1.0 + 1e-15) {
            return Err(Error::OutOfRange { name: "s", value: s, expected: "0 <= s <= the spline's length" });
        }
        // The first segment whose end is at or past s (the last for s past the end by rounding).
        let i = ends[1..].partition_point(|e| e.0 < s).min(m - 1);
        Ok((i, (s - ends[i].0).clamp(0.0, self.segments[i].length()), ends[i].1))
    }

    /// The state at arc length `s` along the whole spline (`s` and the
    /// energy `∫₀ˢκ²` counted from the first knot).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `s` outside `[0, L]`, [`Error::NonFinite`].
    pub fn state(&self, s: f64) -> Result<CurveState, Error> {
        let (i, local, before) = self.locate(s)?;
        let mut st = self.segments[i].state(local)?;
        st.s = s;
        st.energy += before;
        Ok(st)
    }

    /// The state at arc length `s` of the segment leaving there: at a knot,
    /// the next segment's start (its angle and curvature after a corner),
    /// where [`Spline::state`] gives the arriving segment's end.
    ///
    /// # Errors
    /// As [`Spline::state`].
    pub fn state_leaving(&self, s: f64) -> Result<CurveState, Error> {
        let (i, local, before) = self.locate(s)?;
        let c = &self.segments[i];
        let (i, local, before) = if local >= c.length() && i + 1 < self.segments.len() {
            (i + 1, 0.0, before + c.bending_energy())
        } else {
            (i, local, before)
        };
        let mut st = self.segments[i].state(local)?;
        st.s = s;
        st.energy += before;
        Ok(st)
    }

    /// `n` states uniformly spaced in arc length over the whole spline.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `n` outside `2..=MAX_SAMPLES`;
    /// [`Error::NoCurve`] where no spline was found.
    pub fn sample(&self, n: usize) -> Result<Vec<CurveState>, Error> {
        check_sample_count(n)?;
        if self.segments.is_empty() {
            return Err(Error::NoCurve("no spline was found, so there is nothing to sample"));
        }
        let total = self.length();
        (0..n).map(|j| self.state(total * j as f64 / (n - 1) as f64)).collect()
    }

    /// The status in words.
    pub fn message(&self) -> String {
        let n = self.problem.knots.len();
        let kind = if self.problem.closed { "closed" } else { "open" };
        let name = self.problem.model.name();
        let switched = if self.switched {
            "; the minimum followed from the previous spline ceased to be one, so this is the minimum reached \
             from there"
        } else {
            ""
        };
        let budget = if self.budget_spent {
            format!(
                "; the search stopped at its work budget (LIMITS['spline_work'] = {SPLINE_WORK} segment \
                 iterations) before trying every start{}",
                if self.segments.is_empty() { "" } else { ", so a minimum of lower energy may exist" }
            )
        } else {
            String::new()
        };
        match (self.status, self.alternative) {
            (_, Some(alt)) => format!(
                "no {kind} {name} spline through {n} knots that is a local minimum was found: with the length \
                 free a segment can lower its bending energy by growing without bound, so no curve of least \
                 energy exists (Horn; Levien's MEC); returned instead: the {} spline through the same knots, a bounded minimum ({} Newton and \
                 descent iteration(s))",
                alt.name(),
                self.iterations
            ),
            (Status::Ok, None) => {
                let verdict = match self.stable {
                    Some(true) => "a strict local minimum of its energy",
                    Some(false) => "stationary but not a local minimum of its energy (a saddle)",
                    None => "stationary; whether it is a local minimum is undecided (degenerate second variation)",
                };
                format!(
                    "{kind} {name} spline through {n} knots in {} Newton and descent iteration(s); \
                     {verdict}{switched}{budget}",
                    self.iterations
                )
            }
            (Status::NoStableMinimizer, None) => format!(
                "the {kind} {name} spline through {n} knots found is stationary but {}: {}{budget}",
                if self.stable.is_none() { "its stability is undecided" } else { "not a strict local minimum" },
                match self.problem.model {
                    Model::Free => {
                        "with the length free the bending energy falls as the curve grows, so no curve of least \
                         energy exists near it (Horn; Levien's MEC)"
                    }
                    _ => "a curve of lower energy of the same length exists next to it",
                }
            ),
            (Status::NoSolution, None) => format!(
                "no {kind} {name} spline was found through these {n} knots: neither Newton's method nor the descent \
                 of the energy from the circle, Catmull-Rom and chord tangents converged in {} iterations (largest \
                 residual {:.3e} at unit mean chord){}{budget}",
                self.iterations,
                self.residual,
                match self.problem.model {
                    Model::Free => "; with the length free a stationary spline need not exist (Levien: the MEC \
                                    has none for many inputs; along the tension splines the length grows as sigma \
                                    -> 0): try the scale-invariant energy"
                        .to_string(),
                    Model::Tension { sigma } if sigma * self.mean_chord().powi(2) > HIGH_TENSION => {
                        let h = self.mean_chord();
                        format!(
                            "; the tension is high for knots this far apart: sigma*h^2 = {:.1} (h = {h:.6}, the mean \
                             knot spacing), where each segment turns in layers of width sqrt(2/sigma) and its end \
                             moves like exp(sqrt(sigma/2)*h) with its start data, which the search does not \
                             resolve; sigma below {:.6} (= {HIGH_TENSION}/h^2), or energy='scale_invariant' (free \
                             of scale), is solved for most knots",
                            sigma * h * h,
                            HIGH_TENSION / (h * h)
                        )
                    }
                    _ => "; knots far apart relative to their spacing, very sharp turns or a total length far above \
                          the polygon make this likely"
                        .to_string(),
                }
            ),
        }
    }
}

/// Normalised tension `σh²` (h the mean knot spacing) above which the
/// message of a failed tension spline names the tension as the cause.
pub const HIGH_TENSION: f64 = 60.0;

impl Spline {
    /// The mean chord of the knot polygon.
    fn mean_chord(&self) -> f64 {
        let n = self.problem.knots.len();
        self.problem.polygon_length() / if self.problem.closed { n } else { n - 1 } as f64
    }
}

impl ArcLengthCurve for Spline {
    fn length(&self) -> f64 {
        Spline::length(self)
    }
    fn state_at(&self, s: f64) -> Result<CurveState, Error> {
        self.state(s)
    }
    /// The arc lengths of the corner knots (not the first of a closed spline).
    fn breaks(&self) -> Vec<f64> {
        let ends = self.ends();
        let n = self.problem.knots.len();
        (1..self.segments.len()).filter(|&k| self.problem.corners[k % n]).map(|k| ends[k].0).collect()
    }
}
