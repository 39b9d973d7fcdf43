//! Hermite interpolation by elastica with tension σ: every solution of
//! length at most `n` periods of κ (Brunnett & Wendt 1994, section 4).
//!
//! Problem: given start `(x0, y0, θ0)`, end `(x1, y1, θ1)` and `σ ≥ 0`, find
//! every elastic curve (BW eq. 3) with `x(0), x'(0), x(L), x'(L)` as given
//! and `L ≤ nT`. Unknowns: `κ(0), κ'(0), L`.
//!
//! Method (BW sections 3–4): normalise to `O = 0, U = (0, 1), |P| = 1`
//! (σ → σd²); for each value of the parameter (κ0, or κ0' in case 3) the
//! relations (14)–(16) give `κ1, κ0', κ1'` (Theorem 6); Theorem 7 gives the
//! unique `L ∈ (0, T]` with `κ(L) = κ1, κ'(L) = κ1'` (here
//! [`Elastica::length_to`], plus `jT` for the j-th further period), and by
//! Theorem 8 the curve then meets the end tangent, so one scalar equation
//! remains: `f(κ0) = x¹(L) − P¹ = 0` (35) / (36). Its zeros are searched on
//! the basic interval of Corollary 10 intersected with inequality (18).
//!
//! **Corrected misprint**: (18) as printed has `P²V¹κ0`; the discriminant of
//! (17) is `P²⟨P,V⟩κ0² + 2P²V¹κ0 + σP²(P² − ⟨P,V⟩) + (V¹)²` (factor 2).
//!
//! Bracketing: the paper's observations (at most two zeros per subinterval,
//! convex when two) are empirical, so they are not relied on. Each
//! subinterval between zeros of (40) (borderline crossings, where f has
//! logarithmic cusps) is sampled on a tanh-sinh grid, which crowds points
//! doubly exponentially towards its ends; cells that a slope test cannot
//! certify zero-free are bisected, sign changes are refined by Brent's
//! method and cells still uncertain by golden-section search for a minimum
//! of |f| (tangential zeros). Special values (45) split every subinterval
//! (the paper splits where f vanishes there; splitting always also
//! crowds samples around them, see `find_zeros`). Where (35) vanishes
//! identically (κ0' ≡ 0, Theorem 8's exception; e.g. straight-line data)
//! `x²(L) − P²` is searched instead. Where Theorem 7's L wraps from T to 0+,
//! whole periods are tried.
//! Every candidate is verified by the end conditions in the caller's frame.
//! Circles and the straight line (where Theorem 7 gives no unique L) are
//! checked directly. Completeness is tested against multi-start shooting.

use crate::bounds::kappa_m_bound;
use crate::interpolant::{dedupe_and_sort, Interpolant, Objective, Origin};
use crate::model::check_periods;
use crate::roots::zeros_between;
use std::f64::consts::{FRAC_PI_2, TAU};
use truespline_core::{wrap_angle, ChordFrame, Elastica, Error, Pose};

/// Sampling density: the tanh-sinh points of each subinterval are spaced in
/// its middle as `CELLS` uniform cells would be across the whole search
/// range (see `zeros_between`). In the cross-check against 8 times as many
/// (tests/completeness.rs) a third of 25 already lost nothing; 16 finds the
/// same 66,609 solutions as 25 on 20,000 random problems, 35 % faster.
pub const CELLS: usize = 16;
/// At least this many tanh-sinh cells per subinterval.
const MIN_CELLS: usize = 8;
/// Relative tolerance on (30) when inverting κ (Theorem 7).
const ORBIT_TOL: f64 = 1e-9;
/// Above this normalised tension σd² a solution whose middle runs along the
/// saddle κ ≈ 0 has κ decaying like exp(−sqrt(σ/2)·s), so its start data lie
/// within e^(−sqrt(σ/2)) of the borderline κ_m² = 2σ: beyond double precision
/// once sqrt(σ/2) exceeds ~ln(1e16) ≈ 37. Callers should say so when nothing
/// is found.
pub const RESOLVABLE_TENSION: f64 = 2000.0;

/// Normalised coordinates below this count as 0 for BW's case split.
const SNAP: f64 = 1e-12;

