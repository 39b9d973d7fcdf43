//! Jacobi elliptic functions `sn`, `cn`, `dn`, the amplitude `am` and the
//! integral `D(am u | m) = ∫₀ᵘ sn²(t | m) dt`, for a real parameter
//! `m ∈ [0, 1]` (DLMF §22.2, §22.16, §19.2.6).
//!
//! Written by hand: no well-kept Rust crate provides the Jacobi *functions*
//! (`ellip` provides the integrals: Carlson's `R_F`, `R_D` give the
//! incomplete `F` and `D`; the complete `K`, `D` come from the Landen
//! sequence below, which is the AGM of DLMF 19.8). The method is the descending Landen (Gauss) transformation,
//! DLMF 22.7.1–22.7.3, applied after reducing `u` to `[-K/2, K/2]` with the
//! quarter-period shift DLMF 22.4.3 so that `cn` and `dn` keep full relative
//! accuracy near their small values.
//!
//! Convention, fixed once: the second argument is always the **parameter**
//! `m = k²` and its complement `mc = 1 - m` is carried separately, so that
//! `m` within rounding of 1 (the borderline elastica) loses nothing.

use crate::error::Error;

/// Landen descent stops once the modulus `k_n` of the transformed problem is
/// below this: then `m_n = k_n² < 1e-18` and `sn(u|m_n) = sin u` to within
/// `m_n·|u|/4`, far below one ulp for the reduced `|u| ≤ K/2`.
const LANDEN_STOP: f64 = 1e-9;

/// Upper bound on Landen levels. The complementary modulus at least halves
/// its exponent per level (`k'_{n+1} = 2√k'_n/(1+k'_n)`), so even `mc` = the
/// smallest subnormal needs 12 levels (tested); small, since every curve
/// carries these arrays and is copied by value.
const MAX_LANDEN: usize = 14;

/// Above this many half periods an argument can no longer be reduced without
/// losing all digits of the phase; callers get an error instead of noise.
pub const MAX_HALF_PERIODS: f64 = 1e13;

/// Jacobi elliptic functions at one argument `u`, with the amplitude and the
/// `D`-integral, all *unreduced* (continuous in `u`):
/// `am(u + 2K) = am(u) + π`, `d(u + 2K) = d(u) + 2 D(m)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JacobiValues {
    /// `sn(u | m) = sin(am u)`.
    pub sn: f64,
    /// `cn(u | m) = cos(am u)`.
    pub cn: f64,
    /// `dn(u | m) = sqrt(1 - m sn²)`, always `> 0` for `m < 1`.
    pub dn: f64,
    /// `am(u | m)`, the amplitude: `u = F(am u | m)`.
    pub am: f64,
    /// `D(am u | m) = ∫₀ᵘ sn²(t|m) dt = (u - E(am u|m)) / m` (DLMF 19.2.6).
    pub d: f64,
}

/// A parameter `m ∈ [0, 1]` with everything about it precomputed: the
/// complete integrals and the Landen sequence. Evaluating at many `u` with
/// one `m` (sampling a curve) then costs one descent per point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JacobiParam {
    m: f64,
    mc: f64,
    /// `k' = sqrt(mc)`.
    kp: f64,
    /// `K(m)`; `+inf` when `mc == 0`.
    k: f64,
    /// `D(m) = ∫₀^K sn²`; `+inf` when `mc == 0`.
    d: f64,
    levels: usize,
    /// `k_n` for levels `1..=levels` (index 0 unused).
    kn: [f64; MAX_LANDEN + 1],
    /// `1 - k_n`, computed without cancellation.
    one_minus_kn: [f64; MAX_LANDEN + 1],
    /// `∏ (1 + k_n)`: the argument of the last level is `u / scale`.
    scale: f64,
}

