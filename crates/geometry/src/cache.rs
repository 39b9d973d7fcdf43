//! States kept across queries on one curve.
//!
//! The subdivision searches ([`nearest`](crate::nearest),
//! [`intersect_line`](crate::intersect_line),
//! [`intersect_curves`](crate::intersect_curves)) split cells at their
//! midpoints, so on one curve the same arc lengths `s ≈ j L / 2^d` recur,
//! bit for bit, from query to query. [`StateCache`] keeps the states at
//! those points; [`Cached`] reads through it. A state is returned only for
//! the very `s` it was computed at, so answers are bit-identical with and
//! without the cache.

use std::sync::OnceLock;
use truespline_core::{ArcLengthCurve, CurveState, Error};

/// One kept state and the arc length it was computed at.
type Slot = OnceLock<(f64, CurveState)>;

/// Levels of the subdivision kept for one elastic segment: `2^7 + 1`
/// states (about 9 KiB), enough for the cells of a typical query.
pub const SEGMENT_LEVELS: u32 = 7;
/// The most levels a cache keeps (`2^16 + 1` states, about 5 MB).
pub const MAX_LEVELS: u32 = 16;

/// The states of one curve at `s_j ≈ j L / 2^levels`, `j = 0 … 2^levels`,
/// each filled by the first query that evaluates it; allocated on first
/// use. Safe to share between threads.
#[derive(Debug)]
pub struct StateCache {
    levels: u32,
    slots: OnceLock<Box<[Slot]>>,
}

impl StateCache {
    /// An empty cache of `levels` levels (at most [`MAX_LEVELS`]).
    pub fn new(levels: u32) -> Self {
        StateCache { levels: levels.min(MAX_LEVELS), slots: OnceLock::new() }
    }

    /// A cache for a curve of `pieces` elastic segments: [`SEGMENT_LEVELS`]
    /// levels per segment, `SEGMENT_LEVELS + ⌈log₂ pieces⌉` in all.
    pub fn for_pieces(pieces: usize) -> Self {
        StateCache::new(SEGMENT_LEVELS + pieces.max(1).next_power_of_two().trailing_zeros())
    }

    /// `curve` read through this cache (which must be used with one curve only).
    pub fn with<'a, C: ArcLengthCurve>(&'a self, curve: &'a C) -> Cached<'a, C> {
        Cached { curve, cache: self }
    }

    /// The slot of `s` on a curve of length `len`, if `s` is a subdivision point.
    fn slot(&self, s: f64, len: f64) -> Option<&Slot> {
        let n = 1u64 << self.levels;
        let j = s / len * n as f64;
        // (Also false for NaN, as for s / 0.)
        if !(j > -0.5 && j < n as f64 + 0.5) {
            return None;
        }
        let r = (j + 0.5) as u64;
        if (j - r as f64).abs() > 1e-6 {
            return None;
        }
        let slots = self.slots.get_or_init(|| (0..=n).map(|_| OnceLock::new()).collect());
        slots.get(r as usize)
    }
}

impl Default for StateCache {
    /// An empty cache of [`SEGMENT_LEVELS`] levels.
    fn default() -> Self {
        StateCache::new(SEGMENT_LEVELS)
    }
}

impl Clone for StateCache {
    /// A fresh, empty cache (the clone may describe another curve).
    fn clone(&self) -> Self {
        StateCache::new(self.levels)
    }
}

/// A curve whose subdivision-point states come from a [`StateCache`].
#[derive(Debug, Clone, Copy)]
pub struct Cached<'a, C> {
    curve: &'a C,
    cache: &'a StateCache,
}

impl<C: ArcLengthCurve> ArcLengthCurve for Cached<'_, C> {
    fn length(&self) -> f64 {
        self.curve.length()
    }
    fn state_at(&self, s: f64) -> Result<CurveState, Error> {
        let Some(slot) = self.cache.slot(s, self.curve.length()) else {
            return self.curve.state_at(s);
        };
        if let Some((at, st)) = slot.get() {
            // Another s (rounded differently) in the same slot is evaluated afresh.
            return if at.to_bits() == s.to_bits() { Ok(*st) } else { self.curve.state_at(s) };
        }
        let st = self.curve.state_at(s)?;
        // A thread that filled the slot first keeps it; st is still right for s.
        let _ = slot.set((s, st));
        Ok(st)
    }
    fn translation_period(&self) -> Option<f64> {
        self.curve.translation_period()
    }
    fn breaks(&self) -> Vec<f64> {
        self.curve.breaks()
    }
}