/// BW's normalised data: start at 0 with tangent (0, 1), end `P`, `|P| = 1`,
/// end tangent `V`, tension `σd²`; `d` the chord, `rot` the angle that
/// turns the caller's frame into this one.
#[derive(Debug, Clone, Copy)]
pub struct Normalized {
    /// Chord length d.
    pub chord: f64,
    /// `P = (P¹, P²)`.
    pub p: [f64; 2],
    /// `V = (V¹, V²)`.
    pub v: [f64; 2],
    /// `σ d²`.
    pub sigma: f64,
}

/// Brunnett–Wendt's case split of the normalised data (section 4): which
/// objective functions the search runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Case {
    /// `P² ≠ 0`: parameter κ0, two roots κ1 of (17).
    One,
    /// `P² = 0, V¹ ≠ 0`: parameter κ0, `κ1 = C` (21).
    Two,
    /// `P² = V¹ = 0`: parameter κ0', κ0 a root of (24).
    Three,
}

impl Case {
    /// The paper's number of the case: 1, 2 or 3.
    pub fn number(self) -> u8 {
        match self {
            Case::One => 1,
            Case::Two => 2,
            Case::Three => 3,
        }
    }

    /// The case numbered `n` (1, 2 or 3).
    pub fn from_number(n: u8) -> Option<Case> {
        [Case::One, Case::Two, Case::Three].get(usize::from(n).checked_sub(1)?).copied()
    }
}

/// All solutions, sorted by total energy (the first is the minimiser).
#[derive(Debug, Clone)]
pub struct TensionResult {
    /// The normalised problem.
    pub normalized: Normalized,
    /// BW's case split of the normalised data.
    pub case: Case,
    /// Solutions, sorted by total energy.
    pub solutions: Vec<Interpolant>,
    /// Objective evaluations used.
    pub evaluations: usize,
}

impl Normalized {
    /// Normalise `start → end` (BW section 4).
    pub fn new(start: Pose, end: Pose, sigma: f64) -> Result<Self, Error> {
        let chord = ChordFrame::new(start, end)?.chord;
        if !sigma.is_finite() {
            return Err(Error::NonFinite { name: "sigma" });
        }
        if sigma < 0.0 {
            return Err(Error::OutOfRange {
                name: "sigma",
                value: sigma,
                expected: "sigma >= 0 (the tension sigma must be >= 0 for Brunnett-Wendt's bound on kappa_m)",
            });
        }
        let (dx, dy) = (end.x - start.x, end.y - start.y);
        // Rotate by π/2 − θ0: the start tangent becomes (0, 1).
        let (s, c) = (FRAC_PI_2 - start.theta).sin_cos();
        let p = [(c * dx - s * dy) / chord, (s * dx + c * dy) / chord];
        let (vs, vc) = (end.theta + FRAC_PI_2 - start.theta).sin_cos();
        let sigma_n = sigma * chord * chord;
        if !sigma_n.is_finite() {
            return Err(Error::OutOfRange { name: "sigma", value: sigma, expected: "sigma * chord^2 finite" });
        }
        Ok(Normalized { chord, p, v: [vc, vs], sigma: sigma_n })
    }

    /// `A, B, C` of BW section 3 at κ0.
    fn abc(&self, k0: f64) -> (f64, f64, f64) {
        let (p, v, s) = (self.p, self.v, self.sigma);
        let w = k0 * k0 - s;
        (w * v[1] + s, 0.5 * w * v[0], 0.5 * w * p[0] + k0)
    }

    /// Discriminant of (17) as a quadratic in κ1 (the corrected (18)), /4.
    fn discriminant(&self, k0: f64) -> f64 {
        let (p, v, s) = (self.p, self.v, self.sigma);
        let pv = p[0] * v[0] + p[1] * v[1];
        p[1] * pv * k0 * k0 + 2.0 * p[1] * v[0] * k0 + s * p[1] * (p[1] - pv) + v[0] * v[0]
    }

