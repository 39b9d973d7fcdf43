//! The true spline: an elastic curve through `n ≥ 2` knots, open or closed,
//! one exact elastic segment (BW eq. 3, the core's [`Elastica`]) between
//! consecutive knots, one tension σ for the whole spline, G2 at every
//! smooth interior knot (position, tangent and curvature continuous; κ' may
//! jump: the duck's point force), G1 at a knot with a given tangent, and
//! independent pieces at corners. Open ends (and the ends at corners) are
//! clamped where a tangent is given, else natural (κ = 0).
//!
//! The energies are the papers' side conditions ([`Model`]):
//! tension (BW: `Σ∫(κ² + σ)` with σ given), free length (Horn; Levien's MEC:
//! σ = 0), fixed total length (Kallay: σ the multiplier of `ΣL_i = L`) and
//! scale-invariant (Bruckstein–Netravali eq. 2.8: `L·Σ∫κ²`, stationary
//! where `dB + (B/L) dL = 0`, i.e. a tension spline with `σ = B/L`).
//!
//! **Method: one global Newton.** Unknowns: the tangent angle `θ_k` at every
//! knot (two at a corner), each segment's `(κ0, κ0', L)`, and σ where it is
//! not given. Equations: each segment meets the next knot with the next
//! knot's angle (3 each); at each knot either `κ_end(left) − κ0(right) = 0`
//! (smooth), `κ0 = 0` / `κ_end = 0` (natural end) or `θ_k` given (clamp);
//! plus `ΣL_i = L` or `σΣL_i − ΣB_i = 0`. Every iteration evaluates each
//! segment once in closed form, with the derivatives in `(κ0, κ0')` (and
//! σ) by forward differences of the closed form (the derivatives in `L`
//! and in the start angle are exact: `(cos θ, sin θ, κ, κ')` and the
//! rotation). Each segment's 3 equations are solved for its 3 unknowns in
//! terms of its two knot angles (a 3×3 inverse), which leaves a tridiagonal
//! system in the knot angles (cyclic for a closed spline, bordered by σ):
//! cost linear in the knots. A nested design (Clothoids, Spiro's outer
//! loop) would solve every segment to convergence inside every outer
//! iteration; here all unknowns move together. Damped by backtracking on
//! the squared residual, at most [`MAX_NEWTON`] iterations.
//!
//! First guess: the tangent of the circle through three consecutive knots
//! (the natural-cubic rule `ψ0 = −ψ1/2` at natural ends), each segment's
//! `(κ0, κ0', L)` from the small-angle cubic through its chord. Where
//! Newton does not converge from there, each segment is first polished by
//! a 3×3 Newton on its own end conditions, or replaced by the minimiser of
//! Brunnett–Wendt's G1 Hermite problem ([`solve_tension`]), and then
//! continued from a spline that converges (the scale-invariant one, else
//! the tension spline at σ = 1) along σ or the total length.
//!
//! **The minimum.** A stationary spline may be a saddle; the answer is the
//! least-energy local minimum found by [`descent`] (a trust-region Newton
//! on the energy reduced to the knot angles) from the direct result and
//! from several first tangents, the scale-invariant and fixed-length
//! energies along the tension minima in σ, a fixed length also with one
//! segment moved to another branch (see [`run`]).
//!
//! The problem is solved in the frame where the mean chord is 1 (σ scales
//! as 1/c², κ as 1/c, κ' as 1/c²), so the solution scales with the data.
//!
//! **Stability** (a strict local minimum among curves through the same
//! knots, same clamps): the energy reduced to the knot angles, `E(θ) =
//! Σ E_i(θ_i, θ_{i+1})`, has gradient `∂E/∂θ_k = 2(κ_end,k−1 − κ0,k)` (the
//! moment: the stationarity residuals above), so its Hessian is twice the
//! tridiagonal matrix of the Newton step. By Haynsworth's inertia
//! additivity the index of the second variation of `Σ∫(κ² + σ)` is the sum
//! of each segment's clamped index (its conjugate points: zeros in `(0, L)`
//! of `D(s) = det ∂(x, y, θ)(s)/∂(κ0, κ0', s)`, the free-length Jacobi
//! determinant) and the index of that reduced Hessian. Fixed length
//! (Maddocks 1987): the constrained index is `index − 1 + [dL/dσ < 0]`.
//! Scale-invariant: `(LB)'' = L·H_σ − 2σ ∇L∇Lᵀ`, so a minimum needs index 0
//! and `1 + (2σ/L) dL/dσ > 0` (the matrix determinant lemma).
//! `dL/dσ` along the branch comes from the same tridiagonal system.

mod descent;
mod guess;
mod layout;
mod linear;
mod memo;
mod newton;
mod pieces;
mod problem;
mod result;
mod segment;
mod shape;
mod stability;

pub use problem::SplineProblem;
pub use result::{ArcIndex, Spline, WarmStart};

use crate::fixed_length::solve_length;
use crate::model::{Model, Status};
use crate::tension::solve_tension;
use descent::{chord_segments, descend, rewind};
use guess::{angles_by, circle_sigma, guess_angles, guess_segments, START_RULES};
use layout::{Layout, Side, State};
use memo::SegMemo;
use newton::{continuation, max_abs, newton, residuals};
use result::Warm;
use segment::{chord_guess, polish};
use stability::stability;
use std::f64::consts::TAU;
use std::sync::Arc;
use truespline_core::{wrap_angle, CurveState, Elastica, Pose};

