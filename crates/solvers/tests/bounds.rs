//! The κ_m bound against the paper's table (BW section 4) and against the
//! period condition it encodes, checked on the closed-form curves.
use truespline_core::{Elastica, Pose};
use truespline_solvers::analysis::kappa_m_bound;

#[test]
fn reproduces_the_papers_table() {
    // BW: σ < 7 → |κm| < 11, σ < 22.8 → 12, σ < 40 → 13, σ < 55.1 → 14,
    // σ < 74.4 → 15, σ < 1000 → 45. The bound grows with σ, so checking at
    // the right end of each range checks the whole range.
    for (sigma, paper) in [(7.0, 11.0), (22.8, 12.0), (55.1, 14.0), (74.4, 15.0), (1000.0, 45.0)] {
        let b = kappa_m_bound(sigma).unwrap().kappa_m;
        assert!(b < paper, "sigma {sigma}: bound {b} not below the paper's {paper}");
    }
    // The entry "σ < 40 → 13" is slightly too optimistic: the optimal bound of
    // eq. 37 at σ = 40 is 13.0254 (mpmath); it crosses 13 at σ = 39.5667 (mpmath).
    let b40 = kappa_m_bound(40.0).unwrap().kappa_m;
    assert!((b40 - 13.0254092338342).abs() < 1e-9, "{b40}");
    assert!(kappa_m_bound(39.566).unwrap().kappa_m < 13.0 && kappa_m_bound(39.567).unwrap().kappa_m > 13.0);
    // σ = 0: 4√2 K(1/2) (mpmath: 10.4882302171685).
    assert!((kappa_m_bound(0.0).unwrap().kappa_m - 10.4882302171685).abs() < 1e-12);
}

#[test]
fn bound_is_the_period_condition() {
    // At the bound, the inflectional curve with κ_m² = 2σ + ε* has period
    // exactly 1 (T ≥ L ≥ chord = 1 is what the bound encodes), and a
    // slightly larger κ_m gives T < 1.
    for sigma in [0.0, 0.5, 3.0, 10.99, 40.0, 300.0] {
        let b = kappa_m_bound(sigma).unwrap();
        let c = Elastica::new(Pose::default(), sigma, b.kappa_m, 0.0, 1.0).unwrap();
        assert!(c.is_inflectional());
        assert!((c.period() - 1.0).abs() < 1e-9, "sigma {sigma}: T = {}", c.period());
        let d = Elastica::new(Pose::default(), sigma, b.kappa_m * 1.001, 0.0, 1.0).unwrap();
        assert!(d.period() < 1.0);
    }
}

#[test]
fn bad_sigma() {
    assert!(kappa_m_bound(-1.0).is_err() && kappa_m_bound(f64::NAN).is_err() && kappa_m_bound(1e13).is_err());
}