    /// `(κ0, κ0', κ1, κ1')` for parameter `t` of objective `obj`
    /// (Theorem 6, eqs. 14–26), or `None` where they do not exist.
    fn curvature_data(&self, obj: Objective, t: f64, case3_k0: &[f64]) -> Option<(f64, f64, f64, f64)> {
        let (p, v) = (self.p, self.v);
        match obj {
            Objective::Case1Plus | Objective::Case1Minus => {
                let k0 = t;
                let (a, b, c) = self.abc(k0);
                // At the ends of the intervals from (18) the discriminant is 0 up to
                // rounding of its terms: clamp there instead of losing the end cell.
                let (p1, v1, s1) = (self.p[1], self.v[0], self.sigma);
                let size = (p1 * k0 * k0).abs() + (2.0 * p1 * v1 * k0).abs() + (s1 * p1).abs() + v1 * v1;
                let disc = self.discriminant(k0);
                if disc < -1e-13 * size {
                    return None;
                }
                let disc = disc.max(0.0);
                // (17) is P²κ1² + 2V¹κ1 − Q = 0 with Q as below; its roots
                // (−V¹ ± √disc)/P², each in the form without cancellation
                // (the other from the product of the roots, −Q/P²).
                let q = (k0 * k0 - self.sigma) * (v[0] * p[0] + v[1] * p[1]) + 2.0 * v[0] * k0 + self.sigma * p[1];
                let sq = disc.sqrt();
                let plus = obj == Objective::Case1Plus;
                let k1 = match (v[0] >= 0.0, plus) {
                    (true, false) => -(v[0] + sq) / p[1],
                    (true, true) => {
                        if v[0] + sq == 0.0 {
                            0.0
                        } else {
                            q / (v[0] + sq)
                        }
                    }
                    (false, true) => (sq - v[0]) / p[1],
                    (false, false) => -q / (sq - v[0]),
                };
                // κ0' from (19), or from (15) where P² is small against V¹ (same value on (17)).
                let dk0 = if v[0].abs() > p[1].abs() { (a - k1 * k1) / (2.0 * v[0]) } else { (k1 - c) / p[1] };
                Some((k0, dk0, k1, dk0 * v[1] + b))
            }
            Objective::Case2 => {
                let k0 = t;
                let (a, b, c) = self.abc(k0);
                let dk0 = (a - c * c) / (2.0 * v[0]);
                Some((k0, dk0, c, dk0 * v[1] + b))
            }
            Objective::Case3(i) => {
                let k0 = *case3_k0.get(i)?;
                let (_, _, c) = self.abc(k0);
                Some((k0, t, c, t * v[1]))
            }
        }
    }
}

struct Search {
    norm: Normalized,
    case3_k0: Vec<f64>,
    evaluations: usize,
    start: Pose,
    end: Pose,
    sigma: f64,
}

impl Search {
    /// BW's objective (35)/(36), `f = x¹(L) − P¹`, at parameter t, and the
    /// normalised curve.
    fn eval(&mut self, obj: Objective, j: u32, t: f64) -> Option<(f64, Elastica)> {
        let (f, c) = self.eval_both(obj, j, t)?;
        Some((f[0], c))
    }

    /// Both end-coordinate residuals `(x¹(L) − P¹, x²(L) − P²)` and the curve.
    fn eval_both(&mut self, obj: Objective, j: u32, t: f64) -> Option<([f64; 2], Elastica)> {
        let (probe, l) = self.probe(obj, j, t)?;
        let c = probe.with_length(l).ok()?;
        let e = c.end();
        Some(([e.x - self.norm.p[0], e.y - self.norm.p[1]], c))
    }

    /// The residuals only: the search's hot path (no copy of the curve).
    fn eval_f(&mut self, obj: Objective, j: u32, t: f64) -> Option<[f64; 2]> {
        let (probe, l) = self.probe(obj, j, t)?;
        let (x, y) = probe.point(l).ok()?;
        Some([x - self.norm.p[0], y - self.norm.p[1]])
    }

    /// The normalised curve of parameter t (any length) and Theorem 7's L
    /// for it, plus `j` periods.
    fn probe(&mut self, obj: Objective, j: u32, t: f64) -> Option<(Elastica, f64)> {
        self.evaluations += 1;
        let (k0, dk0, k1, dk1) = self.norm.curvature_data(obj, t, &self.case3_k0)?;
        let probe = Elastica::new(Pose::new(0.0, 0.0, FRAC_PI_2), self.norm.sigma, k0, dk0, 1.0).ok()?;
        let l0 = probe.length_to(k1, dk1, ORBIT_TOL)?;
        let t_period = probe.period();
        let l = if j == 0 {
            l0
        } else if t_period.is_finite() {
            l0 + j as f64 * t_period
        } else {
            return None;
        };
        Some((probe, l))
    }