/// Most knots one spline may have (the memory is linear in it).
pub const MAX_KNOTS: usize = 1_000_000;

/// The tension σ of a spline whose energy is `tension` and whose σ is not
/// given (Python `spline()`, the CLI, the JSON API).
pub const SPLINE_SIGMA: f64 = 1.0;

/// Above this many knots a fresh solve whose direct Newton ends at a strict
/// local minimum returns it without the descents from the other starts
/// (each costs as much as the whole solve: at 10⁶ knots minutes instead of
/// seconds).
pub const MANY_KNOTS: usize = 20_000;

/// The work budget of one solve, in segment iterations (Newton or descent
/// iterations times segments; one costs 1–10 µs): past it no further start
/// of the least-energy search is tried and a descent stops where it is, so
/// that the search ends within about a minute whatever the knots (a
/// 30,000-knot random walk took 170 s without it). The direct Newton is
/// always run to its end. A 10,000-knot random walk needs 5.5·10⁶.
pub const SPLINE_WORK: usize = 6_000_000;

/// Most Newton iterations of one solve.
pub const MAX_NEWTON: usize = 60;

/// Newton iterations tried from a start rule before its descent: from a
/// start in a minimum's quadratic basin Newton converges in 4 or 5 (the
/// benchmark's waves); beyond that the descent is the cheaper way.
const NEWTON_FIRST: usize = 6;

/// Converged when every residual, in the unit-mean-chord frame, is below
/// this (positions, angles and curvatures are all of order 1 there).
pub const SPLINE_TOL: f64 = 1e-12;

/// Solve `problem` from scratch (with corners, under tension or the free
/// length, piece by piece: the pieces between corners are independent).
///
/// # Errors
/// None beyond those of [`SplineProblem::new`]; a spline that cannot be
/// found is a result with [`Status::NoSolution`].
pub fn solve_spline(problem: &SplineProblem) -> Spline {
    if let Some(sp) = pieces::solve_by_pieces(problem) {
        return sp;
    }
    let lay = Layout::new(problem);
    let (theta, wrap) = guess_angles(&lay);
    let sigma0 = match problem.model {
        Model::Tension { sigma } => sigma * lay.scale * lay.scale,
        Model::Free => 0.0,
        Model::ScaleInvariant => circle_sigma(&lay),
        Model::FixedLength { .. } => 1.0,
    };
    let mut st = State { theta, u: vec![[0.0; 3]; lay.segs.len()], sigma: sigma0, wrap };
    for i in 0..lay.segs.len() {
        st.u[i] = chord_guess(st.start(&lay, i), st.target(&lay, i));
    }
    run(problem, &lay, st, vec![SegMemo::default(); lay.segs.len()], None, false)
}

/// Solve `problem` starting from `previous` (a solved spline through the
/// same number of knots, e.g. before one knot moved): its angles and
/// segment data as the first guess. Falls back to [`solve_spline`] where
/// that does not converge.
pub fn solve_spline_from(problem: &SplineProblem, previous: &Spline) -> Spline {
    let same = previous.segments.len() == Layout::new(problem).segs.len()
        && previous.problem.knots.len() == problem.knots.len()
        && previous.problem.closed == problem.closed
        && previous.problem.corners == problem.corners
        && previous.problem.tangents.iter().map(Option::is_some).eq(problem.tangents.iter().map(Option::is_some))
        && std::mem::discriminant(&previous.problem.model) == std::mem::discriminant(&problem.model);
    if !same {
        return solve_spline(problem);
    }
    if let Some(w) = &previous.warm.0 {
        // The predecessor's own state, frame and memo: only what moved is evaluated again.
        let lay = Layout::in_frame(problem, w.origin, w.scale);
        let mut st = w.state.clone();
        if let Model::Tension { sigma } = problem.model {
            st.sigma = sigma * w.scale * w.scale;
        }
        for (k, s) in lay.slots.iter().enumerate() {
            if let Some(t) = s.fixed {
                st.theta[k] = t;
            }
        }
        let warm = run(problem, &lay, st, w.memo.clone(), Some((previous, w.as_ref())), true);
        return if warm.status == Status::NoSolution { solve_spline(problem) } else { warm };
    }
    let lay = Layout::new(problem);
    let c = lay.scale;
    let (mut theta, wrap) = guess_angles(&lay);
    let mut u = vec![[0.0; 3]; lay.segs.len()];
    for (t, &o) in lay.seg_orig.iter().enumerate() {
        let seg = &previous.segments[o];
        u[t] = [seg.kappa0() * c, seg.dkappa0() * c * c, seg.length() / c];
        let [_, _, a, b] = lay.segs[t];
        theta[a] = seg.start().theta;
        if !(lay.cyclic && t + 1 == lay.segs.len()) {
            theta[b] = seg.end().theta;
        }
    }
    let wrap = if lay.cyclic {
        let last = &previous.segments[*lay.seg_orig.last().expect("a segment")];
        last.end().theta - theta[0]
    } else {
        wrap
    };
    let st = State { theta, u, sigma: previous.sigma * c * c, wrap };
    let warm = run(problem, &lay, st, vec![SegMemo::default(); lay.segs.len()], None, true);
    if warm.status == Status::NoSolution {
        solve_spline(problem)
    } else {
        warm
    }
}

