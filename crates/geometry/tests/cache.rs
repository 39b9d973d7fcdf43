//! The state cache: queries through it give bit-identical answers to
//! queries without it, and repeated queries on one curve evaluate less.

use std::cell::Cell;
use truespline_core::{ArcLengthCurve, CurveState, Elastica, Error, Pose};
use truespline_geometry::{intersect_curves, intersect_line, nearest, CurvatureBounds, StateCache, SEGMENT_LEVELS};

/// A curve that counts its evaluations.
struct Counted<'a>(&'a Elastica, &'a Cell<usize>);

impl ArcLengthCurve for Counted<'_> {
    fn length(&self) -> f64 {
        self.0.length()
    }
    fn state_at(&self, s: f64) -> Result<CurveState, Error> {
        self.1.set(self.1.get() + 1);
        self.0.state_at(s)
    }
}

fn curves() -> Vec<Elastica> {
    (0..40)
        .map(|i| {
            let u = |k: f64| (i as f64 * 0.618_033_988_749_895 * k).fract();
            Elastica::new(
                Pose::new(u(1.0), u(5.0), 6.0 * u(7.0)),
                2.0 * u(2.0) - 0.5,
                2.0 * u(3.0) - 1.0,
                2.0 * u(4.0) - 1.0,
                1.0 + 4.0 * u(6.0),
            )
            .expect("a curve")
        })
        .collect()
}

#[test]
fn cached_queries_are_bit_identical_and_evaluate_less() {
    let cs = curves();
    // Evaluations of [nearest, curve–line, curve–curve]: [plain, cached].
    let mut evals = [[0usize; 2]; 3];
    for (i, c) in cs.iter().enumerate() {
        let other = &cs[(i + 3) % cs.len()];
        let (b, bo) = (CurvatureBounds::of_elastica([c]), CurvatureBounds::of_elastica([other]));
        let (cache, cache_o) = (StateCache::new(SEGMENT_LEVELS), StateCache::new(SEGMENT_LEVELS));
        let n = Cell::new(0);
        let (plain, plain_o) = (Counted(c, &n), Counted(other, &n));
        let (cached, cached_o) = (cache.with(&plain), cache_o.with(&plain_o));
        let mut count = |kind: usize, which: usize, f: &mut dyn FnMut()| {
            n.set(0);
            f();
            evals[kind][which] += n.get();
        };
        // Each query once plainly, then twice through the cache (the first
        // fills it): the answers agree bit for bit.
        for k in 0..20 {
            let p = [3.0 * (k as f64 * 0.37).sin(), 3.0 * (k as f64 * 0.71).cos()];
            let mut want = None;
            count(0, 0, &mut || want = Some(nearest(&plain, p, b, 1e-12).unwrap()));
            for _ in 0..2 {
                count(0, 1, &mut || assert_eq!(want, Some(nearest(&cached, p, b, 1e-12).unwrap())));
            }
            let mut want = vec![];
            count(1, 0, &mut || want = intersect_line(&plain, b, p, [1.0, 0.3], 1e-12).unwrap());
            for _ in 0..2 {
                count(1, 1, &mut || assert_eq!(want, intersect_line(&cached, b, p, [1.0, 0.3], 1e-12).unwrap()));
            }
        }
        let mut want = vec![];
        count(2, 0, &mut || want = intersect_curves(&plain, b, &plain_o, bo, false, false, 1e-12).unwrap());
        for _ in 0..2 {
            count(2, 1, &mut || {
                assert_eq!(want, intersect_curves(&cached, b, &cached_o, bo, false, false, 1e-12).unwrap())
            });
        }
        let want = intersect_curves(&plain, b, &plain, b, true, false, 1e-12).unwrap();
        assert_eq!(want, intersect_curves(&cached, b, &cached, b, true, false, 1e-12).unwrap());
    }
    // Warm, only the points off the subdivision (Newton's) are evaluated:
    // two cached passes, the first of which fills, cost less than one plain.
    for (kind, [plain, cached]) in ["nearest", "curve–line", "curve–curve"].iter().zip(evals) {
        assert!(cached < plain, "{kind}: {plain} plain evaluations, {cached} for two cached passes");
    }
}

#[test]
fn a_cache_clone_starts_empty() {
    let c = &curves()[0];
    let n = Cell::new(0);
    let counted = Counted(c, &n);
    let cache = StateCache::new(SEGMENT_LEVELS);
    let b = CurvatureBounds::of_elastica([c]);
    nearest(&cache.with(&counted), [0.5, 0.5], b, 1e-12).unwrap();
    let fresh = cache.clone();
    n.set(0);
    nearest(&cache.with(&counted), [0.5, 0.5], b, 1e-12).unwrap();
    let warm = n.get();
    n.set(0);
    nearest(&fresh.with(&counted), [0.5, 0.5], b, 1e-12).unwrap();
    assert!(n.get() > warm, "a clone kept the states: {} vs {warm} evaluations", n.get());
}
