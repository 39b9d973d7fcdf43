//! Identities the mathematics guarantees, checked on the closed form:
//! Brunnett–Wendt eqs. 8–12, the ODE itself by finite differences, closed
//! forms of line and circle, rigid motions, scaling, reversal and splitting.
//! (The comparison with an independent ODE integration of 10,000 segments
//! is tests/test_elastica_ode.py.)

use truespline_core::{Elastica, Error, Pose, Regime};

/// Tiny deterministic generator (xorshift64*), so the tests need no crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

fn random_curves(n: usize) -> Vec<Elastica> {
    let mut r = Rng(0x9E3779B97F4A7C15);
    (0..n)
        .map(|i| {
            let sigma = match i % 4 {
                0 => 0.0,
                1 => r.range(-20.0, 0.0),
                _ => r.range(0.0, 30.0),
            };
            let start = Pose::new(r.range(-3.0, 3.0), r.range(-3.0, 3.0), r.range(-4.0, 4.0));
            Elastica::new(start, sigma, r.range(-4.0, 4.0), r.range(-6.0, 6.0), r.range(0.1, 6.0)).unwrap()
        })
        .collect()
}

/// Scale of the curve's data, for dimensionless error bounds.
fn scale(c: &Elastica) -> f64 {
    1.0 + c.kappa_m().abs() * c.length() + c.sigma().abs().sqrt() * c.length()
}

#[test]
fn brunnett_wendt_relations_8_to_12() {
    for c in random_curves(400) {
        let (s0, sig) = (c.start(), c.sigma());
        let (k0, dk0) = (c.kappa0(), c.dkappa0());
        let r = (2.0 * dk0).hypot(k0 * k0 - sig);
        if r == 0.0 {
            continue;
        }
        // eq. 7: φ, and ϑ = θ0.
        let phi = (2.0 * dk0 / r).atan2((k0 * k0 - sig) / r);
        let (ce, se) = (s0.theta + phi).sin_cos();
        let km2 = c.kappa_m() * c.kappa_m();
        assert!((km2 - sig - r).abs() <= 1e-12 * (km2.abs() + sig.abs()), "supplement to Thm 7");
        let tol = 1e-11 * scale(&c).powi(3);
        for j in 0..=8 {
            let st = c.state(c.length() * j as f64 / 8.0).unwrap();
            let (dx, dy) = (st.x - s0.x, st.y - s0.y);
            let psi = st.theta - s0.theta;
            // (8) 4κ'² = R² − (κ² − σ)²
            let lhs8 = 4.0 * st.dkappa * st.dkappa;
            assert!((lhs8 - (r * r - (st.kappa.powi(2) - sig).powi(2))).abs() <= tol * (1.0 + r * r));
            // (9) κ' = −½R sin(ψ − φ); (11) κ² = R cos(ψ − φ) + σ
            assert!((st.dkappa + 0.5 * r * (psi - phi).sin()).abs() <= tol * (1.0 + r));
            assert!((st.kappa.powi(2) - r * (psi - phi).cos() - sig).abs() <= tol * (1.0 + r + sig.abs()));
            // (10) κ(s) − κ0 = −½R⟨C'(φ+ϑ), x(s) − x(0)⟩, C' = (−sin, cos)
            let n_dot = -ce * dx + se * dy;
            assert!((st.kappa - k0 + 0.5 * r * n_dot).abs() <= tol * (1.0 + r));
            // (12) E(s) = R⟨C(φ+ϑ), x(s) − x(0)⟩ + σs
            let e_dot = se * dx + ce * dy;
            assert!((st.energy - r * e_dot - sig * st.s).abs() <= tol * (1.0 + r + sig.abs()) * (1.0 + c.length()));
        }
    }
}

