//! The bound on κ_m for interpolating elastica (Brunnett–Wendt Theorem 9 and
//! Corollary 10), derived here for every σ ≥ 0 including σ = 0.
//!
//! An elastic curve with chord `|x(L) − x(0)| = 1` and `L ≤ T` (at most one
//! period of κ) has, for every ε > 0 (BW eq. 37),
//!
//! ```text
//! κ_m² ≤ max{ 2σ + ε,  (4√2 K(m_ε))² + σ },   m_ε = 1 − ε / (2(σ + ε)),
//! ```
//!
//! because a curve with κ_m² ≥ 2σ + ε is inflectional with parameter
//! `k² = κ_m²/(2(κ_m² − σ)) ≤ m_ε` and period `T = 4K(k²)/sqrt((κ_m² − σ)/2) ≥ L ≥ 1`;
//! a non-inflectional curve has `κ_m² ≤ 2σ`. The first term grows with ε
//! and the second falls, so the best bound is where they meet:
//! `σ + ε* = 32 K(m_ε*)²`, `κ_m² ≤ 2σ + ε*` (Corollary 10 with equality in
//! eq. 38). For σ = 0 (not covered by BW, who assume σ > 0) every
//! inflectional curve has `k² = 1/2`, so `T ≥ 1` gives directly
//! `κ_m² ≤ 32 K(1/2)²`, `|κ_m| ≤ 4√2 K(1/2) = 10.4882…` — the limit
//! ε → 0 of the same construction.

use truespline_core::Error;

/// Bisection steps for ε*: the bracket [0, ε_hi] with ε_hi < 2e4·(1 + σ)
/// shrinks below one ulp of ε* well within 200 halvings.
const MAX_BISECTION: usize = 200;

/// 32·K(1/2)², the σ = 0 bound on κ_m².
fn k_half_bound() -> f64 {
    let k = ellip::elliprf(0.0, 0.5, 1.0).unwrap_or(f64::NAN);
    32.0 * k * k
}

/// The bound of BW Theorem 9 / Corollary 10 at one σ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KappaBound {
    /// Tension σ the bound is for (chord normalised to 1).
    pub sigma: f64,
    /// The optimal ε* of eq. 37 (0 for σ = 0).
    pub epsilon: f64,
    /// `|κ_m| ≤ kappa_m`, i.e. `sqrt(2σ + ε*)`.
    pub kappa_m: f64,
}

/// The smallest bound on `|κ_m|` that BW eq. 37 gives for tension `sigma`
/// (chord 1, length at most one period of κ); see the module text.
///
/// # Errors
/// [`Error::NonFinite`] for NaN/inf, [`Error::OutOfRange`] for `sigma < 0`
/// (the bound needs σ ≥ 0: for σ < 0 every curve is inflectional with
/// `k² < 1/2` and the argument changes) or `sigma > 1e12`.
pub fn kappa_m_bound(sigma: f64) -> Result<KappaBound, Error> {
    if !sigma.is_finite() {
        return Err(Error::NonFinite { name: "sigma" });
    }
    if !(0.0..=1e12).contains(&sigma) {
        return Err(Error::OutOfRange {
            name: "sigma",
            value: sigma,
            expected: "0 <= sigma <= 1e12 (tension scaled to chord 1)",
        });
    }
    if sigma == 0.0 {
        let b = k_half_bound();
        return Ok(KappaBound { sigma, epsilon: b, kappa_m: b.sqrt() });
    }
    // g(ε) = σ + ε − 32 K(m_ε)² increases with ε; mc_ε = ε/(2(σ + ε)) exactly.
    let g = |eps: f64| -> f64 {
        let k = ellip::elliprf(0.0, eps / (2.0 * (sigma + eps)), 1.0).unwrap_or(f64::NAN);
        sigma + eps - 32.0 * k * k
    };
    let (mut lo, mut hi) = (0.0_f64, k_half_bound() + 1.0);
    // g(0+) = −∞. K(m_ε) falls towards K(1/2) as ε grows, so g turns positive
    // once ε passes about 32K(1/2)² − σ plus a logarithmic margin: doubling
    // the bracket 64 times covers every σ ≤ 1e12.
    let mut grow = 0;
    while g(hi) <= 0.0 && grow < 64 {
        hi *= 2.0;
        grow += 1;
    }
    for _ in 0..MAX_BISECTION {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(KappaBound { sigma, epsilon: hi, kappa_m: (2.0 * sigma + hi).sqrt() })
}