    /// The candidate in the caller's frame, if it meets the end conditions.
    fn verify(&self, c: &Elastica, origin: Origin, j: u32) -> Option<Interpolant> {
        let d = self.norm.chord;
        let curve =
            Elastica::new(self.start, self.sigma, c.kappa0() / d, c.dkappa0() / (d * d), c.length() * d).ok()?;
        Interpolant::verified(curve, self.end, d, origin, j)
    }
}

/// One objective's search: the objective, its intervals, the cuts (zeros of
/// (40) and special values (45)) and the width of the whole search range.
type Family = (Objective, Vec<(f64, f64)>, Vec<f64>, f64);

/// `n · bound(σ/n²)`: the κ_m bound when L ≤ nT (T ≥ 1/n), by scaling.
fn bound_for_periods(sigma: f64, n: u32) -> Result<f64, Error> {
    let n = n as f64;
    Ok(n * kappa_m_bound(sigma / (n * n))?.kappa_m)
}

/// Every elastic curve with tension `sigma ≥ 0` from `start` to `end`
/// (positions and tangent directions) of length at most `periods` periods
/// of its curvature, sorted by total energy `∫(κ² + σ)`.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for NaN/inf data, σ < 0,
/// coincident end points, `periods` outside `1..=64`.
pub fn solve_tension(start: Pose, end: Pose, sigma: f64, periods: u32) -> Result<TensionResult, Error> {
    solve_tension_sampled(start, end, sigma, periods, CELLS)
}

/// [`solve_tension`] with sampling density `cells` instead of [`CELLS`]: a
/// denser search for cross-checking the default one.
///
/// # Errors
/// As [`solve_tension`]; `cells` outside `4..=4096` is [`Error::OutOfRange`].
pub fn solve_tension_sampled(
    start: Pose,
    end: Pose,
    sigma: f64,
    periods: u32,
    cells: usize,
) -> Result<TensionResult, Error> {
    if !(4..=4096).contains(&cells) {
        return Err(Error::OutOfBounds { name: "cells", value: cells as f64, lo: 4.0, hi: 4096.0 });
    }
    check_periods(periods)?;
    let mut norm = Normalized::new(start, end, sigma)?;
    // Cases 2 and 3 (P² = 0, V¹ = 0) are exact conditions that rounding of the
    // rotation never meets: data within SNAP of them are solved in that case
    // (the end conditions are then checked against the data as given).
    if norm.p[1].abs() <= SNAP {
        norm.p = [norm.p[0].signum(), 0.0];
        if norm.v[0].abs() <= SNAP {
            norm.v = [0.0, norm.v[1].signum()];
        }
    }
    let (p, v, s) = (norm.p, norm.v, norm.sigma);
    let bound = bound_for_periods(s, periods)?;
    let case = if p[1] != 0.0 {
        Case::One
    } else if v[0] != 0.0 {
        Case::Two
    } else {
        Case::Three
    };
    let mut search = Search { norm, case3_k0: Vec::new(), evaluations: 0, start, end, sigma };
    // (objective, intervals, cuts: zeros of (40) and special values (45), width of the whole search range)
    let mut families: Vec<Family> = Vec::new();
    let mut specials = special_values(&norm);
    if s == 0.0 {
        // At σ = 0, κ0 → 0 is a pole of f (the length grows without bound,
        // f like 1/κ0, undefined at 0): a cut there crowds the samples
        // towards it, where zeros on its flanks were lost between the pole
        // and a coarse sample beside it.
        specials.push(0.0);
    }
    let with_specials = |mut breaks: Vec<f64>| {
        breaks.extend(&specials);
        breaks
    };
    match case {
        Case::One => {
            let ivs = search_intervals(&norm, bound);
            let (bp, bm) = borderline_groups(&norm);
            families.push((Objective::Case1Plus, ivs.clone(), with_specials(bp), 2.0 * bound));
            families.push((Objective::Case1Minus, ivs, with_specials(bm), 2.0 * bound));
        }
        Case::Two => families.push((
            Objective::Case2,
            vec![(-bound, bound)],
            with_specials(borderline_roots(&norm)),
            2.0 * bound,
        )),
        Case::Three => {
            let k0s = case3_kappa0(&norm);
            let dk_max = 0.5 * (bound * bound - s).max(0.0);
            for (i, &k0) in k0s.iter().enumerate() {
                if k0.abs() <= bound {
                    // κ0' ranges over ±(bound² − σ)/2, far wider than where solutions
                    // lie: sample 8 times as densely (case 3 data are exceptional).
                    // Where κ0² = σ, κ0' = 0 is the circle or line: L is undetermined
                    // there and f has a pole; split the interval at it.
                    let mut cuts = if (k0 * k0 - s).abs() <= 1e-12 * (1.0 + s) { vec![0.0] } else { Vec::new() };
                    // The borderline crossings (κ_m² = 2σ, where f has logarithmic
                    // cusps; the zeros of (40) in case 1): N = 4κ0'² + κ0²(κ0² − 2σ) = 0.
                    let n = 2.0 * s - k0 * k0;
                    if n > 0.0 {
                        let t = 0.5 * k0.abs() * n.sqrt();
                        cuts.extend([-t, t]);
                    }
                    families.push((Objective::Case3(i), vec![(-dk_max, dk_max)], cuts, 2.0 * dk_max / 8.0));
                }
            }
            search.case3_k0 = k0s;
        }
    }
    let mut found: Vec<Interpolant> = Vec::new();
    for (obj, ivs, cuts, width) in &families {
        for j in 0..periods {
            for &(lo, hi) in ivs {
                for t in find_zeros(&mut search, *obj, j, lo, hi, cuts, cells, *width) {
                    if let Some((_, c)) = search.eval(*obj, j, t) {
                        // Where Theorem 7's L wraps (κ1 = κ0, κ1' = κ0': L = T, not 0+)
                        // f jumps, and a zero sits at the jump: also try the nearest
                        // whole number of periods.
                        let t_per = c.period();
                        let mut lengths = vec![c.length()];
                        if t_per.is_finite() {
                            let n = (c.length() / t_per).round().max(1.0);
                            if (c.length() - n * t_per).abs() < 1e-6 * t_per {
                                lengths.push(n * t_per);
                            }
                        }
                        for l in lengths {
                            let Ok(c) = c.with_length(l) else { continue };
                            if let Some(sol) = search.verify(&c, Origin::Tension(*obj), j) {
                                found.push(sol);
                            }
                        }
                    }
                }
            }
        }
    }
    found.extend(constant_curvature_solutions(&search, periods));
    dedupe_and_sort(&mut found, periods, |s| s.curve.total_energy());
    Ok(TensionResult { normalized: norm, case, solutions: found, evaluations: search.evaluations })
}

