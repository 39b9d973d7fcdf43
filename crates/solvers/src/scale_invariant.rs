//! Curves of least scale-invariant energy `C* = L·∫κ² ds` with free length
//! through given end poses (Bruckstein & Netravali 1990, eqs. 2.8–2.12):
//! every stationary curve of length at most `n` periods of κ, sorted by C*.
//!
//! The paper's route: since C* is scale invariant, fix `L` and constrain
//! only `ΔY = ∫ sin Ψ = 0` (2.9), in the frame where the chord is the
//! positive x-axis; the Euler–Lagrange equation is `2Ψ'' = λ cos Ψ` (2.10).
//! **Misprints corrected**: below (2.9) the induced ΔX is `∫ cos Ψ`, not
//! `∫ sin Ψ`; the first integral (2.11) of (2.10) is
//! `Ψ'² = λ sin Ψ + η`, not `(λ cos Ψ + η)`.
//!
//! Every solution is an elastic curve: with `a = λ/2`, `κ = Ψ'` satisfies
//! `κ' = a cos Ψ`, `κ² = c + 2a sin Ψ` (the corrected 2.11, `c = η`) and
//! hence `κ'' + κ³/2 − cκ/2 = 0`: BW's eq. 3 with tension `σ = c`. The
//! force `(0, a)` is perpendicular to the chord; equivalently (scaling the
//! curve about its start) `σL = ∫κ²`, and `ΔY = (∫κ² − σL)/(2a)`.
//!
//! Univariate method (ours, after BW section 4): scale so that
//! `κ0² + |a| = 1`, i.e. `κ0 = sin u`, `a = cos u·|cos u|`, `u ∈ [0, 2π)`.
//! Then `σ = κ0² − 2a sin Ψ0`, `κ0' = a cos Ψ0`, the end data are
//! `κ1 = ±sqrt(σ + 2a sin Ψ1)`, `κ1' = a cos Ψ1`, Theorem 7 gives the unique
//! `L ∈ (0, T]` reaching them (plus `jT`), and one equation remains:
//! `f(u) = y(L) = 0` with `x(L) > 0`. Its zeros are found by the robust
//! bracketing of [`crate::roots`] between the values of u where f is
//! singular or undefined: `a = 0` (circles), the borderline
//! `σ = 2|a|` (separatrix, logarithmic cusps), `κ1 = 0` (the two signs of
//! κ1 meet) and `κ0 = 0`. The circles themselves (`a = 0`, symmetric data,
//! `C* = (ΔΨ)²`, the equality case of 2.12) and the straight line are
//! checked directly. Each curve is then scaled to the caller's chord.

use crate::interpolant::{dedupe_and_sort, Interpolant, Origin};
use crate::model::check_periods;
use crate::roots::zeros_between;
use crate::tension::CELLS;
use std::f64::consts::{PI, TAU};
use truespline_core::{ChordFrame, Elastica, Error, Pose};

/// Relative tolerance on the curvature orbit when inverting κ (Theorem 7).
const ORBIT_TOL: f64 = 1e-9;
/// At least this many tanh-sinh cells per subinterval of u.
const MIN_CELLS: usize = 8;

/// All stationary curves of [`solve_scale_invariant`], sorted by
/// `C* = L·∫κ²` (the first is the minimiser among them).
#[derive(Debug, Clone)]
pub struct ScaleInvariantResult {
    /// Start and end tangent angles relative to the chord, in (−π, π].
    pub psi: [f64; 2],
    /// Solutions (origin [`Origin::ScaleInvariant`], or
    /// [`Origin::Constant`] for arcs and the line), sorted by C*.
    pub solutions: Vec<Interpolant>,
    /// Objective evaluations used.
    pub evaluations: usize,
}

/// The scale-invariant problem in its own frame: chord along +x from the
/// origin, tangent angles `psi0`, `psi1` relative to it.
struct Problem {
    psi0: f64,
    psi1: f64,
    start: Pose,
    end: Pose,
    chord: f64,
    evaluations: usize,
}

impl Problem {
    /// The curve of parameter u (`κ0 = sin u`, `a = cos u·|cos u|`) run to
    /// the end data with κ1 of sign `s1`, plus `j` periods; `None` where the
    /// end angle is not on its orbit or the length is not unique.
    fn curve(&mut self, u: f64, s1: f64, j: u32) -> Option<Elastica> {
        let (probe, l) = self.probe(u, s1, j)?;
        probe.with_length(l).ok()
    }

    /// `y(L)`, the objective, without copying the curve (the search's hot path).
    fn objective(&mut self, u: f64, s1: f64, j: u32) -> Option<f64> {
        let (probe, l) = self.probe(u, s1, j)?;
        probe.state(l).ok().map(|e| e.y)
    }

    /// The curve of parameter u (any length) and its length L (+ j periods).
    fn probe(&mut self, u: f64, s1: f64, j: u32) -> Option<(Elastica, f64)> {
        self.evaluations += 1;
        let (k0, cu) = u.sin_cos();
        let a = cu * cu.abs();
        let (sin0, cos0) = self.psi0.sin_cos();
        let (sin1, cos1) = self.psi1.sin_cos();
        let sigma = k0 * k0 - 2.0 * a * sin0;
        let k1sq = sigma + 2.0 * a * sin1;
        // κ1 = 0 up to rounding of the terms of κ1²: clamp (the two signs meet there).
        if k1sq < -1e-13 * (k0 * k0 + 4.0 * a.abs()) {
            return None;
        }
        let k1 = s1 * k1sq.max(0.0).sqrt();
        let probe = Elastica::new(Pose::new(0.0, 0.0, self.psi0), sigma, k0, a * cos0, 1.0).ok()?;
        let l0 = probe.length_to(k1, a * cos1, ORBIT_TOL)?;
        let t = probe.period();
        let l = if j == 0 {
            l0
        } else if t.is_finite() {
            l0 + j as f64 * t
        } else {
            return None;
        };
        Some((probe, l))
    }