impl JacobiParam {
    /// Precompute for parameter `m` and its complement `mc` (`m + mc = 1`
    /// up to rounding; pass `mc` computed without cancellation when `m` is
    /// near 1).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless `0 ≤ m ≤ 1`, `0 ≤ mc ≤ 1` and
    /// `|m + mc - 1| ≤ 1e-12`.
    #[inline(always)]
    pub fn new(m: f64, mc: f64) -> Result<Self, Error> {
        if !(0.0..=1.0).contains(&m) || !(0.0..=1.0).contains(&mc) || (m + mc - 1.0).abs() > 1e-12 {
            return Err(Error::OutOfRange { name: "m", value: m, expected: "parameter m in [0, 1] with mc = 1 - m" });
        }
        let kp = mc.sqrt();
        let mut p = JacobiParam {
            m,
            mc,
            kp,
            k: f64::INFINITY,
            d: f64::INFINITY,
            levels: 0,
            kn: [0.0; MAX_LANDEN + 1],
            one_minus_kn: [1.0; MAX_LANDEN + 1],
            scale: 1.0,
        };
        if mc > 0.0 {
            // Descending Landen: k_n = (1 − k'_{n−1})/(1 + k'_{n−1}); where k' is
            // near 1 written as k_{n−1}²/(1 + k'_{n−1})² so it does not cancel.
            // Each form uses only the well-determined one of m and mc.
            let (mut k_prev, mut kp_prev) = (m.sqrt(), kp);
            // Σ_{n≥1} 2^{n−1} c_n² / m, c_n = k_n·a_n, a_n = 1/∏(1 + k_i): the
            // AGM of DLMF 19.8.6 written in the Landen moduli.
            let (mut sum, mut pow2) = (0.0, 1.0);
            while (kp_prev < 0.5 || k_prev >= LANDEN_STOP) && p.levels < MAX_LANDEN {
                let one_plus = 1.0 + kp_prev;
                let kn =
                    if kp_prev < 0.5 { (1.0 - kp_prev) / one_plus } else { (k_prev / one_plus) * (k_prev / one_plus) };
                p.levels += 1;
                p.kn[p.levels] = kn;
                p.one_minus_kn[p.levels] = 2.0 * kp_prev / one_plus;
                p.scale *= 1.0 + kn;
                let c = kn / p.scale;
                sum += pow2 * (c * c / m);
                pow2 *= 2.0;
                kp_prev = 2.0 * kp_prev.sqrt() / one_plus;
                k_prev = kn;
            }
            // K = (π/2)∏(1 + k_n) (DLMF 19.8.5 by Landen, 19.8.12) and
            // D = (K − E)/m = K(1/2 + sum) (19.8.6: a sum of positive terms, no
            // cancellation); the truncation at k_N < 1e-9 is below 1e-18.
            p.k = std::f64::consts::FRAC_PI_2 * p.scale;
            p.d = p.k * (0.5 + sum);
        }
        Ok(p)
    }

    /// The parameter `m = k²`.
    pub fn m(&self) -> f64 {
        self.m
    }
    /// The complementary parameter `mc = 1 - m`.
    pub fn mc(&self) -> f64 {
        self.mc
    }
    /// `(K(m), D(m))` for `m < 1`, finite.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] at `m = 1` (`mc = 0`), where both are infinite.
    pub fn complete_integrals(&self) -> Result<(f64, f64), Error> {
        if self.mc > 0.0 {
            Ok((self.k, self.d))
        } else {
            Err(Error::OutOfRange {
                name: "m",
                value: self.m,
                expected: "m < 1 (mc > 0): K(m) and D(m) are infinite at m = 1",
            })
        }
    }

    /// Complete elliptic integral of the first kind `K(m)` (DLMF 19.2.8),
    /// the quarter period of `sn`; `+inf` for `m = 1`.
    pub fn quarter_period(&self) -> f64 {
        self.k
    }
    /// `D(m) = (K - E)/m = ∫₀^K sn²` (DLMF 19.2.6, complete); `+inf` for `m = 1`.
    pub fn complete_d(&self) -> f64 {
        self.d
    }