/// Circles κ ≡ ±sqrt(σ) and the line through the data (Theorem 7 leaves
/// their length undetermined, so they are checked directly).
fn constant_curvature_solutions(search: &Search, periods: u32) -> Vec<Interpolant> {
    let norm = &search.norm;
    let mut out = Vec::new();
    let mut try_curve = |k: f64, l: f64| {
        if let Ok(c) = Elastica::new(Pose::new(0.0, 0.0, FRAC_PI_2), norm.sigma, k, 0.0, l) {
            if let Some(sol) = search.verify(&c, Origin::Constant, 0) {
                out.push(sol);
            }
        }
    };
    // Line: P = (0, 1), V = (0, 1), L = 1.
    try_curve(0.0, 1.0);
    if norm.sigma > 0.0 {
        let k = norm.sigma.sqrt();
        // Turning from π/2 to the direction of V, counter-clockwise for κ > 0.
        let turn = (norm.v[1].atan2(norm.v[0]) - FRAC_PI_2).rem_euclid(TAU);
        for (kk, tt) in [(k, turn), (-k, TAU - turn)] {
            let tt = if tt == 0.0 { TAU } else { tt };
            for j in 0..periods {
                try_curve(kk, (tt + j as f64 * TAU) / k);
            }
        }
    }
    out
}

