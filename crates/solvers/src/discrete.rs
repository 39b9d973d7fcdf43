//! Discrete minimal-energy trajectories (Bruckstein & Netravali 1990,
//! sections 3 and 4).
//!
//! A polygon of `N + 1` equal links with directions `Ψ0 … ΨN`, the first and
//! last given, runs from `(0, 0)` to the positive x-axis: `ΔY = Σ sin Ψi = 0`
//! (3.2 / 4.8) and `ΔX = Σ cos Ψi > 0`; it is scaled afterwards to `ΔX = 1`.
//! Costs, with `Δi = Ψi − Ψi−1`:
//! - [`Cost::ScaleInvariant`]: `C*_D = Σ Δi²` (3.3);
//! - [`Cost::Length`]: `C_D = Σ Δi²/l` (3.1; the printed `1/i` is `1/l`, the
//!   discrete `∫κ² ds`) with both constraints (3.2) at `ΔX = 1`, so
//!   `l = 1/Σ cos Ψi` and `C_D = (Σ Δi²)(Σ cos Ψi)`: Horn's free length,
//!   discretised;
//! - [`Cost::FixedLength`]: the same `C_D = Σ Δi²/l` with every link of
//!   the given length `l = L/(N + 1)` (the total length `L` is data), from
//!   `(0, 0)` to `(1, 0)`: both (3.2) as constraints with two multipliers,
//!   the discrete version of the length-constrained problem (2.2)–(2.3)
//!   (Kallay's curve in the limit); with unit links, `Σ Δi²` under
//!   `Σ sin Ψi = 0` and `Σ cos Ψi = (N + 1)/L`;
//! - [`Cost::Weighted`]: `Σ Wi Δi²` (4.2);
//! - [`Cost::Barrier`]: `Σ ρ(Δi)`, `ρ(k) = |k/K|^m` (4.6, 4.7; the absolute
//!   value makes odd m a penalty too).
//!
//! Stationary points of `cost + λ Σ sin Ψi` solve the recursions of the
//! paper. Derived here from the Lagrangian, `∂/∂Ψi`:
//! `φ'_i(Δi) − φ'_{i+1}(Δi+1) + λ cos Ψi = 0`, with `φ_i` the cost of one turn.
//! For `φ = Δ²` this is (3.5) and for `φ = WiΔ²` (4.3) as printed. For the
//! barrier it gives `s(Δi+1) = s(Δi) + (λK^m/m) cos Ψi` with
//! `s(x) = sgn(x)|x|^(m−1)`; **the printed barrier recursion** (second "4.3")
//! has exponent `2m − 1` and `λK^{2m}/(2m)`, which is this recursion for
//! `ρ = (k/K)^{2m}`, not for (4.6) as printed: corrected here (tests check the
//! corrected one against direct minimisation).
//!
//! Two solvers: [`shoot`] runs the recursion from `(Ψ1, λ)` as the paper
//! does (its sweeps, figures 3–8), and Newton's method on the KKT system
//! (`crate::polygon`: tridiagonal Hessian with a border, O(N) per step, N up to [`MAX_LINKS`]) finds
//! the stationary trajectories from several starts, including every
//! shooting solution; each is classified as a local minimum or not by the
//! inertia of the KKT matrix.

use crate::fixed_length::solve_length;
use crate::model::Status;
use crate::polygon::{link_angles, solve_from, trajectory_cost, turn, Cost, Trajectory, TRAJECTORY_TOL};
use truespline_core::{Error, Pose};

/// Most links accepted.
pub const MAX_LINKS: usize = 100_001;
/// Largest barrier exponent m accepted (|Δ/K|^m overflows beyond it for
/// turns a few times K).
pub const MAX_BARRIER_EXPONENT: f64 = 64.0;
/// Shooting sweeps (the paper's method) are run up to this many links.
const SWEEP_MAX_LINKS: usize = 201;