    /// `(sn, cn, dn)` for `0 ≤ u ≤ K/2` by the Landen descent.
    #[inline]
    fn landen(&self, u: f64) -> (f64, f64, f64) {
        let w = u / self.scale;
        let (mut s, mut c) = w.sin_cos();
        let kl = self.kn[self.levels];
        // dn at the last level: m_N < 1e-18, so 1 - m_N s²/2 is exact to rounding.
        let mut d = 1.0 - 0.5 * kl * kl * s * s;
        for n in (1..=self.levels).rev() {
            let kn = self.kn[n];
            let den = 1.0 + kn * s * s;
            let s_new = (1.0 + kn) * s / den;
            let c_new = c * d / den;
            // 1 - k s² = (1-k) + k c²: no cancellation when k ≈ 1, s ≈ 1.
            d = (self.one_minus_kn[n] + kn * c * c) / den;
            s = s_new;
            c = c_new;
        }
        (s, c, d)
    }

    /// Evaluate all functions at `u`.
    ///
    /// Special cases: `m = 0` gives `sin, cos, 1, u`; `m = 1` gives
    /// `tanh, sech, sech, gd(u)` (DLMF 22.5.ii).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] if `u` is not finite or more than
    /// [`MAX_HALF_PERIODS`] half periods from 0.
    pub fn eval(&self, u: f64) -> Result<JacobiValues, Error> {
        let (v, q) = self.eval_reduced(u)?;
        if self.mc == 0.0 {
            return Ok(v);
        }
        // The reduced sn, cn (before the sign flip of odd half periods).
        let sign = if q.rem_euclid(2.0) == 1.0 { -1.0 } else { 1.0 };
        Ok(JacobiValues { am: q * std::f64::consts::PI + (sign * v.sn).atan2(sign * v.cn), ..v })
    }

    /// As [`eval`](Self::eval) but without the amplitude (`am` is NaN where
    /// `m < 1`: its `atan2` is the one costly step the curve's closed form
    /// does not need), with the number `q` of half periods reduced.
    pub(crate) fn eval_reduced(&self, u: f64) -> Result<(JacobiValues, f64), Error> {
        if !u.is_finite() {
            return Err(Error::NonFinite { name: "u" });
        }
        if self.mc == 0.0 {
            return Ok((self.eval_m1(u), 0.0));
        }
        let half = 2.0 * self.k;
        let q = (u / half).round();
        if q.abs() > MAX_HALF_PERIODS {
            return Err(Error::OutOfRange { name: "u", value: u, expected: "|u| below 1e13 half periods 2K(m)" });
        }
        let r = u - q * half;
        let (sr, cr, dr) = if r.abs() <= 0.5 * self.k {
            let (s, c, d) = self.landen(r.abs());
            (s.copysign(r), c, d)
        } else {
            // Quarter-period shift DLMF 22.4.3 with t = K - |r| ∈ [0, K/2]:
            // sn(K - t) = cd t, cn(K - t) = k' sd t, dn(K - t) = k' nd t.
            let t = (self.k - r.abs()).max(0.0);
            let (s, c, d) = self.landen(t);
            ((c / d).copysign(r), self.kp * s / d, self.kp / d)
        };
        let odd = q.rem_euclid(2.0) == 1.0;
        let sign = if odd { -1.0 } else { 1.0 };
        let d_reduced = sr * sr * sr / 3.0 * carlson_rd(cr * cr, dr * dr);
        // sn, cn flip sign each half period; am = qπ + atan2(sr, cr) (in eval).
        Ok((JacobiValues { sn: sign * sr, cn: sign * cr, dn: dr, am: f64::NAN, d: 2.0 * q * self.d + d_reduced }, q))
    }