/// Solve `problem` from `guide`, another spline along the same curve
/// (e.g. through fewer or more knots of it), `at[k]` the arc length along
/// `guide` nearest knot `k`: the first guess takes each knot angle and
/// each segment's start curvature from `guide` there. As a warm start
/// (see [`solve_spline_from`]), a direct result that is a strict local
/// minimum is returned without the other starts; falls back to
/// [`solve_spline`] where no spline is found from there.
pub fn solve_spline_near(problem: &SplineProblem, guide: &Spline, at: &[f64]) -> Spline {
    let n = problem.knots.len();
    let states: Option<Vec<CurveState>> = at.iter().map(|&s| guide.state_leaving(s).ok()).collect();
    let Some(mut states) = states.filter(|s| s.len() == n && !guide.segments.is_empty()) else {
        return solve_spline(problem);
    };
    // The guide's angle unwrapped along it: each segment's start angle
    // may differ from the previous end by a multiple of 2π (a corner by
    // its turn in (−π, π]), so the angles are carried segment to segment.
    let segs = &guide.segments;
    let mut start_of = Vec::with_capacity(segs.len());
    let mut unwrapped = segs[0].start().theta;
    for (i, c) in segs.iter().enumerate() {
        if i > 0 {
            unwrapped += wrap_angle(c.start().theta - segs[i - 1].end().theta);
        }
        start_of.push(unwrapped - c.start().theta);
        unwrapped += c.end().theta - c.start().theta;
    }
    // The unwrapped angle of the segment leaving (or arriving at) `s`.
    let leaving = |s: f64| -> f64 {
        guide.state_leaving(s).map_or(f64::NAN, |st| {
            let (i, local, _) = guide.locate(s).unwrap_or((0, 0.0, 0.0));
            let i = if local >= segs[i].length() && i + 1 < segs.len() { i + 1 } else { i };
            st.theta + start_of[i]
        })
    };
    let arriving = |s: f64| -> f64 {
        guide.state(s).map_or(f64::NAN, |st| st.theta + guide.locate(s).map_or(0.0, |(i, _, _)| start_of[i]))
    };
    for (k, st) in states.iter_mut().enumerate() {
        st.theta = leaving(at[k]);
    }
    let lay = Layout::new(problem);
    let c = lay.scale;
    let (mut theta, _) = guess_angles(&lay);
    let total = guide.length();
    // Turning of `guide` from knot k to the next, arriving there (across
    // its end when closed).
    let turning = |k: usize| {
        let j = (k + 1) % n;
        if j > k {
            arriving(at[j]) - states[k].theta
        } else {
            (arriving(total) - states[k].theta) + (arriving(at[j]) - leaving(0.0))
        }
    };
    let mut u = vec![[0.0; 3]; lay.segs.len()];
    for (t, &o) in lay.seg_orig.iter().enumerate() {
        let j = (o + 1) % n;
        let length = if j > o { at[j] - at[o] } else { total - at[o] + at[j] };
        let st = &states[o];
        u[t] = [st.kappa * c, st.dkappa * c * c, length.max(1e-12 * total) / c];
        let [_, _, a, b] = lay.segs[t];
        theta[a] = st.theta;
        if !(lay.cyclic && t + 1 == lay.segs.len()) {
            theta[b] = st.theta + turning(o);
        }
    }
    let wrap = if lay.cyclic {
        let o = *lay.seg_orig.last().expect("a segment");
        states[o].theta + turning(o) - theta[0]
    } else {
        0.0
    };
    for (k, sl) in lay.slots.iter().enumerate() {
        if let Some(t) = sl.fixed {
            // The given angle, on the guide's turn.
            theta[k] = t + std::f64::consts::TAU * ((theta[k] - t) / std::f64::consts::TAU).round();
        }
    }
    let mut st = State { theta, u, sigma: guide.sigma * c * c, wrap };
    // A segment that is not one of the guide's (it spans a knot the guide
    // has, or ends where the guide has none) misses its next knot from the
    // guide's data: solved for its own end conditions first.
    for i in 0..lay.segs.len() {
        let (start, target) = (st.start(&lay, i), st.target(&lay, i));
        let misses = st
            .end(&lay, i)
            .is_none_or(|e| (e.x - target[0]).hypot(e.y - target[1]) + (e.theta - target[2]).abs() > 1e-6);
        if misses {
            // Polished from the guide's data, else from the small-angle
            // cubic; a polish that found a loop is not taken.
            let short = |u: &[f64; 3]| u[2] < 1.5 * target[0].hypot(target[1]);
            let from = |u0| polish(start, target, st.sigma, u0).filter(short);
            if let Some(u) = from(st.u[i]).or_else(|| from(chord_guess(start, target))) {
                st.u[i] = u;
            }
        }
    }
    let near = run(problem, &lay, st, vec![SegMemo::default(); lay.segs.len()], None, true);
    if near.status == Status::NoSolution {
        solve_spline(problem)
    } else {
        Spline { switched: false, ..near }
    }
}

/// Where the search ended: the spline's state and verdict, and whether it
/// is another minimum than the one warm-started from, or another model's
/// spline (no minimiser of the problem's own energy was found).
struct Found {
    state: State,
    stable: Option<bool>,
    switched: bool,
    alternative: Option<Model>,
}