    /// The curve scaled and placed in the caller's frame, if it meets the data.
    fn verify(&self, c: &Elastica, origin: Origin, j: u32) -> Option<Interpolant> {
        let x = c.end().x;
        if !(x > 0.0) {
            return None;
        }
        let g = self.chord / x;
        let curve =
            Elastica::new(self.start, c.sigma() / (g * g), c.kappa0() / g, c.dkappa0() / (g * g), c.length() * g)
                .ok()?;
        self.check(curve, origin, j)
    }

    /// `curve` (in the caller's frame), if it meets the end data to [`ACCEPT`].
    fn check(&self, curve: Elastica, origin: Origin, j: u32) -> Option<Interpolant> {
        if !(curve.length() > 0.0) {
            return None;
        }
        Interpolant::verified(curve, self.end, self.chord, origin, j)
    }
}

/// Values of u in `[0, 2π]` where `f(u)` is singular or undefined (module doc).
fn breaks(psi0: f64, psi1: f64) -> Vec<f64> {
    let mut out = vec![0.0, 0.5 * PI, PI, 1.5 * PI, TAU];
    let (s0, s1) = (psi0.sin(), psi1.sin());
    // tan²u = q on the half where sign(a) = sign(cos u) = g.
    let mut add = |q: f64, g: f64| {
        if q > 0.0 {
            let r = q.sqrt().atan();
            let c = if g > 0.0 { 0.0 } else { PI };
            out.extend([c + r, c - r].map(|v| v.rem_euclid(TAU)));
        }
    };
    for g in [1.0, -1.0] {
        // Borderline σ = 2|a|: sin²u = 2cos²u(1 + g sin Ψ0).
        add(2.0 * (1.0 + g * s0), g);
        // κ1 = 0: sin²u = 2g cos²u (sin Ψ0 − sin Ψ1).
        add(2.0 * g * (s0 - s1), g);
    }
    out.sort_by(f64::total_cmp);
    out.dedup_by(|x, y| (*x - *y).abs() <= 1e-15);
    out
}

/// Every stationary curve of Bruckstein & Netravali's scale-invariant
/// energy `C* = L·∫κ² ds` (2.8) from `start` to `end` (positions and tangent
/// directions), with length free, of at most `periods` periods of its
/// curvature; sorted by C*, the first is the minimiser among them. Each is
/// an elastic curve with `σ = ∫κ²/L ≥ 0` whose force is perpendicular to
/// the chord, and each satisfies `C* ≥ (ΔΨ)²` (2.12), with equality for
/// the circular arcs of symmetric data.
///
/// # Errors
/// [`Error::NonFinite`] / [`Error::OutOfRange`] for NaN/inf data,
/// coincident end points, `periods` outside `1..=64`.
pub fn solve_scale_invariant(start: Pose, end: Pose, periods: u32) -> Result<ScaleInvariantResult, Error> {
    let frame = ChordFrame::new(start, end)?;
    check_periods(periods)?;
    let (chord, psi0, psi1) = (frame.chord, frame.psi0, frame.psi1);
    let mut pb = Problem { psi0, psi1, start, end, chord, evaluations: 0 };
    let cuts = breaks(psi0, psi1);
    let mut found = Vec::new();
    for j in 0..periods {
        for s1 in [1.0, -1.0] {
            for w in cuts.windows(2) {
                let n = ((4.85 * CELLS as f64 * (w[1] - w[0]) / TAU).ceil() as usize).max(MIN_CELLS);
                let zeros = zeros_between(&mut |u| pb.objective(u, s1, j).map(|y| [y; 2]), w[0], w[1], n);
                for u in zeros {
                    if let Some(sol) = pb.curve(u, s1, j).and_then(|c| pb.verify(&c, Origin::ScaleInvariant, j)) {
                        found.push(sol);
                    }
                }
            }
        }
    }
    found.extend(constant_curvature(&pb, periods));
    dedupe_and_sort(&mut found, periods, |s| s.curve.length() * s.curve.bending_energy());
    Ok(ScaleInvariantResult { psi: [psi0, psi1], solutions: found, evaluations: pb.evaluations })
}

/// Circular arcs (symmetric data, `Ψ0 + Ψ1 ≡ 0 mod 2π` up to turns) with
/// turning `ΔΨ = Ψ1 − Ψ0 + 2πm`, `0 < |ΔΨ| < 2π·periods`, and the
/// segment (`Ψ0 ≡ Ψ1 ≡ 0`). For an arc `σ = κ²`, `C* = (ΔΨ)²`.
fn constant_curvature(pb: &Problem, periods: u32) -> Vec<Interpolant> {
    let mut out = Vec::new();
    let line = Elastica::new(pb.start, 0.0, 0.0, 0.0, pb.chord);
    if let Some(sol) = line.ok().and_then(|c| pb.check(c, Origin::Constant, 0)) {
        out.push(sol);
    }
    let base = pb.psi1 - pb.psi0;
    let m = periods as i64 + 1;
    for i in -m..=m {
        let turn = base + TAU * i as f64;
        if turn == 0.0 || turn.abs() >= TAU * periods as f64 {
            continue;
        }
        // Chord 2 sin(ΔΨ/2)/κ.
        let k = 2.0 * (0.5 * turn).sin() / pb.chord;
        if k == 0.0 {
            continue;
        }
        if let Some(sol) =
            Elastica::new(pb.start, k * k, k, 0.0, turn / k).ok().and_then(|c| pb.check(c, Origin::Constant, 0))
        {
            out.push(sol);
        }
    }
    out
}