#[test]
fn satisfies_the_ode_by_finite_differences() {
    // Central differences of order 4 with h = 1e-3: truncation ~h⁴·f⁽⁵⁾.
    let h = 1e-3;
    for c in random_curves(200) {
        let sc = scale(&c);
        for j in 1..8 {
            let s = c.length() * j as f64 / 8.0;
            let p: Vec<_> = [-2.0, -1.0, 1.0, 2.0].iter().map(|k| c.state(s + k * h).unwrap()).collect();
            let d = |f: &dyn Fn(&truespline_core::CurveState) -> f64| {
                (f(&p[0]) - 8.0 * f(&p[1]) + 8.0 * f(&p[2]) - f(&p[3])) / (12.0 * h)
            };
            let st = c.state(s).unwrap();
            let tol = 1e-7 * sc.powi(6);
            assert!((d(&|q| q.x) - st.theta.cos()).abs() < tol, "x' = cos θ");
            assert!((d(&|q| q.y) - st.theta.sin()).abs() < tol, "y' = sin θ");
            assert!((d(&|q| q.theta) - st.kappa).abs() < tol * (1.0 + st.kappa.abs()), "θ' = κ");
            assert!((d(&|q| q.kappa) - st.dkappa).abs() < tol * (1.0 + st.dkappa.abs()), "κ = κ'");
            let kpp = -0.5 * st.kappa.powi(3) + 0.5 * c.sigma() * st.kappa;
            assert!((d(&|q| q.dkappa) - kpp).abs() < tol * (1.0 + kpp.abs()), "eq. 3");
            assert!((d(&|q| q.energy) - st.kappa * st.kappa).abs() < tol * (1.0 + st.kappa.powi(2)), "E' = κ²");
        }
    }
}

#[test]
fn line_and_circle_closed_forms() {
    let l = Elastica::new(Pose::new(1.0, 2.0, 0.5), 3.0, 0.0, 0.0, 4.0).unwrap();
    assert_eq!(l.regime(), Regime::Line);
    let e = l.end();
    assert!((e.x - (1.0 + 4.0 * 0.5f64.cos())).abs() < 1e-15 && (e.y - (2.0 + 4.0 * 0.5f64.sin())).abs() < 1e-15);
    assert_eq!((e.kappa, e.energy, l.period()), (0.0, 0.0, f64::INFINITY));
    for &k in &[0.5, -1.7, 3.0] {
        let c = Elastica::new(Pose::default(), k * k, k, 0.0, 5.0).unwrap();
        assert_eq!(c.regime(), Regime::Circle);
        assert!((c.period() - 2.0 * std::f64::consts::PI / k.abs()).abs() < 1e-14 * c.period());
        for j in 0..=10 {
            let s = 0.5 * j as f64;
            let st = c.state(s).unwrap();
            assert!((st.x - (k * s).sin() / k).abs() < 1e-14, "x = sin(κs)/κ");
            assert!((st.y - (1.0 - (k * s).cos()) / k).abs() < 1e-14, "y = (1 − cos κs)/κ");
            assert!((st.theta - k * s).abs() < 1e-14 && (st.energy - k * k * s).abs() < 1e-13);
        }
    }
}

#[test]
fn regimes_follow_theorem_2() {
    let make = |sig, k0, dk0| Elastica::new(Pose::default(), sig, k0, dk0, 1.0).unwrap();
    assert_eq!(make(1.0, 0.5, 0.0).regime(), Regime::NonInflectional); // κm² = 2 − 0.25 < 2σ
    assert_eq!(make(2.0, 2.0, 0.0).regime(), Regime::Borderline); // κ0² = 2σ, κ0' = 0
    assert_eq!(make(1.0, 0.0, 0.1).regime(), Regime::Inflectional);
    assert_eq!(make(0.0, 1.0, 0.0).regime(), Regime::Inflectional);
    assert!((make(0.0, 1.0, 0.3).parameter() - 0.5).abs() < 1e-15, "σ = 0: k² = 1/2 (Horn)");
    assert_eq!(make(-1.0, 1.0, 0.0).regime(), Regime::Inflectional);
    let b = make(2.0, 2.0, 0.0);
    assert_eq!((b.parameter(), b.period()), (1.0, f64::INFINITY));
    // sech profile on the borderline: κ = κm sech(κm s/2).
    let st = b.state(0.7).unwrap();
    assert!((st.kappa - 2.0 / (0.7f64).cosh()).abs() < 1e-14);
}