fn check(links: usize, psi0: f64, psi_n: f64, cost: &Cost) -> Result<(), Error> {
    if !(2..=MAX_LINKS).contains(&links) {
        return Err(Error::OutOfBounds { name: "links", value: links as f64, lo: 2.0, hi: MAX_LINKS as f64 });
    }
    for (name, v) in [("psi0", psi0), ("psiN", psi_n)] {
        if !v.is_finite() {
            return Err(Error::NonFinite { name });
        }
    }
    match cost {
        Cost::Weighted(w) => {
            if w.len() != links - 1 {
                return Err(Error::OutOfRange {
                    name: "weights",
                    value: w.len() as f64,
                    expected: "one weight per turn: links - 1 of them",
                });
            }
            if let Some(bad) = w.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                return Err(Error::OutOfRange {
                    name: "weights",
                    value: *bad,
                    expected: "every weight finite and > 0",
                });
            }
        }
        Cost::FixedLength { length } => {
            if !length.is_finite() {
                return Err(Error::NonFinite { name: "total_length" });
            }
            if !(*length > 1.0) {
                return Err(Error::OutOfRange {
                    name: "total_length",
                    value: *length,
                    expected: "a total length above the chord, 1 (from (0, 0) to (1, 0))",
                });
            }
        }
        Cost::Barrier { k, m } => {
            if !(k.is_finite() && *k > 0.0) {
                return Err(Error::OutOfRange { name: "K", value: *k, expected: "a finite K > 0" });
            }
            // m ≥ 2: Newton needs a twice differentiable cost.
            if !(m.is_finite() && (2.0..=MAX_BARRIER_EXPONENT).contains(m)) {
                return Err(Error::OutOfBounds { name: "m", value: *m, lo: 2.0, hi: MAX_BARRIER_EXPONENT });
            }
        }
        _ => {}
    }
    Ok(())
}

/// The paper's recursion from `(Ψ0, Ψ1, λ)`: `Ψ2 … ΨN` for `links = N + 1`
/// links ((3.5), (4.3), the corrected barrier recursion), or `None` where it
/// leaves the reals or overflows. Not for [`Cost::Length`], whose recursion
/// involves the unknown sums S and C.
pub fn shoot(links: usize, psi0: f64, psi1: f64, lambda: f64, cost: &Cost) -> Result<Option<Vec<f64>>, Error> {
    check(links, psi0, psi1, cost)?;
    if !lambda.is_finite() {
        return Err(Error::NonFinite { name: "lambda" });
    }
    if matches!(cost, Cost::Length | Cost::FixedLength { .. }) {
        return Err(Error::OutOfRange {
            name: "cost",
            value: 0.0,
            expected: "a separable cost (not \"length\") for shooting",
        });
    }
    let nn = links - 1;
    let mut psi = vec![psi0, psi1];
    for i in 1..nn {
        // φ'_{i+1}(Δi+1) = φ'_i(Δi) + λ cos Ψi, inverted for Δi+1.
        let d = psi[i] - psi[i - 1];
        let target = turn(cost, i, d).1 + lambda * psi[i].cos();
        let next = match cost {
            Cost::Barrier { k, m } => {
                // φ' = m·sgn(x)|x/K|^(m−1)/K.
                let u = target * k / m;
                k * u.signum() * u.abs().powf(1.0 / (m - 1.0))
            }
            Cost::Weighted(w) => target / (2.0 * w[i]),
            _ => target / 2.0,
        };
        let v = psi[i] + next;
        if !v.is_finite() || v.abs() > 1e6 {
            return Ok(None);
        }
        psi.push(v);
    }
    Ok(Some(psi))
}

/// Every stationary trajectory found, sorted by cost; each a KKT point with
/// `ΔX > 0`. Starts: the linear interpolation of the angles, sinusoidal
/// detours of it, for the fixed length Kallay's curves, and (up to 201 links, not for the
/// length costs) every solution of the paper's shooting sweep over `(Ψ1, λ)`.
///
/// # Errors
/// [`Error::OutOfBounds`] for `links` outside `2..=`[`MAX_LINKS`] or `m`
/// outside `[2, `[`MAX_BARRIER_EXPONENT`]`]`; [`Error::OutOfRange`] for
/// weights of the wrong number or not positive, `K ≤ 0`;
/// [`Error::NonFinite`] for NaN/inf angles.
pub fn trajectories(links: usize, psi0: f64, psi_n: f64, cost: &Cost) -> Result<Vec<Trajectory>, Error> {
    check(links, psi0, psi_n, cost)?;
    let nn = links - 1;
    if nn == 1 {
        return Ok(single_turn(psi0, psi_n, cost).into_iter().collect());
    }
    let mut starts = newton_starts(nn, psi0, psi_n);
    match cost {
        Cost::Length => {}
        Cost::FixedLength { length } => starts.extend(kallay_starts(links, psi0, psi_n, *length)),
        _ if links <= SWEEP_MAX_LINKS => starts.extend(sweep(links, psi0, psi_n, cost)),
        _ => {}
    }
    let mut found: Vec<Trajectory> = Vec::new();
    for s in starts {
        if let Some(t) = solve_from(s, psi0, psi_n, cost) {
            if !found.iter().any(|f| f.psi.iter().zip(&t.psi).all(|(p, q)| (p - q).abs() < 1e-7)) {
                found.push(t);
            }
        }
    }
    found.sort_by(|a, b| a.cost.total_cmp(&b.cost));
    Ok(found)
}