    /// Values at `u + h` from the values at `u` and at `h` by the addition
    /// theorems (DLMF 22.8.1–3; for `D`, DLMF 22.16.27 in the form
    /// `D(u+h) = D(u) + D(h) + sn u sn h sn(u+h)`). Each step rounds a few
    /// ulp, so a caller re-anchors with [`eval`](Self::eval) every few dozen
    /// steps. Requires `|h| ≤ K` (the amplitude is unwrapped against
    /// `am u + am h`, which is then within π/2 of `am(u + h)`).
    #[inline]
    pub fn add(&self, a: &JacobiValues, h: &JacobiValues) -> JacobiValues {
        let m = self.m;
        // 1 − m sn²a sn²h as mc + m (cn²a + sn²a cn²h): free of cancellation.
        let den = self.mc + m * (a.cn * a.cn + a.sn * a.sn * h.cn * h.cn);
        let sn = (a.sn * h.cn * h.dn + h.sn * a.cn * a.dn) / den;
        let cn = (a.cn * h.cn - a.sn * h.sn * a.dn * h.dn) / den;
        let dn = (a.dn * h.dn - m * a.sn * h.sn * a.cn * h.cn) / den;
        let guess = a.am + h.am;
        let off = sn.atan2(cn) - guess;
        let am = guess + (off - std::f64::consts::TAU * (off / std::f64::consts::TAU).round());
        JacobiValues { sn, cn, dn, am, d: a.d + h.d + a.sn * h.sn * sn }
    }

    /// `m = 1`: hyperbolic limit, no period.
    fn eval_m1(&self, u: f64) -> JacobiValues {
        let sn = u.tanh();
        let sech = 1.0 / u.cosh();
        let d = if u.abs() >= 0.5 {
            u - sn
        } else {
            // u - tanh u cancels for small u; the Carlson form does not.
            sn * sn * sn / 3.0 * carlson_rd(sech * sech, sech * sech)
        };
        JacobiValues { sn, cn: sech, dn: sech, am: 2.0 * (0.5 * u).tanh().atan(), d }
    }

    /// Inverse: the argument `u ∈ (-2K, 2K]` with `sn u = sn`, `cn u = cn`
    /// (`sn² + cn² = 1`), i.e. `u = F(atan2(sn, cn) | m)` (DLMF 19.25.5,
    /// `F(φ|m) = sin φ · R_F(cos²φ, 1 - m sin²φ, 1)`).
    pub fn arg_from(&self, sn: f64, cn: f64) -> f64 {
        if self.mc == 0.0 {
            return sn.atanh();
        }
        let dn2 = self.mc + self.m * cn * cn;
        let f = if sn == 0.0 { 0.0 } else { sn * carlson_rf(cn * cn, dn2) };
        if cn >= 0.0 {
            f
        } else {
            // F(π - φ) = 2K - F(φ); sn = 0, cn < 0 is u = 2K.
            let side = if sn < 0.0 { -1.0 } else { 1.0 };
            side * 2.0 * self.k - f
        }
    }
}

/// Below this `max(x, y)`, `R_F(x, y, 1)` is its logarithmic limit to
/// all digits (the next term is `O(max(x, y)·ln)`).
const RF_LOG_LIMIT: f64 = 1e-40;

/// `R_F(x, y, 1)` (DLMF 19.16.1) for `x, y ≥ 0`, not both 0; for tiny `x, y`
/// the limit `ln(4/(√x + √y))` (DLMF 19.27.3), where `ellip`'s iteration
/// does not converge (arguments near the subnormal range, as at the
/// curvature zero of a nearly straight line with tension).
#[inline]
fn carlson_rf(x: f64, y: f64) -> f64 {
    if x.max(y) < RF_LOG_LIMIT {
        return (4.0 / (x.sqrt() + y.sqrt())).ln();
    }
    ellip::elliprf(x, y, 1.0).unwrap_or(f64::NAN)
}