#[test]
fn rigid_motions_scaling_mirror() {
    for c in random_curves(100) {
        let (a, cx, cy) = (0.7, 0.3, -1.1);
        let rot = c.rotated(a, cx, cy).unwrap();
        let sc = c.scaled(2.5).unwrap();
        let tr = c.translated(4.0, -2.0).unwrap();
        let mi = c.mirrored().unwrap();
        assert!((sc.sigma() - c.sigma() / 6.25).abs() <= 1e-15 * c.sigma().abs());
        assert!((sc.bending_energy() - c.bending_energy() / 2.5).abs() <= 1e-12 * (1.0 + c.bending_energy()));
        let tol = 1e-12 * scale(&c).powi(2) * (1.0 + c.start().x.abs() + c.start().y.abs());
        for j in 0..=6 {
            let s = c.length() * j as f64 / 6.0;
            let p = c.state(s).unwrap();
            let (sa, ca) = a.sin_cos();
            let q = rot.state(s).unwrap();
            assert!((q.x - (cx + ca * (p.x - cx) - sa * (p.y - cy))).abs() < tol);
            assert!((q.y - (cy + sa * (p.x - cx) + ca * (p.y - cy))).abs() < tol);
            assert!((q.theta - p.theta - a).abs() < tol && (q.kappa - p.kappa).abs() < tol * (1.0 + p.kappa.abs()));
            let q = sc.state(2.5 * s).unwrap();
            assert!((q.x - 2.5 * p.x).abs() < 2.5 * tol && (q.y - 2.5 * p.y).abs() < 2.5 * tol);
            assert!((q.kappa - p.kappa / 2.5).abs() < tol * (1.0 + p.kappa.abs()));
            let q = tr.state(s).unwrap();
            assert!((q.x - p.x - 4.0).abs() < tol && (q.y - p.y + 2.0).abs() < tol);
            let q = mi.state(s).unwrap();
            assert!(
                (q.x - p.x).abs() < tol
                    && (q.y + p.y).abs() < tol
                    && (q.kappa + p.kappa).abs() < tol * (1.0 + p.kappa.abs())
            );
        }
    }
}

#[test]
fn reversal_and_splitting_reproduce_the_curve() {
    for c in random_curves(100) {
        let tol = 1e-11 * scale(&c).powi(2) * (1.0 + c.start().x.abs() + c.start().y.abs());
        let rev = c.reversed().unwrap();
        let s_split = 0.37 * c.length();
        let (a, b) = c.split(s_split).unwrap();
        assert!((a.length() + b.length() - c.length()).abs() < 1e-15 * c.length());
        assert!(
            (a.bending_energy() + b.bending_energy() - c.bending_energy()).abs() < tol * (1.0 + c.bending_energy())
        );
        for j in 0..=6 {
            let s = c.length() * j as f64 / 6.0;
            let p = c.state(s).unwrap();
            let q = rev.state(c.length() - s).unwrap();
            assert!((q.x - p.x).abs() < tol && (q.y - p.y).abs() < tol, "reversed point");
            assert!((q.kappa + p.kappa).abs() < tol * (1.0 + p.kappa.abs()), "reversed curvature");
            let q = if s <= s_split { a.state(s).unwrap() } else { b.state(s - s_split).unwrap() };
            assert!((q.x - p.x).abs() < tol && (q.y - p.y).abs() < tol && (q.theta - p.theta).abs() < tol);
        }
    }
}

#[test]
fn critical_points_and_bounding_box() {
    for c in random_curves(100) {
        let tol = 1e-9 * scale(&c);
        for s in c.inflection_points().unwrap() {
            assert!(c.state(s).unwrap().kappa.abs() < tol * (1.0 + c.kappa_m().abs()), "κ = 0 at inflections");
        }
        for e in c.curvature_extrema().unwrap() {
            let st = c.state(e.s).unwrap();
            assert!(st.dkappa.abs() < tol * (1.0 + c.kappa_m().powi(2)), "κ' = 0 at extrema");
            if e.is_max {
                assert!((st.kappa.abs() - c.kappa_m().abs()).abs() < tol * (1.0 + c.kappa_m().abs()));
            }
        }
        // The box contains a dense sampling and is touched by it.
        let bb = c.bounding_box().unwrap();
        let pts = c.sample(4001).unwrap();
        let (mut xl, mut xh, mut yl, mut yh) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for p in &pts {
            assert!(
                p.x >= bb.x_min - 1e-12
                    && p.x <= bb.x_max + 1e-12
                    && p.y >= bb.y_min - 1e-12
                    && p.y <= bb.y_max + 1e-12
            );
            xl = xl.min(p.x);
            xh = xh.max(p.x);
            yl = yl.min(p.y);
            yh = yh.max(p.y);
        }
        // Sampling at spacing h misses an extreme by at most h²κ/8.
        let h = c.length() / 4000.0;
        let gap = h * h * (1.0 + c.kappa_m().abs()) + 1e-12;
        assert!(xl - bb.x_min < gap && bb.x_max - xh < gap && yl - bb.y_min < gap && bb.y_max - yh < gap);
    }
}