/// The search for the least-energy local minimum from the first guess `st`.
///
/// 1. The direct global Newton (from `st`, then from polished segments).
///    Following a previous spline (`follow`), a stable result is the minimum the user is on
///    and is returned at once; so is a stable result for more than
///    [`MANY_KNOTS`] knots (the other starts would multiply the work).
/// 2. Descents of the reduced energy ([`descent`]) from the direct result
///    where it is not a minimum (along its negative mode), and, cold, from
///    the circle, Catmull–Rom and chord tangents ([`guess::START_RULES`]).
///    σ given (tension, free): directly. Scale-invariant: the tension
///    minima along σ to `σ = B/L` (the minimum over σ of `T(σ)²/4σ`,
///    `T(σ)` the tension minimum, equals the least `L·B`). Fixed length:
///    along σ to `ΣL_i = L` (`L(σ)` falls with σ), continued along the
///    length beyond σ's reach. These two also start from a taut strip
///    ([`SIGMA_TAUT`]) and follow its minimum down in σ.
/// 3. Fixed length, cold: from the least minimum found, each segment on
///    each of its other two-pose curves, then the descent at the length
///    ([`switched_branches`]).
/// 4. Of the minima found, the least energy; the free length without a
///    minimum returns the scale-invariant spline, named.
fn run(
    problem: &SplineProblem,
    lay: &Layout,
    st: State,
    mut memo: Vec<SegMemo>,
    prev: Option<(&Spline, &Warm)>,
    follow: bool,
) -> Spline {
    let side = side_of(problem, lay);
    let (mut used, mut res) = (0, f64::INFINITY);
    let memo = &mut memo;
    let model = problem.model;
    let attempt = |mut init: State, cap: usize, used: &mut usize, res: &mut f64, memo: &mut Vec<SegMemo>| {
        let (it, good, r) = newton(lay, &mut init, side, cap, memo);
        *used += it;
        *res = res.min(r);
        good.then_some(init)
    };
    let mut direct = attempt(st.clone(), MAX_NEWTON, &mut used, &mut res, memo);
    if direct.is_none() {
        let mut polished = st.clone();
        if guess_segments(lay, &mut polished) {
            direct = attempt(polished, MAX_NEWTON, &mut used, &mut res, memo);
        }
    }
    let mut found: Vec<Found> = Vec::new();
    let mut from_saddle = None;
    if let Some(d) = direct {
        let verdict = stability(lay, &d, model, memo);
        if verdict == Some(true) && (follow || problem.knots.len() > MANY_KNOTS) {
            let f = Found { state: d, stable: verdict, switched: false, alternative: None };
            return finish(problem, lay, Some(f), used, res, memo, prev);
        }
        if verdict != Some(true) {
            from_saddle = Some(d.clone());
        }
        found.push(Found { state: d, stable: verdict, switched: false, alternative: None });
    }
    // The starts of the descents: the saddle (or the warm state), then the
    // rules. From a rule's start Newton runs first, [`NEWTON_FIRST`] steps:
    // where it reaches a stable stationary point, that minimum stands for
    // the start (a few steps instead of a descent: on the benchmark's waves
    // the cold solve takes 16 instead of 55 µs a knot; on 400 random sets
    // the answers are the same); the descent runs where it does not.
    let mut starts: Vec<(State, bool)> = from_saddle.into_iter().map(|s| (s, false)).collect();
    if follow {
        starts.push((st.clone(), false));
    }
    let have_min = found.iter().any(|f| f.stable == Some(true));
    for (j, rule) in START_RULES.iter().enumerate() {
        if j == 0 && have_min {
            continue; // the direct Newton started there and found a minimum
        }
        let (theta, wrap) = angles_by(lay, *rule);
        let mut s = State { theta, u: st.u.clone(), sigma: st.sigma, wrap };
        chord_segments(lay, &mut s);
        starts.push((s, true));
    }
    if !matches!(side, Side::Given) {
        let (theta, wrap) = guess_angles(lay);
        let mut s = State { theta, u: st.u.clone(), sigma: SIGMA_TAUT, wrap };
        if guess_segments(lay, &mut s) {
            starts.push((s, false));
        }
    }
    let switched = follow;
    // The longest tension minimum that buckled short of a fixed length.
    let mut buckled: Option<State> = None;
    for (start, newton_first) in starts {
        if budget_spent(lay, used) {
            break;
        }
        if newton_first {
            let reached = attempt(start.clone(), NEWTON_FIRST, &mut used, &mut res, memo);
            if let Some(d) = reached.filter(|d| stability(lay, d, model, memo) == Some(true)) {
                found.push(Found { state: d, stable: Some(true), switched, alternative: None });
                if switched {
                    break;
                }
                continue;
            }
        }
        let minimum = match side {
            Side::Given => descend_at(lay, start, side, model, memo, &mut used),
            Side::ScaleInvariant | Side::Length(_) => {
                along_sigma(lay, start, side, model, memo, &mut used, &mut buckled)
            }
        };
        if let Some(state) = minimum {
            found.push(Found { state, stable: Some(true), switched, alternative: None });
            if switched {
                break; // the nearest minimum is the one the user moves to
            }
        }
    }
    if let (Side::Length(total), Some(base)) = (side, &buckled) {
        if !found.iter().any(|f| f.stable == Some(true)) {
            if let Some(state) = looped(lay, base, total, model, memo, &mut used) {
                found.push(Found { state, stable: Some(true), switched, alternative: None });
            }
        }
    }
    let energy = |s: &State| objective(lay, s, model);
    let least = found
        .iter()
        .filter(|f| f.stable == Some(true))
        .min_by(|a, b| energy(&a.state).total_cmp(&energy(&b.state)))
        .map(|f| f.state.clone());
    // At a fixed length only: under tension and scale-invariant the same
    // switch reaches lower minima on campaign cases 4, 16, 38, 1002 and
    // 1006 (and the six knots at σ = 1), each a curve that crosses
    // itself where the other starts end at one that does not; which of the
    // two a designer is given is a choice the API does not offer yet.
    if let (Side::Length(_), false, Some(base)) = (side, follow, least) {
        if lay.segs.len() <= MAX_SWITCH_SEGMENTS {
            if let Some(state) = switched_branches(lay, &base, side, model, memo, &mut used) {
                found.push(Found { state, stable: Some(true), switched, alternative: None });
            }
        }
    }
    if model == Model::Free && !found.iter().any(|f| f.stable == Some(true)) {
        let mut s = st.clone();
        s.sigma = circle_sigma(lay);
        chord_segments(lay, &mut s);
        let scale_invariant =
            along_sigma(lay, s, Side::ScaleInvariant, Model::ScaleInvariant, memo, &mut used, &mut None);
        if let Some(state) = scale_invariant {
            let f = Found { state, stable: Some(false), switched: false, alternative: Some(Model::ScaleInvariant) };
            return finish(problem, lay, Some(f), used, res, memo, prev);
        }
    }
    let best = found.into_iter().min_by(|a, b| {
        (a.stable != Some(true)).cmp(&(b.stable != Some(true))).then(energy(&a.state).total_cmp(&energy(&b.state)))
    });
    finish(problem, lay, best, used, res, memo, prev)
}