/// `R_D(x, y, 1)` (DLMF 19.16.5) for `x, y ≥ 0`, not both 0.
#[inline]
fn carlson_rd(x: f64, y: f64) -> f64 {
    ellip::elliprd(x, y, 1.0).unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + b.abs())
    }

    #[test]
    fn circular_and_hyperbolic_limits() {
        let p0 = JacobiParam::new(0.0, 1.0).unwrap();
        let p1 = JacobiParam::new(1.0, 0.0).unwrap();
        for &u in &[-7.3, -1.0, -0.2, 0.0, 0.4, 1.3, 2.9, 11.0] {
            let a = p0.eval(u).unwrap();
            assert!(close(a.sn, u.sin(), 1e-15) && close(a.cn, u.cos(), 1e-15));
            assert!(close(a.dn, 1.0, 1e-16) && close(a.am, u, 1e-15));
            assert!(close(a.d, 0.5 * (u - u.sin() * u.cos()), 1e-14));
            let b = p1.eval(u).unwrap();
            assert!(close(b.sn, u.tanh(), 1e-15) && close(b.cn, 1.0 / u.cosh(), 1e-15));
            assert!(close(b.am, u.sinh().atan(), 1e-15));
            assert!(close(b.d, u - u.tanh(), 1e-14));
        }
    }

    #[test]
    fn pythagorean_identities_and_inverse() {
        for &m in &[1e-12, 0.1, 0.5, 0.9, 0.999999, 1.0 - 1e-14] {
            let p = JacobiParam::new(m, 1.0 - m).unwrap();
            for i in -40..=40 {
                let u = 0.173 * i as f64 * p.quarter_period().min(30.0);
                let v = p.eval(u).unwrap();
                // Each Landen level rounds ~2 ulp and there are at most 8 here.
                assert!((v.sn * v.sn + v.cn * v.cn - 1.0).abs() < 8e-15);
                assert!((v.dn * v.dn + m * v.sn * v.sn - 1.0).abs() < 8e-15);
                // sin(am) carries the identity error above plus ulp(|am|).
                let tol = 8e-15 + 4e-16 * v.am.abs();
                assert!((v.sn - v.am.sin()).abs() < tol && (v.cn - v.am.cos()).abs() < tol);
                let r = p.eval(p.arg_from(v.sn, v.cn)).unwrap();
                assert!((r.sn - v.sn).abs() < 1e-14 && (r.cn - v.cn).abs() < 1e-14);
            }
        }
    }

    /// K and D from the Landen sequence against Carlson's `R_F(0, mc, 1)` and
    /// `R_D(0, mc, 1)/3` (duplication, an independent algorithm), to a few ulp.
    #[test]
    fn complete_integrals_match_carlson() {
        assert_eq!(JacobiParam::new(1.0, 5e-324).unwrap().levels, 12);
        let mut mcs = vec![5e-324, 1e-300, 1e-100, 1e-20, 1e-12, 1e-6, 1.0 - 1e-300, 1.0 - 1e-12, 1.0];
        mcs.extend((1..100).map(|i| i as f64 / 100.0));
        for mc in mcs {
            let m = if mc == 1.0 { 0.0 } else { 1.0 - mc };
            let p = JacobiParam::new(m, mc).unwrap();
            let k = ellip::elliprf(0.0, mc, 1.0).unwrap();
            let d = ellip::elliprd(0.0, mc, 1.0).unwrap() / 3.0;
            assert!((p.quarter_period() - k).abs() <= 2e-15 * k, "K at mc = {mc}: {} vs {k}", p.quarter_period());
            assert!((p.complete_d() - d).abs() <= 2e-15 * d, "D at mc = {mc}: {} vs {d}", p.complete_d());
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(JacobiParam::new(-0.1, 1.1).is_err());
        assert!(JacobiParam::new(0.5, 0.6).is_err());
        assert!(JacobiParam::new(f64::NAN, 0.5).is_err());
        let p = JacobiParam::new(0.5, 0.5).unwrap();
        assert!(p.eval(f64::INFINITY).is_err());
        assert!(p.eval(1e300).is_err());
    }
}