/// Over a period of κ the curve repeats by a translation (θ changes by a
/// whole number of turns), the identity the periodic box and fit rely on;
/// the box of a curve of many periods still contains and touches a dense
/// sampling.
#[test]
fn translation_period_and_long_boxes() {
    use truespline_core::ArcLengthCurve;
    let mut checked = 0;
    for c in random_curves(200) {
        let Some(t) = c.translation_period() else { continue };
        if t > 50.0 {
            continue;
        }
        let long = c.with_length(20.37 * t).unwrap();
        let d = |s: f64| {
            let (a, b) = (long.state(s).unwrap(), long.state(s + t).unwrap());
            (b.x - a.x, b.y - a.y, (b.theta - a.theta) / std::f64::consts::TAU, b.kappa - a.kappa)
        };
        let d0 = d(0.0);
        let tol = 1e-12 * scale(&long);
        for s in [0.13 * t, 0.71 * t, 5.4 * t, 18.9 * t] {
            let ds = d(s);
            assert!((ds.0 - d0.0).abs() < tol && (ds.1 - d0.1).abs() < tol, "translation");
            assert!((ds.2 - ds.2.round()).abs() < 1e-12 && ds.3.abs() < tol * (1.0 + c.kappa_m().abs()));
        }
        let bb = long.bounding_box().unwrap();
        let n = 200_000;
        let pts = long.sample(n + 1).unwrap();
        let (mut xl, mut xh, mut yl, mut yh) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for p in &pts {
            xl = xl.min(p.x);
            xh = xh.max(p.x);
            yl = yl.min(p.y);
            yh = yh.max(p.y);
        }
        let h = long.length() / n as f64;
        let gap = h * h * (1.0 + c.kappa_m().abs()) + tol;
        assert!(xl >= bb.x_min - tol && xh <= bb.x_max + tol && yl >= bb.y_min - tol && yh <= bb.y_max + tol);
        assert!(xl - bb.x_min < gap && bb.x_max - xh < gap && yl - bb.y_min < gap && bb.y_max - yh < gap);
        checked += 1;
    }
    assert!(checked > 100, "{checked} periodic curves");
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = Pose::default();
    assert!(matches!(Elastica::new(p, f64::NAN, 0.0, 0.0, 1.0), Err(Error::NonFinite { name: "sigma" })));
    assert!(matches!(Elastica::new(p, 0.0, f64::INFINITY, 0.0, 1.0), Err(Error::NonFinite { name: "kappa0" })));
    assert!(matches!(Elastica::new(p, 0.0, 0.0, 0.0, -1.0), Err(Error::OutOfRange { name: "length", .. })));
    assert!(matches!(
        Elastica::new(Pose::new(0.0, f64::NAN, 0.0), 0.0, 0.0, 0.0, 1.0),
        Err(Error::NonFinite { name: "y0" })
    ));
    assert!(Elastica::new(p, 0.0, 1e200, 0.0, 1.0).is_err(), "κ_m² overflows");
    assert!(Elastica::new(p, 1.0, 1.0, 1.0, 1e300).is_err(), "too many periods");
    let c = Elastica::new(p, 1.0, 1.0, 1.0, 1.0).unwrap();
    assert!(
        c.state(f64::NAN).is_err() && c.sample(1).is_err() && c.scaled(0.0).is_err() && c.subsegment(0.5, 2.0).is_err()
    );
    let msg = Elastica::new(p, 0.0, 0.0, 0.0, -1.0).unwrap_err().to_string();
    assert!(msg.contains("length") && msg.contains(">= 0"), "{msg}");
}

