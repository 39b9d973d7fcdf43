//! Random curves for the campaigns (shared with the offset campaign of
//! `truespline-output`).

use truespline_core::{Elastica, Pose};

/// A campaign's size: `full` under `make test-full` (`TRUESPLINE_FULL`
/// set), else `quick` (the rule of tests/sizes.py and of the solvers'
/// tests/common).
#[allow(dead_code)] // the geometry campaigns keep one size
pub fn size(quick: usize, full: usize) -> usize {
    if std::env::var_os("TRUESPLINE_FULL").is_some() {
        full
    } else {
        quick
    }
}

/// A small deterministic generator (SplitMix64), so that every run and
/// machine draws the same curves.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1].
    pub fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        (z ^ (z >> 31)) as f64 / u64::MAX as f64
    }
    /// Uniform in [a, b].
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// A random curve in every regime (σ of both signs, inflectional and not,
/// up to several periods of κ): σ ∈ [−2, 2], κ0, κ0' ∈ [−2, 2], L ∈ [0.2, 8].
pub fn curve(rng: &mut Rng) -> Elastica {
    loop {
        let start = Pose::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-3.2, 3.2));
        let (sigma, k0, dk0, len) =
            (rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), rng.range(0.2, 8.0));
        if let Ok(c) = Elastica::new_checked(start, sigma, k0, dk0, len) {
            return c;
        }
    }
}