/// A descent of the reduced energy from `start` ([`descend`]: at its σ,
/// or at the fixed length of `side`): the minimum, converged, if one is
/// reached.
fn descend_at(
    lay: &Layout,
    mut start: State,
    side: Side,
    model: Model,
    memo: &mut [SegMemo],
    used: &mut usize,
) -> Option<State> {
    let verdict = |s: &State, m: &mut [SegMemo]| stability(lay, s, model, m);
    descend(lay, &mut start, side, memo, used, verdict).then_some(start)
}

/// Most tension minima evaluated along σ by [`along_sigma`].
const MAX_SIGMA_STEPS: usize = 60;

/// The scale-invariant or fixed-length minimum from the tension minima
/// along σ: `h(σ) = σ − B/L` (scale-invariant) or `L − L(σ)` (fixed
/// length), both rising with σ, bracketed by factors of 4 from `start`'s σ
/// and narrowed by the Illinois rule in `asinh(σ/σ_min)` (log σ on either
/// side of 0) to `|h| ≤ 1e-7`, then converged by the global Newton with the
/// side equation and checked by the model's own stability verdict. A fixed
/// length longer than the σ > 0 tension minima reach is a compressed
/// strip: the bracket goes on through negative σ ([`next_sigma`]), the
/// descents following the local minima there; where that fails, the least-σ
/// minimum is continued along the length, and where that ends at a saddle
/// the least-σ minimum is left in `buckled` (the longest of the starts')
/// for [`looped`].
fn along_sigma(
    lay: &Layout,
    start: State,
    side: Side,
    model: Model,
    memo: &mut [SegMemo],
    used: &mut usize,
    buckled: &mut Option<State>,
) -> Option<State> {
    let tension = Model::Tension { sigma: 1.0 };
    let h = |s: &State| -> f64 {
        let len = s.length();
        match side {
            Side::Length(total) => total - len,
            _ => s.sigma - s.ends(lay).map_or(f64::NAN, |e| e.iter().map(|e| e.energy).sum::<f64>()) / len,
        }
    };
    let at = |sigma: f64, from: &State, memo: &mut [SegMemo], used: &mut usize| {
        let s = descend_at(lay, State { sigma, ..from.clone() }, Side::Given, tension, memo, used)?;
        let v = h(&s);
        v.is_finite().then_some((s, v))
    };
    let sigma0 = if start.sigma > 0.0 { start.sigma } else { 1.0 };
    let (mut a, mut ha) = at(sigma0, &start, memo, used)?;
    let (mut b, mut hb) = (a.clone(), ha);
    let mut steps = 0;
    // Bracket: a with h ≤ 0, b with h ≥ 0.
    while (ha > 0.0) == (hb > 0.0) && steps < MAX_SIGMA_STEPS {
        steps += 1;
        let (from, up) = if ha > 0.0 { (&a, false) } else { (&b, true) };
        let next =
            next_sigma(from.sigma, up, matches!(side, Side::Length(_))).and_then(|sigma| at(sigma, from, memo, used));
        let Some((s, v)) = next else {
            // Fixed length longer than σ's reach: continue along the length.
            let Side::Length(total) = side else { return None };
            let base = if ha > 0.0 { a } else { b };
            let mut cont = base.clone();
            let from_len = cont.length();
            let step = |_: &mut State, p: f64| Side::Length(p);
            let (ok, _) = continuation(lay, &mut cont, from_len, total, step, used, memo);
            if ok && stability(lay, &cont, model, memo) == Some(true) {
                return Some(cont);
            }
            if buckled.as_ref().is_none_or(|b| b.length() < base.length()) {
                *buckled = Some(base);
            }
            return None;
        };
        if up {
            if v <= 0.0 {
                (a, ha) = (s.clone(), v);
            }
            (b, hb) = (s, v);
        } else {
            if v > 0.0 {
                (b, hb) = (s.clone(), v);
            }
            (a, ha) = (s, v);
        }
    }
    // Illinois in log σ.
    let (mut side_a, mut side_b) = (0u8, 0u8);
    let mut best = if ha.abs() < hb.abs() { a.clone() } else { b.clone() };
    while steps < MAX_SIGMA_STEPS && ha.abs().min(hb.abs()) > 1e-7 {
        steps += 1;
        let (la, lb) = (to_line(a.sigma), to_line(b.sigma));
        let (wa, wb) = (if side_a >= 2 { 0.5 } else { 1.0 }, if side_b >= 2 { 0.5 } else { 1.0 });
        let t = (wb * hb * la - wa * ha * lb) / (wb * hb - wa * ha);
        let t = if t.is_finite() && t > la.min(lb) && t < la.max(lb) { t } else { 0.5 * (la + lb) };
        let sigma = from_line(t);
        let from = if (t - la).abs() < (t - lb).abs() { a.clone() } else { b.clone() };
        let Some((s, v)) = at(sigma, &from, memo, used) else { break };
        if v <= 0.0 {
            (a, ha, side_a, side_b) = (s.clone(), v, 0, side_b + 1);
        } else {
            (b, hb, side_b, side_a) = (s.clone(), v, 0, side_a + 1);
        }
        if v.abs() <= ha.abs().min(hb.abs()) {
            best = s;
        }
    }
    let (it, good, _) = newton(lay, &mut best, side, MAX_NEWTON, memo);
    *used += it;
    (good && stability(lay, &best, model, memo) == Some(true)).then_some(best)
}

