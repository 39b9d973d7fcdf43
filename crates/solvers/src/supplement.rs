//! The supplement to Brunnett–Wendt's Theorem 7: the length L ∈ (0, T] at
//! which the curvature with κ(0) = κ0, κ'(0) = κ0' reaches κ1, κ1', in the
//! paper's own form with Bulirsch's el2 and cel (BW appendix, `ellip`).
//!
//! The solver uses the equivalent [`Elastica::length_to`] (difference of
//! Jacobi arguments); this transcription is kept as the paper's formula and
//! the tests check that both agree.
//!
//! Corrected misprint: the case table reads "L = L' − T for L' > 0"; it must
//! be "for L' > T" (the first line already covers 0 < L' ≤ T).
//!
//! [`Elastica::length_to`]: truespline_core::Elastica::length_to

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `L` of the supplement to BW Theorem 7, or `None` for a line, a circle,
/// κ0κ1 ≤ 0 on a non-inflectional curve (Theorem 7 ii), or a failure of el2.
pub fn supplement_length(sigma: f64, kappa0: f64, dkappa0: f64, kappa1: f64, dkappa1: f64) -> Option<f64> {
    // "for simplicity we assume that κ0 is not positive … by reflecting the
    // interpolation data": reflection flips the sign of all curvature data.
    let (k0, dk0, k1, dk1) =
        if kappa0 > 0.0 { (-kappa0, -dkappa0, -kappa1, -dkappa1) } else { (kappa0, dkappa0, kappa1, dkappa1) };
    let r = (2.0 * dk0).hypot(k0 * k0 - sigma);
    let km2 = r + sigma;
    if r == 0.0 || km2 <= 0.0 {
        return None;
    }
    let km = km2.sqrt(); // |κ_m|; sign(κ_m) = −1
    let inflectional = km2 > 2.0 * sigma;
    let (int_i, t): (Box<dyn Fn(f64) -> Option<f64>>, f64) = if inflectional {
        let scale = (0.5 * r).sqrt();
        let kc = (1.0 - km2 / (2.0 * r)).max(0.0).sqrt();
        let t = 4.0 * ellip::cel(kc, 1.0, 1.0, 1.0).ok()? / scale;
        (
            Box::new(move |ki: f64| {
                let z = ((km2 - ki * ki).max(0.0)).sqrt() / km;
                if z >= 1.0 {
                    return Some(t / 4.0);
                }
                Some(ellip::el2(z / (1.0 - z * z).sqrt(), kc, 1.0, 1.0).ok()? / scale)
            }),
            t,
        )
    } else {
        if k0 * k1 <= 0.0 {
            return None;
        }
        let lc = (1.0 - 2.0 * r / km2).max(0.0).sqrt();
        let t = if lc > 0.0 { 4.0 / km * ellip::cel(lc, 1.0, 1.0, 1.0).ok()? } else { f64::INFINITY };
        (
            Box::new(move |ki: f64| {
                let z = (((km2 - ki * ki) / (2.0 * r)).max(0.0)).sqrt();
                if z >= 1.0 {
                    return if t.is_finite() { Some(t / 2.0) } else { None };
                }
                let x = z / (1.0 - z * z).sqrt();
                if lc == 0.0 {
                    // el2(x, 0, 1, 1) = asinh(x) = atanh(z) (BW appendix, κ_m² = 2σ).
                    return Some(2.0 / km * x.asinh());
                }
                Some(2.0 / km * ellip::el2(x, lc, 1.0, 1.0).ok()?)
            }),
            t,
        )
    };
    let int0 = int_i(k0)?;
    let int1 = int_i(k1)?;
    let s_m = -sign(dk0) * int0;
    if !t.is_finite() {
        let l = s_m + sign(dk1) * int1;
        return (l > 0.0).then_some(l);
    }
    let npos = |x: f64| if x >= 0.0 { 1.0 } else { 0.0 };
    let dsign = |x: f64, y: f64| if x > 0.0 { -sign(y) } else { sign(y) };
    let lp =
        if inflectional { s_m + t - npos(k1) * t / 2.0 + dsign(k1, dk1) * int1 } else { s_m + t + sign(dk1) * int1 };
    Some(if lp > 0.0 && lp <= t {
        lp
    } else if lp <= 0.0 {
        lp + t
    } else {
        lp - t
    })
}