/// The fast path: the first local minimum (stable KKT point) that Newton's
/// method reaches from the linear interpolation of the angles, then from
/// its sinusoidal detours in turn; no shooting sweep. Not necessarily the
/// cheapest of [`trajectories`] where several minima exist; `None` where
/// no start reaches one.
///
/// # Errors
/// As [`trajectories`].
pub fn first_minimizer(links: usize, psi0: f64, psi_n: f64, cost: &Cost) -> Result<Option<Trajectory>, Error> {
    check(links, psi0, psi_n, cost)?;
    let nn = links - 1;
    if nn == 1 {
        return Ok(single_turn(psi0, psi_n, cost));
    }
    // Starts built one at a time: the first usually suffices.
    Ok((0..START_AMPLITUDES.len() + 1)
        .filter_map(|k| solve_from(newton_start(nn, psi0, psi_n, k), psi0, psi_n, cost))
        .find(|t| t.stable))
}

/// Periods of κ of the continuous fixed-length curves used as starts.
const KALLAY_PERIODS: u32 = 3;

/// Newton starts for [`Cost::FixedLength`]: the link directions of every
/// stationary continuous curve of the same data (Kallay's, solved in closed
/// form by [`crate::solve_length`]) that turns by `ΨN − Ψ0` exactly (the
/// discrete ends are angles, not directions mod 2π), sampled at the links'
/// midpoints.
fn kallay_starts(links: usize, psi0: f64, psi_n: f64, length: f64) -> Vec<Vec<f64>> {
    let (a, b) = (Pose::new(0.0, 0.0, psi0), Pose::new(1.0, 0.0, psi_n));
    let Ok(found) = solve_length(a, b, length, KALLAY_PERIODS) else { return Vec::new() };
    found
        .solutions
        .iter()
        .map(|c| &c.solution.curve)
        .filter(|c| (c.end().theta - psi_n).abs() < 1e-6)
        .filter_map(|c| link_angles(c, links))
        .collect()
}

/// Two links: no free angle; the data meet ΔY = 0 with ΔX > 0 (and, for
/// [`Cost::FixedLength`], ΔX = 1) or not.
fn single_turn(psi0: f64, psi_n: f64, cost: &Cost) -> Option<Trajectory> {
    let psi = vec![psi0, psi_n];
    let g = psi0.sin() + psi_n.sin();
    let delta_x = psi0.cos() + psi_n.cos();
    let off_x = match cost {
        Cost::FixedLength { length } => (delta_x - 2.0 / length).abs(),
        _ => 0.0,
    };
    (g.abs().max(off_x) <= TRAJECTORY_TOL && delta_x > 0.0).then(|| Trajectory {
        cost: trajectory_cost(&psi, cost),
        psi,
        lambda: 0.0,
        multipliers: matches!(cost, Cost::FixedLength { .. }).then_some([0.0, 0.0]),
        residual: g.abs().max(off_x),
        stable: true,
        delta_x,
    })
}

/// Amplitudes of the sinusoidal detours used as Newton starts.
const START_AMPLITUDES: [f64; 6] = [-3.0, -1.5, -0.75, 0.75, 1.5, 3.0];

/// Newton start `k`: the linear interpolation of the angles (k = 0) or its
/// detour by `START_AMPLITUDES[k − 1]·sin(πi/N)`.
fn newton_start(nn: usize, psi0: f64, psi_n: f64, k: usize) -> Vec<f64> {
    let amp = if k == 0 { 0.0 } else { START_AMPLITUDES[k - 1] };
    (0..=nn)
        .map(|i| {
            let t = i as f64 / nn as f64;
            psi0 + (psi_n - psi0) * t + if amp == 0.0 { 0.0 } else { amp * (std::f64::consts::PI * t).sin() }
        })
        .collect()
}

/// All Newton starts (see [`newton_start`]).
fn newton_starts(nn: usize, psi0: f64, psi_n: f64) -> Vec<Vec<f64>> {
    (0..=START_AMPLITUDES.len()).map(|k| newton_start(nn, psi0, psi_n, k)).collect()
}

