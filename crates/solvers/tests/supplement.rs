//! The paper's supplement to Theorem 7 (el2/cel) against the closed form:
//! for random curves and L ∈ (0, T), from κ(L), κ'(L) it returns L.
use truespline_core::{Elastica, Pose, Regime};
use truespline_solvers::analysis::supplement_length;

#[test]
fn supplement_reproduces_the_length() {
    let mut state = 0x1234_5678_9abc_def0u64;
    let mut next = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut checked = 0;
    for i in 0..2000 {
        let sigma = if i % 5 == 0 { 0.0 } else { 30.0 * next() };
        let (k0, dk0) = (8.0 * next() - 4.0, 10.0 * next() - 5.0);
        let c = Elastica::new(Pose::default(), sigma, k0, dk0, 1.0).unwrap();
        if !matches!(c.regime(), Regime::Inflectional | Regime::NonInflectional) || c.period() > 200.0 {
            continue;
        }
        let l = c.period() * (0.02 + 0.96 * next());
        let st = c.state(l).unwrap();
        let got = supplement_length(sigma, k0, dk0, st.kappa, st.dkappa).expect("defined");
        assert!((got - l).abs() <= 1e-9 * c.period(), "sigma={sigma} k0={k0} dk0={dk0}: L={l}, supplement {got}");
        let ours = c.length_to(st.kappa, st.dkappa, 1e-9).unwrap();
        assert!((ours - got).abs() <= 1e-9 * c.period());
        checked += 1;
    }
    assert!(checked > 1000, "{checked}");
}