/// The σ (unit mean chord) of the last start of the scale-invariant and
/// fixed-length searches: a taut strip, its curvature within about
/// `1/√σ` (an eighth of a chord) of the knots, from which [`along_sigma`]
/// follows the tension minima down in σ. The rules' starts begin at the
/// circles' σ and may follow another branch: on campaign case 1006 (25
/// knots, closed) they reach `L·∫κ²` = 3482.34, the taut start 3303.43,
/// the discretised minimum. (At σ = 256 the descent from the polished
/// segments fails there: steeper boundary layers, no gain.)
const SIGMA_TAUT: f64 = 64.0;

/// The fixed-length minimum where the slack goes into one segment, tried
/// where no start reached a minimum: from the tension minimum `base`
/// (shorter than `total`, [`along_sigma`]'s `buckled`), for each segment in
/// turn, its least-energy stable curve of its own length plus the whole
/// slack (Kallay's problem, [`solve_length`], a loop where the slack is
/// large), the others polished at that curve's σ, converged by the global
/// Newton at the total length; the least energy of the stable results.
/// (Campaign case 1001: 19 knots, a total length 1.5 times the polygon;
/// the tension minima buckle below σ = −5.2 at unit mean chord, 7.8 short
/// of it, and their continuation along the length ends at a saddle; the
/// minimum, ∫κ² = 5.018 as the discretisation from its curve finds, puts
/// the slack in one segment 20 times its chord.) The budget bounds the
/// trials through their Newton iterations.
fn looped(
    lay: &Layout,
    base: &State,
    total: f64,
    model: Model,
    memo: &mut [SegMemo],
    used: &mut usize,
) -> Option<State> {
    let slack = total - base.length();
    least_per_segment(lay, base, model, used, |i, start, end, used| {
        // One period of κ holds a loop (and costs a quarter of two).
        let found = solve_length(start, end, base.u[i][2] + slack, 1).ok()?;
        let c = found.solutions.iter().find(|c| c.stable == Some(true)).map(|c| c.solution.curve)?;
        let mut st = State { sigma: c.sigma(), ..base.clone() };
        put_segment(lay, &mut st, i, &c);
        for j in (0..lay.segs.len()).filter(|&j| j != i) {
            st.u[j] = polish(st.start(lay, j), st.target(lay, j), st.sigma, st.u[j])?;
        }
        let (it, good, _) = newton(lay, &mut st, Side::Length(total), MAX_NEWTON, memo);
        *used += it;
        (good && stability(lay, &st, model, memo) == Some(true)).then_some(st)
    })
}

/// The least energy of the states `trial(i, start, end, used)` reaches for
/// each segment `i` (its start pose, and the target end pose of `base`),
/// the segments tried in turn until the work budget is spent.
fn least_per_segment(
    lay: &Layout,
    base: &State,
    model: Model,
    used: &mut usize,
    mut trial: impl FnMut(usize, Pose, Pose, &mut usize) -> Option<State>,
) -> Option<State> {
    let mut best: Option<(f64, State)> = None;
    for i in 0..lay.segs.len() {
        if budget_spent(lay, *used) {
            break;
        }
        let target = base.target(lay, i);
        let Some(st) = trial(i, base.start(lay, i), Pose::new(target[0], target[1], target[2]), used) else {
            continue;
        };
        let e = objective(lay, &st, model);
        if best.as_ref().is_none_or(|(b, _)| e < *b) {
            best = Some((e, st));
        }
    }
    best.map(|(_, st)| st)
}

/// Segment `i` of `st` replaced by the curve `c` from its start to its
/// target point and direction: the whole turns by which `c`'s end angle
/// differs from the target's go to the later angles ([`rewind`]).
fn put_segment(lay: &Layout, st: &mut State, i: usize, c: &Elastica) {
    let turns = ((c.end().theta - st.target(lay, i)[2]) / TAU).round() * TAU;
    rewind(lay, st, i, turns);
    st.u[i] = [c.kappa0(), c.dkappa0(), c.length()];
}