/// The paper's sweep: 2-D Newton on `(Ψ1, λ)` for `ΨN(Ψ1; λ) = ΨN` and
/// `δ(Ψ1; λ) = 0` (3.6), from a grid of starts; returns the sequences found.
fn sweep(links: usize, psi0: f64, psi_n: f64, cost: &Cost) -> Vec<Vec<f64>> {
    let nn = (links - 1) as f64;
    let resid = |p1: f64, l: f64| -> Option<([f64; 2], Vec<f64>)> {
        let psi = shoot(links, psi0, p1, l, cost).ok()??;
        let g: f64 = psi.iter().map(|a| a.sin()).sum();
        Some(([psi[psi.len() - 1] - psi_n, g], psi))
    };
    let mut out = Vec::new();
    let step0 = (psi_n - psi0) / nn;
    for a in -4..=4 {
        for b in -4..=4 {
            let (mut p1, mut l) = (psi0 + step0 + a as f64 * 0.4 / nn.sqrt(), b as f64 * 20.0 / (nn * nn));
            for _ in 0..40 {
                let Some((r, psi)) = resid(p1, l) else { break };
                if r[0].abs().max(r[1].abs()) < 1e-11 {
                    out.push(psi);
                    break;
                }
                let h1 = 1e-7 * (1.0 + p1.abs());
                let h2 = 1e-7 * (1.0 + l.abs()) / (nn * nn);
                let (Some((r1, _)), Some((r2, _))) = (resid(p1 + h1, l), resid(p1, l + h2)) else { break };
                let j = [[(r1[0] - r[0]) / h1, (r2[0] - r[0]) / h2], [(r1[1] - r[1]) / h1, (r2[1] - r[1]) / h2]];
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                if !(det.abs() > 0.0) {
                    break;
                }
                let d1 = (r[0] * j[1][1] - r[1] * j[0][1]) / det;
                let d2 = (j[0][0] * r[1] - j[1][0] * r[0]) / det;
                // Damped: the recursion amplifies errors in Ψ1 over N steps.
                let t = (0.3 / d1.abs().max(1e-300)).min(1.0);
                p1 -= t * d1;
                l -= t * d2;
            }
        }
    }
    out
}

/// Every stationary trajectory of one problem (or, `fast`, the first
/// minimum reached), the minimiser (the cheapest strict local minimum) and
/// the status; [`TrajectorySet::message`] says it in words.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectorySet {
    /// Stationary trajectories, sorted by cost.
    pub solutions: Vec<Trajectory>,
    /// Index of the minimiser.
    pub minimizer: Option<usize>,
    /// How the solve ended.
    pub status: Status,
    /// Whether only the fast path ran (no shooting sweep).
    pub fast: bool,
}

/// [`trajectories`] (or, `fast`, [`first_minimizer`]) with the minimiser
/// and status.
///
/// # Errors
/// As [`trajectories`].
pub fn solve_trajectories(
    links: usize,
    psi0: f64,
    psi_n: f64,
    cost: &Cost,
    fast: bool,
) -> Result<TrajectorySet, Error> {
    let solutions: Vec<Trajectory> = if fast {
        first_minimizer(links, psi0, psi_n, cost)?.into_iter().collect()
    } else {
        trajectories(links, psi0, psi_n, cost)?
    };
    let minimizer = solutions.iter().position(|t| t.stable);
    let status = match (solutions.is_empty(), minimizer) {
        (true, _) => Status::NoSolution,
        (false, None) => Status::NoStableMinimizer,
        (false, Some(_)) => Status::Ok,
    };
    Ok(TrajectorySet { solutions, minimizer, status, fast })
}

impl TrajectorySet {
    /// The status in words (Bruckstein & Netravali's discrete problem).
    pub fn message(&self) -> String {
        let n = self.solutions.len();
        match (self.status, self.fast) {
            (Status::NoSolution, true) => "fast path: Newton's method reached no local minimum from the linear start \
                 or its detours; trajectory(..., fast=False) also runs the shooting sweep"
                .into(),
            (Status::NoSolution, false) => "no trajectory meets the data: no stationary angle sequence with \
                 sum(sin psi) = 0 and a positive x-displacement was found"
                .into(),
            (Status::NoStableMinimizer, _) => format!("{n} stationary trajectories, none a local minimum"),
            (Status::Ok, _) => {
                let minima = self.solutions.iter().filter(|t| t.stable).count();
                format!(
                    "{n} stationary trajectories ({minima} local minima); solution {} is the minimiser",
                    self.minimizer.unwrap_or(0)
                )
            }
        }
    }
}