/// The parts of `[-bound, bound]` where (18) (corrected) holds: the basic
/// interval of Corollary 10 intersected with (18), the κ0 where case-1
/// solutions can exist, for a given bound on |κ_m|.
pub fn search_intervals(norm: &Normalized, bound: f64) -> Vec<(f64, f64)> {
    let (p, v, s) = (norm.p, norm.v, norm.sigma);
    let pv = p[0] * v[0] + p[1] * v[1];
    let (a2, a1, a0) = (p[1] * pv, 2.0 * p[1] * v[0], s * p[1] * (p[1] - pv) + v[0] * v[0]);
    let mut cuts = vec![-bound, bound];
    if a2 != 0.0 {
        let d = a1 * a1 - 4.0 * a2 * a0;
        if d > 0.0 {
            let q = -0.5 * (a1 + a1.signum() * d.sqrt());
            cuts.extend([q / a2, a0 / q].into_iter().filter(|r| r.is_finite() && r.abs() < bound));
        }
    } else if a1 != 0.0 {
        let r = -a0 / a1;
        if r.abs() < bound {
            cuts.push(r);
        }
    }
    cuts.sort_by(f64::total_cmp);
    let mut out: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        if w[1] > w[0] && norm.discriminant(mid) >= 0.0 {
            match out.last_mut() {
                Some(last) if last.1 == w[0] => last.1 = w[1],
                _ => out.push((w[0], w[1])),
            }
        }
    }
    out
}

/// Zeros of one objective on `[lo, hi]`, split at `cuts`: the zeros of
/// (40), where f has logarithmic cusps, and the special values (45). BW
/// section 4 splits at a special value where f vanishes there without a
/// solution; we split at every one, because the tanh-sinh samples crowd at
/// the ends of a subinterval: on 60,000 random problems the unsplit search
/// lost three pairs of solutions at small σd² (0.2–2.6), in narrow dips of
/// f inside the coarse middle of [−bound, bound]; with these splits it
/// finds them (6 % more evaluations).
/// See [`zeros_between`].
fn find_zeros(
    search: &mut Search,
    obj: Objective,
    j: u32,
    lo: f64,
    hi: f64,
    cuts: &[f64],
    cells: usize,
    width: f64,
) -> Vec<f64> {
    if !(hi > lo) {
        return Vec::new();
    }
    let mut cuts: Vec<f64> = cuts.iter().copied().filter(|b| *b > lo && *b < hi).collect();
    cuts.extend([lo, hi]);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut out = Vec::new();
    // A cut ends one subinterval and starts the next: evaluate it once.
    let mut at_cut: Option<(f64, Option<[f64; 2]>)> = None;
    for w in cuts.windows(2) {
        // The middle spacing of n tanh-sinh cells on [a, b] is about
        // 4.85·(b − a)/n: as fine as `cells` uniform cells across `width`.
        let n = ((4.85 * cells as f64 * (w[1] - w[0]) / width).ceil() as usize).max(MIN_CELLS);
        let mut f = |t: f64| match at_cut {
            Some((c, v)) if c == t => v,
            _ => {
                let v = search.eval_f(obj, j, t);
                if t == w[1] {
                    at_cut = Some((t, v));
                }
                v
            }
        };
        out.extend(zeros_between(&mut f, w[0], w[1], n));
    }
    out
}

/// Coefficients `[c8, c7, …, c0]` of BW's polynomial (40) in κ0, whose
/// zeros are the κ0 where a case-1 solution family crosses the borderline
/// `κ_m² = 2σ` (Theorem 11 (i); with P² = 0 it is case 2, Theorem 11 (ii)).
/// Checked: it equals the resultant in κ1 of (17) and (43) once |V| = 1
/// (derived with sympy), and in the tests its zeros are where one of the two
/// roots κ1 of (17) gives `4κ0'² = σ² − (κ0² − σ)²` (42).
pub fn borderline_polynomial(norm: &Normalized) -> [f64; 9] {
    let ([p1, p2], [v1, v2], s) = (norm.p, norm.v, norm.sigma);
    let (a, b) = (p1 * p1, p2 * p2);
    let r = a + b;
    let c8 = r * r;
    let c7 = 8.0 * p1 * r;
    let c6 = -4.0 * (-4.0 * v1 * p1 * p2 + 2.0 * v2 * (a - b) + s * r * r - 2.0 * (3.0 * a + b));
    let c5 = -8.0 * (-4.0 * v1 * p2 + p1 * (4.0 * v2 + 3.0 * s * r - 4.0));
    let c4 = 2.0
        * (-24.0 * v1 * s * p1 * p2 + 4.0 * v2 * (3.0 * s * (a - b) - 4.0) + s * s * r * (3.0 * a + 2.0 * b)
            - 4.0 * s * (7.0 * a + b)
            + 16.0);
    let c3 = 8.0 * s * (-8.0 * v1 * p2 + p1 * (8.0 * v2 + s * (3.0 * a + 2.0 * b) - 8.0));
    let c2 = -4.0
        * s
        * (-8.0 * v1 * s * p1 * p2 + 2.0 * v2 * (s * (3.0 * a - 2.0 * b) - 8.0) + s * s * a * r
            - 2.0 * s * (5.0 * a - 2.0 * b)
            + 16.0);
    let c1 = -8.0 * s * s * p1 * (4.0 * v2 + s * a - 4.0);
    let c0 = s * s * (4.0 * v2 + s * a - 4.0).powi(2);
    [c8, c7, c6, c5, c4, c3, c2, c1, c0]
}