#[test]
fn sampling_by_addition_steps_matches_direct_evaluation() {
    for c in random_curves(100) {
        let tol = 1e-13 * scale(&c).powi(2) * (1.0 + c.start().x.abs() + c.start().y.abs());
        for &n in &[2usize, 3, 33, 1000] {
            let pts = c.sample(n).unwrap();
            assert_eq!(pts.len(), n);
            assert_eq!(pts[n - 1].s, c.length());
            for p in &pts {
                let q = c.state(p.s).unwrap();
                assert!((p.x - q.x).abs() < tol && (p.y - q.y).abs() < tol && (p.theta - q.theta).abs() < tol);
                assert!(
                    (p.kappa - q.kappa).abs() < tol * (1.0 + q.kappa.abs())
                        && (p.energy - q.energy).abs() < tol * (1.0 + q.energy)
                );
            }
        }
    }
}

/// `point` is `state` without the angle: the same position, bit for bit,
/// on every regime (line, circle, borderline included).
#[test]
fn point_is_the_position_of_state() {
    let mut curves = random_curves(200);
    let o = Pose::new(0.3, -0.2, 0.7);
    curves.extend([
        Elastica::new(o, 0.0, 0.0, 0.0, 2.0).unwrap(),
        Elastica::new(o, 4.0, 2.0, 0.0, 2.0).unwrap(),
        Elastica::new(o, 2.0, 2.0, 0.0, 5.0).unwrap(),
        Elastica::new(o, 2.0, 0.5, -0.25 * 15f64.sqrt(), 5.0).unwrap(),
    ]);
    for c in curves {
        for k in 0..=7 {
            let s = c.length() * k as f64 / 7.0;
            let (st, (x, y)) = (c.state(s).unwrap(), c.point(s).unwrap());
            assert!(st.x == x && st.y == y, "{c:?} at s = {s}");
        }
        assert!(c.point(f64::NAN).is_err());
    }
}

#[test]
fn length_to_inverts_the_curvature_within_one_period() {
    // Theorem 7: from κ(L), κ'(L) the unique L ∈ (0, T] is recovered.
    let mut checked = 0;
    for c in random_curves(300) {
        let t = c.period();
        if !matches!(c.regime(), Regime::Inflectional | Regime::NonInflectional | Regime::Borderline) {
            continue;
        }
        for frac in [0.013, 0.25, 0.5, 0.77, 0.999] {
            let l = if t.is_finite() { frac * t } else { 5.0 * frac };
            let st = c.state(l).unwrap();
            let got = c.length_to(st.kappa, st.dkappa, 1e-9).expect("on the orbit");
            assert!((got - l).abs() <= 1e-12 * scale(&c) * l.max(1.0), "{c:?} L={l} got {got}");
            checked += 1;
        }
        let bad = c.length_to(c.kappa_m() * 2.0, 0.0, 1e-9);
        assert!(bad.is_none(), "off the orbit");
    }
    assert!(checked > 500);
    let circle = Elastica::new(Pose::default(), 1.0, 1.0, 0.0, 1.0).unwrap();
    assert_eq!(circle.length_to(1.0, 0.0, 1e-9), None);
    let dn = Elastica::new(Pose::default(), 1.0, 0.5, 0.0, 1.0).unwrap();
    assert_eq!(dn.length_to(-0.5, 0.0, 1e-9), None, "Theorem 7 (ii): κ0·κ1 ≤ 0 on a dn curve");
}

#[test]
fn with_length_is_new_with_that_length() {
    for c in random_curves(50) {
        let d = c.with_length(2.5 * c.length()).unwrap();
        let e = Elastica::new(c.start(), c.sigma(), c.kappa0(), c.dkappa0(), 2.5 * c.length()).unwrap();
        assert_eq!(d, e);
        assert_eq!(d.end(), e.end());
    }
    assert!(random_curves(1)[0].with_length(-1.0).is_err());
}