/// The least-energy minimum reached from the fixed-length minimum `base`
/// with one segment moved to its least-energy other two-pose tension curve
/// at `base`'s σ (Brunnett–Wendt, within [`SWITCH_PERIODS`]), by
/// the descent at the fixed length ([`descend`]: σ follows the length as
/// the angles move). The searches along σ follow each segment's branch;
/// a minimum with a segment on another branch can lie beyond a fold of
/// that branch. (Campaign case 1013: 27 knots, the search along σ ends at
/// `∫κ²` = 50.9675, σ = 0.675; with the third segment on its longer curve
/// the descent reaches 50.9010, σ = 1.665, the discretisation's minimum.)
fn switched_branches(
    lay: &Layout,
    base: &State,
    side: Side,
    model: Model,
    memo: &mut [SegMemo],
    used: &mut usize,
) -> Option<State> {
    least_per_segment(lay, base, model, used, |i, start, end, used| {
        let found = solve_tension(start, end, base.sigma.max(0.0), SWITCH_PERIODS).ok()?;
        let own = base.u[i][2];
        let c = found.solutions.iter().map(|s| s.curve).find(|c| (c.length() - own).abs() >= 1e-6 * own)?;
        let mut st = base.clone();
        put_segment(lay, &mut st, i, &c);
        descend_at(lay, st, side, model, memo, used)
    })
}

/// Periods of κ searched for another curve of a segment by
/// [`switched_branches`] (one holds the loops a minimiser can have).
const SWITCH_PERIODS: u32 = 1;

/// [`switched_branches`] runs up to this many segments (the campaign's
/// 3–30 knots): it costs one descent of the whole spline per segment,
/// quadratic in the segments (27 knots, case 1013: 0.45 s of 0.65 s).
const MAX_SWITCH_SEGMENTS: usize = 32;

/// The least |σ| of [`along_sigma`]'s bracket, and the most.
const SIGMA_MIN: f64 = 1e-8;
const SIGMA_MAX: f64 = 1e8;
/// The first negative σ tried below [`SIGMA_MIN`] (unit mean chord: the
/// strip's compression at which a segment of unit chord starts to buckle
/// is of order π²).
const SIGMA_FIRST_NEGATIVE: f64 = -1.0 / 64.0;

/// The next σ of the bracket from `sigma`: ×4 or ÷4 away from or towards
/// 0, through 0 to negative σ where `negative` (fixed length), `None`
/// beyond [`SIGMA_MIN`] … [`SIGMA_MAX`].
fn next_sigma(sigma: f64, up: bool, negative: bool) -> Option<f64> {
    let next = match (up, sigma > 0.0) {
        (true, true) => sigma * 4.0,
        (false, true) if sigma / 4.0 >= SIGMA_MIN => sigma / 4.0,
        (false, true) => SIGMA_FIRST_NEGATIVE,
        (false, false) => sigma * 4.0,
        (true, false) if sigma / 4.0 <= SIGMA_FIRST_NEGATIVE => sigma / 4.0,
        (true, false) => SIGMA_MIN,
    };
    (next.abs() <= SIGMA_MAX && (next > 0.0 || negative)).then_some(next)
}

/// σ on a line where the bracket's steps are even: `asinh(σ/σ_min)`, the
/// logarithm of |σ| on either side of 0.
fn to_line(sigma: f64) -> f64 {
    (sigma / SIGMA_MIN).asinh()
}

fn from_line(t: f64) -> f64 {
    t.sinh() * SIGMA_MIN
}

/// The side equation of the problem's energy.
fn side_of(problem: &SplineProblem, lay: &Layout) -> Side {
    match problem.model {
        Model::Tension { .. } | Model::Free => Side::Given,
        Model::ScaleInvariant => Side::ScaleInvariant,
        Model::FixedLength { length } => Side::Length(length / lay.scale),
    }
}

/// The model's energy at `st`, in the unit-mean-chord frame (NaN where a
/// segment cannot be evaluated).
fn objective(lay: &Layout, st: &State, model: Model) -> f64 {
    let Some(ends) = st.ends(lay) else { return f64::NAN };
    let (bend, len): (f64, f64) = (ends.iter().map(|e| e.energy).sum(), st.length());
    match model {
        Model::Tension { .. } => bend + st.sigma * len,
        Model::ScaleInvariant => bend * len,
        Model::Free | Model::FixedLength { .. } => bend,
    }
}