/// Real zeros of (40): eigenvalues of the companion matrix (Schur
/// decomposition, `nalgebra`) with imaginary part below 1e-6·(1 + |re|),
/// polished by Newton steps on the polynomial, sorted, repeats merged.
pub fn borderline_roots(norm: &Normalized) -> Vec<f64> {
    let c = borderline_polynomial(norm);
    if c[0] == 0.0 || !c.iter().all(|v| v.is_finite()) {
        return Vec::new();
    }
    let deg = c.len() - 1;
    // Companion matrix of the monic polynomial x^8 + (c7/c8) x^7 + … .
    let mut m = nalgebra::DMatrix::<f64>::zeros(deg, deg);
    for j in 0..deg {
        m[(0, j)] = -c[j + 1] / c[0];
    }
    for i in 1..deg {
        m[(i, i - 1)] = 1.0;
    }
    let horner = |x: f64| c.iter().fold((0.0, 0.0), |(p, dp), &ci| (p * x + ci, dp * x + p));
    let mut out: Vec<f64> = m
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im.abs() <= 1e-6 * (1.0 + z.re.abs()))
        .map(|z| {
            let mut x = z.re;
            for _ in 0..4 {
                let (p, dp) = horner(x);
                let step = p / dp;
                if step.is_finite() && step.abs() < 1e-3 * (1.0 + x.abs()) {
                    x -= step;
                }
            }
            x
        })
        .collect();
    out.sort_by(f64::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * (1.0 + a.abs()));
    out
}

/// The zeros of (40) grouped by objective function (BW section 4: "checking
/// for each zero of (40) which of the two κ1-values … provides κ_m² = 2σ"):
/// `(case1_plus, case1_minus)`; a zero goes to the branch with the smaller
/// `|4κ0'² + κ0²(κ0² − 2σ)|` (that quantity is `(κ_m² − 2σ)κ_m²`).
pub fn borderline_groups(norm: &Normalized) -> (Vec<f64>, Vec<f64>) {
    let (mut plus, mut minus) = (Vec::new(), Vec::new());
    let n_of = |obj, k0: f64| {
        norm.curvature_data(obj, k0, &[])
            .map_or(f64::INFINITY, |(k0, dk0, _, _)| (4.0 * dk0 * dk0 + k0 * k0 * (k0 * k0 - 2.0 * norm.sigma)).abs())
    };
    for r in borderline_roots(norm) {
        if n_of(Objective::Case1Plus, r) <= n_of(Objective::Case1Minus, r) {
            plus.push(r);
        } else {
            minus.push(r);
        }
    }
    (plus, minus)
}

/// The special values (45) of κ0 where κ0' = 0 or κ0² = σ (Theorem 8's
/// exceptions): ±sqrt(σ) and the roots of (P¹κ0 + 2)² = σ(P¹)² + 4V².
pub fn special_values(norm: &Normalized) -> Vec<f64> {
    let (p, v, s) = (norm.p, norm.v, norm.sigma);
    let mut out = Vec::new();
    if s > 0.0 {
        out.extend([-s.sqrt(), s.sqrt()]);
    }
    let rhs = s * p[0] * p[0] + 4.0 * v[1];
    if rhs >= 0.0 && p[0] != 0.0 {
        out.extend([(-2.0 + rhs.sqrt()) / p[0], (-2.0 - rhs.sqrt()) / p[0]]);
    }
    out
}

/// Normalised tension above which [`layer_energy`] estimates the minimum.
pub const LAYER_TENSION: f64 = 200.0;
/// Relative error of [`layer_energy`] against the minimiser found: at most
/// 9e-6 at σd² = 201 and falling like exp(−sqrt(σ/2)) above (measured on
/// random data with |δ| ≤ π/2); a minimiser farther above it was missed.
pub const LAYER_MARGIN: f64 = 1e-4;

/// The energy `∫(κ² + σ)` of the nearly straight curve that joins the
/// normalised poses under high tension (σd² above [`LAYER_TENSION`], else
/// `None`), to relative O(exp(−sqrt(σ/2))) and O(1/σ): a line of direction
/// φ with a boundary layer at each end. A layer is the tail of the
/// borderline (homoclinic) elastica `κ = 2b·sech(b(s − s0))`, `b =
/// sqrt(σ/2)`; turning the tangent by δ onto the line it holds `∫κ² =
/// 4b(1 − cos(δ/2))`, adds `(2/b)(1 − cos(δ/2))` of length beyond its
/// projection and leaves its knot `(2/b)·sin(δ/2)` off the line. So φ
/// solves `sin(χ − φ) = (2/b)(sin(δ0/2) + sin(δ1/2))` (χ the chord's
/// direction, δ0 = θ0 − φ, δ1 = θ1 − φ; a fixed point contracting like
/// 1/b) and the energy is `σ·cos(χ − φ) + 8b·Σ(1 − cos(δi/2))`. Only
/// where both layers turn by at most π/2 (`None` otherwise): nearer π a
/// layer may turn either way round and the estimate is no guide.
pub fn layer_energy(norm: &Normalized) -> Option<f64> {
    let s = norm.sigma;
    if s <= LAYER_TENSION {
        return None;
    }
    let b = (0.5 * s).sqrt();
    let chi = norm.p[1].atan2(norm.p[0]);
    let (th0, th1) = (FRAC_PI_2, norm.v[1].atan2(norm.v[0]));
    let mut phi = chi;
    for _ in 0..12 {
        let off = (2.0 / b) * ((0.5 * wrap_angle(th0 - phi)).sin() + (0.5 * wrap_angle(th1 - phi)).sin());
        phi = chi - off.clamp(-1.0, 1.0).asin();
    }
    let deltas = [wrap_angle(th0 - phi), wrap_angle(th1 - phi)];
    if deltas.iter().any(|d| d.abs() > FRAC_PI_2) {
        return None;
    }
    let layers: f64 = deltas.iter().map(|d| 1.0 - (0.5 * d).cos()).sum();
    Some(s * (chi - phi).cos() + 8.0 * b * layers)
}

/// Case 3's values of κ0, the roots of (24): `κ0² = σ` (κ0 = 0 at σ = 0),
/// or `(P¹κ0 + 2)² = σ(P¹)² + 4V²`; [`Objective::Case3`]`(i)` runs on the
/// i-th.
fn case3_kappa0(norm: &Normalized) -> Vec<f64> {
    let (p, v, s) = (norm.p, norm.v, norm.sigma);
    let mut k0s = Vec::new();
    if s > 0.0 {
        k0s.extend([s.sqrt(), -s.sqrt()]);
    } else {
        k0s.push(0.0);
    }
    let rhs = s * p[0] * p[0] + 4.0 * v[1];
    if rhs >= 0.0 {
        k0s.extend([(-2.0 + rhs.sqrt()) / p[0], (-2.0 - rhs.sqrt()) / p[0]]);
    }
    k0s
}

/// BW's objective function (35) of case 1 or 2, for plotting: `f(t) =
/// x¹(L) − P¹` in the normalised frame at κ0 = `t`, or `None` where it is
/// undefined. `j` adds whole periods to L. Case 3's objectives (36) are
/// not plotted and give `None`.
pub fn objective_value(norm: &Normalized, obj: Objective, j: u32, t: f64) -> Option<f64> {
    let mut search = Search {
        norm: *norm,
        case3_k0: Vec::new(),
        evaluations: 0,
        start: Pose::new(0.0, 0.0, FRAC_PI_2),
        end: Pose::new(norm.p[0], norm.p[1], norm.v[1].atan2(norm.v[0])),
        sigma: norm.sigma,
    };
    search.eval(obj, j, t).map(|r| r.0)
}