/// The spline in the caller's frame, verified, with its stability
/// verdict (`None` for the state: no spline was found). A segment equal
/// to `prev`'s (start, σ, κ0, κ0', L bit for bit) keeps `prev`'s segment
/// and its evaluated end; the check below verifies it against the knots.
fn finish(
    problem: &SplineProblem,
    lay: &Layout,
    found: Option<Found>,
    iterations: usize,
    residual: f64,
    memo: &mut Vec<SegMemo>,
    prev: Option<(&Spline, &Warm)>,
) -> Spline {
    let failed = |iterations, residual| Spline {
        problem: problem.clone(),
        segments: Vec::new(),
        sigma: f64::NAN,
        stable: None,
        status: Status::NoSolution,
        iterations,
        residual,
        switched: false,
        alternative: None,
        budget_spent: budget_spent(lay, iterations),
        warm: WarmStart::default(),
        index: Default::default(),
    };
    let Some(Found { state: st, stable, switched, alternative }) = found else {
        return failed(iterations, residual);
    };
    let c = lay.scale;
    let mut segments = vec![None; lay.segs.len()];
    let mut ends = vec![CurveState::default(); lay.segs.len()];
    for (t, &o) in lay.seg_orig.iter().enumerate() {
        let p = lay.pts[lay.segs[t][0]];
        let start = Pose::new(p[0] * c + lay.origin[0], p[1] * c + lay.origin[1], st.theta[lay.segs[t][2]]);
        let [k0, dk0, len] = st.u[t];
        let data = (start, st.sigma / (c * c), k0 / c, dk0 / (c * c), len * c);
        let kept = prev.and_then(|(sp, w)| {
            let seg = sp.segments.get(o)?;
            ((seg.start(), seg.sigma(), seg.kappa0(), seg.dkappa0(), seg.length()) == data).then(|| (*seg, w.ends[o]))
        });
        // Else one closed-form evaluation of the end in the caller's frame:
        // the check below, and finite ends and energies (as `Elastica::new_checked`).
        (segments[o], ends[o]) = match kept {
            Some((seg, end)) => (Some(seg), end),
            None => match Elastica::new(data.0, data.1, data.2, data.3, data.4) {
                Ok(seg) => (Some(seg), seg.end()),
                Err(_) => (None, CurveState::default()),
            },
        };
    }
    let Some(segments) = segments.into_iter().collect::<Option<Vec<Elastica>>>() else {
        return failed(iterations, residual);
    };
    let finite = ends.iter().all(|e| [e.x, e.y, e.theta, e.kappa, e.dkappa, e.energy].iter().all(|v| v.is_finite()));
    if !finite || !verified(problem, &segments, &ends) {
        return failed(iterations, residual);
    }
    let residual =
        st.memo_ends(lay, memo).map_or(f64::NAN, |e| max_abs(&residuals(lay, &st, &e, side_of(problem, lay))));
    let status = match (problem.model.has_stability(), stable, alternative) {
        (_, _, Some(_)) => Status::NoStableMinimizer,
        (true, Some(true), _) | (false, _, _) => Status::Ok,
        (true, _, _) => Status::NoStableMinimizer,
    };
    let sigma = st.sigma / (c * c);
    let warm =
        WarmStart(Some(Arc::new(Warm { origin: lay.origin, scale: c, state: st, memo: std::mem::take(memo), ends })));
    Spline {
        problem: problem.clone(),
        segments,
        sigma,
        stable,
        status,
        iterations,
        residual,
        switched,
        alternative,
        budget_spent: budget_spent(lay, iterations),
        warm,
        index: Default::default(),
    }
}

/// Whether `used` iterations have spent the work budget of a spline with
/// `lay`'s segments.
fn budget_spent(lay: &Layout, used: usize) -> bool {
    used.saturating_mul(lay.segs.len()) >= SPLINE_WORK
}

/// Relative tolerance of the final check in the caller's frame: positions
/// to `1e-10` of the mean chord, angles to `1e-10`, curvature jumps at
/// smooth knots to `1e-9` per mean chord (Newton stops at 1e-12; the rest
/// is the rounding of the change of frame).
const VERIFY_POS: f64 = 1e-10;

/// Positions are also allowed the rounding of the coordinates themselves,
/// `64ε·max(|x|, |y|)`: knots far from the origin relative to their spacing
/// (10⁶ knots on a circle, or a drawing at x = 10⁷ in steps of 1) cannot be
/// met closer than that in doubles.
const VERIFY_ROUNDING: f64 = 64.0 * f64::EPSILON;

const VERIFY_KAPPA: f64 = 1e-9;

/// Every segment (with its `ends`) meets its knots with the angles of its neighbours, and
/// every smooth knot (or natural end) has the curvature it must have.
fn verified(p: &SplineProblem, segs: &[Elastica], ends: &[CurveState]) -> bool {
    let n = p.knots.len();
    let scale = p.polygon_length() / segs.len() as f64;
    let m = segs.len();
    for (i, s) in segs.iter().enumerate() {
        let e = ends[i];
        let q = p.knots[(i + 1) % n];
        let a = s.start();
        let k = p.knots[i];
        let allowed = |p: [f64; 2]| VERIFY_POS * scale + VERIFY_ROUNDING * p[0].abs().max(p[1].abs());
        if (e.x - q[0]).hypot(e.y - q[1]) > allowed(q) || (a.x - k[0]).hypot(a.y - k[1]) > allowed(k) {
            return false;
        }
        if let Some(t) = p.tangents[i] {
            if wrap_angle(a.theta - t).abs() > VERIFY_POS {
                return false;
            }
        }
    }
    for k in 0..n {
        let inc = if k > 0 {
            Some(k - 1)
        } else if p.closed {
            Some(m - 1)
        } else {
            None
        };
        let out = (k < m).then_some(k);
        let natural_start = p.tangents[k].is_none() && (inc.is_none() || p.corners[k]);
        let natural_end = p.tangents[k].is_none() && (out.is_none() || p.corners[k]);
        if let Some(o) = out {
            if natural_start && segs[o].kappa0().abs() * scale > VERIFY_KAPPA {
                return false;
            }
        }
        if let Some(i) = inc {
            let e = ends[i];
            if natural_end && e.kappa.abs() * scale > VERIFY_KAPPA {
                return false;
            }
            if let (Some(o), false) = (out, p.corners[k]) {
                let s = segs[o].start();
                if wrap_angle(e.theta - s.theta).abs() > VERIFY_POS {
                    return false;
                }
                if p.tangents[k].is_none() && (e.kappa - segs[o].kappa0()).abs() * scale > VERIFY_KAPPA {
                    return false;
                }
            }
        }
    }
    true
}
